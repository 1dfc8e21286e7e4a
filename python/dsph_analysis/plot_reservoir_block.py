"""Pressure on the face of the driven block of examples/reservoir against
Westergaard's parabola.

  cd examples/reservoir && ../../build/lmp -in in.reservoir -log log.reservoir
  PYTHONPATH=../../python /usr/bin/python3 -m dsph_analysis.plot_reservoir_block [--img ../../doc/validation/img]

Reads reservoir_face.dump (written at the peak ground acceleration a_g) and
the a_g of the VERIFY reservoir_force line of log.reservoir; prints and draws
p = -F_d / (dx x 1 m) of every face particle against the parabola
p(y) = (7/8) rho_w a sqrt(H_w (H_w - y)) and its mean over the particle's
strip (what the fix lumps).
"""

import argparse
import os
import re

import numpy as np

p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("--dir", default=".")
p.add_argument("--Hw", type=float, default=7.75)
p.add_argument("--dx", type=float, default=0.5)
p.add_argument("--rho_w", type=float, default=1000.0)
p.add_argument("--img", default=None)
a = p.parse_args()

log = open(os.path.join(a.dir, "log.reservoir")).read()
m = re.search(r"^VERIFY reservoir_force .* a_g=(\S+) t=(\S+)$", log, re.M)
ag, t = float(m.group(1)), float(m.group(2))
lines = open(os.path.join(a.dir, "reservoir_face.dump")).read().splitlines()
d = np.array([l.split() for l in lines[9:]], dtype=float)
y, Ma, Fd = d[:, 2], d[:, 4], d[:, 6]
order = np.argsort(y)
y, Ma, Fd = y[order], Ma[order], Fd[order]
pm = -Fd / a.dx    # normal -x: a_n = -a_x, F_d = M_a a_n


def strip_mean(yc):
    lo, hi = np.clip(yc - a.dx / 2, 0, a.Hw), np.clip(yc + a.dx / 2, 0, a.Hw)
    return 7 / 8 * a.rho_w * ag * np.sqrt(a.Hw) * 2 / 3 * ((a.Hw - lo) ** 1.5 - (a.Hw - hi) ** 1.5) / a.dx


ps = strip_mean(y)
wet = ps != 0.0
print("a_g = {:.6g} m/s^2; {} wet face particles; largest |p/p_strip - 1| = {:.2%}; dry particles carry {:.3g} Pa".format(
    ag, wet.sum(), np.max(np.abs(pm[wet] / ps[wet] - 1)), np.max(np.abs(pm[~wet])) if (~wet).any() else 0.0))
for yy, pp, qq in zip(y, pm, ps):
    print("  y = {:5.2f} m  p = {:10.2f} Pa  strip mean {:10.2f} Pa  parabola at y {:10.2f} Pa".format(
        yy, pp, qq, 7 / 8 * a.rho_w * ag * np.sqrt(max(a.Hw * (a.Hw - yy), 0.0))))

if a.img:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    yy = np.linspace(0, a.Hw, 400)
    fig, ax = plt.subplots(figsize=(5.5, 5))
    ax.plot(7 / 8 * a.rho_w * ag * np.sqrt(a.Hw * (a.Hw - yy)) / 1e3, yy, "k-", lw=1,
            label="Westergaard (7/8) rho_w a sqrt(H_w (H_w - y))")
    ax.vlines(ps[wet] / 1e3, y[wet] - a.dx / 2, np.minimum(y[wet] + a.dx / 2, a.Hw), colors="C0", lw=1.5,
              label="the same, mean over each particle's strip")
    ax.plot(pm / 1e3, y, "C3o", ms=4, label="measured: -F_d / (dx x 1 m) per face particle")
    ax.axhline(a.Hw, color="C0", ls=":", lw=0.8)
    ax.text(0.1, a.Hw + 0.15, "water level H_w = {} m".format(a.Hw), fontsize=8, color="C0")
    ax.set_xlabel("hydrodynamic pressure on the face, p [kPa]")
    ax.set_ylabel("height above the reservoir bottom, y [m]")
    ax.set_title("block driven at a_g = {:.3g} m/s^2 (peak, t = {:.3g} s simulated)".format(ag, t), fontsize=10)
    ax.legend(fontsize=7, loc="upper right")
    ax.set_xlim(left=0)
    fig.tight_layout()
    fig.savefig(os.path.join(a.img, "reservoir_block_pressure.png"), dpi=120)
