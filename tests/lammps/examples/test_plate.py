"""Oscillating cantilever plate (Gray, Monaghan & Swift 2001; SPEC section 7):
examples/plate/in.plate at reduced cost. Half a period (two zero crossings
of the first-mode modal velocity) at nh = 10 and nh = 14 particles across the
thickness, with the example's settings (cubic kernel, h = dx, artificial
viscosity 1 1, no artificial stress).

The thin-plate period is computed here from rho0, K, G of the material in
potentials/test_solids.dsph, and the constants in.plate types for its own
theory and masses must be the file's.

doc/validation/plate.md: the period converges at first order in 1/nh from
above (SPH plates are too soft near their free surfaces). Measured: +7.57 %
at nh = 10, +5.64 % at nh = 14 (ratio 0.745, 1/nh scaling gives 0.714);
checked: both longer than theory, within 8.5 % and 6.5 % (one percentage
point above the measured errors), the ratio of the errors in (0.6, 0.85),
and neither run gains energy (the artificial viscosity must win against
every growing mode)."""

import math
import os
from lmprun import run, verify_lines, check, example_copy
from dsph_inputs import material

here = example_copy("plate")    # in.plate runs in a temporary copy
MAT, L, H = "plate_gms", 0.2, 0.02
m = material(MAT)
E = 9.0 * m["K"] * m["G"] / (3.0 * m["K"] + m["G"])
nu = (3.0 * m["K"] - 2.0 * m["G"]) / (2.0 * (3.0 * m["K"] + m["G"]))
k = 1.87510407 / L    # first clamped-free mode
T = 2.0 * math.pi / math.sqrt(E * H ** 2 * k ** 4 / (12.0 * m["rho0"] * (1.0 - nu ** 2)))

res = {}
for nh in (10, 14):
    out = run(os.path.join(here, "in.plate"), cwd=here,
              variables={"nh": nh, "periods": 0.5, "mat": MAT, "L": L, "H": H})
    v = verify_lines(out).get("plate_period")
    check(v is not None, "nh={} prints a VERIFY plate_period line".format(nh), out)
    check(all(v[c] == m[c] for c in ("rho0", "K", "G")),
          "nh={}: rho0, K, G of in.plate ({:g}, {:g}, {:g}) are {}'s in the materials file".format(
              nh, v["rho0"], v["K"], v["G"], MAT), out)
    check(v["crossings"] >= 2, "nh={}: {} zero crossings of the modal velocity".format(
        nh, int(v["crossings"])), out)
    signed = (v["measured"] - T) / T
    check(signed > 0.0, "nh={}: period {:.6g} s longer than thin-plate theory {:.6g} s "
          "(SPH plate is softer, not stiffer)".format(nh, v["measured"], T), out)
    check(0.85 < v["energy_ratio"] <= 1.0,
          "nh={}: energy ratio after the run {:.4f} in (0.85, 1]".format(nh, v["energy_ratio"]), out)
    res[nh] = signed

check(res[10] < 0.085, "nh=10: rel. error {:.4f} < 0.085".format(res[10]))
check(res[14] < 0.065, "nh=14: rel. error {:.4f} < 0.065".format(res[14]))
ratio = res[14] / res[10]
check(0.6 < ratio < 0.85, "first-order convergence: error ratio nh=14/nh=10 {:.3f} in (0.6, 0.85) "
      "(1/nh: {:.3f})".format(ratio, 10.0 / 14.0))
