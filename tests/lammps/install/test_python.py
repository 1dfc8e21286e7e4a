"""Debian's python3-lammps with the package's styles (python/dsph.py,
build/libdsph_python.so): examples/python/damage_stress.py runs the notched
bar (examples/notch) from Python; its numpy arrays of damage and stress agree
with the dump the same input writes, and that dump is the one build/lmp
writes. The step count and particle count Python reports are those of the
build/lmp run of the same input (its last thermo line). Both runs work in
temporary copies of the example tree (lmprun.example_tree), potentials
included, so that the input's ../../potentials resolves inside each copy."""

import os
import shutil
import subprocess
import sys

import numpy as np

from lmprun import run, check, fail, thermo, example_tree, example_copy, SOURCE_DIR

lib = os.environ.get("DSPH_PYTHON_LIB", "")
if not os.path.exists(lib):
    fail("no libdsph_python.so at '{}'".format(lib))
try:
    import lammps  # noqa: F401
except ImportError:
    fail("python3-lammps is not installed (tools/setup-deps.sh installs it)")

top = example_tree(["notch"])
cwd = os.path.join(top, "examples", "notch")

script = os.path.join(SOURCE_DIR, "examples", "python", "damage_stress.py")
p = subprocess.run([sys.executable, script, "in.notch"], cwd=cwd, stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True, timeout=600,
                   env=dict(os.environ, DSPH_PYTHON_LIB=lib, PYTHONPATH=os.path.join(SOURCE_DIR, "python")))
out = p.stdout
check(p.returncode == 0, "damage_stress.py ran in.notch from Python", out)
line = [l for l in out.splitlines() if l.startswith("PYTHON ")]
check(len(line) == 1, "one PYTHON summary line: {}".format(line), out)
kv = dict(t.split("=") for t in line[0].split()[1:])
check(float(kv["max_damage"]) == 1.0 and int(kv["damaged"]) > 50,
      "the bar cracked: max damage 1, {} damaged particles".format(kv["damaged"]), out)

# the numpy arrays against the dump written by the same run (write_dump, %g)
npz = np.load(os.path.join(cwd, "damage_stress.npz"))
dump = np.loadtxt(os.path.join(cwd, "notch_final.dump"), skiprows=9)
order = np.argsort(npz["id"])
ids, D, S, s = npz["id"][order], npz["damage"][order], npz["deviatoric"][order], npz["stress"][order]
check(np.array_equal(ids, dump[:, 0].astype(int)), "same particle ids as the dump")
check(np.allclose(D, dump[:, 4], rtol=1e-5, atol=1e-6), "damage array = d_dsph_damage of the dump "
      "(max difference {:.1e})".format(np.abs(D - dump[:, 4]).max()))
n = len(ids)
check(int(kv["particles"]) == n, "Python reports the {} particles of its arrays".format(n))
check(S.shape == (n, 6) and s.shape == (n, 10), "deviatoric stress ({0}, 6), stress measures ({0}, 10)".format(n))
check(np.array_equal(s[:, 9], D), "column 10 of compute dsph/stress/atom is the damage array")
intact = D == 0
check(np.allclose(s[intact, 3:9] + s[intact, 0:1] * np.array([1, 1, 1, 0, 0, 0]), S[intact],
                  rtol=1e-9, atol=1e-6 * np.abs(S).max()),
      "intact particles: stress measures = -p I + S of the state arrays")

# the same input through build/lmp, in a copy of its own: the same dump,
# line for line, and the step and particle count of its last thermo line
ref = example_copy("notch")
last = thermo(run(os.path.join(ref, "in.notch"), cwd=ref))[-1][-1]
check(int(kv["step"]) == int(last["Step"]) and int(kv["particles"]) == int(last["Atoms"]),
      "Python's step {} and particle count {} are build/lmp's ({:.0f}, {:.0f})".format(
          kv["step"], kv["particles"], last["Step"], last["Atoms"]))
with open(os.path.join(cwd, "notch_final.dump")) as a, open(os.path.join(ref, "notch_final.dump")) as b:
    check(a.read() == b.read(), "Python and build/lmp write the same notch_final.dump")
shutil.rmtree(top, ignore_errors=True)
shutil.rmtree(os.path.dirname(os.path.dirname(ref)), ignore_errors=True)
