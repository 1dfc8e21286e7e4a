"""Stability map (doc/validation/stability.md): one point of each failure
class, run and classified by the map's own code (dsph_analysis.stability_map:
run_point, measure, classify), so that a method that should fail is seen to
fail, and one that should not is seen to pass.

Points (problem | formulation/artificial stress | CFL | resolution), the
numbers measured when the map was made, and what is asserted besides the
class (a margin from the class threshold, so that the class is not decided
by round-off):

- stable:   block | plain/off | 0.3 | nx 12: energy growth 1.8e-3 in 10
            periods; asserted growth < 5e-3, no clumping, no damage.
- energy:   block | plain/0.3 4 | 0.3 | nx 12: growth 0.20 (the artificial
            stress adds energy at free surfaces); asserted > 0.05.
- clumping: rings | plain/off | 0.3 | dx 2 mm: clumped fraction 0.13 (the
            rings' detector: a neighbour closer than dx/2); asserted > 0.05.
- damage:   rockblock | plain/0.3 4 | 0.3 | nx 24: damageable gk_rock whose
            exact strain amplitude is 0.6 eps_min, yet max D > 0 (the
            energy gained from the artificial stress, x4.1, breaks it; at nx 12
            the gain is x1.22 and D stays 0).
- blowup:   block | plain/off | 2.0 | nx 12: the runaway check of fix
            dsph/integrate stops the run within 20 steps (dt_max_ratio 0
            lets it start).
"""

import os

from lmprun import check, example_tree, SOURCE_DIR

from dsph_analysis import stability_map as sm

# the map runs its inputs in ROOT/examples/<problem>: a temporary copy of
# the folders it needs, not the repository
sm.ROOT = example_tree(["energy", "rings", "stability"])

LMP = os.environ.get("DSPH_LMP", os.path.join(SOURCE_DIR, "build", "lmp"))


def point(problem, method, cfl, y, expected):
    r = sm.run_point(problem, method, cfl, y, lmp=LMP)
    desc = "%s: class %s (growth %s, clumped %s, dmax %s, error %s)" % (
        sm.key(problem, method, cfl, y), r["class"], r["energy_growth"], r["clumped_max"],
        r["dmax"], r["error"])
    print(desc)
    check(r["class"] == expected, "%s is classified %s" % (sm.key(problem, method, cfl, y), expected))
    return r


def main():
    # the classifier alone, on made-up measurements: the order of the classes
    base = {"error": None, "nonfinite": False, "lost": False, "clumped_max": 0.0, "dmax": 0.0,
            "energy_growth": 0.0, "subcritical": True, "conserved": True}
    check(sm.classify(base) == "stable", "classify: nothing measured -> stable")
    check(sm.classify(dict(base, energy_growth=0.011)) == "energy", "classify: growth 1.1 % -> energy")
    check(sm.classify(dict(base, energy_growth=0.011, conserved=False)) == "stable",
          "classify: growth of a driven problem is not an energy failure")
    check(sm.classify(dict(base, dmax=1e-6, energy_growth=0.5)) == "damage",
          "classify: D > 0 below eps_min -> damage (before energy)")
    check(sm.classify(dict(base, dmax=1.0, subcritical=False)) == "stable",
          "classify: D > 0 above eps_min is not spurious")
    check(sm.classify(dict(base, clumped_max=0.02, dmax=1.0)) == "clumping",
          "classify: clumped fraction 0.02 -> clumping (before damage)")
    check(sm.classify(dict(base, lost=True, clumped_max=0.5)) == "blowup",
          "classify: particle loss -> blowup (first)")

    r = point("block", "plain/off", 0.3, 12, "stable")
    check(r["energy_growth"] is not None and r["energy_growth"] < 5e-3,
          "stable point: energy growth %.3g < 5e-3" % r["energy_growth"])
    check(r["clumped_max"] == 0.0 and r["dmax"] == 0.0, "stable point: no clumping, no damage")

    r = point("block", "plain/0.3 4", 0.3, 12, "energy")
    check(r["energy_growth"] > 0.05, "energy point: growth %.3g > 0.05" % r["energy_growth"])

    r = point("rings", "plain/off", 0.3, 2.0, "clumping")
    check(r["clumped_max"] > 0.05, "clumping point: clumped fraction %.3g > 0.05" % r["clumped_max"])

    r = point("rockblock", "plain/0.3 4", 0.3, 24, "damage")
    check(r["subcritical"] and r["dmax"] > 0.0, "damage point: D max %.3g > 0 below eps_min" % r["dmax"])

    r = point("block", "plain/off", 2.0, 12, "blowup")
    check("runaway" in (r["error"] or ""), "blowup point: stopped by the runaway check")


if __name__ == "__main__":
    main()
