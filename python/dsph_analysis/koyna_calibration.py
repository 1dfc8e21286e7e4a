"""Score readings of the Koyna forcing against the paper's findings.

Usage (after runs of examples/koyna/koyna.in with -var tag NAME):
  PYTHONPATH=python /usr/bin/python3 -m dsph_analysis.koyna_calibration NAME=LABEL [NAME=LABEL ...]

Prints a Markdown table: one row per run, the measured findings and a score:
first the paper's main finding, where and when the first crack starts (time
and site, 2 criteria), then its magnitudes (8 criteria), each the number
matched within the tolerances below. The calibrated reading is the best in
magnitudes among the readings that match the first crack.
"""

import math
import sys

from .koyna_metrics import PAPER, measure

# finding -> (test on the measured dict, description of the tolerance)
def _ratio_ok(v, ref, factor=1.5):
    return v > 0 and ref / factor <= v <= ref * factor


def _has_peak(peaks, f, tol=1.0):
    return any(abs(p - f) <= tol for p in peaks or [])


CRITERIA = [
    ("first damage t", lambda m: abs(m["first_damage_t"] - PAPER["first_damage_t"]) <= 0.02,
     "within 0.02 s of 0.09 s"),
    ("at the neck", lambda m: m.get("first_damage_regions", {}).get("neck", 0.0) >= 0.5,
     "half of the first damaged particles within 12 m of the neck"),
    ("D(0.37 s)", lambda m: _ratio_ok(m["dfrac_037"], PAPER["dfrac_037"]), "within x1.5 of 0.08"),
    ("D(0.44 s)", lambda m: _ratio_ok(m["dfrac_044"], PAPER["dfrac_044"]), "within x1.5 of 0.12"),
    ("KE max", lambda m: _ratio_ok(m["ke_mean_max"], PAPER["ke_mean_max"]), "within x1.5 of 226 MJ"),
    ("KE max t", lambda m: abs(m["ke_mean_max_t"] - PAPER["ke_mean_max_t"]) <= 0.1,
     "within 0.1 s of 0.35 s"),
    ("E_el range", lambda m: _ratio_ok(m["eel_range"][1], PAPER["eel_range"][1]),
     "95th percentile within x1.5 of 313 MJ"),
    ("early stress", lambda m: _ratio_ok(m["early_vm"], PAPER["early_vm"]),
     "peak von Mises before damage within x1.5 of 70 MPa"),
    ("KE peaks", lambda m: _has_peak(m.get("ke_peaks"), 10.0) and _has_peak(m.get("ke_peaks"), 20.0),
     "peaks within 1 Hz of 10 and 20 Hz among the 6 strongest"),
    ("E_el peaks", lambda m: _has_peak(m.get("eel_peaks"), 10.0) and _has_peak(m.get("eel_peaks"), 20.0),
     "peaks within 1 Hz of 10 and 20 Hz among the 6 strongest"),
]


def g(v, unit=1.0, fmt="{:.3g}"):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "none"
    return fmt.format(v / unit)


def wall_time(tag):
    """Total wall time [s] from the run's log (TAG.log), or None."""
    try:
        with open(tag + ".log") as f:
            for line in f:
                if line.startswith("Total wall time:"):
                    h, mi, sec = line.split()[-1].split(":")
                    return 3600 * int(h) + 60 * int(mi) + int(sec)
    except OSError:
        pass
    return None


def row(label, m, wall=None):
    hits = [ok(m) for _, ok, _ in CRITERIA]
    reg = m.get("first_damage_regions", {})
    site = "none" if not reg else max(reg, key=reg.get) + " ({:.0%} neck)".format(reg.get("neck", 0.0))
    cells = [
        label,
        g(m["first_damage_t"], fmt="{:.2f}"),
        site,
        g(m["dfrac_037"]), g(m["dfrac_044"]), g(m["dfrac_end"]),
        g(m["ke_mean_max"], 1e6) + " @ " + g(m["ke_mean_max_t"], fmt="{:.2f}"),
        g(m["ke_dam_mean_max"], 1e6),
        g(m["eel_range"][0], 1e6) + "-" + g(m["eel_range"][1], 1e6),
        g(m["early_vm"], 1e6),
        ", ".join("{:.0f}".format(p) for p in (m.get("ke_peaks") or [])),
        ", ".join("{:.0f}".format(p) for p in (m.get("eel_peaks") or [])),
        "{}/2 + {}/{}".format(sum(hits[:2]), sum(hits[2:]), len(hits) - 2),
        "-" if wall is None else "{:d}".format(wall),
    ]
    return "| " + " | ".join(cells) + " |"


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    print("| reading | first damage [s] | site (main region) | D 0.37 s | D 0.44 s | D end | "
          "KE cycle-mean max [MJ] @ t [s] | of it, dam [MJ] | E_el 5-95 % [MJ] | early von Mises [MPa] | "
          "KE peaks [Hz] | E_el peaks [Hz] | score | wall [s] |")
    print("|" + " --- |" * 14)
    print("| paper | 0.09 | neck | 0.08 | 0.12 | 0.12 (plateau) | 226 @ 0.35 | - | 253-313 | 70 (colour scale) | "
          "0.5, 10, 19.8, 30.1, 40.2 | 10, 20 | - | - |")
    for spec in sys.argv[1:]:
        tag, label = spec.split("=", 1) if "=" in spec else (spec, spec)
        print(row(label, measure(tag), wall_time(tag)))
    print()
    print("Score: first crack (time, site) matched out of 2 + magnitudes matched out of {}: ".format(len(CRITERIA) - 2) +
          "; ".join("{} {}".format(n, d) for n, _, d in CRITERIA) + ".")


if __name__ == "__main__":
    main()
