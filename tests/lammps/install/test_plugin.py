"""dsphplugin.so loads with 'plugin load' into a LAMMPS built with the PLUGIN
package (tools/build-lammps.sh), registers every style of the table, and
runs the elastic block to the same energies as build/lmp."""

import os
import re
from lmprun import run, thermo, check, fail, rel, SOURCE_DIR
from dsph_inputs import ELASTIC_BLOCK

host = os.environ.get("DSPH_PLUGIN_LMP", "")
so = os.environ.get("DSPH_PLUGIN_SO", "")
if not os.path.exists(host):
    fail("no PLUGIN-enabled LAMMPS at '{}': run tools/build-lammps.sh".format(host))

out = run("plugin load {}\nplugin list\n".format(so), lmp=host)
with open(os.path.join(SOURCE_DIR, "src", "DAMAGE-SPH", "dsph_styles.cpp")) as f:
    table = re.findall(r'\{"(dsph/[a-z/]+)"', f.read())
check(len(table) >= 6, "style table has {} entries".format(len(table)))
listed = re.findall(r"^\s*\d+:\s+(\w+) style plugin (\S+)", out, re.M)
for name in table:
    check(any(n == name for _, n in listed), "plugin list shows {}".format(name), out)
kinds = {n: k for k, n in listed}
check(kinds.get("dsph/solid") == "pair", "dsph/solid registered as a pair style", out)
check(kinds.get("dsph/integrate") == "fix", "dsph/integrate registered as a fix style", out)
check(kinds.get("dsph/stress/atom") == "compute", "dsph/stress/atom registered as a compute",
      out)

# a real run through the plugin: same energies as the driver
block = ELASTIC_BLOCK
v = {"potdir": os.path.join(SOURCE_DIR, "potentials"), "steps": 100}
via_plugin = thermo(run("plugin load {}\ninclude {}\n".format(so, block), lmp=host, variables=v))[-1][-1]
via_driver = thermo(run(block, variables=v))[-1][-1]
check(via_plugin["Step"] == 100, "plugin run completed 100 steps")
e_p, e_d = via_plugin["KinEng"] + via_plugin["PotEng"], via_driver["KinEng"] + via_driver["PotEng"]
# same objects, same LAMMPS source: identical (measured 0 difference)
check(rel(e_p, e_d) < 1e-12, "plugin and driver give the same energy ({:.17g} vs {:.17g}, rel {:.1e})".format(
    e_p, e_d, rel(e_p, e_d)))
