"""Figure of doc/validation/absorb.md: a P and an S pulse in a strip with
absorbing (fix dsph/absorb) or free ends, examples/absorb/in.absorb.
Left: energy in the strip (KE + elastic) over time, divided by the initial
energy. Right: reflected energy fraction against the pulse half-width.

  PYTHONPATH=python /usr/bin/python3 -m dsph_analysis.plot_absorb [path/to/lmp]   (default build/lmp)

Runs LAMMPS 4 + 8 times (about 30 s on one core) and writes
doc/validation/img/absorb_normal.png."""

import os
import re
import subprocess
import sys

import matplotlib
matplotlib.use("Agg")
import matplotlib.pyplot as plt

from . import SOURCE_DIR as HERE
EX = os.path.join(HERE, "examples", "absorb")
LMP = sys.argv[1] if len(sys.argv) > 1 else os.path.join(HERE, "build", "lmp")
OUT = os.path.join(HERE, "doc", "validation", "img", "absorb_normal.png")


def run(**var):
    cmd = [LMP, "-in", "in.absorb", "-log", "none", "-nocite"]
    for k, v in var.items():
        cmd += ["-var", k, str(v)]
    out = subprocess.run(cmd, cwd=EX, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                         universal_newlines=True, check=True).stdout
    rows, block = [], None
    for line in out.splitlines():
        w = line.split()
        if w and w[0] == "Step":
            block = []
            rows.append(block)
            continue
        if block is not None:
            try:
                block.append([float(x) for x in w])
            except ValueError:
                block = None
    m = re.search(r"VERIFY absorb_reflected .*measured=(\S+)", out)
    return rows[-1], float(m.group(1))


fig, (ax1, ax2) = plt.subplots(1, 2, figsize=(11, 4.2))
for wave, colour in (("p", "C0"), ("s", "C3")):
    for ends, style in (("absorb", "-"), ("free", "--")):
        rows, frac = run(wave=wave, ends=ends, nthermo=5)
        e0 = rows[0][5]
        lw = 3.5 if (wave, ends) == ("p", "free") else 1.5    # under the S line at 1
        ax1.plot([r[1] * 1e3 for r in rows], [r[5] / e0 for r in rows], style, color=colour, lw=lw,
                 label="{} pulse, {} ends ({:.3g} % back)".format(wave.upper(), ends, 100 * frac))
ax1.set_xlabel("time (ms)")
ax1.set_ylabel("(KE + elastic energy) / initial energy")
ax1.set_ylim(-0.05, 1.1)
ax1.set_title("pulse half-width 15 dx, strip 2 m, dx = 1 cm")
ax1.legend(fontsize=8, loc="center left")
ax1.grid(alpha=0.3)

widths = (5, 7.5, 15, 30)
for wave, colour, mark in (("p", "C0", "o"), ("s", "C3", "s")):
    fr = [run(wave=wave, w=w, L=3.0)[1] for w in widths]
    ax2.loglog(widths, [100 * f for f in fr], mark + "-", color=colour, label="{} pulse".format(wave.upper()))
ax2.loglog(widths, [100 * 2.07e-3 * (15.0 / w) ** 2 for w in widths], "k:", label="slope -2")
ax2.axhline(2.0, color="gray", lw=0.8)
ax2.text(13.0, 2.25, "2 % (required at 15 dx)", fontsize=8, color="gray")
ax2.set_xticks(widths)
ax2.set_xticklabels(["5", "7.5", "15", "30"])
ax2.minorticks_off()
ax2.set_xlabel("pulse half-width w (particle spacings dx)")
ax2.set_ylabel("reflected energy (%)")
ax2.set_title("absorbing ends, normal incidence (theory: 0)")
ax2.legend(fontsize=8)
ax2.grid(alpha=0.3, which="both")
fig.tight_layout()
fig.savefig(OUT, dpi=110)
print("wrote", OUT)
