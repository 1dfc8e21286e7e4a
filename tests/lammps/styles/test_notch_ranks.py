"""The notched bar (examples/notch/in.notch: a crack opens at the notch and
the bar separates) on 1, 3 and 4 MPI ranks: the decomposition changes only
the order of the sums, so the runs must agree to round-off grown through
the fracture, not to a physical tolerance.

Compared with the 1-rank run, at the end (0.01 s, 10030 steps): the
damage fraction, the fracture dissipation, the kinetic and elastic energy
(compute dsph/energy), the number of opened particles, and per particle
(a dump of every particle at 17 digits, matched by the particle's lattice
site at the start, as the atom IDs depend on the decomposition) damage,
density and position.
Measured (at 452ae10, the crack-speed bound on): relative differences of
the global numbers at most 3.4e-12 (3 ranks) and 3.5e-12 (4 ranks),
largest per-particle |dD| 8.2e-13 and 4.4e-13, |drho|/rho 8.2e-13 and
6.7e-13, |dx| 2.1e-14 m; the opened count (44) and the 98 fully damaged
particles identical. (Before it, at 2e90903: 4.7e-12, |dD| 8.4e-14,
|drho|/rho 8.2e-13, |dx| 5.1e-14 m.) Checked at about 5 times the larger:
global numbers to 2.5e-11 relative, |dD| < 5e-12, |drho|/rho < 5e-12,
|dx| < 2.5e-13 m, the same opened count and the same fully damaged
particles. A crack that took another path on more ranks changes D by
O(1) somewhere and fails these at once."""

import os

import numpy as np

from lmprun import run, check, fail, patched_example

TOL_GLOBAL, TOL_D, TOL_RHO, TOL_X = 2.5e-11, 5e-12, 5e-12, 2.5e-13
REPORT = ('print "RANKS dfrac=$(c_en[6]:%.15g) efrac=$(c_en[8]:%.15g) ke=$(c_en[1]:%.15g) '
          'el=$(c_en[2]:%.15g) opened=$(f_int[6]) step=$(step)"\n'
          'write_dump all custom ranks.dump f_x0[1] f_x0[2] x y d_dsph_damage d_dsph_rho '
          'modify format float %.17g\n')
# the atom IDs create_atoms gives depend on the decomposition: particles are
# matched by their lattice site at the start of the run
START = "fix             x0 all store/state 0 x y\n"
RUN = "run             $(round(v_tend/dt))\n"
DX = 0.01


def notch(np_):
    cwd, path = patched_example("notch", "in.notch", RUN, START, "in.notch_ranks", append=REPORT)
    out = run(path, np=np_, cwd=cwd)
    line = [l for l in out.splitlines() if l.startswith("RANKS ")]
    if len(line) != 1:
        fail("no RANKS line from {} rank(s)".format(np_), out)
    kv = {k: float(v) for k, v in (t.split("=") for t in line[0].split()[1:])}
    with open(os.path.join(cwd, "ranks.dump")) as f:
        lines = f.read().splitlines()
    names = lines[8].split()[2:]
    a = np.array([l.split() for l in lines[9:]], dtype=float)
    a = a[np.lexsort((np.floor(a[:, 1] / DX), np.floor(a[:, 0] / DX)))]    # by lattice site
    dump = {n: a[:, k] for k, n in enumerate(names)}
    return kv, dump, out


ref, dref, out1 = notch(1)
check(ref["opened"] > 0 and ref["dfrac"] > 0.05,
      "1 rank: the bar cracks (damage fraction {:.4g}, {:.0f} opened)".format(ref["dfrac"], ref["opened"]), out1)
for np_ in (3, 4):
    kv, d, out = notch(np_)
    check(kv["step"] == ref["step"], "{} ranks: {:.0f} steps as on 1 rank".format(np_, kv["step"]), out)
    worst = max(abs(kv[k] - ref[k]) / abs(ref[k]) for k in ("dfrac", "efrac", "ke", "el"))
    check(worst < TOL_GLOBAL,
          "{} ranks: damage fraction {:.12g}, fracture dissipation {:.10g} J, KE {:.10g} J, elastic "
          "{:.10g} J as on 1 rank to {:.1e} (< {})".format(np_, kv["dfrac"], kv["efrac"], kv["ke"], kv["el"],
                                                          worst, TOL_GLOBAL), out)
    check(kv["opened"] == ref["opened"], "{} ranks: {:.0f} opened particles, as on 1 rank".format(
        np_, kv["opened"]))
    if not (np.array_equal(np.floor(d["f_x0[1]"] / DX), np.floor(dref["f_x0[1]"] / DX)) and
            np.array_equal(np.floor(d["f_x0[2]"] / DX), np.floor(dref["f_x0[2]"] / DX))):
        fail("{} ranks: the dump has particles at other lattice sites than on 1 rank".format(np_))
    dD = np.max(np.abs(d["d_dsph_damage"] - dref["d_dsph_damage"]))
    drho = np.max(np.abs(d["d_dsph_rho"] - dref["d_dsph_rho"]) / dref["d_dsph_rho"])
    dx = max(np.max(np.abs(d["x"] - dref["x"])), np.max(np.abs(d["y"] - dref["y"])))
    check(dD < TOL_D and drho < TOL_RHO and dx < TOL_X,
          "{} ranks: per particle max |dD| {:.1e} (< {}), |drho|/rho {:.1e} (< {}), |dx| {:.1e} m (< {})".format(
              np_, dD, TOL_D, drho, TOL_RHO, dx, TOL_X))
    same = np.array_equal(d["d_dsph_damage"] >= 1.0, dref["d_dsph_damage"] >= 1.0)
    check(same, "{} ranks: the same {} fully damaged particles".format(
        np_, int(np.sum(dref["d_dsph_damage"] >= 1.0))))
