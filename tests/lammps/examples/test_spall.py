"""Spallation (examples/spall/in.spall): a compressive pulse reflected from a
free surface as tension damages the plate where the tension exceeded the
Grady-Kipp threshold and nowhere else; the damage-resistant copy of the
material never damages; the damaged zone agrees with an independent 1D
finite-difference Grady-Kipp solution; 1 and 2 MPI ranks give the same
damage field. Run with ny = 4 rows (the problem is uniform in y, so this is
the same per-column result as the example's ny = 20)."""

import math
import os
import tempfile
import time

from lmprun import run, verify_lines, check, fail, SOURCE_DIR

T_START = time.time()
EXAMPLE = os.path.join(SOURCE_DIR, "examples", "spall", "in.spall")
POT = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
NX, DX, AMP, LAM, RISE = 200, 0.01, 2.5, 100, 0.1


def gk1d(nx=NX, dx=DX, amp=AMP, lam=LAM, rise=RISE, cfl=0.5, visc=0.1):
    """1D uniaxial-strain reference: staggered-grid finite differences
    (velocities at nodes, strain and D per cell of size ~dx), the same
    material, threshold volume V = dx^2 * 1 m, piston pulse and run length
    as in.spall; tensile stress M eps (1 - D), D^(1/3) integrated with the
    Grady-Kipp rate of the undamaged strain; a small linear viscosity in
    compression (visc * rho c h * strain rate). Returns (depth, D) per cell."""
    rho, K, G, k, m = 2400.0, 16.7e9, 8.1e9, 1.0e28, 6.0
    M = K + 4.0 * G / 3.0
    c = math.sqrt(M / rho)
    cg = 0.4 * c
    epsmin = (dx * dx * k) ** (-1.0 / m)
    a3 = (8.0 * math.pi * cg ** 3 * k / ((m + 1) * (m + 2) * (m + 3))) ** (1.0 / 3.0)
    p = (m + 3.0) / 3.0
    v0 = amp * M * epsmin / (rho * c)
    tau = lam * dx / c
    tr = rise * tau
    length = (nx - 0.5) * dx - 2.5 * dx      # piston face to free surface, as in.spall
    n = int(round(length / dx))
    hh = length / n
    dt = cfl * hh / c
    nsteps = int(math.ceil((length / c + tr + tau) / dt))
    v = [0.0] * (n + 1)
    eps = [0.0] * n
    s = [0.0] * n
    sig = [0.0] * n
    t = 0.0
    for _ in range(nsteps):
        th = t + 0.5 * dt
        for i in range(1, n):
            v[i] += dt * (sig[i] - sig[i - 1]) / (rho * hh)
        v[n] -= dt * sig[n - 1] / (rho * 0.5 * hh)
        if th < tr:
            v[0] = v0 * th / tr
        elif th < tr + tau:
            v[0] = v0 * (1.0 - (th - tr) / tau)
        else:
            v[0] += dt * sig[0] / (rho * 0.5 * hh)
        t += dt
        for j in range(n):
            de = (v[j + 1] - v[j]) / hh
            eps[j] += dt * de
            e = eps[j]
            if e > epsmin and s[j] < 1.0:
                s[j] = min(1.0, s[j] + dt * p * a3 * e ** (m / 3.0))
            q = visc * rho * c * hh * de if de < 0.0 else 0.0
            sig[j] = (M * e * (1.0 - s[j] ** 3) if e > 0.0 else M * e) + q
    return [(n - j - 0.5) * hh for j in range(n)], [x ** 3 for x in s]


def read_dump(path):
    """{(round(x0/dx), round(y0/dx)): (x, D)} from dump.spall (id x0 y0 x y D over)"""
    with open(path) as f:
        lines = f.read().splitlines()
    start = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
    out = {}
    for l in lines[start + 1:]:
        v = l.split()
        if v:
            out[(round(float(v[1]) / DX), round(float(v[2]) / DX))] = (float(v[3]), float(v[5]))
    return out


def spall(np):
    d = tempfile.mkdtemp(prefix="dsph_spall_")
    out = run(EXAMPLE, np=np, cwd=d,
              variables={"pot": POT, "ny": 4, "png": "no", "dump": "yes"})
    return verify_lines(out), read_dump(os.path.join(d, "dump.spall"))


t1 = time.time()
r, field1 = spall(1)
t_np1 = time.time() - t1
dmg, ela, zone, safe = r["spall_damage"], r["spall_elastic"], r["spall_zone"], r["spall_safe"]

# ---- damage-resistant copy --------------------------------------------------
check(ela["n_over_threshold"] > 0,
      "elastic copy: {} particles saw sigma_max/(K+4G/3) > eps_min".format(int(ela["n_over_threshold"])))
check(ela["D_max"] == 0.0 and ela["n_damaged"] == 0, "elastic copy (no k, m): D = 0 everywhere")

# ---- damage exactly where the threshold was exceeded ------------------------
check(dmg["D_max"] == 1.0, "spall: fully damaged material (D_max = 1)")
check(dmg["violations"] == 0,
      "no particle damaged without eps_eff > eps_min at some step (fix ave/atom indicator)")
check(dmg["n_damaged"] == dmg["n_over_threshold"],
      "damaged particles ({}) = particles over threshold ({})".format(int(dmg["n_damaged"]),
                                                                    int(dmg["n_over_threshold"])))
check(safe["n_surface"] > 0 and safe["D_max_surface"] == 0.0,
      "no damage at depths < 0.8 xi_th = {} m ({} particles; tension below threshold there)".format(
          safe["xi_surface_max"], int(safe["n_surface"])))
check(safe["n_compressed_only"] > 0 and safe["D_max_compressed_only"] == 0.0,
      "no damage deeper than {} m, which the reflected tension never reached ({} particles)".format(
          safe["xi_compressed_min"], int(safe["n_compressed_only"])))

# ---- where: threshold depth and the 1D Grady-Kipp reference ------------------
xi_th = zone["xi_th"]
check(0.85 * xi_th <= zone["xi_damaged_min"] <= 1.1 * xi_th,
      "damage starts at depth {:.4f} m, threshold depth lambda sigma_th/(2 sigma0) = {:.4f} m".format(
          zone["xi_damaged_min"], xi_th))
xi1, D1 = gk1d()
half = [x for x, d in zip(xi1, D1) if d >= 0.5]
ref_lo, ref_hi = min(half), max(half)
tol = 4 * DX
check(abs(zone["xi_D_ge_half_min"] - ref_lo) <= tol and abs(zone["xi_D_ge_half_max"] - ref_hi) <= tol,
      "zone D >= 0.5: SPH {:.3f}-{:.3f} m, 1D finite differences {:.3f}-{:.3f} m (to 4 dx)".format(
          zone["xi_D_ge_half_min"], zone["xi_D_ge_half_max"], ref_lo, ref_hi))
check(zone["xi_D_ge_half_max"] < zone["lambda_half"] + 0.1,
      "zone ends near lambda/2 = {} m (where the reflected tension reaches sigma0)".format(zone["lambda_half"]))

# ---- undamaged tension map vs linear elasticity -------------------------------
for i in range(1, 6):
    t = r["spall_tension_%d" % i]
    # measured ratios 0.95-1.27: artificial stress (eps = 0.3) raises the
    # tension state by ~5-10 %, the SPH free surface by more near it
    check(0.85 < t["ratio"] < 1.35,
          "elastic tension max at xi/lambda = {:.3f}: {:.3e} Pa vs sigma0 min(2 xi/lambda, 1) = {:.3e} "
          "(ratio {:.3f})".format(t["xi_over_lambda"], t["sigma_max"], t["expected"], t["ratio"]))
    expect_over = t["xi"] > xi_th
    check((t["over_threshold"] > 1.0) == expect_over,
          "  sigma_max/sigma_th = {:.3f}: {} threshold as predicted".format(
              t["over_threshold"], "above" if expect_over else "below"))
pulse = r["spall_pulse"]
check(0.85 < pulse["ratio"] < 1.0,
      "incident pulse at mid-plate {:.3e} Pa = {:.3f} rho c_L v0 (viscosity rounds the peak)".format(
          pulse["sigma_mid_plate"], pulse["ratio"]))

# ---- 1 vs 2 MPI ranks ------------------------------------------------------------
t2 = time.time()
r2, field2 = spall(2)
t_np2 = time.time() - t2
if set(field1) != set(field2):
    fail("1 and 2 ranks dumped different particle sets")
dD = max(abs(field1[k][1] - field2[k][1]) for k in field1)
dxmax = max(abs(field1[k][0] - field2[k][0]) for k in field1)
# measured: max |dD| = 6.0e-12, max |dx| = 6.7e-16 m (summation order only)
check(dD < 1e-8, "1 vs 2 ranks: max |D1 - D2| = {:.2e} < 1e-8 (max |x1 - x2| = {:.1e} m)".format(dD, dxmax))
for key in ("n_damaged", "n_D_ge_half", "violations", "n_over_threshold"):
    check(r2["spall_damage"][key] == dmg[key], "1 vs 2 ranks: same {} ({})".format(key, int(dmg[key])))

print("test_spall runtime {:.1f} s (np=1 {:.1f} s, np=2 {:.1f} s)".format(time.time() - T_START, t_np1, t_np2))
