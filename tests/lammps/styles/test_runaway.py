"""A bad time step stops with a message instead of hanging.

A small block shaken at its base (the case that used to hang: with
timestep 0.01, about 150 times the stable step, the particles flew off, the
shrink-wrapped box grew without bound and the neighbour binning never
finished) and a single particle shot away from a resting block:
- at 150x the stable step the run does not start: an error names the ratio;
- at 1.5x it starts with a warning;
- let through (dt_max_ratio 0), it stops at once naming the runaway
  particle, before the neighbour build;
- two blocks flying apart at half the sound speed each, with a step small
  enough to pass the per-step checks, stop the run when the box has grown
  1000 times, at the step their flight predicts.
Where each case stops is checked by the step it names, not by the wall
time (which depends on the load of the machine; it is printed only); a case
that hangs instead is stopped by run()'s hang guard (600 s) and fails."""

import re
import time

from lmprun import run, check
from dsph_inputs import SOLIDS

SHAKEN = """
units           si
dimension       2
boundary        s s p
atom_modify     map array
lattice         sq 1.0 origin 0.5 0.5 0.0
region          box block 0 10 -3 6 -0.5 0.5
create_box      1 box
create_atoms    1 box
mass            1 2400.0
region          gr block INF INF -3 0 INF INF
group           ground region gr
pair_style      dsph/solid 1.0
pair_coeff      * * {solids} gk_rock_elastic
fix             int all dsph/integrate {fixargs}
fix             g ground dsph/ground sine x 1.0 10.0 0.0 y 1.0 10.0 0.0
timestep        {dt}
thermo          100
run             {steps}
"""
# stable step: 0.3 * 1.25 m / c_L, c_L = 3385 m/s
DT_STABLE = 0.3 * 1.25 / 3385.3



def timed(script, **kw):
    t0 = time.time()
    out = run(script, **kw)
    return out, time.time() - t0


out, wall = timed(SHAKEN.format(solids=SOLIDS, fixargs="", dt=0.01, steps=1000), expect_fail=True)
check("is 90.3 times the stable limit" in out and "dt_max_ratio 0" in out,
      "timestep 0.01 (90x stable) refused at setup in {:.1f} s".format(wall), out)

out, wall = timed(SHAKEN.format(solids=SOLIDS, fixargs="", dt=1.5 * DT_STABLE, steps=20))
check("WARNING: Fix dsph/integrate: timestep" in out and "exceeds the stable limit" in out,
      "1.5x the stable step runs with a warning ({:.1f} s)".format(wall), out)

out, wall = timed(SHAKEN.format(solids=SOLIDS, fixargs="dt_max_ratio 0", dt=0.01, steps=1000),
                  expect_fail=True)
check("runaway particle at step" in out and "moved" in out,
      "let through, the runaway stops naming the particle in {:.1f} s".format(wall), out)
line = [l for l in out.splitlines() if "runaway particle" in l][0]
check("particle " in line and "|v| =" in line, "the message names the particle and its speed: " + line.strip()[:160])
step = int(re.search(r"runaway particle at step (\d+)", line).group(1))
check(step <= 10, "it stops at once: at step {} of the 1000 asked for".format(step))

FLY = """
units           si
dimension       2
boundary        s s p
atom_modify     map array
lattice         sq 0.01 origin 0.5 0.5 0.0
region          box block 0 12 0 2 -0.5 0.5
create_box      1 box
region          a block 0 2 INF INF INF INF
region          b block 10 12 INF INF INF INF
create_atoms    1 region a
create_atoms    1 region b
mass            1 0.24
pair_style      dsph/solid 0.01 visc off artstress off
pair_coeff      * * {solids} gk_rock_elastic
neighbor        0.003 bin
group           a region a
group           b region b
fix             int all dsph/integrate
velocity        a set -1700.0 0.0 0.0 units box
velocity        b set 1700.0 0.0 0.0 units box
timestep        1.0e-6
run             40000
"""
out, wall = timed(FLY.format(solids=SOLIDS), expect_fail=True)
check("the simulation box grew from" in out and "x1000" in out,
      "two blocks flying apart at 0.5 c_L stop the run when the box has grown 1000x ({:.1f} s)".format(wall), out)
m = re.search(r"box grew from (\S+) to (\S+) m \(x1000\) since the start of the run at step (\d+)", out)
x0, x1, step = float(m.group(1)), float(m.group(2)), int(m.group(3))
# the box is shrink-wrapped at each neighbour list build (every few steps at
# this speed): it stops within a few steps after the extent passed 1000 x0,
# and that extent is the blocks' flight apart at 2 x 1700 m/s since step 0
flight = 2 * 1700.0 * 1.0e-6 * step
check(x1 > 1000.0 * x0 and x1 - 1000.0 * x0 < 4 * 2 * 1700.0 * 1.0e-6,
      "the box passed 1000 x {:.6g} m by less than 4 steps of flight: {:.6g} m".format(x0, x1))
check(abs(x1 - x0 - flight) < 4 * 2 * 1700.0 * 1.0e-6,
      "the box grew by the flight at 2 x 1700 m/s for the {} steps run: {:.6g} m vs {:.6g} m".format(
          step, x1 - x0, flight))
