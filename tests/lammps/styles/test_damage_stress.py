"""Which stress the momentum equation and the artificial stress see in damaged
particles (SPEC section 3; doc/validation/damage.md, "Which stress the
Jaumann rotation and artificial stress use").

A periodic square lattice in uniform isotropic tension sigma = s I (set
through the density, S = 0) is in equilibrium: every SPH force cancels by
symmetry. Giving one column of particles damage D scales its tensile
stress by (1 - D); the column's neighbours then feel exactly the missing
pull,

  f_x(i) = m^2 D (s / rho^2) [ -sum_col dW/dx_i  +  eps sum_col f^n dW/dx_i ],

the first term from the stress, the second from the artificial stress
(R = -eps sigma / rho^2 of the damaged stress is also scaled by (1 - D)).
If the artificial stress were built from the undamaged stress, the
damaged column would keep R and only the first term would remain, so the
ratio of the forces with and without artificial stress would be 1.
Measured here: f(D) is linear in D (a fully damaged particle transmits no
tension), and f(artstress on)/f(off) = 1 - eps sum f^n dW / sum dW < 1 (a
fully damaged particle gets no artificial stress). Also the per-particle
stress compute: damaged sigma_max of a D = 1 particle is 0, undamaged is s.

Second part, the Jaumann rotation: a free block of the damage-resistant
gk_rock_elastic (so D stays at the value set) with a deviatoric state
S = diag(1, -1, 0) MPa in rigid rotation (omega = 300/s, dt = 1e-7 s, kept on its circle
by fix setforce with the centripetal force) for 0.3 rad. The rotation terms
use the undamaged S, so S must turn with the material, by the same angle
for D = 0, 0.5 and 1, with its invariants unchanged. Had they used the
damaged stress (tensile principal value scaled by 1 - D), S would turn at
(1 - D/2) omega here: 0.3 rad would become 0.225 rad for D = 0.5."""

import math
import os
import tempfile
import time

from lmprun import run, check, SOURCE_DIR

T_START = time.time()
POT = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
DX, RHO0, K, S_T = 0.01, 2400.0, 16.7e9, 1.0e6     # s = 1 MPa isotropic tension
EPS_ART, N_ART, HFAC = 0.3, 4, 1.25
RHO = RHO0 * (1.0 - S_T / K)                       # P = K (rho/rho0 - 1) = -s
MASS = RHO0 * DX * DX

INPUT = """units si
dimension 2
boundary p p p
atom_style atomic
atom_modify map array
lattice sq {dx}
region box block 0 12 0 6 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 {mass}
pair_style dsph/solid {dx} hfac {hfac} visc off artstress {art}
pair_coeff * * {pot} gk_rock
fix int all dsph/integrate
timestep 1.0e-7
run 0 post no
region col block -0.5 0.5 INF INF INF INF
group col region col
set group all d_dsph_rho {rho}
set group col d_dsph_damage {D}
compute s all dsph/stress/atom
compute su all dsph/stress/atom stress undamaged
dump d all custom 1 forces.dump id x y fx fy c_s[3] c_su[3]
dump_modify d sort id format float %.17g
run 0 post no
"""


def forces(D, art):
    d = tempfile.mkdtemp(prefix="dsph_dcol_")
    run(INPUT.format(dx=DX, mass=MASS, hfac=HFAC, art=art, pot=POT, rho=repr(RHO), D=D), cwd=d)
    with open(os.path.join(d, "forces.dump")) as f:
        lines = f.read().splitlines()
    start = [i for i, l in enumerate(lines) if l.startswith("ITEM: ATOMS")][0]
    cols = {}
    for l in lines[start + 1:]:
        v = [float(x) for x in l.split()]
        ix = int(round(v[1] / DX)) % 12
        cols.setdefault(ix, []).append(v[3:])
    return cols


# kernel sums over the damaged column (x = 0) seen from (k dx, 0)
h = HFAC * DX
sig2 = 10.0 / (7.0 * math.pi * h * h)


def w(r):
    q = r / h
    return sig2 * ((1 - 1.5 * q * q + 0.75 * q ** 3) if q < 1 else (0.25 * (2 - q) ** 3 if q < 2 else 0.0))


def dwdr(r):
    q = r / h
    return sig2 / h * ((-3 * q + 2.25 * q * q) if q < 1 else (-0.75 * (2 - q) ** 2 if q < 2 else 0.0))


def sums(k):
    s1 = s2 = 0.0
    for j in range(-3, 4):
        r = DX * math.hypot(k, j)
        g = dwdr(r) * k * DX / r                  # dW/dx_i
        s1 += g
        s2 += (w(r) / w(DX)) ** N_ART * g
    return s1, s2


c = MASS * MASS * S_T / (RHO * RHO)
for k in (1, 2):
    s1, s2 = sums(k)
    expect_off = -c * s1
    expect_on = -c * (s1 - EPS_ART * s2)
    for D in (1.0, 0.5):
        for art, expect in (("off", expect_off), ("{} {}".format(EPS_ART, N_ART), expect_on)):
            cols = forces(D, art)
            fx = [v[0] for v in cols[k]]
            fx_mirror = [v[0] for v in cols[12 - k]]
            got = sum(fx) / len(fx)
            check(abs(got - D * expect) <= 1e-9 * abs(expect) and max(abs(x - got) for x in fx) <= 1e-9 * abs(got)
                  and abs(sum(fx_mirror) / len(fx_mirror) + got) <= 1e-9 * abs(got),
                  "D = {} artstress {}: force on column +{} = {:.9e} N, expected D * {:.9e} (mirror column -{} "
                  "opposite)".format(D, art, k, got, expect, k))
    ratio = expect_on / expect_off
    if k == 1:    # f^n = (W(r)/W(dx))^4 is small beyond the nearest neighbours
        check(ratio < 0.9, "column +1: f(artstress on)/f(off) = {:.4f} (would be 1 if the damaged particle kept "
              "its artificial stress)".format(ratio))
    else:
        print("column +{}: f(artstress on)/f(off) = {:.7f}".format(k, ratio))

cols = forces(1.0, "{} {}".format(EPS_ART, N_ART))
col0 = cols[0]
check(all(abs(v[0]) < 1e-12 * c * 1e4 for v in col0), "damaged column itself: net force 0 (symmetric)")
check(all(abs(v[2]) <= 1e-9 * S_T for v in col0),
      "D = 1: damaged sigma_max = {:.2e} Pa (no tension carried)".format(max(abs(v[2]) for v in col0)))
check(all(abs(v[3] / S_T - 1.0) < 1e-9 for v in col0), "D = 1: undamaged sigma_max = s = {:.3e} Pa".format(S_T))
others = [v for kk in range(3, 10) for v in cols[kk]]
check(all(abs(v[0]) < 1e-9 * abs(c * sums(1)[0]) for v in others),
      "particles farther than 2h from the column: force 0 (uniform tension balances)")

# ---- Jaumann rotation of a damaged particle ---------------------------------
# (damage_stress principal, whose stored S stays the undamaged one; with
# degrade a fully damaged particle stores the rubble's deviator instead)
ROT = """units si
dimension 2
boundary f f p
atom_style atomic
atom_modify map array
lattice sq {dx}
region box block -12 12 -12 12 -0.5 0.5
create_box 1 box
region blk block -7.5 7.5 -7.5 7.5 INF INF
create_atoms 1 region blk
mass 1 {mass}
pair_style dsph/solid {dx} hfac {hfac} damage_stress principal
pair_coeff * * {pot} gk_rock_elastic
fix int all dsph/integrate
timestep {dt}
run 0 post no
set group all d2_dsph_stress[1] {s0}
set group all d2_dsph_stress[2] -{s0}
set group all d_dsph_damage {D}
region core block -1.5 1.5 -1.5 1.5 INF INF
group core region core
variable w equal {omega}
variable vx atom -v_w*y
variable vy atom v_w*x
variable fx atom -mass*v_w*v_w*x
variable fy atom -mass*v_w*v_w*y
velocity all set v_vx v_vy NULL units box
fix hold all setforce v_fx v_fy 0.0
compute s all dsph/stress/atom
compute su all dsph/stress/atom stress undamaged
compute c core reduce ave c_su[4] c_su[5] c_su[7] c_su[2] c_su[3] c_s[3]
thermo_style custom step c_c[1] c_c[2] c_c[3] c_c[4] c_c[5] c_c[6]
thermo_modify format float %.15g
thermo 100
run {n}
"""
OMEGA, DT_ROT, NROT, S0 = 300.0, 1.0e-7, 10000, 1.0e6
theta = OMEGA * DT_ROT * NROT
lat = sum(-i * i * dwdr(DX * math.hypot(i, j)) * DX / math.hypot(i, j) * DX * DX
          for i in range(-3, 4) for j in range(-3, 4) if (i, j) != (0, 0))
states = {}
for D in (0.0, 0.5, 1.0):
    d = tempfile.mkdtemp(prefix="dsph_rot_")
    from lmprun import thermo
    last = thermo(run(ROT.format(dx=DX, mass=MASS, hfac=HFAC, pot=POT, dt=DT_ROT, s0=S0, D=D, omega=OMEGA, n=NROT),
                      cwd=d))[-1][-1]
    sxx, syy, sxy, vm, smax, smax_d = (last["c_c[%d]" % i] for i in range(1, 7))
    theta_s = 0.5 * math.atan2(sxy, 0.5 * (sxx - syy))
    states[D] = (sxx, syy, sxy)
    # lattice sum of the SPH velocity gradient: the spin is lat * omega
    check(abs(theta_s / theta - lat) < 1e-3,
          "D = {}: S turned by {:.5f} rad for a material rotation of {:.5f} rad (ratio {:.5f}, SPH lattice sum {:.5f};"
          " rotation terms from the damaged stress would give {:.3f})".format(D, theta_s, theta, theta_s / theta, lat,
                                                                            1.0 - D / 2.0))
    # |S| is kept by the midpoint-rule rotation terms (measured change 1.6e-14);
    # a forward-Euler rotation would grow it by ~ 2 theta omega dt = 1.8e-5
    # here. Bound: 1e-9.
    dev = math.hypot(0.5 * (sxx - syy), sxy)
    growth = 1e-9
    check(abs(dev / S0 - 1.0) <= growth,
          "  in-plane deviatoric magnitude {:.7e} Pa (s0 = {:.7e}; change {:.2e} <= {:.2e})".format(
              dev, S0, dev / S0 - 1.0, growth))
    # The velocity gradient is taken at the half-step positions, so a rigid
    # rotation has no volume change (measured mean stress 0.38 Pa); at the
    # end-of-step positions it would have a spurious dilatation rate
    # omega^2 dt, a mean in-plane stress (K + G/3) theta omega dt = 0.17 MPa
    # here. Bound: 1e-3 of that.
    mean = 0.5 * (sxx + syy)
    spurious = (K + 8.1e9 / 3.0) * theta * OMEGA * DT_ROT
    check(abs(mean) <= 1e-3 * spurious,
          "  mean in-plane stress {:.4g} Pa (first-order kinematic error bound {:.4g} Pa; von Mises {:.5g} Pa)".format(
              mean, spurious, vm))
    check(abs(smax_d - (1.0 - D) * smax) <= 1e-9 * S0,
          "  damaged sigma_max {:.6e} = (1 - D) x undamaged {:.6e}".format(smax_d, smax))
check(all(max(abs(a - b) for a, b in zip(states[D], states[0.0])) <= 1e-9 * S0 for D in states),
      "S after the rotation is the same for D = 0, 0.5, 1 (damage does not enter the Jaumann terms)")

print("test_damage_stress runtime {:.1f} s".format(time.time() - T_START))
