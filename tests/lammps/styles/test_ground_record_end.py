"""A run longer than its accelerogram (doc/fix_dsph_ground.rst, "Runs longer
than the record"): no error; after the last sample the ground acceleration
is zero and the ground coasts with its final velocity, with one warning,
printed at the first step past the end (not again in a later run), and none
when the run stops inside the record. With baseline linear the corrected
record ends at rest, so the ground then stays where it started."""

import os
import re
import tempfile
from lmprun import run, check, fail
from dsph_inputs import ground_input

tmp = tempfile.mkdtemp(prefix="dsph_record_end_")
DT = 0.001
# a = 1 m/s^2 for 0.1 s: at the end v = 0.1 m/s, u = 0.005 m
with open(os.path.join(tmp, "step.txt"), "w") as f:
    f.write("# t ax\n0.0 1.0\n0.05 1.0\n0.1 1.0\n")
# a triangle 0 -> 1 -> 0: baseline linear removes its mean (it is symmetric)
with open(os.path.join(tmp, "tri.txt"), "w") as f:
    f.write("0.0 0.0\n0.05 1.0\n0.1 0.0\n")

REPORT = 'print "GROUND t=$(time:%.17g) ux=$(f_g[5]:%.17g) vx=$(f_g[8]:%.17g) ax=$(f_g[11]:%.17g)"\n'
WARNING = "WARNING: Fix dsph/ground g: the record {} ends at t = 0.1 s; from here on the ground coasts"


def ground(out):
    rows = [dict(kv.split("=") for kv in line.split()[1:]) for line in out.splitlines()
            if line.startswith("GROUND ")]
    if not rows:
        fail("no GROUND line", out)
    return [{k: float(v) for k, v in r.items()} for r in rows]


def script(rec, runs, extra=""):
    s = ground_input("file {} {}".format(rec, extra), DT, "thermo 1000")
    for n in runs:
        s += "run {}\n".format(n) + REPORT
    return s


# inside the record: no warning
out = run(script("step.txt", [80]), cwd=tmp)
check("ends at" not in out, "a run inside the record does not warn", out)
g = ground(out)[-1]
check(abs(g["vx"] - 0.08) < 1e-12 and abs(g["ax"] - 1.0) < 1e-12,
      "inside the record: v = a t = {:.12g} m/s, a = {:.12g}".format(g["vx"], g["ax"]))

# past the end, over two runs: one warning, zero acceleration, coasting
out = run(script("step.txt", [150, 150]), cwd=tmp)
n = len(re.findall(re.escape(WARNING.format("step.txt")), out))
check(n == 1, "past the end: {} warning (expected 1, at the first step past 0.1 s)".format(n), out)
check(re.search(r"coasts with v = \(0\.1 0 0\) m/s", out) is not None,
      "the warning gives the final velocity 0.1 m/s", out)
for g in ground(out):
    t = g["t"]
    check(abs(g["ax"]) == 0.0, "t = {:.3g} s: ground acceleration 0 after the record".format(t))
    check(abs(g["vx"] - 0.1) < 1e-12, "t = {:.3g} s: ground velocity stays 0.1 m/s ({:.15g})".format(t, g["vx"]))
    u = 0.005 + 0.1 * (t - 0.1)
    check(abs(g["ux"] - u) < 1e-12, "t = {:.3g} s: u = 0.005 + 0.1 (t - 0.1) = {:.12g} m ({:.15g})".format(
        t, u, g["ux"]))

# baseline linear: the corrected record ends at rest where it started
out = run(script("tri.txt", [200], "baseline linear"), cwd=tmp)
check(WARNING.format("tri.txt") in out and "coasts with v = (" in out, "baseline linear: the same warning", out)
g = ground(out)[-1]
check(abs(g["vx"]) < 1e-14 and abs(g["ux"]) < 1e-14 and g["ax"] == 0.0,
      "baseline linear: the ground is at rest at its start after the record (u {:.2e}, v {:.2e})".format(
          g["ux"], g["vx"]))
