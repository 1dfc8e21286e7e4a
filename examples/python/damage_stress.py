#!/usr/bin/python3
"""Run a DAMAGE-SPH input from Python (Debian's python3-lammps) and read the
per-particle damage and stress as numpy arrays.

    cd examples/notch && PYTHONPATH=../../python /usr/bin/python3 ../python/damage_stress.py in.notch

(PYTHONPATH: the dsph module of the source tree; not needed once cmake
--install has put it on Debian's python3 path.)

Prints the number of particles, the largest damage, how many particles are
damaged, the largest von Mises stress (compute dsph/stress/atom: the acting
stress) and the largest deviatoric stress component of fix dsph/integrate,
and writes the arrays with the particles' ids to damage_stress.npz.
"""

import sys

import numpy as np
from lammps import lammps

import dsph

inp = sys.argv[1] if len(sys.argv) > 1 else "in.notch"
lmp = lammps(cmdargs=["-log", "none", "-screen", "none", "-nocite"])
dsph.register(lmp)
lmp.file(inp)

nlocal = lmp.extract_global("nlocal")
ids = np.array(lmp.numpy.extract_atom("id", nelem=nlocal))
D = dsph.damage(lmp)                 # fix dsph/integrate's d_dsph_damage
S = dsph.stress(lmp)                 # its deviatoric stress, xx yy zz xy xz yz
s = dsph.stress_measures(lmp)        # compute dsph/stress/atom: acting stress
vm = s[:, dsph.COLUMNS.index("von_mises")]
print("PYTHON particles={} max_damage={:.9g} damaged={} max_von_mises={:.9g} "
      "max_deviatoric={:.9g} step={}".format(len(D), D.max(), int((D > 0).sum()), vm.max(),
                                         np.abs(S).max(), lmp.extract_global("ntimestep")))
np.savez("damage_stress.npz", id=ids, damage=D, deviatoric=S, stress=s)
lmp.close()
