"""Score Koyna readings against the paper's goal (second pass).

Usage (after runs of examples/koyna/koyna.in with -var tag NAME; bash
examples/koyna/readings.sh runs them):
  PYTHONPATH=python /usr/bin/python3 -m dsph_analysis.koyna_readings NAME=LABEL [NAME=LABEL ...]

Prints a Markdown table, one row per run, of the measures of
koyna_metrics.measure that decide between readings, and the goal check:

  families   all three crack families of the paper present at the end: neck,
             middle (lower dam, from the inclined downstream face), heel
             (upstream half of the dam-base interface band); present = damaged
             particles (D > 0.5) in the box >= 1 % of the dam's particles
  first      first damage at 0.09 +- 0.01 s, half of it within 12 m of the neck
  D 0.37     damage fraction within x1.5 of 0.08 at 0.37 s
  D 0.44     damage fraction within x1.5 of 0.12 at 0.44 s
  KE         cycle-mean kinetic energy maximum (dam + base) within x1.5 of
             226 MJ and within 0.1 s of 0.35 s
  E_el base  elastic energy mostly in the base: its time-mean share > 0.5
  residual   energy balance residual <= 1 % of the ground work (largest over
             the run)
"""

import math
import sys

from .koyna_calibration import wall_time
from .koyna_metrics import PAPER, measure


def _ratio_ok(v, ref, factor=1.5):
    return v > 0 and ref / factor <= v <= ref * factor


GOAL = [
    ("families", lambda m: all(v >= 0.01 for k, v in m.get("families", {}).items()
                               if k in ("neck", "middle", "heel")) and "families" in m),
    ("first", lambda m: abs(m["first_damage_t"] - PAPER["first_damage_t"]) <= 0.01 + 1e-9
     and m.get("first_damage_regions", {}).get("neck", 0.0) >= 0.5),
    ("D 0.37", lambda m: _ratio_ok(m["dfrac_037"], PAPER["dfrac_037"])),
    ("D 0.44", lambda m: _ratio_ok(m["dfrac_044"], PAPER["dfrac_044"])),
    ("KE", lambda m: _ratio_ok(m["ke_mean_max"], PAPER["ke_mean_max"])
     and abs(m["ke_mean_max_t"] - PAPER["ke_mean_max_t"]) <= 0.1),
    ("E_el base", lambda m: m.get("eel_base_share", 0.0) > 0.5),
    ("residual", lambda m: m["balance_rel"] <= 0.01),
]


def g(v, unit=1.0, fmt="{:.3g}"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "-"
    return fmt.format(v / unit)


def goal_hits(m):
    return [ok(m) for _, ok in GOAL]


def row(label, m, wall=None):
    hits = goal_hits(m)
    fam = m.get("families", {})
    on = m.get("family_onset", {})
    reg = m.get("first_damage_regions", {})
    cells = [
        label,
        g(m["first_damage_t"], fmt="{:.2f}") + " ({:.0%} neck)".format(reg.get("neck", 0.0)),
        " / ".join(g(m[k]) for k in ("dfrac_037", "dfrac_044", "dfrac_end")),
        g(m["ke_mean_max"], 1e6) + " @ " + g(m["ke_mean_max_t"], fmt="{:.2f}"),
        g(m.get("ke_over_rigid"), fmt="{:.2f}") + " / " + g(m.get("ke_dam_over_rigid"), fmt="{:.2f}"),
        g(m.get("eel_dam_mean"), 1e6) + " / " + g(m.get("eel_base_mean"), 1e6)
        + " (" + g(m.get("eel_base_share"), fmt="{:.2f}") + ")",
        g(m.get("eel_band10"), fmt="{:.2f}") + " / " + g(m.get("eel_band20"), fmt="{:.2f}"),
        g(m.get("ke_band10"), fmt="{:.2f}") + " / " + g(m.get("ke_band20"), fmt="{:.2f}"),
        " / ".join(g(fam.get(k), fmt="{:.3f}") for k in ("neck", "middle", "heel", "crest")),
        " / ".join(g(on.get(k), fmt="{:.2f}") for k in ("neck", "middle", "heel")),
        g(m["balance_rel"], fmt="{:.1e}"),
        "{}/{} ({})".format(sum(hits), len(hits), ", ".join(n for (n, _), h in zip(GOAL, hits) if h) or "none"),
        "-" if wall is None else "{:d}".format(wall),
    ]
    return "| " + " | ".join(cells) + " |"


HEADER = ("| reading | first damage [s] (share at the neck) | D 0.37 / 0.44 s / end | "
          "KE cycle-mean max [MJ] @ t [s] | KE / rigid: dam + base / dam | "
          "E_el time mean [MJ]: dam / base (base share) | E_el power share: 10 / 20 Hz | "
          "KE power share: 10 / 20 Hz | damaged (D > 0.5) share of the dam at the end: "
          "neck / middle / heel / crest | family present from [s]: neck / middle / heel | "
          "residual / W | goal met | wall [s] |")
PAPER_ROW = ("| paper | 0.09 (neck) | 0.08 / 0.12 / 0.12 | 226 @ 0.35 | 1.0 at 5.45 m/s per component | "
             "253-313 in all (range); mostly base (Fig. 7 as read in issue 21) | main 10, minor 20 | "
             "lines at 10, 19.8, 30.1, 40.2 | all three present | 0.10 / 0.20 / 0.38 | - | 7/7 | - |")


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print(HEADER)
    print("|" + " --- |" * 13)
    print(PAPER_ROW)
    df = None
    for spec in sys.argv[1:]:
        tag, label = spec.split("=", 1) if "=" in spec else (spec, spec)
        m = measure(tag)
        df = m.get("spec_df", df)
        print(row(label, m, wall_time(tag)))
    print()
    print("Goal: families (neck, middle, heel each >= 1 % of the dam damaged, D > 0.5); first damage "
        "0.09 +- 0.01 s at the neck; D(0.37 s) within x1.5 of 0.08; D(0.44 s) within x1.5 of 0.12; "
        "KE cycle-mean max within x1.5 of 226 MJ and 0.1 s of 0.35 s; E_el base share > 0.5; "
        "residual <= 1 % of the ground work. Power shares: spectral power within +-1 Hz of the line "
        "over all f > 0 (linear detrend; frequency step {} Hz).".format(g(df, fmt="{:.2g}")))


if __name__ == "__main__":
    main()
