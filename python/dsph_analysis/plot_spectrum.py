"""Plot power spectral densities written by fix dsph/spectrum.

Usage (from the repository root, Debian's python3 with matplotlib):
  PYTHONPATH=python /usr/bin/python3 -m dsph_analysis.plot_spectrum OUT.png LABEL=FILE [LABEL=FILE ...] [--fmax 50] [--mark 10]

Each FILE is a fix dsph/spectrum output (comment header, then columns
frequency and one PSD per value); the first PSD column is plotted on a log
axis, one curve per file. --mark draws vertical lines at multiples of a
frequency (e.g. the forcing frequency).
"""

import argparse

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def load(path):
    freq, psd, name = [], [], "value"
    with open(path) as f:
        for line in f:
            if line.startswith("# freq"):
                name = line.split()[2]
            if line.startswith("#") or not line.strip():
                continue
            cols = line.split()
            freq.append(float(cols[0]))
            psd.append(float(cols[1]))
    return freq, psd, name


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("out")
    p.add_argument("curves", nargs="+", help="LABEL=FILE")
    p.add_argument("--fmax", type=float, default=50.0)
    p.add_argument("--mark", type=float, default=0.0)
    a = p.parse_args()
    fig, ax = plt.subplots(figsize=(7, 3.6), dpi=100)
    for spec in a.curves:
        label, path = spec.split("=", 1)
        freq, psd, name = load(path)
        keep = [(f, v) for f, v in zip(freq, psd) if 0 < f <= a.fmax and v > 0]
        ax.semilogy([f for f, _ in keep], [v for _, v in keep], label=label, lw=1.2)
    if a.mark > 0:
        k = 1
        while k * a.mark <= a.fmax:
            ax.axvline(k * a.mark, color="0.7", lw=0.8, ls="--", zorder=0)
            k += 1
    ax.set_xlabel("frequency [Hz]")
    ax.set_ylabel("PSD of " + name + " [J$^2$/Hz]")
    ax.legend(frameon=False)
    fig.tight_layout()
    fig.savefig(a.out)


if __name__ == "__main__":
    main()
