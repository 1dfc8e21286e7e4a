"""compute dsph/energy on a small periodic P-wave (the examples/wave/in.wave
pattern, 20 particles per wavelength, 200 steps):

- c_E[1] is sum 1/2 m v^2 of the dumped velocities, summed here, to 1e-12,
  and is not divided by the atom count under thermo_modify norm yes (the
  vector is intensive);
- kinetic + elastic energy is conserved without viscosity (measured 3.7e-4
  of the initial energy over 200 steps at dt = 0.1 h/c_L, falling as dt^2;
  checked at 1e-3); with viscosity kinetic + elastic + dissipated is
  conserved as well (measured 3.3e-4; checked at 1e-3);
- group sums add up (lower + upper = all), the damage fraction is 0 in an
  elastic run and the volume-weighted mean of D after `set d_dsph_damage`;
- the gravitational energy of two fix gravity (one on a subgroup, oblique
  direction) equals -sum m g.x computed independently with compute reduce
  and the fixes' own energies, the `origin` keyword shifts it by -M g.origin,
  total = KE + elastic + PE, and that total is conserved while gravity does
  work (measured 1.8e-6 of the PE drop; checked at 5e-6);
- two MPI ranks give the same vector as one;
- with fix dsph/ground shaking the base of a free block under gravity and
  viscosity, c_E[5] equals the work integrated here, with the trapezoidal
  rule over every step, from the analytic ground motion and the force on
  the ground layer (compute reduce): P = (M_g a_g - F_g) . v_g (measured
  1.2e-6 apart: the time discretisation of the trapezoid; checked at 5e-6),
  and the balance KE + elastic + PE + dissipated - work is conserved
  (measured 2.2e-6 of the work over 500 steps; checked at 1e-5);
- bad arguments and a missing pair style stop with errors that name the
  command."""

import math
import os
import tempfile
from lmprun import run, thermo, check, rel, SOURCE_DIR

pot = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")
M = 7800.0 * 0.01 * 0.01    # particle mass
N, NLOW = 80, 40            # 20 x 4 particles, 2 rows in group lower

SETUP = """
variable        ppw index 20
variable        dx equal 0.01
units           si
dimension       2
boundary        p p p
atom_style      atomic
atom_modify     map array
lattice         sq ${dx}
region          box block 0 ${ppw} 0 4 -0.5 0.5
create_box      1 box
create_atoms    1 box
mass            1 $(7800.0*v_dx*v_dx)
region          low block INF INF INF 1.5 INF INF
group           lower region low
group           upper subtract all lower
pair_style      dsph/solid ${dx} visc ${visc} artstress off
pair_coeff      * * POT steel_like
neighbor        $(0.3*v_dx) bin
fix             int all dsph/integrate
variable        k equal 2.0*PI/(v_ppw*v_dx)
variable        cL equal sqrt((160.0e9+4.0*80.0e9/3.0)/7800.0)
variable        vx0 atom 1.0*sin(v_k*x)
velocity        all set v_vx0 0.0 0.0
timestep        $(0.1*1.25*v_dx/v_cL)
""".replace("POT", pot)

ENERGY = SETUP + """
compute         E all dsph/energy
compute         El lower dsph/energy
compute         Eu upper dsph/energy
thermo_style    custom step ke c_E[1] c_E[2] c_E[3] c_E[4] c_E[5] c_E[6] c_E[7] c_El[1] c_Eu[1] c_El[2] c_Eu[2]
thermo_modify   norm ${norm} format float %.17g
thermo          10
dump            v all custom 10 v.dump id vx vy vz
dump_modify     v format float %.17g
run             200
"""


def series(rows, col):
    return [r[col] for r in rows]


def excursion(values, scale):
    return (max(values) - min(values)) / scale


# --- no viscosity: ke, conservation, groups, damage fraction ---------------
def dumped_ke(path):
    """sum 1/2 M v^2 of every frame of a dump of id vx vy vz"""
    frames, lines = [], open(path).read().splitlines()
    for k, line in enumerate(lines):
        if line.startswith("ITEM: NUMBER OF ATOMS"):
            n = int(lines[k + 1])
        elif line.startswith("ITEM: ATOMS"):
            frames.append(sum(0.5 * M * sum(float(x) ** 2 for x in l.split()[1:4])
                              for l in lines[k + 1:k + 1 + n]))
    return frames


tmp = tempfile.mkdtemp(prefix="dsph_energy_")
rows = thermo(run(ENERGY, variables={"visc": "off", "norm": "no"}, cwd=tmp))[-1]
check(len(rows) == 21, "21 thermo rows over 200 steps")
ke = dumped_ke(os.path.join(tmp, "v.dump"))
check(len(ke) == len(rows), "{} dump frames".format(len(ke)))
worst = max(rel(r["c_E[1]"], k) for r, k in zip(rows, ke) if k > 0)
check(worst < 1e-12, "c_E[1] is sum 1/2 m v^2 of the dumped velocities (worst relative difference {:.2e})"
      .format(worst))
e0 = rows[0]["c_E[1]"]
check(abs(e0 - 0.5 * M * sum(math.sin(2 * math.pi * i / 20) ** 2 for i in range(20)) * 4) < 1e-12 * e0,
      "initial kinetic energy is sum 1/2 m v^2 of the sine field ({:.15g})".format(e0))
check(max(r["c_E[2]"] for r in rows) > 0.9 * e0, "energy moves into elastic strain energy (max {:.4g})".format(
    max(r["c_E[2]"] for r in rows)))
mech = [r["c_E[1]"] + r["c_E[2]"] for r in rows]
exc = excursion(mech, e0)
check(exc < 1e-3, "kinetic + elastic conserved without viscosity: excursion {:.2e} < 1e-3".format(exc))
check(all(r["c_E[4]"] == 0.0 for r in rows), "no dissipated energy with visc off")
check(all(r["c_E[3]"] == 0.0 and r["c_E[5]"] == 0.0 for r in rows), "no gravity, no ground work: PE and work 0")
check(all(r["c_E[6]"] == 0.0 for r in rows), "damage fraction 0 in an elastic run")
check(all(abs(r["c_E[7]"] - (r["c_E[1]"] + r["c_E[2]"] + r["c_E[3]"])) <= 1e-12 * e0 for r in rows),
      "c_E[7] = KE + elastic + PE")
for k in ("1", "2"):
    w = max(abs(r["c_El[" + k + "]"] + r["c_Eu[" + k + "]"] - r["c_E[" + k + "]"]) for r in rows)
    check(w <= 1e-12 * e0, "group sums add up for c_E[{}] (lower + upper = all, {:.1e})".format(k, w))

# --- two MPI ranks: same sums ---------------------------------------------
rows_2 = thermo(run(ENERGY, np=2, variables={"visc": "off", "norm": "no"}))[-1]
worst = max(rel(a["c_E[" + k + "]"], b["c_E[" + k + "]"]) for a, b in zip(rows, rows_2) for k in "127"
            if b["c_E[" + k + "]"] != 0.0)
check(worst < 1e-10, "np=2 gives the serial KE, elastic and total energy (worst {:.1e})".format(worst))

# --- thermo_modify norm yes: ke is divided by N, the compute is not -------
rows_n = thermo(run(ENERGY, variables={"visc": "off", "norm": "yes"}))[-1]
check(all(a["c_E[" + k + "]"] == b["c_E[" + k + "]"] for a, b in zip(rows_n, rows) for k in "1247"),
      "norm yes: c_E[1], [2], [4], [7] are the totals of the norm no run, not divided by N")
check(abs(rows_n[0]["KinEng"] * N - rows[0]["KinEng"]) < 1e-12 * rows[0]["KinEng"],
      "while thermo ke is divided by N = {}".format(N))

# --- viscosity: KE + elastic + dissipated conserved ------------------------
rows_v = thermo(run(ENERGY, variables={"visc": "1.0 2.0", "norm": "no"}))[-1]
lost = 1.0 - (rows_v[-1]["c_E[1]"] + rows_v[-1]["c_E[2]"]) / e0
check(lost > 0.1, "viscosity removes {:.1%} of the mechanical energy".format(lost))
check(rows_v[-1]["c_E[4]"] > 0.1 * e0, "dissipated energy accumulates ({:.4g})".format(rows_v[-1]["c_E[4]"]))
bal = [r["c_E[1]"] + r["c_E[2]"] + r["c_E[4]"] for r in rows_v]
exc = excursion(bal, e0)
check(exc < 1e-3, "kinetic + elastic + dissipated conserved with viscosity: excursion {:.2e} < 1e-3".format(exc))

# --- damage fraction: volume-weighted mean of D ---------------------------
DAMAGE = SETUP + """
set             group lower d_dsph_damage 0.5
compute         E all dsph/energy
compute         El lower dsph/energy
compute         Eu upper dsph/energy
thermo_style    custom step c_E[6] c_El[6] c_Eu[6]
thermo_modify   format float %.17g
run             0
"""
r = thermo(run(DAMAGE, variables={"visc": "off"}))[-1][-1]
check(abs(r["c_E[6]"] - 0.25) < 1e-14, "damage fraction of all = 0.25 with D = 0.5 in half the volume ({})".format(r["c_E[6]"]))
check(abs(r["c_El[6]"] - 0.5) < 1e-14 and r["c_Eu[6]"] == 0.0, "damage fraction per group 0.5 and 0")

# --- gravitational potential energy ----------------------------------------
GRAVITY = SETUP + """
fix             g1 all gravity ${g1} vector 1 -2 0
fix             g2 lower gravity ${g2} vector 0 -1 0
compute         E all dsph/energy
compute         Eo all dsph/energy origin 0.1 0.02 0
compute         pu all property/atom xu yu
variable        pe1 atom -mass*${g1}/sqrt(5.0)*(c_pu[1]-2.0*c_pu[2])
variable        pe2 atom mass*${g2}*c_pu[2]
compute         r1 all reduce sum v_pe1
compute         r2 lower reduce sum v_pe2
variable        peref equal c_r1+c_r2
variable        fixpe equal f_g1+f_g2
thermo_style    custom step c_E[1] c_E[2] c_E[3] c_E[7] v_peref v_fixpe c_Eo[3]
thermo_modify   norm no format float %.17g
thermo          20
run             200
"""
# strong enough (and different on the two groups) that in 200 steps the
# body gains more kinetic energy from gravity than the wave holds, and strains
G1, G2 = 2.0e5, 1.0e5
rows_g = thermo(run(GRAVITY, variables={"visc": "off", "g1": G1, "g2": G2}))[-1]
worst = max(abs(r["c_E[3]"] - r["v_peref"]) / abs(r["v_peref"]) for r in rows_g)
check(worst < 1e-12, "PE = -sum m g.x of both fix gravity, against compute reduce (worst {:.1e})".format(worst))
worst = max(abs(r["c_E[3]"] - r["v_fixpe"]) / abs(r["v_fixpe"]) for r in rows_g)
check(worst < 1e-12, "PE agrees with the energies of the fix gravity themselves ({:.1e})".format(worst))
g1o = G1 / math.sqrt(5.0) * (0.1 - 2.0 * 0.02)
g2o = -G2 * 0.02
shift = N * M * g1o + NLOW * M * g2o
worst = max(abs((r["c_Eo[3]"] - r["c_E[3]"]) - shift) for r in rows_g)
check(worst < 1e-12 * abs(shift) + 1e-14, "origin keyword shifts PE by M g.origin ({:.6g}, error {:.1e})".format(shift, worst))
check(all(abs(r["c_E[7]"] - (r["c_E[1]"] + r["c_E[2]"] + r["c_E[3]"])) < 1e-12 * abs(r["c_E[7]"]) for r in rows_g),
      "total includes PE")
gain = rows_g[-1]["c_E[1]"] - rows_g[0]["c_E[1]"]
drop = rows_g[0]["c_E[3]"] - rows_g[-1]["c_E[3]"]
check(drop > 2.0 * rows_g[0]["c_E[1]"], "gravity does work: PE falls by {:.4g}, KE rises by {:.4g}".format(drop, gain))
tot = [r["c_E[7]"] for r in rows_g]
exc = excursion(tot, drop)
check(exc < 5e-6, "KE + elastic + PE conserved under gravity: excursion {:.2e} of the PE drop (< 5e-6, "
      "measured 1.8e-6)".format(exc))

# --- work of fix dsph/ground closes the balance ---------------------------
GROUND = """units si
dimension 2
boundary f f p
atom_modify map array
lattice sq 0.01
region box block -2 14 -2 10 -0.5 0.5
create_box 1 box
region body block 0 12 0 8 -0.5 0.5
create_atoms 1 region body
mass 1 0.78
region base block INF INF INF 1.5 INF INF
group base region base
pair_style dsph/solid 0.01 visc 1 1 artstress off
pair_coeff * * POT steel_like
neighbor 0.003 bin
fix int all dsph/integrate
fix gr base dsph/ground sine x 2.0e5 5000 0
fix grav all gravity 9.81 vector 0 -1 0
timestep 2.0e-7
compute E all dsph/energy
variable bal equal c_E[7]+c_E[4]-c_E[5]
compute fb base reduce sum fx
variable Mg equal mass(base)
thermo_style custom step time c_E[1] c_E[4] c_E[5] v_bal c_fb v_Mg
thermo_modify norm no format float %.17g
thermo 1
run 500
""".replace("POT", pot)
rows_w = thermo(run(GROUND))[-1]
work = rows_w[-1]["c_E[5]"]
check(work > 100 * rows_w[0]["v_bal"], "the ground does work on the block ({:.6g})".format(work))
# from rest, phase 0: a = A sin wt, v = A/w (1 - cos wt)
A, W = 2.0e5, 2.0 * math.pi * 5000.0
power = [(r["v_Mg"] * A * math.sin(W * r["Time"]) - r["c_fb"]) * A / W * (1.0 - math.cos(W * r["Time"]))
         for r in rows_w]
wtrap = sum(0.5 * (p0 + p1) * (r1["Time"] - r0["Time"])
            for p0, p1, r0, r1 in zip(power, power[1:], rows_w, rows_w[1:]))
check(rel(work, wtrap) < 5e-6, "c_E[5] = {:.10g} J is the work integrated from the ground motion and "
      "the force on the ground, {:.10g} J (rel {:.2e} < 5e-6)".format(work, wtrap, rel(work, wtrap)))
bal = [r["v_bal"] for r in rows_w]
exc = excursion(bal, work)
check(exc < 1e-5, "KE + elastic + PE + dissipated - work conserved: excursion {:.2e} of the work (< 1e-5, "
      "measured 2.2e-6)".format(exc))

# --- errors ----------------------------------------------------------------
HEAD = SETUP.replace("${visc}", "off")
cases = [
    ("unknown keyword", HEAD + "compute E all dsph/energy foo 1\n",
     "Compute dsph/energy: unknown keyword 'foo' (allowed: origin)"),
    ("origin needs three values", HEAD + "compute E all dsph/energy origin 1 2\n",
     "Compute dsph/energy: keyword origin needs three values"),
    ("origin not a number", HEAD + "compute E all dsph/energy origin 1 2 abc\n",
     "Compute dsph/energy: argument origin z: 'abc' is not a number"),
    ("origin overflow", HEAD + "compute E all dsph/energy origin 1e999 0 0\n",
     "Compute dsph/energy: argument origin x: '1e999'"),
    ("unknown group", HEAD + "compute E nosuchgroup dsph/energy\n", "Could not find compute group ID"),
    ("no dsph/solid pair style", """units si
dimension 2
lattice sq 0.01
region box block 0 4 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 0.78
fix nve all nve
compute E all dsph/energy
thermo_style custom step c_E[1]
run 0
""", "Compute dsph/energy requires pair_style dsph/solid"),
]
for what, script, text in cases:
    out = run(script, expect_fail=True)
    check(text in out, "{}: error says '{}'".format(what, text), out)
