"""fix dsph/absorb, the Lysmer-Kuhlemeyer absorbing boundary (examples/absorb).

1. in.absorb: a Gaussian P and S velocity pulse (half-width 15 dx) in a strip
   periodic in y, both halves meeting an absorbing end at normal incidence:
   the energy that comes back must be < 2 % (0 in theory). Measured 2.07e-3
   (P) and 1.97e-3 (S) with the plain velocity gradient, 4.8e-4 and 1.7e-4
   with vgrad corrected, 5.0e-4 and 6.2e-4 with formulation corrected;
   checked at about 1.5 times these. With free ends the
   same pulses come back whole (> 99 %): the measurement can fail. The
   energy balance E0 = KE + E_el + E_absorbed (compute dsph/energy element 9,
   the sum of the two fixes' scalars) closes to 4.4e-7 and 1.2e-7 of E0
   (plain), 1e-9 and 8e-8 (vgrad corrected), 1.0e-7 and 3.9e-8
   (formulation corrected); checked at 1e-6.
2. A strip shaken through fix dsph/ground at one end, absorbing at the other
   with and without `ref`: W_ground = d(KE + E_el) + E_absorbed closes;
   the dissipated energy is E_absorbed + W_ref and >= 0; anchored in the
   ground (`ref`), the dashpots of a quasi-rigidly moving body dissipate a
   small fraction of what dashpots anchored at rest do (measured 9.7e-4,
   checked < 2e-3).
3. Bad input: errors that name the command, the argument and what is allowed.
4. With --report (not run by ctest; about 12 minutes on one core):
   in.oblique, plane P and SV wave packets at 0, 30 and 60 degrees against
   the analytic Lysmer-Kuhlemeyer energy coefficients (lk() below, an
   independent implementation of src/DAMAGE-SPH/dsph_absorb.h, checked
   against the numbers of tests/unit/test_absorb.cpp), averaged over the
   packet's spectrum; the reflected energy split into P and SV from the
   velocity field (doc/validation/absorb.md)."""

import cmath
import math
import os
import sys
import tempfile

from lmprun import run, verify_lines, check, fail, example_copy
from dsph_inputs import material, SOLIDS

EX = example_copy("absorb")    # the inputs run in a temporary copy of examples/absorb
steel = material("steel_like")
RHO, K, G = steel["rho0"], steel["K"], steel["G"]
CP = math.sqrt((K + 4.0 * G / 3.0) / RHO)
CS = math.sqrt(G / RHO)


def check_constants(v, what):
    check((v["rho0"], v["K"], v["G"]) == (RHO, K, G),
          "{}: rho0, K, G of the input are steel_like's in the materials file".format(what))


# ---- Lysmer-Kuhlemeyer reflection, plane strain --------------------------------


def lk(pwave, ti, a=1.0, b=1.0):
    """Energy fractions (reflected as the incident kind, as the other kind)
    for a plane P (pwave) or SV wave at angle ti on the viscous boundary."""
    lam = K - 2.0 * G / 3.0
    ci, co = (CP, CS) if pwave else (CS, CP)
    si = math.sin(ti)
    so = si * co / ci
    coc = complex(math.sqrt(1.0 - so * so)) if so <= 1.0 else complex(0.0, math.sqrt(so * so - 1.0))

    def row(dx, dy, p, c):
        px, py = (dx, dy) if p else (-dy, dx)
        dp = dx * px + dy * py
        return ((lam * dp + 2.0 * G * dx * px) / c - a * RHO * CP * px,
                G * (dx * py + dy * px) / c - b * RHO * CS * py)

    gi = row(math.cos(ti), si, pwave, ci)
    gs = row(-math.cos(ti), si, pwave, ci)
    go = row(-coc, so, not pwave, co)
    det = gs[0] * go[1] - gs[1] * go[0]
    rs = (-gi[0] * go[1] + gi[1] * go[0]) / det
    ro = (-gs[0] * gi[1] + gs[1] * gi[0]) / det
    es = abs(rs) ** 2
    eo = 0.0 if so > 1.0 else abs(ro) ** 2 * co * coc.real / (ci * math.cos(ti))
    return es, eo


# the energy fractions tests/unit/test_absorb.cpp checks dsph_absorb.h (C++) against
for deg, pw, same, other in ((30, True, 1.5948e-5, 1.6181e-4), (60, True, 2.5178e-2, 1.5103e-2),
                             (30, False, 1.3947e-2, 2.0662e-2), (60, False, 1.1196e-1, 0.0)):
    es, eo = lk(pw, math.radians(deg))
    if abs(es - same) > 1e-3 * same or abs(eo - other) > 1e-3 * max(other, 1e-12):
        fail("lk() {} at {} deg: {:.5g} {:.5g}, the header gives {:.5g} {:.5g}".format(
            "P" if pw else "SV", deg, es, eo, same, other))
print("ok: lk() reproduces the coefficients of dsph_absorb.h at 30 and 60 degrees")

# ---- 1. normal incidence -------------------------------------------------------

res = {}
for wave in ("p", "s"):
    for ends, vgrad, form in (("absorb", "plain", "plain"), ("free", "plain", "plain"),
                              ("absorb", "corrected", "plain"), ("absorb", "corrected", "corrected")):
        out = run(os.path.join(EX, "in.absorb"), cwd=EX,
                  variables={"wave": wave, "ends": ends, "vgrad": vgrad, "form": form})
        v = verify_lines(out).get("absorb_reflected")
        if not v:
            fail("no VERIFY absorb_reflected line from in.absorb", out)
        check_constants(v, "in.absorb")
        res[wave, ends, vgrad, form] = v

TOL = {("p", "plain", "plain"): 3e-3, ("s", "plain", "plain"): 3e-3,
       ("p", "corrected", "plain"): 7e-4, ("s", "corrected", "plain"): 2.5e-4,
       ("p", "corrected", "corrected"): 7.5e-4, ("s", "corrected", "corrected"): 9.5e-4}
for (wave, vgrad, form), tol in TOL.items():
    v = res[wave, "absorb", vgrad, form]
    what = "vgrad {}, formulation {}".format(vgrad, form)
    check(v["measured"] < tol and tol <= 0.02,
          "{} pulse at normal incidence, {}: reflected energy fraction {:.3e} < {} (theory 0; "
          "required < 2 %)".format(wave.upper(), what, v["measured"], tol))
    check(abs(v["balance_residual"]) < 1e-6,
          "{} pulse, {}: E0 = E + E_absorbed (compute dsph/energy [9]) to {:.2e} of E0 (< 1e-6)"
          .format(wave.upper(), what, v["balance_residual"]))
    check(abs(v["absorbed"] + v["measured"] - 1.0) < 1e-6,
          "{} pulse, {}: absorbed {:.6f} + reflected = 1".format(wave.upper(), what, v["absorbed"]))
for wave in ("p", "s"):
    v = res[wave, "free", "plain", "plain"]
    check(v["measured"] > 0.99 and v["absorbed"] == 0.0,
          "{} pulse, free ends: {:.4f} of the energy comes back, nothing absorbed".format(
              wave.upper(), v["measured"]))
check(abs(res["p", "absorb", "plain", "plain"]["c"] / CP - 1) < 1e-5
      and abs(res["s", "absorb", "plain", "plain"]["c"] / CS - 1) < 1e-5,
      "the pulses run at c_p = {:.6g} and c_s = {:.6g} m/s of the file".format(CP, CS))

# ---- 2. reference velocity of a fix dsph/ground --------------------------------

SHAKE = """
units           si
dimension       2
boundary        s p p
atom_modify     map array
lattice         sq 0.01 origin 0.5 0.5 0.0
region          box block 0 100 0 4 -0.5 0.5
create_box      1 box
create_atoms    1 box
mass            1 0.78
pair_style      dsph/solid 0.01 visc off artstress off
pair_coeff      * * {solids} steel_like
neighbor        0.003 bin
fix             int all dsph/integrate
region          rg block INF 0.03 INF INF INF INF units box
region          rb block 0.99 INF INF INF INF INF units box
group           ground region rg
group           bound region rb
fix             g ground dsph/ground sine x 0.01 200.0 0.0 amplitude velocity
fix             ab bound dsph/absorb normal 1 0 0 {ref}
timestep        6.0e-7
compute         E all dsph/energy
thermo_style    custom step c_E[1] c_E[2] c_E[5] c_E[9] f_ab f_ab[2] f_ab[3]
thermo_modify   norm no format float %.12g
run             0
variable        E0 equal $(c_E[7])
run             8333
print           "VERIFY shake W=$(c_E[5]:%.12g) dE=$(c_E[7]-v_E0:%.12g) absorbed=$(c_E[9]:%.12g) fix_absorbed=$(f_ab:%.12g) dissipated=$(f_ab[2]:%.12g) wref=$(f_ab[3]:%.12g) fx=$(f_ab[4]:%.12g)"
"""
sh = {}
for name, ref in (("ref", "ref g"), ("rest", "")):
    out = run(SHAKE.format(solids=SOLIDS, ref=ref))
    v = verify_lines(out).get("shake")
    if not v:
        fail("no VERIFY shake line", out)
    sh[name] = v
    resid = v["W"] - v["dE"] - v["absorbed"]
    check(abs(resid) < 1e-4 * abs(v["W"]),
          "shaken strip, boundary {}: W_ground {:.6g} = dE {:.6g} + E_absorbed {:.6g} J to {:.1e} of W (< 1e-4)"
          .format(name, v["W"], v["dE"], v["absorbed"], resid / v["W"]))
    check(v["absorbed"] == v["fix_absorbed"], "compute dsph/energy [9] is the fix's scalar")
    check(abs(v["dissipated"] - (v["absorbed"] + v["wref"])) <= 1e-10 * abs(v["absorbed"])
          and v["dissipated"] > 0.0,
          "boundary {}: dissipated {:.6g} = absorbed + W_ref {:.6g} > 0".format(name, v["dissipated"], v["wref"]))
check(sh["rest"]["wref"] == 0.0, "without ref the reference motion does no work")
ratio = sh["ref"]["dissipated"] / sh["rest"]["dissipated"]
check(ratio < 2e-3, "a quasi-rigidly shaken strip (200 Hz: wavelength 29 m, strip 1 m): dashpots anchored in the "
      "ground dissipate {:.3g} of what dashpots anchored at rest do (< 2e-3; 1 if ref were ignored)".format(ratio))

# ---- 2b. continuation: two runs, and write_restart + read_restart --------------

CONT = """
units           si
dimension       2
boundary        s p p
atom_modify     map array sort 0 0
if "${{mode}} == read" then "jump SELF read"
lattice         sq 0.01 origin 0.5 0.5 0.0
region          box block 0 60 0 4 -0.5 0.5
create_box      1 box
create_atoms    1 box
mass            1 0.78
variable        xi atom (x-0.3)/0.05
variable        vp atom 0.1*exp(-v_xi*v_xi)
velocity        all set v_vp v_vp 0.0 units box
region          rl block INF 0.01 INF INF INF INF units box
region          rr block 0.59 INF INF INF INF INF units box
group           left region rl
group           right region rr
jump            SELF common
label           read
read_restart    ab.restart
label           common
pair_style      dsph/solid 0.01 visc 1.0 1.0 artstress off
pair_coeff      * * {solids} steel_like
neighbor        0.003 bin
neigh_modify    every 1 delay 0 check no
fix             int all dsph/integrate
fix             absl left dsph/absorb normal -1 0 0
fix             absr right dsph/absorb normal 1 0 0 area 0.012
timestep        6.0e-7
if "${{mode}} == plain" then "run 300"
if "${{mode}} == split" then "run 150" "run 150"
if "${{mode}} == write" then "run 150" "write_restart ab.restart" "quit"
if "${{mode}} == read" then "run 150"
print           "VERIFY cont E=$(f_absl:%.17g) E2=$(f_absr[2]:%.17g) ke=$(ke:%.17g) fx=$(f_absr[4]:%.17g)"
""".format(solids=SOLIDS)
cdir = tempfile.mkdtemp(prefix="dsph_absorb_cont_")
cont = {}
for mode in ("plain", "split", "write", "read"):
    out = run(CONT, cwd=cdir, variables={"mode": mode})
    if mode != "write":
        cont[mode] = verify_lines(out).get("cont") or fail("no VERIFY cont line ({})".format(mode), out)
check(cont["plain"]["E"] > 0.0 and cont["plain"]["fx"] != 0.0, "the pulse reaches the boundaries in 300 steps")
for mode in ("split", "read"):
    check(cont[mode] == cont["plain"], "300 steps as {}: absorbed energies, KE and boundary force identical "
          "to one run of 300 ({})".format("150 + 150" if mode == "split" else "150 + write_restart + "
                                          "read_restart + 150", cont[mode]))

# ---- 3. bad input --------------------------------------------------------------

HEAD = """units si
dimension 2
boundary s p p
atom_modify map array
lattice sq 0.01
region box block 0 6 0 6 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 0.78
region re block 0.05 INF INF INF INF INF units box
group edge region re
pair_style dsph/solid 0.01
pair_coeff * * {} steel_like
fix int all dsph/integrate
""".format(SOLIDS)
RUN = "timestep 1e-7\nrun 1\n"
cases = [
    ("no arguments", "fix a edge dsph/absorb\n", "Illegal fix dsph/absorb command: expected 'fix ID group dsph/absorb normal nx ny nz"),
    ("normal missing", "fix a edge dsph/absorb area 0.01\n", "keyword normal nx ny nz (the outward normal of the boundary) is required"),
    ("normal too short", "fix a edge dsph/absorb normal 1 0\n", "keyword normal needs three numbers nx ny nz"),
    ("normal not a number", "fix a edge dsph/absorb normal 1 abc 0\n", "Fix dsph/absorb: argument normal ny: 'abc' is not a number"),
    ("normal zero", "fix a edge dsph/absorb normal 0 0 0\n", "argument normal: the vector (0 0 0) has no direction"),
    ("normal z in 2d", "fix a edge dsph/absorb normal 1 0 1\n", "argument normal nz: must be 0 in a 2d simulation"),
    ("area zero", "fix a edge dsph/absorb normal 1 0 0 area 0\n", "argument area: must be > 0"),
    ("area inf", "fix a edge dsph/absorb normal 1 0 0 area inf\n", "argument area: 'inf' is not a finite number"),
    ("unknown keyword", "fix a edge dsph/absorb normal 1 0 0 damp 2\n", "unknown keyword 'damp' (allowed: normal, ref, area)"),
    ("ref missing value", "fix a edge dsph/absorb normal 1 0 0 ref\n", "keyword ref needs the ID of a fix dsph/ground"),
    ("ref no such fix", "fix a edge dsph/absorb normal 1 0 0 ref nog\n" + RUN, "argument ref: fix ID nog does not exist"),
    ("ref wrong style", "fix a edge dsph/absorb normal 1 0 0 ref int\n" + RUN, "argument ref: fix int is of style dsph/integrate; ref must name a fix dsph/ground"),
    ("boundary with prescribed motion", "fix g edge dsph/ground sine x 1 10 0\nfix a edge dsph/absorb normal 1 0 0\n" + RUN, "are in the group of fix dsph/ground g, whose motion is prescribed"),
]
for what, tail, expected in cases:
    out = run(HEAD + tail, expect_fail=True)
    err = [l for l in out.splitlines() if "ERROR" in l]
    check(err and expected in err[0], "{}: error says '{}'".format(what, expected), out)
out = run("units si\ndimension 2\nboundary s p p\nlattice sq 0.01\nregion box block 0 4 0 4 -0.5 0.5\n"
          "create_box 1 box\ncreate_atoms 1 box\nmass 1 1\npair_style zero 0.02\npair_coeff * *\n"
          "fix a all dsph/absorb normal 1 0 0\nrun 0\n", expect_fail=True)
check("Fix dsph/absorb a requires pair_style dsph/solid" in out, "without dsph/solid: error names the pair style")

# ---- 4. oblique incidence (report) ---------------------------------------------


def spectrum_average(pwave, th, lam, W):
    """lk() averaged over the packet: wave vectors (q, ky) weighted by the
    energy |K|^2 exp(-(q - kx)^2 W^2 / 2) of the initial velocity field."""
    k = 2.0 * math.pi / lam
    kx, ky = k * math.cos(th), k * math.sin(th)
    n, lo, hi = 2001, max(kx - 8.0 * math.sqrt(2.0) / W, 1e-6 * k), kx + 8.0 * math.sqrt(2.0) / W
    sw = ss = so = sa = 0.0
    for j in range(n):
        q = lo + (hi - lo) * j / (n - 1)
        w = (q * q + ky * ky) * math.exp(-(q - kx) ** 2 * W * W / 2.0)
        a = math.atan2(ky, q)
        es, eo = lk(pwave, a)
        sw += w
        ss += w * es
        so += w * eo
        sa += w * (a - th) ** 2
    return ss / sw, so / sw, math.degrees(math.sqrt(sa / sw))


def split(path, ny, dx):
    """Fractions of the kinetic energy of the half x > L/2 that are P
    (velocity along the wave vector) and SV (across it): the +ky mode of
    the velocity, Fourier transformed in x."""
    import numpy as np
    with open(path) as f:
        lines = f.readlines()
    i = next(j for j, l in enumerate(lines) if l.startswith("ITEM: ATOMS"))
    d = np.loadtxt(lines[i + 1:])
    ix = np.rint(d[:, 1] / dx - 0.5).astype(int)
    iy = np.rint(d[:, 2] / dx - 0.5).astype(int) % ny
    nx = ix.max() + 1
    ky = 2.0 * math.pi / (ny * dx)
    ph = np.exp(-1j * ky * (iy + 0.5) * dx)
    vx = np.zeros(nx, complex)
    vy = np.zeros(nx, complex)
    np.add.at(vx, ix, d[:, 3] * ph)
    np.add.at(vy, ix, d[:, 4] * ph)
    right = np.arange(nx) >= nx // 2
    fx, fy = np.fft.fft(np.where(right, vx, 0)), np.fft.fft(np.where(right, vy, 0))
    q = 2.0 * math.pi * np.fft.fftfreq(nx, dx)
    kn = np.sqrt(q * q + ky * ky)
    el = np.sum(abs((fx * q + fy * ky) / kn) ** 2)
    et = np.sum(abs((fy * q - fx * ky) / kn) ** 2)
    return el / (el + et), et / (el + et)


if "--report" in sys.argv:
    tmp = tempfile.mkdtemp(prefix="dsph_absorb_")
    print("\n| wave | angle (deg) | lambda/dx | reflected, measured | as P | as SV | theory (packet) "
          "| as P | as SV | theory (plane wave at the angle) | balance residual |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- | --- | --- | --- |")
    cases = [("p", 0, 4, 24), ("s", 0, 4, 24), ("p", 30, 48, None), ("p", 60, 28, None),
             ("s", 30, 48, None), ("s", 60, 28, None)]
    extra = [a for a in sys.argv[1:] if a != "--report"]
    if extra:    # e.g. p:60:56 for one case at another resolution
        cases = [(w, int(t), int(n), None if int(t) else 24) for w, t, n in (a.split(":") for a in extra)]
    for wave, deg, ny, lam0 in cases:
        dump = os.path.join(tmp, "{}{}.dump".format(wave, deg))
        var = {"wave": wave, "theta": deg, "ny": ny, "dump": "yes", "dumpfile": dump}
        if lam0:
            var["lam0"] = lam0
        out = run(os.path.join(EX, "in.oblique"), cwd=EX, variables=var, timeout=3600)
        v = verify_lines(out)["absorb_oblique"]
        check_constants(v, "in.oblique")
        th = math.radians(deg)
        pw = wave == "p"
        es, eo, spread = spectrum_average(pw, th, v["lambda"], v["W"])
        ps, pe = lk(pw, th)
        m = v["measured"]
        fp, fs = split(dump, ny, v["dx"]) if deg else ((1.0, 0.0) if pw else (0.0, 1.0))
        tp, ts = (es, eo) if pw else (eo, es)
        pct = lambda x: "{:.3g} %".format(100.0 * x)
        print("| {} | {} | {:.1f} | {} | {} | {} | {} | {} | {} | {} | {:.1e} |".format(
            wave.upper(), deg, v["lambda"] / v["dx"], pct(m), pct(m * fp), pct(m * fs), pct(es + eo),
            pct(tp), pct(ts), pct(ps + pe), v["balance_residual"]))
        print("    (packet: W = {:.3g} m, angular spread {:.2f} deg rms; {} steps)".format(
            v["W"], spread, int(v["steps"])))
