"""examples/koyna/koyna_reservoir.in, short: the Koyna scene at dx = 2 m,
settled under gravity (and the water) for 1 s, then its one-cycle ground
pulse (0.25 s) and 0.05 s of free vibration, reservoir full (H_w =
91.75 m) and empty, one rank each, in a temporary copy of examples/koyna.

Checked against statics, from the force the held ground layer carries at
the end of the settling (fix setforce's total before zeroing, read after
the input zeroes the velocities), which is independent of fix
dsph/reservoir's own books:
- full: the ground takes the water's push, rho_w g H_w^2 / 2 per metre of
  dam (41.3 MN) in +x, and the weight of dam and base, -M g in y;
- empty: no horizontal force, the same weight;
- the water pushes the settled crest downstream of the empty dam's
  (measured 18 mm).
What is left of the settling transient sets the errors: with the input's
0.4 s of settling they were 5.1e-3 (full, x) and 1.0e-2 (empty, x, of the
full push); with 1 s, measured: full x 7.1e-5, y 2.5e-7; empty x 1.9e-4
of the full push, y 1.6e-5. Checked at about 3 times these.
And the input's energy balance of pulse and free vibration (W_ground +
W_h = dE + KE_water + viscous + residual), the residual recomputed here
from the terms it prints: measured 8.9e-5 (full) and 3.9e-4 (empty) of
|W_ground|, checked at 3e-4 and 1.2e-3."""

import os
import re

from lmprun import run, check, fail, patched_example

RHO_W, G, HW = 1000.0, 9.81, 91.75
F_WATER = 0.5 * RHO_W * G * HW ** 2
# (x: of the water's push, y: of the weight, balance: of |W_ground|)
TOL = {"full": {"x": 2.5e-4, "y": 1e-6, "balance": 3e-4},
       "empty": {"x": 6e-4, "y": 5e-5, "balance": 1.2e-3}}
VARS = {"dx": 2.0, "tsettle": 1.0, "tfree": 0.05}
HOLD = "unfix           hold\n"
PROBE = 'print "TEST hold fx=$(f_hold[1]:%.10g) fy=$(f_hold[2]:%.10g) msolid=$(mass(solid):%.10g)"\n'


def koyna(reservoir):
    cwd, path = patched_example("koyna", "koyna_reservoir.in", HOLD, PROBE, "in.reservoir_test")
    out = run(path, cwd=cwd, variables=dict(VARS, reservoir=reservoir))
    m = re.search(r"^TEST hold fx=(\S+) fy=(\S+) msolid=(\S+)", out, re.M)
    u0 = re.search(r"^RESERVOIR settled: reservoir \S+, crest at (\S+) m", out, re.M)
    b = re.search(r"^RESERVOIR balance: W_ground (\S+) \+ W_h (\S+) J = dE (\S+) \+ KE_water (\S+) \+ "
                  r"viscous (\S+) \+ residual (\S+) J", out, re.M)
    if not (m and u0 and b):
        fail("koyna_reservoir.in ({}): no TEST hold, settled or balance line".format(reservoir), out)
    return [float(x) for x in m.groups()], float(u0.group(1)), [float(x) for x in b.groups()], out


for reservoir in ("full", "empty"):
    tol = TOL[reservoir]
    (fx, fy, msolid), u0, bal, out = koyna(reservoir)
    ex = fx / F_WATER - 1.0 if reservoir == "full" else fx / F_WATER
    ey = fy / (-msolid * G) - 1.0
    if reservoir == "full":
        check(abs(ex) < tol["x"],
              "full: the held ground takes {:.6g} N in x, the water's rho_w g H_w^2/2 = {:.6g} N ({:+.2e}, "
              "tolerance {})".format(fx, F_WATER, ex, tol["x"]), out)
        u_full = u0
    else:
        check(abs(ex) < tol["x"], "empty: horizontal force on the ground {:.4g} N = {:.1e} of the full "
              "reservoir's push (< {})".format(fx, ex, tol["x"]), out)
        check(u_full > u0, "the water pushes the settled crest downstream: {:.4f} m full, {:.4f} m empty "
              "({:.1f} mm)".format(u_full, u0, 1e3 * (u_full - u0)))
    check(abs(ey) < tol["y"], "{}: the held ground carries {:.6g} N in y, the weight -M g of dam and base "
          "{:.6g} N ({:+.2e}, tolerance {})".format(reservoir, fy, -msolid * G, ey, tol["y"]), out)
    wg, wh, de, kew, visc, _ = bal
    resid = wg + wh - (de + kew + visc)
    check(wg != 0.0 and abs(resid) < tol["balance"] * abs(wg),
          "{}: W_ground {:.6g} + W_h {:.6g} J = dE {:.6g} + KE_water {:.6g} + viscous {:.6g} J, residual "
          "{:.3g} J = {:.2e} of |W_ground| (< {})".format(reservoir, wg, wh, de, kew, visc, resid,
                                                        resid / abs(wg), tol["balance"]), out)
