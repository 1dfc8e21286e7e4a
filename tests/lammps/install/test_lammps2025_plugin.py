"""dsphplugin.so built against LAMMPS 4 Feb 2025 (build/lammps-4Feb2025/)
in the 4Feb2025 LAMMPS of tools/build-lammps.sh: 'plugin load' registers
every style, LAMMPS_PLUGIN_PATH loads it without a command, and the
examples' VERIFY checks give the numbers of build/lmp (29Sep2021)."""

import os
import re

from lmprun import run, check, fail, thermo, SOURCE_DIR
from dsph_inputs import ELASTIC_BLOCK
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

# auto_dt changes the timestep as fix dt/reset does, outputs included: a
# dump every 2 ms of simulated time (dump_modify every/time) lands on the
# first step at or after each multiple. The elastic block in rubber
# (c_L = 36 m/s, |v| up to 2.5 m/s): dt varies by 3 % over the run, enough
# to shift two of the 15 dumps by a step when the outputs are not told
# (measured with the output_reset_dt call removed: steps 40 and 219 for 41
# and 220)
with open(ELASTIC_BLOCK) as f:
    block = f.read()
for a, b in (("fix             int all dsph/integrate\n", "fix             int all dsph/integrate auto_dt yes\n"),
             ("timestep        3.0e-7\n", "timestep        1.0e-9\ndump            d all custom 1 dump.t.* id\n"
              "dump_modify     d every/time 2.0e-3 first yes\n"),
             ("thermo_style    custom step ke pe press", "thermo_style    custom step time dt"),
             ("mass 1 0.78", "mass 1 0.1"), ("steel_like", "rubber")):
    check(a in block, "in.elastic_block has '{}'".format(a.strip()))
    block = block.replace(a, b)
import tempfile
tmp = tempfile.mkdtemp(prefix="dsph_dt_")
out = run(block, lmp=host, cwd=tmp, variables={"potdir": os.path.join(SOURCE_DIR, "potentials"),
                                               "steps": 300, "thermoevery": 1})
rows = thermo(out)[-1]
time_of = {int(r["Step"]): r["Time"] for r in rows}
dts = [r["Dt"] for r in rows[1:]]
check(max(dts) / min(dts) > 1.02, "auto_dt varied dt from {:.4g} to {:.4g} s".format(min(dts), max(dts)), out)
dumped = sorted(int(f.split(".")[-1]) for f in os.listdir(tmp) if f.startswith("dump.t."))
expected = [0] + [s for s in sorted(time_of) if s > 0 and
                  int(time_of[s] / 2.0e-3 + 1e-9) > int(time_of[s - 1] / 2.0e-3 + 1e-9)]
check(len(dumped) >= 10 and dumped == expected,
      "dumps every 2 ms while dt changes: steps {} (expected {})".format(dumped, expected), out)

# the examples through the auto-loaded plugin
compare_examples(host)
