"""Elastic verification examples: P-wave speed (SPEC 7: < 1 % at >= 20
particles per wavelength, error falling with resolution) and total-energy
drift of free vibration without viscosity over 100 periods.

c_L = sqrt((K + 4G/3)/rho0) comes from potentials/test_solids.dsph (read
here); the constants the inputs type for their own use must be the file's.
Measured: speed error 5.05e-3 at 40 and 4.85e-4 at 80 particles per
wavelength, energy drift 3.87e-4 and largest excursion 5.27e-4; each is
checked at 1.5 times the measured value."""

import os
from lmprun import run, verify_lines, thermo, check, rel, example_tree
from dsph_inputs import material

ex = os.path.join(example_tree(["wave", "energy"]), "examples")    # temporary copies
steel = material("steel_like")


def check_constants(v, what):
    check(all(v[k] == steel[k] for k in ("rho0", "K", "G")),
          "{}: rho0, K, G of the input ({:g}, {:g}, {:g}) are steel_like's in the materials file"
          .format(what, v["rho0"], v["K"], v["G"]))


errs = {}
for ppw, tol in ((40, 7.5e-3), (80, 7.5e-4)):
    out = run(os.path.join(ex, "wave", "in.wave"), cwd=os.path.join(ex, "wave"),
              variables={"ppw": ppw})
    v = verify_lines(out)["wave_speed"]
    check_constants(v, "in.wave")
    errs[ppw] = rel(v["measured"], steel["cL"])
    check(errs[ppw] < tol, "wave speed at {} particles/wavelength {:.6g} m/s vs c_L = {:.6g} m/s of the "
          "file: rel. error {:.2e} < {}".format(ppw, v["measured"], steel["cL"], errs[ppw], tol))
check(errs[80] < errs[40], "error falls with resolution ({:.2e} -> {:.2e})".format(errs[40], errs[80]))

out = run(os.path.join(ex, "energy", "in.energy"), cwd=os.path.join(ex, "energy"))
v = verify_lines(out)["energy_drift"]
check_constants(v, "in.energy")
T = 2.0 * v["L"] / steel["cL"]    # fundamental longitudinal period of the free block
dt_T = 0.3 * 1.25 * 0.01 / steel["cL"] / T    # one step in periods (cfl h / c_L)
check(100.0 <= v["time"] / T < 100.0 + 2 * dt_T,
      "energy run covers {:.4f} periods 2 L / c_L of the file (100 and at most 2 steps)".format(v["time"] / T))
check(v["measured"] < 6e-4, "energy drift over 100 periods {:.2e} < 6e-4".format(v["measured"]))
etot = [row["v_etot"] for row in thermo(out)[-1]]
excursion = (max(etot) - min(etot)) / etot[0]
check(len(etot) > 300, "{} thermo samples over the run".format(len(etot)))
check(excursion < 8e-4, "largest excursion of the total energy {:.2e} < 8e-4".format(excursion))
