"""examples/energy/in.energy3d, the 3D free block without viscosity (13 x 9
x 9 steel-like particles, fundamental longitudinal mode), 20 periods, run
in a temporary copy of examples/energy. Its line

    VERIFY energy_balance gain=(E - E0)/E0 dissipated=Ediss/E0 residual=(E - E0 + Ediss)/E0

is checked against the target doc/validation/corrected.md sets for the
artificial-stress forms, |E - E0|/E0 < 0.5 %:
- without artificial stress and with the shifted form `0.6 4 shifted` the
  gain stays below it (documented after 20 periods: +1.29e-3 and +1.94e-3)
  and nothing is booked as dissipation;
- the standard form `0.3 4` gains far more (documented +1.70): the same
  check fails it, so the check can fail;
- the dissipative form `0.3 4 dissipative` never adds energy: gain < 0,
  the energy it removes booked as dissipation, residual below 1e-4
  (documented 3.5e-5).
The numbers printed must be those of the thermo output of the run: the
gain is recomputed here from its first and last ke + pe."""

import os

from lmprun import run, verify_lines, thermo, check, example_copy

TARGET = 5e-3
HERE = example_copy("energy")
INPUT = os.path.join(HERE, "in.energy3d")


def block(art):
    out = run(INPUT, cwd=HERE, variables={"art": art, "periods": 20})
    v = verify_lines(out).get("energy_balance")
    check(v is not None and v["periods"] == 20, "in.energy3d [{}] printed VERIFY energy_balance over 20 "
          "periods".format(art), out)
    rows = thermo(out)[-1]
    e0, e1 = rows[0]["v_etot"], rows[-1]["v_etot"]
    gain = (e1 - e0) / e0
    check(abs(gain - v["gain"]) <= 1e-3 * abs(gain) + 1e-8,
          "[{}] the printed gain {:.4e} is (E - E0)/E0 of the thermo output ({:.4e})".format(
              art, v["gain"], gain))
    check(abs(v["residual"] - (v["gain"] + v["dissipated"])) <= 2e-4 * max(abs(v["gain"]), 1e-4),
          "[{}] residual = gain + dissipated".format(art))
    return v


for art in ("off", "0.6 4 shifted"):
    v = block(art)
    check(abs(v["gain"]) < TARGET and v["dissipated"] == 0.0,
          "artstress {}: |E - E0|/E0 after 20 periods {:.3e} < {} (target), nothing dissipated".format(
              art, v["gain"], TARGET))

v = block("0.3 4")
check(v["gain"] > 100 * TARGET, "standard form 0.3 4: gains {:.3g} of E0, far above the target".format(v["gain"]))

v = block("0.3 4 dissipative")
check(v["gain"] < 0.0 and v["dissipated"] > 0.1 and abs(v["residual"]) < 1e-4,
      "dissipative: gain {:.3e}, dissipated {:.3e}, E - E0 + Ediss = {:.2e} E0 (< 1e-4)".format(
          v["gain"], v["dissipated"], v["residual"]))
