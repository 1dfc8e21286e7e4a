"""dsphplugin.so built against LAMMPS 4 Feb 2025 (build/lammps-4Feb2025/)
in the 4Feb2025 LAMMPS of tools/build-lammps.sh: 'plugin load' registers
every style, LAMMPS_PLUGIN_PATH loads it without a command, and the
examples' VERIFY checks give the numbers of build/lmp (29Sep2021)."""

import os
import re

from lmprun import run, check, fail, thermo, SOURCE_DIR
from lammps2025 import compare_examples, style_table

host = os.environ.get("DSPH_LMP_2025", "")
so = os.environ.get("DSPH_PLUGIN_SO_2025", "")
if not os.path.exists(host):
    fail("no LAMMPS 4Feb2025 at '{}': run tools/build-lammps.sh".format(host))
if not os.path.exists(so):
    fail("no 4Feb2025 plugin at '{}'".format(so))

table = style_table()
os.environ.pop("LAMMPS_PLUGIN_PATH", None)
out = run("plugin load {}\nplugin list\n".format(so), lmp=host)
check("LAMMPS (4 Feb 2025" in out, "host is LAMMPS 4 Feb 2025", out)
listed = dict((n, k) for k, n in re.findall(r"^\s*\d+:\s+(\w+) style plugin (\S+)", out, re.M))
for name in table:
    check(name in listed, "plugin load: plugin list shows {} ({})".format(name, listed.get(name)), out)

# without the command: LAMMPS_PLUGIN_PATH names the folder of dsphplugin.so
out = run("plugin list\n", lmp=host)
check("dsph/solid" not in out, "without plugin load or LAMMPS_PLUGIN_PATH no style is there", out)
os.environ["LAMMPS_PLUGIN_PATH"] = os.path.dirname(so)
out = run("plugin list\n", lmp=host)
listed = dict((n, k) for k, n in re.findall(r"^\s*\d+:\s+(\w+) style plugin (\S+)", out, re.M))
for name in table:
    check(name in listed, "LAMMPS_PLUGIN_PATH: auto-loaded {}".format(name), out)

# auto_dt changes the timestep as fix dt/reset does, outputs included: a dump
# every 2 us of simulated time (dump_modify every/time) lands on the first
# step at or after each multiple, although the run starts at dt = 1 ns
here = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(here, "in.elastic_block")) as f:
    block = f.read()
block = block.replace("fix             int all dsph/integrate\n",
                      "fix             int all dsph/integrate auto_dt yes\n")
block = block.replace("timestep        3.0e-7\n", "timestep        1.0e-9\n"
                      "dump            d all custom 1 dump.t.* id\n"
                      "dump_modify     d every/time 2.0e-6 first yes\n")
block = block.replace("thermo_style    custom step ke pe press", "thermo_style    custom step time dt")
check("auto_dt yes" in block and "every/time" in block, "auto_dt input made from in.elastic_block")
import tempfile
tmp = tempfile.mkdtemp(prefix="dsph_dt_")
out = run(block, lmp=host, cwd=tmp, variables={"potdir": os.path.join(SOURCE_DIR, "potentials"),
                                               "steps": 60, "thermoevery": 1})
rows = thermo(out)[-1]
time_of = {int(r["Step"]): r["Time"] for r in rows}
dt = rows[-1]["Dt"]
check(dt > 1e-8, "auto_dt set the stable step {:.3g} s".format(dt), out)
dumped = sorted(int(f.split(".")[-1]) for f in os.listdir(tmp) if f.startswith("dump.t."))
expected = [0] + [s for s in sorted(time_of) if s > 0 and
                  int(time_of[s] / 2.0e-6 + 1e-9) > int(time_of[s - 1] / 2.0e-6 + 1e-9)]
check(len(dumped) >= 3 and dumped == expected,
      "dumps every 2 us after the dt changes: steps {} (expected {})".format(dumped, expected), out)

# the examples through the auto-loaded plugin
compare_examples(host)
