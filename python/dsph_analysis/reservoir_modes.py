"""Fundamental frequency of the Koyna dam with an empty and a full reservoir
(examples/koyna/koyna_reservoir.in), against a hand calculation with the
same Westergaard added mass.

  cd examples/koyna
  mpirun -np 2 ../../build/lmp -in koyna_reservoir.in -var reservoir empty -var modes yes -log log.reservoir_empty
  mpirun -np 2 ../../build/lmp -in koyna_reservoir.in -var reservoir full -var modes yes -log log.reservoir_full
  PYTHONPATH=../../python /usr/bin/python3 -m dsph_analysis.reservoir_modes [--img ../../doc/validation/img]

1. Frequencies: the crest displacement u(t) (relative to the ground) of the
   free vibration after the pulse is fitted with two damped sinusoids plus a
   straight line (least squares; starting values from the peaks of a
   zero-padded Hann-windowed spectrum, which is printed as a cross-check).
2. Mode shape of the empty dam: every particle's displacement in the free
   vibration, projected on exp(i 2 pi f_empty t) (Hann window, mean and
   trend removed), turned to the phase of the crest, real part.
3. Rayleigh quotient with that shape phi: omega^2 = K*/M*, M* = sum m phi^2
   over dam and base. The reservoir adds dM* = sum_face M_a phi_x^2 (M_a the
   added mass the fix lumps on each face particle, the same formula) and
   leaves K* as it is (the hydrostatic load is constant), so
     f_full / f_empty = sqrt(M* / (M* + dM*)).
   With the empty shape the quotient is an upper bound of the full
   frequency (Rayleigh's principle).
"""

import argparse
import os
import sys

import numpy as np
from scipy.optimize import least_squares

p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
p.add_argument("--dir", default=".", help="where the runs wrote their files (examples/koyna)")
p.add_argument("--Hw", type=float, default=91.75, help="water depth [m]")
p.add_argument("--rho_w", type=float, default=1000.0)
p.add_argument("--dx", type=float, default=1.0)
p.add_argument("--tpulse", type=float, default=0.25, help="end of the pulse [s] (1/fp)")
p.add_argument("--img", default=None, help="folder for the figures (none: no figures)")
args = p.parse_args()

RHO = {1: 2400.0, 2: 2900.0, 3: 2900.0}


def series(tag):
    a = np.loadtxt(os.path.join(args.dir, "reservoir_{}_series.dat".format(tag)))
    return a


def spectrum_peaks(t, u, n=2, fmin=0.8, fmax=20.0):
    """peaks of the zero-padded Hann periodogram (frequency, amplitude)"""
    dt = t[1] - t[0]
    x = u - np.polyval(np.polyfit(t, u, 1), t)
    w = np.hanning(len(x))
    nfft = 1 << 18
    X = np.abs(np.fft.rfft(x * w, nfft))
    f = np.fft.rfftfreq(nfft, dt)
    sel = (f > fmin) & (f < fmax)
    idx = np.nonzero(sel)[0]
    loc = [i for i in idx[1:-1] if X[i] > X[i - 1] and X[i] >= X[i + 1]]
    loc.sort(key=lambda i: -X[i])
    return [(f[i], X[i]) for i in loc[:n]], f, X


def fit_modes(t, u, guesses):
    """u = c0 + c1 t + sum_k A_k exp(-z_k w_k t) cos(w_k t + p_k)"""
    t0 = t[0]
    tt = t - t0
    nm = len(guesses)

    def model(q):
        y = q[0] + q[1] * tt
        for k in range(nm):
            A, f, z, ph = q[2 + 4 * k: 6 + 4 * k]
            w = 2 * np.pi * f
            y = y + A * np.exp(-z * w * tt) * np.cos(w * tt + ph)
        return y

    q0 = [np.mean(u), 0.0]
    for f, amp in guesses:
        q0 += [np.std(u) * (1.0 if not q0[2:] else 0.2), f, 0.02, 0.0]
    best = None
    for ph0 in np.linspace(0, 2 * np.pi, 8, endpoint=False):
        q = list(q0)
        q[5] = ph0
        r = least_squares(lambda q: model(q) - u, q, method="lm", max_nfev=20000)
        if best is None or r.cost < best.cost:
            best = r
    q = best.x
    modes = []
    for k in range(nm):
        A, f, z, ph = q[2 + 4 * k: 6 + 4 * k]
        modes.append((abs(f), abs(A), z))
    modes.sort(key=lambda m: -m[1])
    rms = np.sqrt(np.mean((model(q) - u) ** 2)) / np.std(u)
    return modes, rms, model(q)


def read_dump(path):
    """times (steps), ids, types, x[frame, atom], y[frame, atom]"""
    with open(path) as fh:
        text = fh.read().split("ITEM: TIMESTEP\n")[1:]
    steps, xs, ys = [], [], []
    ids = types = None
    for fr in text:
        lines = fr.split("\n", 8)
        steps.append(int(lines[0]))
        a = np.array(lines[8].split(), dtype=float).reshape(-1, 4)
        if ids is None:
            ids, types = a[:, 0].astype(int), a[:, 1].astype(int)
        xs.append(a[:, 2])
        ys.append(a[:, 3])
    return np.array(steps), ids, types, np.array(xs), np.array(ys)


def project(t, X, f):
    """complex amplitude of every column of X at frequency f (Hann, detrended)"""
    tt = t - t.mean()
    A = np.vstack([np.ones_like(tt), tt]).T
    coef, *_ = np.linalg.lstsq(A, X, rcond=None)
    Y = X - A @ coef
    w = np.hanning(len(t))
    e = np.exp(-2j * np.pi * f * t) * w
    return 2.0 * (e @ Y) / w.sum()


def westergaard_strip(y, Hw, rho, dx):
    a = np.clip(y - dx / 2, 0.0, Hw)
    b = np.clip(y + dx / 2, 0.0, Hw)
    return 7.0 / 8.0 * rho * np.sqrt(Hw) * 2.0 / 3.0 * ((Hw - a) ** 1.5 - (Hw - b) ** 1.5)


# ---- 1. frequencies ------------------------------------------------------------
res = {}
for tag in ("empty", "full"):
    s = series(tag)
    t, u = s[:, 0], s[:, 1]
    free = t >= args.tpulse + 0.05
    pk, fgrid, X = spectrum_peaks(t[free], u[free])
    modes, rms, fitted = fit_modes(t[free], u[free], pk)
    # the same fit on each half of the window: how well the window fixes f
    tf, uf = t[free], u[free]
    half = len(tf) // 2
    fh = [fit_modes(tf[a:b], uf[a:b], pk)[0][0][0] for a, b in ((0, half), (half, len(tf)))]
    res[tag] = dict(t=t, u=u, free=free, peaks=pk, modes=modes, rms=rms, fitted=fitted,
                    fgrid=fgrid, X=X, series=s, halves=fh)
    print("{:5s}: crest displacement spectrum peaks {} Hz; fit: {} (rms misfit {:.1%} of the signal)".format(
        tag, ", ".join("{:.3f}".format(f) for f, _ in pk),
        ", ".join("f {:.4f} Hz amplitude {:.3g} mm damping {:.3f}".format(f, 1e3 * A, z) for f, A, z in modes),
        rms))
    print("       fundamental fitted on the first and the second half of the window: {:.4f}, {:.4f} Hz".format(*fh))

f_e, f_f = res["empty"]["modes"][0][0], res["full"]["modes"][0][0]
print("measured: f_empty = {:.4f} Hz, f_full = {:.4f} Hz, f_full/f_empty = {:.4f}".format(f_e, f_f, f_f / f_e))

# ---- 2. mode shape of the empty dam ----------------------------------------------
path = os.path.join(args.dir, "reservoir_empty_free.dump")
if not os.path.exists(path):
    sys.exit("no {} (run the empty case with -var modes yes)".format(path))
steps, ids, types, xs, ys = read_dump(path)
s = res["empty"]["series"]
dt_series = (s[1, 0] - s[0, 0]) / 16.0         # series every 16 steps
# the dump's first frame is at the start of the free vibration (t = tpulse)
tdump = args.tpulse + (steps - steps[0]) * dt_series
move = types != 3
cx = project(tdump, xs[:, move], f_e)
cy = project(tdump, ys[:, move], f_e)
x0, y0 = xs[0, move], ys[0, move]
ty = types[move]
crest = (ty == 1) & (y0 > 103.0 - 2 * args.dx)
ph = np.angle(np.mean(cx[crest]))
phx = np.real(cx * np.exp(-1j * ph))
phy = np.real(cy * np.exp(-1j * ph))
imag = np.sqrt(np.sum(np.imag(cx * np.exp(-1j * ph)) ** 2 + np.imag(cy * np.exp(-1j * ph)) ** 2) /
               np.sum(phx ** 2 + phy ** 2))
norm = np.mean(phx[crest])
phx, phy = phx / norm, phy / norm
m = np.array([RHO[k] for k in ty]) * args.dx * args.dx
Mstar = np.sum(m * (phx ** 2 + phy ** 2))
face = (ty == 1) & (x0 < args.dx)
# heights of the lattice sites, where the fix took them (before settling)
yref = (np.floor(y0 / args.dx) + 0.5) * args.dx
Ma = westergaard_strip(yref[face], args.Hw, args.rho_w, args.dx)    # kg per particle (1 m thick)
dM = np.sum(Ma * phx[face] ** 2)
ratio = np.sqrt(Mstar / (Mstar + dM))
print("mode shape (empty, projected at {:.4f} Hz): out-of-phase part {:.1%}; phi = 1 at the crest".format(f_e, imag))
print("  M* = sum m phi^2 = {:.5g} kg (dam and base), dM* = sum_face M_a phi_x^2 = {:.5g} kg "
      "(added mass {:.5g} kg on {} face particles)".format(Mstar, dM, Ma.sum(), int(face.sum())))
print("hand calculation: f_full/f_empty = sqrt(M*/(M* + dM*)) = {:.4f} -> f_full = {:.4f} Hz; measured {:.4f} Hz ({:+.2%})".format(
    ratio, ratio * f_e, f_f, f_f / (ratio * f_e) - 1.0))
print("drop of the frequency: measured {:.2%}, hand calculation {:.2%}; the hand calculation's drop is {:.1%} of the measured".format(
    1 - f_f / f_e, 1 - ratio, (1 - ratio) / (1 - f_f / f_e)))

# the full dam's own mode on the face (for the figure: how far the shape changes)
phx_full = None
path_full = os.path.join(args.dir, "reservoir_full_free.dump")
if os.path.exists(path_full):
    steps_f, _, types_f, xs_f, ys_f = read_dump(path_full)
    tdf = args.tpulse + (steps_f - steps_f[0]) * dt_series
    cxf = project(tdf, xs_f[:, move], f_f)
    cyf = project(tdf, ys_f[:, move], f_f)
    phf = np.angle(np.mean(cxf[crest]))
    phx_full = np.real(cxf * np.exp(-1j * phf))
    phy_full = np.real(cyf * np.exp(-1j * phf))
    nf = np.mean(phx_full[crest])
    phx_full, phy_full = phx_full / nf, phy_full / nf
    Mf = np.sum(m * (phx_full ** 2 + phy_full ** 2))
    dMf = np.sum(Ma * phx_full[face] ** 2)
    print("the full dam's own mode (projected at {:.4f} Hz): M* = {:.5g} kg, dM* = {:.5g} kg; "
          "phi_x at mid-height of the face {:.3f} (empty {:.3f})".format(
              f_f, Mf, dMf, np.interp(args.Hw / 2, yref[face], phx_full[face]),
              np.interp(args.Hw / 2, yref[face], phx[face])))

# ---- figures --------------------------------------------------------------------
if args.img:
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(2, 1, figsize=(8, 7))
    for tag, col in (("empty", "C0"), ("full", "C3")):
        r = res[tag]
        ax[0].plot(r["t"], 1e3 * r["u"], col, lw=1.0,
                   label="{} reservoir (f = {:.3f} Hz)".format(tag, r["modes"][0][0]))
        ax[0].plot(r["t"][r["free"]], 1e3 * r["fitted"], "k--", lw=0.6)
        X = r["X"] / r["X"].max()
        ax[1].plot(r["fgrid"], X, col, label="{} reservoir".format(tag))
    ax[0].axvline(args.tpulse, color="0.5", lw=0.8)
    ax[0].text(args.tpulse + 0.01, ax[0].get_ylim()[1] * 0.85, "end of the ground pulse", fontsize=8)
    ax[0].set_xlabel("simulated time since the pulse started, t [s]")
    ax[0].set_ylabel("crest displacement relative\nto the ground, u_x [mm]")
    ax[0].legend(fontsize=8, loc="lower right")
    ax[0].set_title("Koyna dam, free vibration after a 4 Hz ground pulse (dashed: 2-mode fit)", fontsize=10)
    ax[1].axvline(ratio * f_e, color="k", ls=":", lw=1.0,
                  label="hand calculation (Rayleigh) {:.3f} Hz".format(ratio * f_e))
    ax[1].set_xlim(0, 12)
    ax[1].set_xlabel("frequency [Hz]")
    ax[1].set_ylabel("|FFT| of u_x, free part,\nnormalised (Hann window)")
    ax[1].legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(args.img, "reservoir_koyna_frequency.png"), dpi=120)

    fig, ax = plt.subplots(1, 2, figsize=(10, 5.5), gridspec_kw=dict(width_ratios=[1.4, 1]))
    sc = ax[0].scatter(x0, y0, c=np.hypot(phx, phy), s=4, cmap="viridis", marker="s")
    ix, iy = np.round(x0 / args.dx - 0.5).astype(int), np.round(y0 / args.dx - 0.5).astype(int)
    k = (ix % 6 == 0) & (iy % 6 == 0) & (ty == 1)
    ax[0].quiver(x0[k], y0[k], phx[k], phy[k], angles="xy", scale_units="xy", scale=1 / 12.0, width=0.002)
    ax[0].set_aspect("equal")
    ax[0].set_xlabel("x [m]")
    ax[0].set_ylabel("y [m]")
    ax[0].set_title("fundamental mode of the empty dam, {:.3f} Hz\n(|phi|, 1 at the crest; arrows x 12 m)".format(f_e), fontsize=10)
    fig.colorbar(sc, ax=ax[0], label="|phi| (crest = 1)")
    order = np.argsort(y0[face])
    ax[1].plot(phx[face][order], y0[face][order], "C0", label="empty dam, {:.3f} Hz".format(f_e))
    if phx_full is not None:
        ax[1].plot(phx_full[face][order], y0[face][order], "C0--", label="full reservoir, {:.3f} Hz".format(f_f))
    ax[1].legend(fontsize=8, loc="lower center", title="mode shape phi_x", title_fontsize=8)
    ax[1].set_title("upstream face (x = 0.5 m)", fontsize=10)
    ax2 = ax[1].twiny()
    ax2.plot(Ma[order] / 1e3, y0[face][order], "C3", label="added mass per particle M_a [t]")
    ax2.set_xlabel("added mass per face particle, M_a [t] (red)")
    ax[1].axhline(args.Hw, color="C3", ls=":", lw=0.8)
    ax[1].text(0.02, args.Hw + 1.5, "water level {:.2f} m".format(args.Hw), fontsize=8, color="C3")
    ax[1].set_xlabel("mode shape phi_x on the face (blue)")
    ax[1].set_ylabel("height above the base, y [m]")
    ax[1].set_ylim(0, 105)
    fig.tight_layout()
    fig.savefig(os.path.join(args.img, "reservoir_koyna_mode.png"), dpi=120)
    print("figures in", args.img)
