"""Compare Koyna runs with different bases against a reference run.

Usage (from examples/koyna, after boundary.sh's runs):
  PYTHONPATH=../../python python3 -m dsph_analysis.koyna_boundary --ref runs/b_ground142 TAG[=LABEL]... [--plot PNG] [--json]

For every TAG (the -var tag of a koyna.in run; TAG.log, TAG_series.dat and
TAG.dump are read) it prints the particles, the loop time and the dam's
response -- first damage time, cycle-mean maximum of the dam's kinetic
energy, damage fraction at 0.44 s and at the end, the spectrum of the dam's
kinetic energy -- and each one's relative change against the reference.
The spectrum change is the largest relative change of the spectral power in
those of the bands 0-5 Hz (the dam's own modes), 5-15 Hz (the forcing,
10 Hz), 15-25 Hz (its first harmonic; the kinetic energy of a 10 Hz motion
oscillates at 20 Hz) and 25-50 Hz that hold at least 5 % of the reference's
power (the others are printed too); the relative L2 distance of the two
power spectral densities up to 50 Hz is printed too (a bin-by-bin measure,
sensitive to small shifts of the sharp lines). The first damage time is
resolved to the series cadence.  A case is "within 5 %" when every
change is.
"""

import argparse
import json
import math
import re

import numpy as np

from .koyna_metrics import cycle_mean, read_series
from .lammps_log import parse_log  # loop time, ranks, CPU use

TOL = 0.05
FMAX = 50.0
BANDS = ((0.0, 5.0), (5.0, 15.0), (15.0, 25.0), (25.0, 50.0))
BAND_MIN_SHARE = 0.05


def log_facts(tag):
    """Particle counts, loop time [s], ranks and CPU use from TAG.log.

    LAMMPS' "% CPU use" is CPU time over wall time per rank, so loop time x
    ranks x CPU use is the CPU time the loop took: on a shared machine a
    steadier measure of the cost than the wall time."""
    out = {"dam": None, "base": None, "ground": None, "loop": None, "procs": None, "cpu": None,
           "label": None}
    with open(tag + ".log") as f:
        text = f.read()
    m = re.search(r"^KOYNA forcing: .*base (\S+) x (\S+) m, sides (\w+), (\d+) dam \+ (\d+) base \+ "
                  r"(\d+) ground particles", text, re.M)
    if m:
        out["label"] = "base {:g} x {:g} m, sides {}".format(float(m.group(1)), float(m.group(2)), m.group(3))
        out["dam"], out["base"], out["ground"] = (int(m.group(k)) for k in (4, 5, 6))
    runs, _ = parse_log(tag + ".log")
    if runs:
        out["loop"], out["procs"], out["cpu"] = runs[-1]["loop"], runs[-1]["procs"], runs[-1]["cpu"]
    return out


def psd(t, y):
    """One-sided power spectral density (Hann window, linear trend removed)."""
    dt = float(np.median(np.diff(t)))
    y = y - np.polyval(np.polyfit(t, y, 1), t)
    w = np.hanning(len(y))
    p = np.abs(np.fft.rfft(y * w)) ** 2 * dt / np.sum(w * w)
    f = np.fft.rfftfreq(len(y), dt)
    return f, p


def measure(spec):
    tag, label = spec.split("=", 1) if "=" in spec else (spec, None)
    s = read_series(tag + "_series.dat")
    t = s["t"]
    m = {"tag": tag}
    m.update(log_facts(tag))
    if label:
        m["label"] = label
    dmg = np.nonzero(s["Dfrac_dam"] > 0)[0]
    m["first_damage_t"] = float(t[dmg[0]]) if len(dmg) else float("nan")
    m["cadence"] = float(np.median(np.diff(t)))
    m["dfrac_044"] = float(np.interp(0.44, t, s["Dfrac_dam"]))
    m["dfrac_end"] = float(s["Dfrac_dam"][-1])
    tm, km = cycle_mean(t, s["KE_dam"], 0.1)
    k = int(np.argmax(km))
    m["ke_dam_max"], m["ke_dam_max_t"] = float(km[k]), float(tm[k])
    f, p = psd(t, s["KE_dam"])
    keep = f <= FMAX
    m["_f"], m["_p"], m["_t"], m["_ke"], m["_d"] = f[keep], p[keep], t, s["KE_dam"], s["Dfrac_dam"]
    m["_eel"] = s["Eel_dam"]
    # strongest local maxima of the spectrum
    pk = [i for i in range(1, keep.sum() - 1) if p[i] >= p[i - 1] and p[i] >= p[i + 1]]
    pk.sort(key=lambda i: -p[i])
    m["peaks"] = [float(f[i]) for i in pk[:4]]
    return m


def changes(m, ref):
    c = {
        "first_damage_t": (m["first_damage_t"] / ref["first_damage_t"] - 1.0
                           if math.isfinite(ref["first_damage_t"]) else float("nan")),
        "ke_dam_max": m["ke_dam_max"] / ref["ke_dam_max"] - 1.0,
        "dfrac_044": m["dfrac_044"] / ref["dfrac_044"] - 1.0 if ref["dfrac_044"] > 0 else float("nan"),
        "dfrac_end": m["dfrac_end"] / ref["dfrac_end"] - 1.0 if ref["dfrac_end"] > 0 else float("nan"),
    }
    band, strong = [], []
    total = np.trapz(ref["_p"])
    for lo, hi in BANDS:
        pm = np.trapz(m["_p"][(m["_f"] >= lo) & (m["_f"] < hi)])
        pr = np.trapz(ref["_p"][(ref["_f"] >= lo) & (ref["_f"] < hi)])
        band.append(pm / pr - 1.0)
        if pr >= BAND_MIN_SHARE * total:
            strong.append(pm / pr - 1.0)
    c["spectrum"] = max(strong, key=abs)
    # metrics a run does not have (no damage in an elastic dam) do not count
    c["within"] = all(abs(v) <= TOL for v in c.values() if math.isfinite(v))
    c["bands"] = band
    if len(m["_f"]) == len(ref["_f"]) and np.allclose(m["_f"], ref["_f"]):
        c["spectrum_l2"] = float(np.linalg.norm(m["_p"] - ref["_p"]) / np.linalg.norm(ref["_p"]))
    else:
        c["spectrum_l2"] = float("nan")
    return c


def pct(v):
    return "nan" if not math.isfinite(v) else "{:+.1f} %".format(100.0 * v)


def plot(cases, ref, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(1, 3, figsize=(15, 4.6))
    damaged = any(np.max(m["_d"]) > 0 for m in cases)
    colours = {}
    for m in cases:
        w = m["label"].split(" x ")[0] if m["label"] else m["tag"]
        col = colours.setdefault(w, "C{}".format(len(colours)))
        ls = "-" if "ground" in (m["label"] or "") else "--"
        lab = m["label"] or m["tag"]
        tm, km = cycle_mean(m["_t"], m["_ke"], 0.1)
        ax[0].plot(tm, km / 1e6, ls, color=col, label=lab)
        ax[1].semilogy(m["_f"], m["_p"], ls, color=col, lw=1)
        if damaged:
            ax[2].plot(m["_t"], m["_d"], ls, color=col)
        else:
            te, ee = cycle_mean(m["_t"], m["_eel"], 0.1)
            ax[2].plot(te, ee / 1e6, ls, color=col)
    ax[0].set_xlabel("shaking time [s]")
    ax[0].set_ylabel("dam kinetic energy, cycle mean [MJ]")
    ax[0].set_title("(a) dam kinetic energy")
    ax[1].set_xlabel("frequency [Hz]")
    ax[1].set_ylabel("PSD of the dam kinetic energy [J$^2$/Hz]")
    ax[1].set_title("(b) spectrum of the dam kinetic energy")
    ax[1].set_xlim(0, FMAX)
    ax[2].set_xlabel("shaking time [s]")
    if damaged:
        ax[2].set_ylabel("damage fraction of the dam")
        ax[2].set_title("(c) damage")
    else:
        ax[2].set_ylabel("dam elastic energy, cycle mean [MJ]")
        ax[2].set_title("(c) elastic energy (elastic dam: no damage)")
    ax[0].legend(fontsize=7, loc="upper right")
    for a in ax:
        a.grid(alpha=0.3)
    fig.suptitle("Koyna dam{}, 10 Hz shaking, 1 s: base width and side boundary "
                 "(solid: ground layer on the sides, dashed: absorbing sides)".format(
                     "" if damaged else " (elastic)"))
    fig.tight_layout()
    fig.savefig(path, dpi=110)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--ref", required=True, help="tag of the reference run")
    ap.add_argument("tags", nargs="+")
    ap.add_argument("--plot", help="write the comparison figure (PNG)")
    ap.add_argument("--json", action="store_true", help="print JSON instead of the table")
    a = ap.parse_args()
    ref = measure(a.ref)
    cases = [measure(t) for t in a.tags]
    rows = []
    for m in cases:
        c = changes(m, ref)
        rows.append((m, c))
    if a.json:
        print(json.dumps([{**{k: v for k, v in m.items() if not k.startswith("_")}, "change": c}
                          for m, c in rows], indent=1))
    else:
        n_ref = ref["dam"] + ref["base"] + ref["ground"]
        print("Reference: {} ({}). Changes against it; within 5 % = every change within 5 %. "
              "First damage time to the series cadence ({:.4g} s). Spectrum: power spectral density of "
              "the dam's kinetic energy; d spectrum is the largest change of the power in the bands "
              "that hold >= 5 % of the reference's power (all bands in parentheses); spectrum L2 is "
              "the relative L2 distance of the two PSDs, 0-{:g} Hz.".format(
                  ref["label"], a.ref, ref["cadence"], FMAX))
        share = [np.trapz(ref["_p"][(ref["_f"] >= lo) & (ref["_f"] < hi)]) for lo, hi in BANDS]
        print("Share of the reference's spectral power (0-{:g} Hz) in the bands: {}.".format(
            FMAX, ", ".join("{:g}-{:g} Hz {:.1f} %".format(lo, hi, 100.0 * p / sum(share))
                            for (lo, hi), p in zip(BANDS, share))))
        print()
        print("| case | particles (dam + base + ground) | of the reference's | loop wall [s] (ranks, CPU use) | loop CPU [s] | first damage [s] | "
              "dam KE max [MJ] @ t [s] | D 0.44 s | D end | KE peaks [Hz] | d first damage | d KE max | "
              "d D 0.44 | d D end | d spectrum (bands 0-5, 5-15, 15-25, 25-50 Hz) | spectrum L2 | within 5 % |")
        print("|" + " --- |" * 18)
        for m, c in rows:
            n = m["dam"] + m["base"] + m["ground"]
            print("| {} | {} + {} + {} = {} | {:.0f} % | {:.1f} ({}, {:.0f} %) | {:.1f} | {:.4g} | {:.0f} @ {:.2f} | "
                  "{:.4f} | {:.4f} | {} | {} | {} | {} | {} | {} ({}) | {} | {} |".format(
                      m["label"], m["dam"], m["base"], m["ground"], n, 100.0 * n / n_ref, m["loop"],
                      m["procs"], m["cpu"] or float("nan"),
                      m["loop"] * m["procs"] * (m["cpu"] or float("nan")) / 100.0, m["first_damage_t"], m["ke_dam_max"] / 1e6,
                      m["ke_dam_max_t"], m["dfrac_044"], m["dfrac_end"],
                      ", ".join("{:.1f}".format(x) for x in m["peaks"]),
                      pct(c["first_damage_t"]), pct(c["ke_dam_max"]), pct(c["dfrac_044"]),
                      pct(c["dfrac_end"]), pct(c["spectrum"]), ", ".join(pct(b) for b in c["bands"]),
                      pct(c["spectrum_l2"]), "yes" if c["within"] else "no"))
    if a.plot:
        plot(cases, ref, a.plot)


if __name__ == "__main__":
    main()
