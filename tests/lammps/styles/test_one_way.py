"""The one-way pair/fix structure: fix dsph/integrate advances the state
from pre_force, pair_style dsph/solid only computes forces of the current
state, and the state (fix DSPH/STATE) outlives the integrator.

A notched rock bar (examples/notch) pulled apart at 0.3 m/s cracks during
the first 500 steps and goes on cracking to step 1000, so the checks below
see damage growing across the split.

- unfix + fix dsph/integrate in the middle of the run continues it exactly:
  KE, elastic, dissipated and fracture energy, damage fraction and opened
  cracks after 2 x 500 steps equal those of an uninterrupted 1000-step run
  to all 15 printed digits (a fresh state would lose the stress, the damage
  and the energy sums);
- rerun of a dump written at the end of the run changes no state value and
  reproduces the run's last force (fnorm) to 1e-12 (a rerun that advanced the
  state would change both); so does run 0, twice;
- minimize stops with a clear error (no potential energy to minimise);
- deleting the state (unfix DSPH_STATE) and then running stops with an
  error naming it."""

import os
import tempfile

from lmprun import run, check, fail, SOURCE_DIR

NOTCH = os.path.join(SOURCE_DIR, "examples", "notch", "in.notch")
POT = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")


def notch_input(tail):
    """in.notch up to (not including) its run, then `tail`."""
    text = open(NOTCH).read()
    head = text[:text.index("\nrun ")]
    return head + """
compute         pa all property/atom d_dsph_rho d_dsph_damage d2_dsph_stress[1] d2_dsph_stress[4]
compute         rsum all reduce sum c_pa[1] c_pa[2] c_pa[3] c_pa[4]
thermo_style    custom step c_en[1] c_en[2] c_en[4] c_en[6] c_en[8] f_int[6] fnorm c_rsum[1] c_rsum[2] c_rsum[3] c_rsum[4]
thermo_modify   norm no format float %.15g
thermo          500
""" + tail


def last_row(out, step):
    """The thermo row of `step`, last occurrence, as a list of strings."""
    rows = [l.split() for l in out.splitlines() if l.split()[:1] == [str(step)]]
    if not rows:
        fail("no thermo row for step {}".format(step), out)
    return rows[-1]


VARS = {"pot": POT, "v": 0.3}
REFIT = "fix             int all dsph/integrate density_band 0.9 1.1\n"

# 1. unfix + fix continues the same state
ref = run(notch_input("run 500\nrun 500\n"), variables=VARS)
cut = run(notch_input("run 500\nunfix int\n" + REFIT + "run 500\n"), variables=VARS)
a, b = last_row(ref, 1000), last_row(cut, 1000)
names = ["KE", "E_el", "dissipated", "damage fraction", "fracture", "opened", "fnorm"]
mid = last_row(ref, 500)
check(0.0 < float(mid[4]) < float(a[4]),
      "damage grows across the split (fraction {} at step 500, {} at 1000)".format(mid[4], a[4]))
for k, n in enumerate(names):
    check(a[k + 1] == b[k + 1], "unfix + fix dsph/integrate at step 500: {} at step 1000 is {} as "
          "uninterrupted ({})".format(n, b[k + 1], a[k + 1]), cut)
check(a[8:] == b[8:], "per-particle state sums at step 1000 identical", cut)

# 2. rerun and run 0 do not advance the state
tmp = tempfile.mkdtemp(prefix="dsph_oneway_")
dump = os.path.join(tmp, "end.dump")
out = run(notch_input("""run 500
write_dump all custom {d} id x y z vx vy vz modify format float %.17g
variable s1 equal c_rsum[1]
variable s3 equal c_rsum[3]
variable f0 equal fnorm
print "BEFORE $(v_s1:%.17g) $(v_s3:%.17g) $(v_f0:%.17g)"
rerun {d} dump x y vx vy
print "AFTER $(v_s1:%.17g) $(v_s3:%.17g) $(v_f0:%.17g)"
run 0
run 0
print "RUN0 $(v_s1:%.17g) $(v_s3:%.17g) $(v_f0:%.17g)"
""".format(d=dump)), variables=VARS, cwd=tmp)


def printed(tag):
    rows = [l.split()[1:] for l in out.splitlines() if l.startswith(tag + " ")]
    if not rows:
        fail("no {} line".format(tag), out)
    return [float(x) for x in rows[-1]]


before, after, run0 = printed("BEFORE"), printed("AFTER"), printed("RUN0")
check(before[:2] == after[:2] and before[:2] == run0[:2],
      "rerun and run 0 leave the state unchanged (sum rho {:.17g}, sum S_xx {:.6g})".format(
          before[0], before[1]), out)
for tag, vals in (("rerun", after), ("run 0", run0)):
    rel = abs(vals[2] - before[2]) / before[2]
    check(rel < 1e-12, "{} reproduces the run's last force: fnorm {:.12g} vs {:.12g} (rel {:.1e} < 1e-12)".format(
        tag, vals[2], before[2], rel), out)

# 3. minimize is refused
out = run(notch_input("minimize 1e-8 1e-8 100 1000\n"), variables=VARS, expect_fail=True)
check("cannot be used with minimize" in out, "minimize stops with the dsph/solid error", out)

# 4. the state deleted, the next run stops and says so
out = run(notch_input("run 10\nunfix DSPH_STATE\nrun 10\n"), variables=VARS, expect_fail=True)
check("DSPH_STATE" in out and "deleted" in out, "a run after 'unfix DSPH_STATE' names the missing state", out)
