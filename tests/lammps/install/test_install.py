"""cmake --install into a prefix: 'lmp' found by name on the PATH runs a
DAMAGE-SPH example (examples/wave), and Debian's python3 imports the
installed dsph module and registers the styles."""

import os
import shutil
import subprocess
import sys
import tempfile

from lmprun import run, check, fail, verify_lines, check_workdir, example_tree

build = os.environ.get("DSPH_BUILD_DIR", "")
if not os.path.exists(os.path.join(build, "CMakeCache.txt")):
    fail("no build folder at '{}'".format(build))
prefix = tempfile.mkdtemp(prefix="dsph_prefix_")
p = subprocess.run(["cmake", "--install", build, "--prefix", prefix], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True)
check(p.returncode == 0, "cmake --install {} --prefix {}".format(build, prefix), p.stdout)
for f in ("bin/lmp", "lib/dsph/dsphplugin.so", "lib/python3/dist-packages/dsph.py",
          "lib/python3/dist-packages/libdsph_python.so"):
    check(os.path.exists(os.path.join(prefix, f)), "installed {}".format(f))

env = dict(os.environ, PATH=os.path.join(prefix, "bin") + os.pathsep + os.environ.get("PATH", ""))
found = shutil.which("lmp", path=env["PATH"])
check(found == os.path.join(prefix, "bin", "lmp"), "'lmp' on the PATH is the installed one ({})".format(found))

# the example by the name lmp, in a copy of examples/wave
top = example_tree(["wave"])
cwd = os.path.join(top, "examples", "wave")
with open(os.path.join(cwd, "in.wave")) as f:
    check_workdir(cwd, [f.read()])
p = subprocess.run(["lmp", "-in", "in.wave", "-log", "none"], cwd=cwd, env=env, stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
check(p.returncode == 0, "lmp -in in.wave (by name) ran", p.stdout)
v = verify_lines(p.stdout)
ref = verify_lines(run(os.path.join(cwd, "in.wave"), cwd=cwd))
check(v and v == ref, "same {} VERIFY lines as build/lmp".format(len(v)), p.stdout)

# the installed Python module, found on PYTHONPATH = PREFIX/lib/python3/dist-packages
code = ("import dsph, lammps; l = lammps.lammps(cmdargs=['-log','none','-screen','none']); "
        "print('registered', dsph.register(l), dsph.library_path())")
pyenv = dict(os.environ, PYTHONPATH=os.path.join(prefix, "lib", "python3", "dist-packages"))
pyenv.pop("DSPH_PYTHON_LIB", None)
p = subprocess.run([sys.executable, "-c", code], env=pyenv, stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True, cwd=top)
# as many styles as the package's own lmp lists under "DAMAGE-SPH styles"
h = subprocess.run(["lmp", "-h"], env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   universal_newlines=True, timeout=600).stdout
section = h.split("DAMAGE-SPH styles")[1].split("\n\n")[1]
nstyles = len([l for l in section.splitlines() if l.split()[:1] in (["pair_style"], ["fix"], ["compute"])])
check(p.returncode == 0 and "registered {} ".format(nstyles) + os.path.join(prefix, "lib") in p.stdout,
      "installed dsph module registers the {} styles lmp -h lists, from the installed library".format(nstyles),
      p.stdout)
shutil.rmtree(top, ignore_errors=True)
shutil.rmtree(prefix, ignore_errors=True)
