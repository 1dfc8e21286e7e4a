"""Outputs of the core styles against closed forms: compute dsph/stress/atom
on a prescribed state, the stable-timestep warning and auto_dt, Weibull
flaw thresholds (deterministic, independent of the MPI decomposition) and
the warning when the damage cap was active in a run."""

import math
import os
import tempfile
from lmprun import run, thermo, check, rel, example_copy, SOURCE_DIR

pot = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
K, G, RHO0 = 16.7e9, 8.1e9, 2400.0
HEAD = """units si
dimension 2
boundary p p p
atom_modify map array
lattice sq 0.01
region box block 0 8 0 8 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 0.24
"""

# --- compute dsph/stress/atom on a prescribed uniform state ----------------
S = [2.0e6, -1.0e6, -1.0e6, 1.5e6, 0.0, 0.0]      # deviatoric, xx yy zz xy xz yz
delta, D = -2.0e-4, 0.3                           # rho/rho0 - 1 (tension), damage
d = tempfile.mkdtemp(prefix="dsph_out_")
script = HEAD + """pair_style dsph/solid 0.01 visc off artstress off
pair_coeff * * {pot} gk_rock
fix int all dsph/integrate
set group all d_dsph_rho {rho}
set group all d_dsph_damage {D}
set group all d2_dsph_stress[1] {s[0]}
set group all d2_dsph_stress[2] {s[1]}
set group all d2_dsph_stress[3] {s[2]}
set group all d2_dsph_stress[4] {s[3]}
compute s all dsph/stress/atom
compute u all dsph/stress/atom stress undamaged
dump d all custom 1 {d}/s.dump id c_s[1] c_s[2] c_s[3] c_s[4] c_s[5] c_s[6] c_s[7] c_s[10] c_u[2] c_u[3]
dump_modify d format float %.17g
timestep 1e-7
run 0
""".format(pot=pot, rho=RHO0 * (1 + delta), D=D, s=S, d=d)
run(script)
row = [float(x) for x in open(os.path.join(d, "s.dump")).read().split("ITEM: ATOMS")[1].splitlines()[1].split()]
P = K * delta                                     # EOS pressure
sig = [-P + S[0], -P + S[1], -P + S[2], S[3], 0.0, 0.0]
# principal values of the in-plane block and zz
c, r = 0.5 * (sig[0] + sig[1]), math.hypot(0.5 * (sig[0] - sig[1]), sig[3])
l1, l2, l3 = c + r, c - r, sig[2]
th = 0.5 * math.atan2(2 * sig[3], sig[0] - sig[1])
n1 = (math.cos(th), math.sin(th))
n2 = (-math.sin(th), math.cos(th))
lam = [l1, l2]
lamd = [l * (1 - D) if l > 0 else l for l in lam]
l3d = l3 * (1 - D) if l3 > 0 else l3
sd = [lamd[0] * n1[0] ** 2 + lamd[1] * n2[0] ** 2, lamd[0] * n1[1] ** 2 + lamd[1] * n2[1] ** 2, l3d,
      lamd[0] * n1[0] * n1[1] + lamd[1] * n2[0] * n2[1]]


def vm(s):
    m = (s[0] + s[1] + s[2]) / 3
    dev = [s[0] - m, s[1] - m, s[2] - m]
    return math.sqrt(1.5 * (dev[0] ** 2 + dev[1] ** 2 + dev[2] ** 2 + 2 * s[3] ** 2))


check(rel(row[1], -(sd[0] + sd[1] + sd[2]) / 3) < 1e-10, "pressure of the damaged stress {:.6g}".format(row[1]))
check(rel(row[2], vm(sd)) < 1e-10, "von Mises (with zz) {:.6g} = {:.6g}".format(row[2], vm(sd)))
check(rel(row[3], max(lamd[0], lamd[1], l3d)) < 1e-10, "max principal {:.6g}".format(row[3]))
for k, name in enumerate(("sxx", "syy", "szz", "sxy")):
    check(abs(row[4 + k] - sd[k]) < 1e-6 * abs(l1), "{} {:.6g} = {:.6g}".format(name, row[4 + k], sd[k]))
check(row[8] == D, "damage column {}".format(row[8]))
check(rel(row[9], vm(sig)) < 1e-10, "undamaged von Mises {:.6g}".format(row[9]))
check(rel(row[10], l1) < 1e-10, "undamaged max principal {:.6g} = {:.6g}".format(row[10], l1))

# --- timestep: warning above the stable limit, and auto_dt ----------------
cL = math.sqrt((K + 4 * G / 3) / RHO0)
h = 1.25 * 0.01
base = HEAD + "pair_style dsph/solid 0.01\npair_coeff * * {} gk_rock_elastic\n".format(pot)
# 1.8x the stable step: a warning (from 3x on it is an error, test_runaway.py)
out = run(base + "fix int all dsph/integrate\ntimestep 2e-6\nrun 0\n")
check("exceeds the stable limit" in out, "a fixed timestep above cfl h/c_L warns")
out = run(base + "fix int all dsph/integrate\ntimestep 1e-7\nrun 0\n")
check("exceeds the stable limit" not in out, "a stable fixed timestep does not warn")
rows = thermo(run(base + "fix int all dsph/integrate auto_dt yes cfl 0.25\ntimestep 1e-5\n"
                  "thermo_style custom step dt f_int\nthermo_modify format float %.15g\nthermo 1\nrun 3\n"))[-1]
expect = 0.25 * h / cL
check(rel(rows[-1]["Dt"], expect) < 1e-9, "auto_dt sets dt = cfl h / c_L = {:.6g} ({:.6g})".format(
    expect, rows[-1]["Dt"]))
check(rel(rows[-1]["f_int"], expect) < 1e-9, "fix scalar = stable timestep")

# --- Weibull flaws: per-particle thresholds, decomposition-independent -----
def thresholds(seed, np):
    dd = tempfile.mkdtemp(prefix="dsph_flaw_")
    run(HEAD + """pair_style dsph/solid 0.01 flaws {seed}
pair_coeff * * {pot} gk_rock
fix int all dsph/integrate
timestep 1e-7
run 0
write_dump all custom {d}/e.dump id d_dsph_eps_min modify sort id format float %.17g
""".format(seed=seed, pot=pot, d=dd), np=np)
    lines = open(os.path.join(dd, "e.dump")).read().split("ITEM: ATOMS")[1].splitlines()[1:]
    return [float(l.split()[1]) for l in lines if l.strip()]


e1, e2, e7 = thresholds(7, 1), thresholds(7, 2), thresholds(8, 1)
det = (0.01 * 0.01 * 1.0e28) ** (-1.0 / 6.0)
check(len(set(e1)) == len(e1), "flaws: every particle has its own threshold ({} distinct)".format(len(set(e1))))
check(e1 == e2, "flaws: identical thresholds on 1 and 2 ranks")
check(e1 != e7, "flaws: another seed gives other thresholds")
med = sorted(e1)[len(e1) // 2]
# weakest flaw: P(eps1 <= e) = 1 - exp(-(e/det)^m): median = det (ln 2)^(1/m)
check(abs(med / (det * math.log(2) ** (1 / 6.0)) - 1) < 0.1,
      "flaws: median threshold {:.4g} ~ (ln 2)^(1/m) (Vk)^(-1/m) = {:.4g}".format(med, det * math.log(2) ** (1 / 6.0)))

# --- damage cap: reported at the end of the run ------------------------------
ex = example_copy("gradykipp")    # in.gradykipp runs in a temporary copy
out = run(os.path.join(ex, "in.gradykipp"), cwd=ex, variables={"dtfrac": 1.0})
check("the damage increment was capped" in out, "capped damage steps are reported in the log")
out = run(os.path.join(ex, "in.gradykipp"), cwd=ex)
check("the damage increment was capped" not in out, "no report when the cap never acted")

# --- a velocity changed between runs replaces the evaluation velocity --------
# block at rest in its reference state after a first run: with the stale
# evaluation velocity the setup viscous forces would not vanish
rows = thermo(run(HEAD + """pair_style dsph/solid 0.01 visc 1.0 1.0 artstress off
pair_coeff * * {pot} gk_rock_elastic
fix int all dsph/integrate
variable vx atom 2.0*sin(2*PI*x/0.08)
velocity all set v_vx 0 0
variable fabs atom abs(fx)+abs(fy)
compute fmax all reduce max v_fabs
thermo_style custom step c_fmax
thermo_modify format float %.17g
timestep 1e-7
run 20
velocity all set 0 0 0
set group all d_dsph_rho {rho0}
set group all d2_dsph_stress[1] 0.0
set group all d2_dsph_stress[2] 0.0
set group all d2_dsph_stress[3] 0.0
set group all d2_dsph_stress[4] 0.0
run 0
""".format(pot=pot, rho0=RHO0)))
check(rows[0][-1]["c_fmax"] > 0.0, "the first run has viscous and elastic forces ({:.3g} N)".format(
    rows[0][-1]["c_fmax"]))
check(rows[-1][-1]["c_fmax"] == 0.0,
      "zeroed velocities and stress between runs: no force in the next setup ({})".format(rows[-1][-1]["c_fmax"]))
