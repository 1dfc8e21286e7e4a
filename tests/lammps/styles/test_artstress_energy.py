"""Artificial stress without energy gain (pair_style dsph/solid artstress eps n
[standard|dissipative|shifted]).

Free plane-strain block of examples/energy (no viscosity), relative change
(E - E0)/E0 of kinetic + elastic energy; target |drift| < 0.5 % over 100
periods (the design target); checked at 1e-3, 2.3 times the drift measured
with the shifted form. Measured (doc/validation/corrected.md, "Artificial
stress at free surfaces", and again for this test):
  artstress off, 100 periods              +3.87e-4
  0.6 4 shifted, 100 periods              +4.26e-4
  0.3 4 (standard), 10 periods            +5.27 (the test needs > 0.5: it can fail)
  0.3 4 dissipative, 10 periods           -0.725, dissipated 0.725, balance residual 4.8e-6
                                          (checked at 2e-5)
Colliding rings of examples/rings at dx = 2 mm with 0.6 4 shifted: clumped
fraction 0, smallest distance 0.649 dx, restitution 0.720, 1 ring1-ring2 pair
left (the criteria of test_rings.py for the standard form).
"""

import os
from lmprun import run, verify_lines, check, example_copy, SOURCE_DIR

ex = os.path.join(SOURCE_DIR, "examples")
energy_dir = example_copy("energy")    # in.energy runs in a temporary copy
TARGET = 5e-3    # |E - E0| / E0 over 100 periods: the documented target
TOL_SHIFTED = 1e-3    # 2.3 x the measured 4.26e-4 of 0.6 4 shifted


def block(art, periods):
    out = run(os.path.join(energy_dir, "in.energy"), cwd=energy_dir,
              variables={"art": art, "periods": periods})
    v = verify_lines(out)
    check("energy_balance" in v, "in.energy [{}] printed VERIFY energy_balance".format(art), out)
    return v["energy_balance"]


off = block("off", 100)
shifted = block("0.6 4 shifted", 100)
check(abs(shifted["gain"]) < TOL_SHIFTED,
      "shifted: |E - E0|/E0 over 100 periods {:.3e} < {} (target {})".format(shifted["gain"], TOL_SHIFTED,
                                                                           TARGET))
check(abs(shifted["gain"] - off["gain"]) < 2e-4,
      "shifted: drift {:.3e} within 2e-4 of the drift without artificial stress {:.3e}".format(
          shifted["gain"], off["gain"]))
check(shifted["dissipated"] == 0.0, "shifted: nothing booked as dissipation (no viscosity)")

standard = block("0.3 4", 10)
check(standard["gain"] > 0.5,
      "standard form gains energy: (E - E0)/E0 over 10 periods {:.3f} > 0.5".format(standard["gain"]))

diss = block("0.3 4 dissipative", 10)
check(diss["gain"] < 0.0 and diss["dissipated"] > 0.0,
      "dissipative: never adds energy (gain {:.3e}, dissipated {:.3e})".format(diss["gain"],
                                                                            diss["dissipated"]))
check(abs(diss["residual"]) < 2e-5,
      "dissipative: its work is booked as dissipation, E - E0 + Ediss = {:.2e} E0 (< 2e-5, measured "
      "4.8e-6)".format(diss["residual"]))

# rings: the shifted form still stops the clumping and lets the rings rebound
pot = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
out = run(os.path.join(ex, "rings", "in.rings"),
          variables={"dx": 0.002, "tend": 0.05, "threshold": 0.01, "writedata": "no", "pot": pot,
                     "art": "0.6 4 shifted"})
r = verify_lines(out).get("rings_instability")
check(r is not None, "in.rings printed VERIFY rings_instability", out)
check(r["measured"] < 0.01 and r["unstable"] == 0,
      "rings, shifted: clumped fraction {:.4f} < 0.01".format(r["measured"]))
check(r["min_dist_dx"] > 0.5, "rings, shifted: smallest pair distance {:.3f} dx > 0.5 dx".format(
    r["min_dist_dx"]))
check(r["restitution"] > 0.5, "rings, shifted: restitution {:.3f} > 0.5".format(r["restitution"]))
check(r["contacts"] <= 2, "rings, shifted: {:.0f} ring1-ring2 pairs within 2h at the end (<= 2)".format(
    r["contacts"]))
