"""Grady-Kipp damage under uniaxial strain at constant strain rate
(examples/gradykipp/in.gradykipp; SPEC sections 3 and 7): D(t) and the peak
of the damaged stress against the closed form, the integrator's error
against its first-order bound, the t0 -> 0 limit D_peak = 1/(m+4), and the
max_damage_step cap. Tolerances are stated next to each check
(doc/validation/damage.md has the measured numbers)."""

import math
import os
import re
import time

from lmprun import run, verify_lines, check, SOURCE_DIR

T_START = time.time()
EXAMPLE = os.path.join(SOURCE_DIR, "examples", "gradykipp", "in.gradykipp")
POT = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")


def gk(**variables):
    v = {"pot": POT}
    v.update(variables)
    return verify_lines(run(EXAMPLE, variables=v))


# ---- the example's material constants are those of the materials file ----
with open(POT) as f:
    line = [l.split() for l in f if l.split() and l.split()[0] == "gk_rock"]
check(len(line) == 1 and len(line[0]) == 6, "gk_rock is defined once, with 5 values (C_g default)")
rho0, K, G, k, m = (float(x) for x in line[0][1:])
with open(EXAMPLE) as f:
    src = f.read()
for name, val in (("rho0", rho0), ("K", K), ("G", G), ("kw", k), ("mw", m)):
    mm = re.search(r"^variable\s+%s\s+equal\s+(\S+)" % name, src, re.M)
    check(mm and float(mm.group(1)) == val, "in.gradykipp {} = {} as in test_solids.dsph".format(name, val))

# SPH velocity gradient of a linear field on the square lattice, cubic
# spline, h = 1.25 dx: sum_b V (x_ab)^2 (-dW/dr)/r  (1 in the continuum)
h = 1.25
sig2 = 10.0 / (7.0 * math.pi * h * h)


def dwdr(r, sig=sig2):
    """dW/dr of the cubic spline with normalisation sig (2D by default)"""
    q = r / h
    if q < 1.0:
        return sig * (-3.0 * q + 2.25 * q * q) / h
    if q < 2.0:
        return -0.75 * sig * (2.0 - q) ** 2 / h
    return 0.0


lattice = sum(-i * i * dwdr(math.hypot(i, j)) / math.hypot(i, j)
              for i in range(-3, 4) for j in range(-3, 4) if (i, j) != (0, 0))

# ---- default case: erate 2/s, dt = 0.25 of the stable step ----------------
r = gk()
check(r["gk_threshold"]["rel"] < 1e-12,
      "eps_min per particle = (V k)^(-1/m) = {} (round-off)".format(r["gk_threshold"]["eps_min"]))
ratio = r["gk_rate"]["ratio"]
# measured 1.001001; lattice sum 1.001046, finite strain lowers it by ~(K+2G/3)/M * eps ~ 4e-5
check(abs(ratio - lattice) < 2e-4,
      "effective strain rate / erate = {:.6f} is the lattice sum {:.6f} (to 2e-4)".format(ratio, lattice))
# the damage rate is 0 until the stress state passes eps_min; the first
# damaged step follows within 2 steps (1 for a rate taken at the step's end)
fd = r["gk_first_damage"]
check(0.0 < fd["steps_after_t0"] <= 2.0 + 1e-9,
      "first damaged step {:.3f} steps after t0 = eps_min/erate_eff".format(fd["steps_after_t0"]))


def damage_checks(res, label, nominal=True):
    for frac in ("0.2", "0.4", "0.6", "0.8", "1.0"):
        d = res["gk_damage_" + frac]
        # the trapezoidal update leaves only the step in which the threshold
        # is crossed, |error| <= dt r(t0)/2 < dt r(t)/2 (measured 0.08-0.14 of
        # dt r(t)); a first-order update lags ~0.6 dt r(t). 2e-4 for the
        # finite strain (O(eps) ~ 1e-4)
        check(d["err_s_eff"] <= 0.3 * d["bound_s"] + 2e-4,
              "{} t = t0 + {} (t1 - t0): D = {:.6f} vs closed form {:.6f}; |dD^(1/3)| = {:.2e} <= dt r(t) = "
              "0.3 x {:.2e} (lag {:.2f} steps)".format(label, frac, d["D"], d["D_cf_eff"], d["err_s_eff"], d["bound_s"],
                                                d["lag_steps"]))
        check(d["spread"] < 1e-10, "  core particles all in the same state (D spread {:.1e})".format(d["spread"]))
    p = res["gk_peak"]
    # the peak moves by less than a step: relative error <= dt/t_peak (+5e-4)
    tol = p["dt_over_t"] + 5e-4
    check(p["rel_t_eff"] <= tol and p["rel_sigma_eff"] <= tol,
          "{} stress peak t = {:.6e} s (closed form {:.6e}), sigma = {:.6e} Pa ({:.6e}): rel {:.1e}, {:.1e} "
          "<= dt/t_peak + 5e-4 = {:.1e}".format(label, p["t"], p["t_cf_eff"], p["sigma"], p["sigma_cf_eff"],
                                                p["rel_t_eff"], p["rel_sigma_eff"], tol))
    if nominal:
        check(p["rel_t_nominal"] <= tol + 1.5e-3 and p["rel_sigma_nominal"] <= tol + 1.5e-3,
              "  against the nominal-rate closed form: rel {:.1e}, {:.1e} (+1.5e-3 for the lattice sum)".format(
                  p["rel_t_nominal"], p["rel_sigma_nominal"]))
    return p


p = damage_checks(r, "dt")
check(abs(p["D"] - p["D_cf_eff"]) < 5e-3,
      "  D at the peak {:.5f} = closed form {:.5f} (threshold finite: not 1/(m+4) = {:.4f})".format(
          p["D"], p["D_cf_eff"], 1.0 / (m + 4.0)))
check(r["gk_cap"]["limited"] == 0, "max_damage_step 0.05 never active at this dt")

# ---- half the step: the error bound halves ----------------------------------
r2 = gk(dtfrac=0.125)
damage_checks(r2, "dt/2")
check(abs(r2["gk_damage_0.6"]["bound_s"] / r["gk_damage_0.6"]["bound_s"] - 0.5) < 1e-3,
      "the bound dt r(t) is first order in dt")

# ---- 3D: a bar periodic in y and z, V = dx^3 --------------------------------
# the same closed form; the damage phase lasts only ~40 steps here (k V is
# 1e22), so the step is 1/8 of the stable one (at 1/4 the threshold step's
# error, second order, is 0.3 dt r(t); at 1/8 it is 0.15)
sig3 = 1.0 / (math.pi * h ** 3)
lattice3 = sum(-i * i * dwdr(math.sqrt(i * i + j * j + l * l), sig3) / math.sqrt(i * i + j * j + l * l)
               for i in range(-3, 4) for j in range(-3, 4) for l in range(-3, 4) if (i, j, l) != (0, 0, 0))
r3d = gk(dim=3, dtfrac=0.125)
check(r3d["gk_threshold"]["rel"] < 1e-12,
      "3D: eps_min = (V k)^(-1/m) with V = dx^3 = {} (round-off)".format(r3d["gk_threshold"]["eps_min"]))
check(abs(r3d["gk_rate"]["ratio"] - lattice3) < 2e-4,
      "3D: effective strain rate / erate = {:.6f} is the simple-cubic lattice sum {:.6f} (to 2e-4)".format(
          r3d["gk_rate"]["ratio"], lattice3))
damage_checks(r3d, "3D", nominal=False)

# ---- t0 << t_peak: the SPEC limit D_peak = 1/(m+4) ------------------------
# the bare law: at 200/s the rate exceeds the crack-speed bound C_g/R_s,
# which the closed form does not have
r3 = gk(erate=200, dtfrac=0.005, climit="no")
p3 = r3["gk_peak"]
check(r3["gk_peak_t0zero"]["t0_over_tpeak"] < 0.25, "erate 200/s: t0/t_peak = {:.3f}".format(
    r3["gk_peak_t0zero"]["t0_over_tpeak"]))
tol3 = p3["dt_over_t"] + 5e-4
check(p3["rel_t_eff"] <= tol3 and p3["rel_sigma_eff"] <= tol3,
      "erate 200/s: peak vs closed form rel {:.1e}, {:.1e} <= {:.1e}".format(p3["rel_t_eff"], p3["rel_sigma_eff"],
                                                                          tol3))
# closed form with t0 gives 0.09897; 1/(m+4) = 0.1 is its t0 -> 0 limit
check(abs(p3["D"] - 1.0 / (m + 4.0)) < 0.003,
      "erate 200/s: D at the peak = {:.5f} ~ 1/(m+4) = {:.5f} (within 0.003)".format(p3["D"], 1.0 / (m + 4.0)))

# ---- the cap: at the stable step the D^(1/3) increment exceeds 0.05 --------
r4 = gk(dtfrac=1.0)
check(r4["gk_cap"]["limited"] > 0, "dt = stable step: cap active in {} particle-steps (f_ID[2])".format(
    int(r4["gk_cap"]["limited"])))
check(r4["gk_damage_0.8"]["err_s_eff"] > 10 * r["gk_damage_0.8"]["err_s_eff"],
      "  and then D lags the closed form far more than uncapped: |dD^(1/3)| = {:.3f} > 10 x {:.1e}".format(
          r4["gk_damage_0.8"]["err_s_eff"], r["gk_damage_0.8"]["err_s_eff"]))
check(r4["gk_cap"]["D_end"] == 1.0, "  D still reaches 1")

print("test_gradykipp runtime {:.1f} s".format(time.time() - T_START))
