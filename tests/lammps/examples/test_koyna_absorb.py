"""The Koyna scene with absorbing sides (examples/koyna/koyna.in -var sides
absorb): an elastic dam (-var damage off) on a 90 m base, 0.05 s settled,
0.2 s shaken, one rank.

Checks:
- the two side columns of the base carry the dashpots: one particle per
  row of the 16 m base on each side (16 + 16), the ground layer only under
  the base (90 x 3 particles);
- what the dashpots dissipate and absorb, against an estimate made here
  from the particles' velocities: the Lysmer-Kuhlemeyer force of the
  velocity the step evaluates forces with (fix dsph/integrate's v_eval,
  the half-step velocity) relative to the ground's, per particle
  F = -A rho0 (c_p v_rel,n n + c_s v_rel,t) with rho0, K, G of basalt read
  from potentials/koyna.dsph and A = dx x 1 m, times the velocity at the
  end of the step (relative to the ground for the dissipation, absolute
  for the energy taken out of the body), summed over the side columns
  every step and integrated in time (trapezoidal rule). fix dsph/absorb
  books its forces' work exactly whatever the forces are (see
  fix_dsph_absorb.cpp), so the energy balance below closes for any
  dashpot force; this estimate is what tells a wrong force (coefficient,
  impedance, normal, reference velocity). Measured 4.1e-6 (dissipated)
  and 9.0e-6 (absorbed) of the fix's values; checked at 2e-5. (With the
  same velocity in both factors the estimate is 6.4e-3 off: at this step
  a half kick of the dashpot alone changes the relative velocity of a
  boundary particle by dt/2 A rho0 c_p / m = 18 %.) The absorbed energy
  must be a sizeable share of the books (> 5 % of the work; measured
  10 %);
- the energy balance of koyna.in, with the energy the sides absorb booked:
  work by the ground = dE + viscous + fracture (+ friction) + absorbed +
  residual, the residual computed here from the terms the line reports,
  within 5e-4 of the work (measured 2.3e-4);
- a wrong value of `sides`, and `sides absorb` with a rigid base, stop
  with koyna.in's message."""

import math
import os
import re

import numpy as np

from lmprun import run, check, fail, example_copy
from dsph_inputs import material

HERE = example_copy("koyna")    # koyna.in runs in a temporary copy of examples/koyna
EXAMPLE = os.path.join(HERE, "koyna.in")
POT = os.path.join(os.path.dirname(os.path.dirname(HERE)), "potentials", "koyna.dsph")
VARS = {"tend": 0.2, "tsettle": 0.05, "img_every": 0, "tag": "k", "sides": "absorb",
        "base_w": 90, "damage": "off"}
DX = 1.0                        # koyna.in's default spacing: dashpot area dx x 1 m
TOL_DASHPOT = 2e-5              # 5 x the measured 4.1e-6
TOL_BALANCE = 5e-4              # 2 x the measured 2.3e-4

bas = material("basalt", POT)
RHO0 = bas["rho0"]
CP = bas["cL"]
CS = math.sqrt(bas["G"] / RHO0)

# the estimate, every step of the shaking run (inserted before it); the
# ground's velocity: the mean of its particles' (they move as one)
PROBE = """
compute         tst_ve all property/atom d2_dsph_v_eval[1] d2_dsph_v_eval[2]
variable        tst_vex atom c_tst_ve[1]
variable        tst_vey atom c_tst_ve[2]
compute         tst_g ground reduce ave v_tst_vex v_tst_vey
variable        tst_fx atom -{A}*{rho}*{cp}*(v_tst_vex-c_tst_g[1])
variable        tst_fy atom -{A}*{rho}*{cs}*(v_tst_vey-c_tst_g[2])
variable        tst_diss atom -(v_tst_fx*(vx-c_tst_g[1])+v_tst_fy*(vy-c_tst_g[2]))
variable        tst_abs atom -(v_tst_fx*vx+v_tst_fy*vy)
group           tst_sides union sidel sider
compute         tst_p tst_sides reduce sum v_tst_diss v_tst_abs
fix             tst_p all print 1 "$(dt:%.12g) $(c_tst_p[1]:%.12g) $(c_tst_p[2]:%.12g) $(f_absl[2]+f_absr[2]:%.12g) $(f_absl+f_absr:%.12g)" file dashpots.dat screen no
""".format(A=DX * 1.0, rho=repr(RHO0), cp=repr(CP), cs=repr(CS))
RUN = "run             $(round(v_tend/dt))\n"

with open(EXAMPLE) as f:
    text = f.read()
if text.count(RUN) != 1:
    fail("koyna.in has no single shaking run line '{}'".format(RUN.strip()))
inp = os.path.join(HERE, "in.koyna_absorb")
with open(inp, "w") as f:
    f.write(text.replace(RUN, PROBE + RUN) + '''
print "ABSORB sides $(count(sidel)) $(count(sider)) ground $(count(ground))"
''')
out = run(inp, np=1, cwd=HERE, variables=VARS)

m = re.search(r"^ABSORB sides (\d+) (\d+) ground (\d+)", out, re.M)
if not m:
    fail("no ABSORB line", out)
nl, nr, ng = int(m.group(1)), int(m.group(2)), int(m.group(3))
check(nl == 16 and nr == 16, "dashpots on the side columns: {} + {} particles (16 + 16)".format(nl, nr))
check(ng == 90 * 3, "ground layer only under the base: {} particles (270)".format(ng))

# ---- the dashpots against the estimate from the velocities ----------------
s = np.loadtxt(os.path.join(HERE, "dashpots.dat"))
dt, p_diss, p_abs, diss_fix, abs_fix = s.T
# one row per step, the first at the setup of the run: trapezoidal rule
diss_est = np.sum(0.5 * (p_diss[1:] + p_diss[:-1]) * dt[1:])
abs_est = np.sum(0.5 * (p_abs[1:] + p_abs[:-1]) * dt[1:])
ed = abs(diss_est - diss_fix[-1]) / abs(diss_fix[-1])
ea = abs(abs_est - abs_fix[-1]) / abs(abs_fix[-1])
check(diss_fix[-1] > 0.0 and ed < TOL_DASHPOT,
      "dissipated by the dashpots: fix {:.6g} J, from the velocities (rho0 c_p, rho0 c_s of basalt) "
      "{:.6g} J: {:.2e} apart (< {})".format(diss_fix[-1], diss_est, ed, TOL_DASHPOT))
check(ea < TOL_DASHPOT,
      "absorbed from the body: fix {:.6g} J, from the velocities {:.6g} J: {:.2e} apart (< {})".format(
          abs_fix[-1], abs_est, ea, TOL_DASHPOT))
check(np.all(np.diff(diss_fix) >= -1e-9 * abs(diss_fix[-1])),
      "the dissipated energy never decreases (the dashpots only dissipate)")

# ---- the balance of koyna.in ------------------------------------------------
# "KOYNA balance: W_ground W J = dE x + viscous x + ... + residual x J": every
# term the line lists on the right but the residual goes into the sum
b = re.search(r"^KOYNA balance: W_ground (\S+) J = (.*) J\s*$", out, re.M)
terms = dict((k, float(v)) for k, v in re.findall(r"(\w+) (\S+)", b.group(2))) if b else {}
if not b or not {"dE", "viscous", "absorbed", "residual"} <= set(terms):
    fail("no KOYNA balance line with dE, viscous, absorbed and residual", out)
W, absorbed = float(b.group(1)), terms["absorbed"]
booked = [k for k in terms if k != "residual"]
check(abs(absorbed) > 0.05 * abs(W), "the sides absorb {:.3g} J of {:.3g} J ground work (> 5 %)".format(absorbed, W))
check(abs(absorbed - abs_fix[-1]) <= 1e-5 * abs(absorbed),
      "the balance books the fixes' absorbed energy ({:.6g} J)".format(absorbed))
resid = W - sum(terms[k] for k in booked)
check(abs(resid) < TOL_BALANCE * abs(W),
      "balance with absorbing sides: W - ({}) = {:.3g} J = {:.2e} of the ground work (< {})".format(
          " + ".join(booked), resid, resid / W, TOL_BALANCE))

for bad, msg in (({"sides": "open"}, "sides must be ground or absorb"),
                 ({"base": "rigid"}, "sides absorb needs base elastic")):
    o = run(EXAMPLE, np=1, cwd=HERE, expect_fail=True, variables=dict(VARS, **bad))
    check(msg in o, "koyna.in -var {}: '{}'".format(" ".join("{} {}".format(*kv) for kv in bad.items()), msg), o)
print("PASS")
