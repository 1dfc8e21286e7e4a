"""DAMAGE-SPH as an in-tree package of LAMMPS 4 Feb 2025 (tools/install-in-lammps.sh,
-D PKG_DAMAGE-SPH=ON; built by tools/build-lammps.sh): the styles are built
in (lmp -h lists them, no plugin), and the examples' VERIFY checks give the
numbers of build/lmp (29Sep2021)."""

import os
import subprocess

from lmprun import check, fail
from lammps2025 import compare_examples, style_table

lmp = os.environ.get("DSPH_INTREE_LMP_2025", "")
if not os.path.exists(lmp):
    fail("no in-tree LAMMPS 4Feb2025 at '{}': run tools/build-lammps.sh".format(lmp))

os.environ.pop("LAMMPS_PLUGIN_PATH", None)
h = subprocess.run([lmp, "-h"], stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                   universal_newlines=True).stdout
check("DAMAGE-SPH" in h, "lmp -h lists the DAMAGE-SPH package", h[-3000:])
for name in style_table():
    check(name in h, "lmp -h lists {}".format(name), h[-3000:])

compare_examples(lmp)
