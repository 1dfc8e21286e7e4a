"""Figures of a run of examples/koyna/koyna.in, laid out like Das & Cleary's.

Usage (from examples/koyna, after the run; Debian's python3 with matplotlib):
  PYTHONPATH=../../python /usr/bin/python3 -m dsph_analysis.plot_koyna [TAG] [--outdir DIR] [--movie]

Reads TAG_series.dat, TAG.bin (or TAG.dump) and TAG_spectrum.dat (TAG defaults to koyna)
and writes into DIR (default: the current folder):
  TAG_fig2_early_waves.png   von Mises stress of the early waves (0-70 MPa)
  TAG_fig3_fracture.png      von Mises stress (0-300 MPa, --vmax; and on the paper's 0-12.5 GPa
                             scale) and damage at the paper's instants
  TAG_fig4_damage.png        damage fraction of the dam against time
  TAG_fig5_kinetic.png       kinetic energy (dam, base, total, cycle mean) and its PSD
  TAG_fig6_velocity.png      velocity magnitude at the paper's instants (the scale covers the
                             largest speed in the panels)
  TAG_fig7_elastic.png       elastic energy (dam, base, total) and its PSD
  TAG_movie.mp4              damage and stress frames (--movie, needs ffmpeg)
"""

import argparse
import os
import shutil
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from .koyna_metrics import cycle_mean, dump_path, read_dump, read_series  # noqa: E402

FRACTURE_TIMES = (0.10, 0.15, 0.20, 0.26, 0.30, 0.38, 0.44, 1.0, 2.5)
EARLY_TIMES = (0.02, 0.04, 0.06, 0.08)


def frames_at(tag, times, series_t):
    """Dump frames nearest to the wanted times (frame k <-> series row k)."""
    cadence = series_t[1] - series_t[0]
    want = {int(round(t / cadence)): t for t in times if t <= series_t[-1] + 1e-9}
    got = {}
    for k, (step, fr) in enumerate(read_dump(dump_path(tag))):
        if k in want:
            got[want[k]] = fr
        if len(got) == len(want):
            break
    return [(t, got[t]) for t in times if t in got]


def marker_size(fig, ax, fr):
    """Area (points^2) of a square marker one particle spacing wide: the
    spacing from the dam's particle count (its area is 3589 m^2)."""
    ndam = max(int((fr["type"] == 1).sum()), 1)
    dx = (3589.0 / ndam) ** 0.5
    fig.canvas.draw_idle()
    width_pt = ax.get_position().width * fig.get_figwidth() * 72.0
    aspect_w = width_pt / 94.0    # points per metre along x (xlim span 94 m)
    height_pt = ax.get_position().height * fig.get_figheight() * 72.0
    per_m = min(aspect_w, height_pt / 124.0)
    return (1.05 * dx * per_m) ** 2


def panel_row(fig, axes, frames, value, label, cmap, vmin, vmax, scale=1.0):
    sc = None
    for ax, (t, fr) in zip(axes, frames):
        c = value(fr) * scale
        ax.set_aspect("equal")
        ax.set_xlim(-12, 82)     # the dam and the base beneath it
        ax.set_ylim(-18, 106)
        sc = ax.scatter(fr["x"], fr["y"], c=c, s=marker_size(fig, ax, fr), marker="s", cmap=cmap,
                        vmin=vmin, vmax=vmax, linewidths=0)
        ax.set_title("t = {:.2f} s".format(t), fontsize=9)
        ax.set_xticks([])
        ax.set_yticks([])
    for ax in axes[len(frames):]:
        ax.axis("off")
    if sc is not None:
        cb = fig.colorbar(sc, ax=list(axes), fraction=0.03, pad=0.01)
        cb.set_label(label)


def speed(fr):
    return np.hypot(fr["vx"], fr["vy"])


def speed_scale(frames):
    """Top of the velocity colour scale: the largest speed in the panels,
    rounded up to a whole m/s, so that no particle is clipped."""
    return float(np.ceil(max((speed(fr).max() for _, fr in frames), default=1.0)))


def fig_frames(tag, outdir, series, times, rows, name, frames=None):
    """One row of panels per quantity, one panel per instant."""
    if frames is None:
        frames = frames_at(tag, times, series["t"])
    if not frames:
        return None
    ncol = len(frames)
    fig, axes = plt.subplots(len(rows), ncol, figsize=(1.45 * ncol + 1.2, 2.05 * len(rows) + 0.2),
                             dpi=110, squeeze=False)
    fig.subplots_adjust(left=0.01, right=0.93, bottom=0.02, top=0.9, wspace=0.05, hspace=0.25)
    for r, (value, label, cmap, vmin, vmax, scale) in enumerate(rows):
        panel_row(fig, axes[r], frames, value, label, cmap, vmin, vmax, scale)
    path = os.path.join(outdir, "{}_{}.png".format(tag, name))
    fig.savefig(path)
    plt.close(fig)
    return path


def psd(tag):
    data = np.loadtxt(tag + "_spectrum.dat", comments="#", ndmin=2)
    return data[:, 0], data[:, 1], data[:, 2]


def fig_energy(tag, outdir, s, which, name, ylabel, peaks_paper):
    t = s["t"]
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 3.8), dpi=110)
    for col, lab in ((which + "_dam", "dam"), (which + "_base", "base"), (which + "_solid", "dam + base")):
        a.plot(t, s[col] / 1e6, lw=0.8, label=lab)
    if which == "KE":
        tm, km = cycle_mean(t, s["KE_solid"], 0.1)
        a.plot(tm, km / 1e6, "k", lw=1.6, label="dam + base, cycle mean (0.1 s)")
    a.set_xlabel("simulated time t [s]")
    a.set_ylabel(ylabel + " [MJ]")
    a.legend(frameon=False, fontsize=8)
    f, pk, pe = psd(tag)
    p = pk if which == "KE" else pe
    keep = (f > 0) & (f <= 50)
    b.semilogy(f[keep], p[keep], lw=1.0, label="this run")
    for k, fp in enumerate(peaks_paper):
        b.axvline(fp, color="0.6", ls="--", lw=0.8, label="paper's peaks" if k == 0 else None)
    b.set_xlabel("frequency [Hz]")
    b.set_ylabel("PSD of " + ylabel + " [J$^2$/Hz]")
    b.legend(frameon=False, fontsize=8)
    # a line is resolved only if it is more than a bin or two from another
    df = f[1] - f[0] if len(f) > 1 else float("nan")
    b.set_title("0 < t < {:.2f} s, resolution {:.2g} Hz".format(t[-1], df), fontsize=9)
    fig.tight_layout()
    path = os.path.join(outdir, "{}_{}.png".format(tag, name))
    fig.savefig(path)
    plt.close(fig)
    return path


def fig_damage(tag, outdir, s, paper=True):
    fig, ax = plt.subplots(figsize=(6.5, 3.6), dpi=110)
    ax.plot(s["t"], s["Dfrac_dam"], lw=1.4, label="this run")
    if paper:
        ax.plot([0.09, 0.37, 0.44], [0.0, 0.08, 0.12], "ko", ms=5, label="paper: first damage, B, C")
    ax.set_xlabel("simulated time t [s]")
    ax.set_ylabel("damage fraction of the dam")
    ax.legend(frameon=False, fontsize=8)
    fig.tight_layout()
    path = os.path.join(outdir, "{}_fig4_damage.png".format(tag))
    fig.savefig(path)
    plt.close(fig)
    return path


def movie(tag, outdir, s, vmax, every=2):
    if not shutil.which("ffmpeg"):
        print("plot_koyna: ffmpeg not found, no movie")
        return None
    tmp = os.path.join(outdir, tag + "_movie_frames")
    os.makedirs(tmp, exist_ok=True)
    cadence = s["t"][1] - s["t"][0]
    n = 0
    for k, (step, fr) in enumerate(read_dump(dump_path(tag))):
        if k % every:
            continue
        fig, axes = plt.subplots(1, 2, figsize=(9, 4), dpi=90, squeeze=False)
        panel_row(fig, axes[0][:1], [(k * cadence, fr)], lambda f: f["c_sig[2]"], "von Mises [MPa]",
                  "viridis", 0, vmax, 1e-6)
        panel_row(fig, axes[0][1:], [(k * cadence, fr)], lambda f: f["d_dsph_damage"], "damage D",
                  "inferno", 0, 1)
        fig.savefig(os.path.join(tmp, "f{:05d}.png".format(n)))
        plt.close(fig)
        n += 1
    path = os.path.join(outdir, tag + "_movie.mp4")
    subprocess.run(["ffmpeg", "-y", "-loglevel", "error", "-framerate", "12", "-i",
                    os.path.join(tmp, "f%05d.png"), "-pix_fmt", "yuv420p", path], check=True)
    shutil.rmtree(tmp)
    return path


def main():
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("tag", nargs="?", default="koyna")
    p.add_argument("--outdir", default=".")
    p.add_argument("--movie", action="store_true")
    p.add_argument("--nopaper", action="store_true",
                   help="do not mark the paper's values (runs under other forcing)")
    p.add_argument("--times", type=float, nargs="+", default=list(FRACTURE_TIMES),
                   help="instants of the fracture and velocity frames [s] (default: the paper's)")
    p.add_argument("--vmax", type=float, default=300.0,
                   help="top of the von Mises colour scale of the fracture frames [MPa]")
    a = p.parse_args()
    s = read_series(a.tag + "_series.dat")
    frames = frames_at(a.tag, a.times, s["t"])
    vm = ("von Mises stress [MPa]", "viridis")
    made = [
        fig_frames(a.tag, a.outdir, s, EARLY_TIMES,
                   [(lambda f: f["c_sig[2]"], vm[0], vm[1], 0, 70, 1e-6)], "fig2_early_waves"),
        # during fracture the stresses reach the damage threshold (0.29 GPa)
        fig_frames(a.tag, a.outdir, s, a.times,
                   [(lambda f: f["c_sig[2]"], vm[0], vm[1], 0, a.vmax, 1e-6),
                    # the paper's Fig. 3 scale, where its broken material's
                    # stress (which grows without bound) sits
                    (lambda f: f["c_sig[2]"], "von Mises [GPa], paper's scale", vm[1], 0, 12.5,
                     1e-9),
                    (lambda f: f["d_dsph_damage"], "damage D", "inferno", 0, 1, 1.0)],
                   "fig3_fracture", frames),
        fig_frames(a.tag, a.outdir, s, a.times,
                   [(speed, "velocity magnitude [m/s]", "plasma", 0, speed_scale(frames), 1.0)],
                   "fig6_velocity", frames),
        fig_damage(a.tag, a.outdir, s, not a.nopaper),
        fig_energy(a.tag, a.outdir, s, "KE", "fig5_kinetic", "kinetic energy",
                   () if a.nopaper else (0.5, 10.0, 19.8, 30.1, 40.2)),
        fig_energy(a.tag, a.outdir, s, "Eel", "fig7_elastic", "elastic energy",
                   () if a.nopaper else (10.0, 20.0)),
    ]
    if a.movie:
        made.append(movie(a.tag, a.outdir, s, a.vmax))
    for m in made:
        if m:
            print("plot_koyna: wrote", m)


if __name__ == "__main__":
    main()
