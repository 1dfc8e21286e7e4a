"""Final states of two colliding-ring runs side by side (examples/rings).

  cd examples/rings
  ../../build/lmp -in in.rings -var art "0.3 4" -log none && mv rings_art.data rings_standard.data
  ../../build/lmp -in in.rings -var art "0.6 4 shifted" -log none && mv rings_art.data rings_shifted.data
  PYTHONPATH=../../python /usr/bin/python3 -m dsph_analysis.plot_rings_artstress rings_standard.data \\
      "artstress 0.3 4 (standard): restitution 0.751, min distance 0.530 dx" rings_shifted.data \\
      "artstress 0.6 4 shifted: restitution 0.730, min distance 0.510 dx" ../../doc/validation/img/rings_artstress_shifted.png
(the panel titles: restitution and min distance of each run's VERIFY line;
an optional sixth argument says when the states are from; default: in.rings' tend, 0.05 s)
"""
import sys
import numpy as np
import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt


def load(path):
    """id type x y of the Atoms section of a write_data file (atom style atomic)."""
    lines = open(path).read().splitlines()
    i = [k for k, l in enumerate(lines) if l.startswith("Atoms")][0] + 2
    rows = []
    for l in lines[i:]:
        if not l.strip():
            break
        rows.append([float(x) for x in l.split()[:4]])
    return np.array(rows)


def main(f1, t1, f2, t2, out, when="t = 0.05 s, the end of in.rings' default run"):
    fig, ax = plt.subplots(1, 2, figsize=(10, 3.6), sharey=True)
    for a, f, t in ((ax[0], f1, t1), (ax[1], f2, t2)):
        d = load(f)
        for typ, c, lab in ((1, "tab:red", "ring 1"), (2, "tab:green", "ring 2")):
            s = d[d[:, 1] == typ]
            a.scatter(s[:, 2] * 100, s[:, 3] * 100, s=1.5, c=c, label=lab, linewidths=0)
        a.set_aspect("equal")
        a.set_title(t, fontsize=10)
        a.set_xlabel("x [cm]")
    ax[0].set_ylabel("y [cm]")
    h, l = ax[1].get_legend_handles_labels()
    fig.legend(h, l, loc="upper right", ncol=2, markerscale=6, fontsize=9)
    fig.suptitle("Colliding rings, final state ({})".format(when), fontsize=11)
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    if len(sys.argv) not in (6, 7):
        sys.exit(__doc__)
    main(*sys.argv[1:])
