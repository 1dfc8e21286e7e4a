"""build/lmp is Debian's LAMMPS plus DAMAGE-SPH: same results as the system
lmp on a stock example (serial and 2 MPI ranks), and -h lists the package."""

import os
import re
import subprocess
from lmprun import run, thermo, check, SOURCE_DIR

here = os.path.dirname(os.path.abspath(__file__))
inp = os.path.join(here, "in.lj_melt")
system_lmp = os.environ.get("DSPH_SYSTEM_LMP", "/usr/bin/lmp")

for np in (1, 2):
    ours = thermo(run(inp, np=np))[-1][-1]
    ref = thermo(run(inp, np=np, lmp=system_lmp))[-1][-1]
    check(ours["Step"] == 100, "np={} LJ melt ran 100 steps".format(np))
    for col in ("Temp", "E_pair", "TotEng", "Press"):
        check(ours[col] == ref[col],
              "np={} {} identical to Debian lmp ({} vs {})".format(np, col, ours[col], ref[col]))

# -h: the package section lists every style of the style table
p = subprocess.run([os.environ.get("DSPH_LMP", "build/lmp"), "-h"], stdout=subprocess.PIPE,
                   stderr=subprocess.STDOUT, universal_newlines=True, timeout=600)
check(p.returncode == 0, "lmp -h exits 0")
check("* Pair styles:" in p.stdout, "lmp -h prints the stock LAMMPS help")
with open(os.path.join(SOURCE_DIR, "src", "DAMAGE-SPH", "dsph_styles.cpp")) as f:
    names = re.findall(r'\{"(dsph/[a-z/]+)"', f.read())
check(len(names) >= 6, "style table has {} entries".format(len(names)))
section = p.stdout.split("DAMAGE-SPH styles")[-1] if "DAMAGE-SPH styles" in p.stdout else ""
for n in names:
    check(n in section, "lmp -h lists {}".format(n), p.stdout[-3000:])
