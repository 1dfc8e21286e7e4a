"""Plots for doc/validation/forcing.md (fix dsph/ground).

  forcing_energy_balance.png  work done by the ground vs d(KE + E_el + PE) + E_diss
                              over time, from examples/shake/in.shake -var dump yes
  forcing_elcentro.png        ground acceleration, velocity, displacement reported
                              by the fix for the El Centro record
                              (examples/shake/in.record) against an independent
                              integration of the .AT2 file here

Usage (from the repository root; see doc/validation/forcing.md for the runs):

  PYTHONPATH=python /usr/bin/python3 -m dsph_analysis.plot_forcing \
      --shake sine=DIR/shake_sine.dat --shake "El Centro"=DIR/shake_elcentro.dat \
      --record DIR/record_none.dat --record-linear DIR/record_linear.dat \
      --at2 data/accelerograms/elcentro_1940_ns.at2 --outdir doc/validation/img
"""

import argparse
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt    # noqa: E402
import numpy as np                 # noqa: E402

G0 = 9.80665


def load(path):
    data = np.loadtxt(path, comments="#", ndmin=2)
    # fix print writes a line at the setup of every run: of rows with equal
    # times keep the last
    keep = np.append(data[1:, 0] != data[:-1, 0], True)
    return data[keep]


def read_at2(path):
    with open(path) as f:
        lines = f.read().splitlines()
    m = re.search(r"NPTS=\s*(\d+),\s*DT=\s*([0-9.Ee+-]+)", lines[3])
    npts, h = int(m.group(1)), float(m.group(2))
    a = G0 * np.array([float(t) for line in lines[4:] for t in line.split()])
    assert a.size == npts, "NPTS mismatch"
    return h, a


def integrate_exact(t, a, tq):
    """v, u at times tq of the piecewise-linear a(t) from rest at t[0]."""
    h = np.diff(t)
    v = np.concatenate([[0.0], np.cumsum(0.5 * h * (a[:-1] + a[1:]))])
    u = np.zeros_like(v)
    for i in range(len(h)):
        u[i + 1] = u[i] + h[i] * v[i] + h[i] ** 2 * (2.0 * a[i] + a[i + 1]) / 6.0
    i = np.clip(np.searchsorted(t, tq, side="right") - 1, 0, len(t) - 2)
    tau = tq - t[i]
    s = (a[i + 1] - a[i]) / h[i]
    vq = v[i] + tau * (a[i] + 0.5 * s * tau)
    uq = u[i] + tau * (v[i] + tau * (0.5 * a[i] + s * tau / 6.0))
    past = tq > t[-1]
    vq[past] = v[-1]
    uq[past] = u[-1] + v[-1] * (tq[past] - t[-1])
    return vq, uq


def energy_plot(shakes, out):
    fig, axes = plt.subplots(2, len(shakes), figsize=(5.0 * len(shakes), 5.4), squeeze=False,
                             gridspec_kw={"height_ratios": [3, 1.4]})
    for col, (label, path) in enumerate(shakes):
        d = load(path)
        t, ke, pe, diss, work, keb = d[:, 0], d[:, 1], d[:, 2], d[:, 3], d[:, 4], d[:, 5]
        rhs = (ke - ke[0]) + (pe - pe[0]) + (diss - diss[0])
        w = work - work[0]
        ax = axes[0][col]
        ax.plot(t, w, "k-", lw=2.0, label="W (fix dsph/ground)")
        ax.plot(t, rhs, "C3--", lw=1.2, label=r"$\Delta$KE + $\Delta E_{el}$ + $E_{diss}$")
        ax.plot(t, ke - ke[0], "C0-", lw=0.8, label="KE (all)")
        ax.plot(t, keb - keb[0], "C0:", lw=0.8, label="KE (block)")
        ax.plot(t, pe - pe[0], "C2-", lw=0.8, label=r"$E_{el}$ (+PE)")
        ax.plot(t, diss - diss[0], "C1-", lw=0.8, label=r"$E_{diss}$")
        ax.set_title("{}: energy balance".format(label), fontsize=10)
        ax.set_ylabel("energy [J]")
        ax.legend(fontsize=7, loc="upper left")
        ax.grid(alpha=0.3)
        ax2 = axes[1][col]
        scale = max(np.max(np.abs(w)), 1e-300)
        ax2.plot(t, (w - rhs) / scale, "k-", lw=0.8)
        ax2.set_ylabel(r"(W $-$ rhs) / max|W|")
        ax2.set_xlabel("time [s]")
        ax2.grid(alpha=0.3)
        ax2.ticklabel_format(axis="y", style="sci", scilimits=(-2, 2))
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    plt.close(fig)
    print("wrote", out)


def record_plot(record, record_linear, at2, out):
    h, a = read_at2(at2)
    t_s = h * np.arange(a.size)
    d = load(record)
    t = d[:, 0]
    v_py, u_py = integrate_exact(t_s, a, t)
    fig, axes = plt.subplots(3, 1, figsize=(8.0, 6.4), sharex=True)
    axes[0].plot(t_s, a, color="0.6", lw=2.5, label="record (.AT2 x g)")
    axes[0].plot(t, d[:, 1], "k-", lw=0.6, label="fix dsph/ground")
    axes[1].plot(t, v_py, color="0.6", lw=2.5, label="Python: trapezoid of the record")
    axes[1].plot(t, d[:, 2], "k-", lw=0.6, label="fix, baseline none")
    axes[2].plot(t, u_py, color="0.6", lw=2.5, label="Python: exact integral")
    axes[2].plot(t, d[:, 3], "k-", lw=0.6, label="fix, baseline none")
    if record_linear:
        dl = load(record_linear)
        axes[1].plot(dl[:, 0], dl[:, 2], "C3-", lw=0.6, label="fix, baseline linear")
        axes[2].plot(dl[:, 0], dl[:, 3], "C3-", lw=0.6, label="fix, baseline linear")
    err_v = np.max(np.abs(d[:, 2] - v_py))
    err_u = np.max(np.abs(d[:, 3] - u_py))
    axes[0].set_ylabel(r"$a_g$ [m/s$^2$]")
    axes[1].set_ylabel(r"$v_g$ [m/s]")
    axes[2].set_ylabel(r"$u_g$ [m]")
    axes[2].set_xlabel("time [s]")
    axes[0].set_title("El Centro 1940 N-S through fix dsph/ground "
                      "(max |fix - Python|: v {:.1e} m/s, u {:.1e} m)".format(err_v, err_u),
                      fontsize=10)
    for ax in axes:
        ax.grid(alpha=0.3)
        ax.legend(fontsize=7, loc="upper right")
    fig.tight_layout()
    fig.savefig(out, dpi=80)
    plt.close(fig)
    print("wrote", out, "max|dv| = {:.3e} m/s, max|du| = {:.3e} m".format(err_v, err_u))


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--shake", action="append", default=[],
                   help="LABEL=FILE written by in.shake -var dump yes (repeatable)")
    p.add_argument("--record", help="file written by examples/shake/in.record")
    p.add_argument("--record-linear", help="the same with -var baseline linear")
    p.add_argument("--at2", default="data/accelerograms/elcentro_1940_ns.at2")
    p.add_argument("--outdir", default="doc/validation/img")
    args = p.parse_args()
    os.makedirs(args.outdir, exist_ok=True)
    if args.shake:
        shakes = []
        for s in args.shake:
            label, _, path = s.partition("=")
            if not path:
                label, path = os.path.basename(s), s
            shakes.append((label, path))
        energy_plot(shakes, os.path.join(args.outdir, "forcing_energy_balance.png"))
    if args.record:
        record_plot(args.record, args.record_linear, args.at2,
                    os.path.join(args.outdir, "forcing_elcentro.png"))
    if not args.shake and not args.record:
        p.print_help()
        sys.exit(1)


if __name__ == "__main__":
    main()
