"""An elastic run of dsph/solid gives the same energies on 1, 2 and 4 MPI
ranks (1e-9 relative after 200 steps), with newton on and off, with half and
full neighbour lists, with neighbour rebuilds during the run, and in 3D."""

import os
from lmprun import run, thermo, check, rel, SOURCE_DIR
from dsph_inputs import ELASTIC_BLOCK

inp = ELASTIC_BLOCK
pot = os.path.join(SOURCE_DIR, "potentials")
TOL = 1e-9


def energies(np, **v):
    v.setdefault("potdir", pot)
    last = thermo(run(inp, np=np, variables=v))[-1][-1]
    pressures.append((np, dict(v), last["Press"]))
    return last["KinEng"], last["PotEng"], last["Step"]


pressures = []


ke1, pe1, step = energies(1)
check(step == 200, "ran 200 steps")
check(ke1 > 0 and pe1 > 0, "energies positive (ke {:.6g}, pe {:.6g})".format(ke1, pe1))
for np in (2, 4):
    ke, pe, _ = energies(np)
    check(rel(ke + pe, ke1 + pe1) < TOL,
          "np={} ke+pe {:.17g} vs np=1 {:.17g} (rel {:.2e} < {})".format(
              np, ke + pe, ke1 + pe1, rel(ke + pe, ke1 + pe1), TOL))
    check(rel(ke, ke1) < TOL, "np={} ke rel diff {:.2e}".format(np, rel(ke, ke1)))

# ghosts keep the density of the last force pass between neighbour rebuilds
# and get it anew after one: 2 ranks with a rebuild every 7 steps, the atoms
# sorted at each (so that the ghosts are refilled in a new order). Measured:
# 1e-15 relative; ghosts keeping their stale density after the rebuild give
# 3e-10 in ke+pe and 1.3e-8 in the pressure
TOL_REBUILD = 1e-12
ker, per, _ = energies(2, check="no", nevery=7, sort=7)
check(rel(ker + per, ke1 + pe1) < TOL_REBUILD,
      "np=2, rebuild and sort every 7 steps: ke+pe rel diff {:.2e} < {}".format(
          rel(ker + per, ke1 + pe1), TOL_REBUILD))
check(rel(pressures[-1][2], pressures[0][2]) < TOL_REBUILD,
      "np=2, rebuild and sort every 7 steps: pressure rel diff {:.2e} < {}".format(
          rel(pressures[-1][2], pressures[0][2]), TOL_REBUILD))

keo, peo, _ = energies(1, newton="off")
check(rel(keo + peo, ke1 + pe1) < TOL,
      "newton off vs on: rel diff {:.2e} < {}".format(rel(keo + peo, ke1 + pe1), TOL))
keo2, peo2, _ = energies(2, newton="off")
check(rel(keo2 + peo2, ke1 + pe1) < TOL,
      "newton off, 2 ranks vs newton on, 1 rank: rel diff {:.2e}".format(
          rel(keo2 + peo2, ke1 + pe1)))

kef, pef, _ = energies(1, neigh="full")
check(rel(kef + pef, ke1 + pe1) < TOL, "full list vs half list: rel diff {:.2e}".format(rel(kef + pef, ke1 + pe1)))
kef2, pef2, _ = energies(2, neigh="full")
check(rel(kef2 + pef2, ke1 + pe1) < TOL, "full list, 2 ranks: rel diff {:.2e}".format(rel(kef2 + pef2, ke1 + pe1)))

ke3, pe3, _ = energies(1, dim=3, nx=10, steps=100)
ke3b, pe3b, _ = energies(2, dim=3, nx=10, steps=100, newton="off")
check(ke3 > 0 and pe3 > 0, "3D block runs (ke {:.6g})".format(ke3))
check(rel(ke3b + pe3b, ke3 + pe3) < TOL,
      "3D: 2 ranks newton off vs 1 rank newton on: rel {:.2e}".format(rel(ke3b + pe3b, ke3 + pe3)))

# the virial (pair part of the pressure) is the same whichever way it is summed:
# r.F over owned+ghost atoms (half list, newton on) or per pair (newton off, full list)
p_ref = [p for np, v, p in pressures if np == 1 and "neigh" not in v and "newton" not in v and "dim" not in v][0]
check(abs(p_ref) > 1e3, "pressure is non-trivial ({:.6g} Pa)".format(p_ref))
for np, v, p in pressures:
    if "dim" in v:
        continue
    check(rel(p, p_ref) < 1e-8, "pressure np={} {} = {:.10g} vs {:.10g}".format(
        np, {k: x for k, x in v.items() if k != "potdir"}, p, p_ref))
