"""fix dsph/reservoir: Westergaard added mass and hydrostatic pressure on a
vertical face, against the closed forms (dsph_westergaard.h).

The body: a stiff block 1.5 m thick and 10 m high (gk_rock_elastic, dx
0.5 m, 3 x 20 particles), water on its -x face (face normal -x) to
H_w = 7.75 m (not a multiple of dx: the top wet strip is half wet), held or
driven through 3 columns of ground particles behind it (+x). The block's
fundamental frequency with the water is about 300 Hz, so at 5 Hz it moves
as a rigid body to (5/300)^2 = 3e-4.

1. driven at a_g = 1 m/s^2 sin(2 pi 5 Hz t): least-squares gains over the
   first half period (0.1 s, 200 samples) against a_g:
   - total hydrodynamic force (fix vector 3) = -(7/12) rho_w H_w^2 a_g
     (normal -x: a_n = -a_x), to < 0.3 % (measured 0.071 %);
   - the pressure of every face particle, F_d / (dx x 1 m), against
     Westergaard's parabola averaged over the particle's strip, to < 0.4 %
     (measured: 0.14 % at worst);
     the particles above the water carry nothing;
   - the resultant at 0.4 H_w (moment / force), to < 0.4 % (measured
     0.12 %);
   - independently of the fix's own books, the force the ground must exert
     to drive the block, -R_x (fix dsph/ground vector 2), is
     (M_block + (7/12) rho_w H_w^2) a_g: the water's share to < 0.3 %
     (measured 0.11 %). With added_mass no the same check gives the block
     alone (the water's share < 1 % of the Westergaard mass), so it fails
     when the added mass does not act.
2. hydrostatic, block held and damped to rest: the ground reaction is
   rho_w g H_w^2 / 2 to < 3e-8 (measured 8.8e-9), the lumped force (vector
   4) to 1e-12, its resultant at H_w/3 to < 0.6 % (measured 0.21 %: the
   strip lumping on a 0.5 m spacing).
   (Each tolerance about 3 times the measured error.)
3. energy, block held, load applied suddenly, no damping:
   W_h = d(KE + E_el) + KE_water + E_visc to 5 times the measured residual
   (1.1e-4 of W_h at dt 2.5e-5 s; it falls as dt^2); leaving out KE_water
   misses it by 7e-3 of W_h.
4. 2 MPI ranks give the same forces; write_restart/read_restart continues
   the reference positions (W_h, KE_water and the forces).
5. wrong commands stop with an error naming the argument and what is allowed.
"""

import os
import tempfile

import numpy as np

from lmprun import run, check, fail, SOURCE_DIR
from dsph_inputs import SOLIDS

RHO_W, G = 1000.0, 9.81
HW = 7.75
DX = 0.5
M_PARTICLE = 2400.0 * DX * DX          # gk_rock_elastic
M_BLOCK = 3 * 20 * M_PARTICLE          # 36000 kg
MA_WESTERGAARD = 7.0 / 12.0 * RHO_W * HW ** 2    # 35036 kg per metre of face
FH_HYDROSTATIC = 0.5 * RHO_W * G * HW ** 2       # 294607 N per metre

tmp = tempfile.mkdtemp(prefix="dsph_reservoir_")

# tolerances, about 3 x the errors measured (in the docstring)
TOL_FORCE, TOL_PRESSURE, TOL_RESULTANT, TOL_REACTION = 3e-3, 4e-3, 4e-3, 3e-3
TOL_HYDRO_REACTION, TOL_HYDRO_RESULTANT = 3e-8, 6e-3


def block(ground_fix, reservoir_args, dt, nsteps, extra="", before="", after_run=""):
    return """
units           si
dimension       2
boundary        s s p
atom_modify     map array
lattice         sq 0.5 origin 0.5 0.5 0.0
region          box block 0 6 0 20 -0.5 0.5
create_box      1 box
create_atoms    1 box
mass            1 {m}
region          gr block 1.5 INF INF INF INF INF units box
region          fr block INF 0.5 INF INF INF INF units box
group           ground region gr
group           block subtract all ground
group           face region fr
pair_style      dsph/solid 0.5 artstress off
pair_coeff      * * {solids} gk_rock_elastic
neighbor        0.15 bin
neigh_modify    every 1 delay 0 check yes
fix             int all dsph/integrate
fix             g ground {ground_fix}
{before}
fix             res face dsph/reservoir depth {hw} normal -x {res}
timestep        {dt}
thermo          100
thermo_modify   norm no
{extra}
run             {n}
{after}
""".format(m=M_PARTICLE, solids=SOLIDS, ground_fix=ground_fix, res=reservoir_args, hw=HW,
           dt=dt, n=nsteps, extra=extra, before=before, after=after_run)


def series(path):
    a = np.loadtxt(path)
    if a.ndim != 2 or len(a) < 10:
        fail("too few rows in " + path)
    return a


def gain(y, x):
    """least-squares y = c x"""
    return float(np.dot(y, x) / np.dot(x, x))


def face_frames(path):
    """{id: (y, [M_a per frame], [F_d per frame])} from dump 'id y f_res[2] f_res[4]'"""
    frames = open(path).read().split("ITEM: TIMESTEP")[1:]
    rows = {}
    for fr in frames:
        lines = fr.strip().splitlines()
        for l in lines[8:]:
            i, y, ma, fd = l.split()
            r = rows.setdefault(int(i), [float(y), [], []])
            r[1].append(float(ma))
            r[2].append(float(fd))
    return rows


def strip_mean_mass(yc):
    """Westergaard added mass per area averaged over [yc - dx/2, yc + dx/2] clipped to the water"""
    a, b = max(0.0, min(yc - DX / 2, HW)), max(0.0, min(yc + DX / 2, HW))
    if b <= a:
        return 0.0
    m = 7.0 / 8.0 * RHO_W * np.sqrt(HW) * 2.0 / 3.0 * ((HW - a) ** 1.5 - (HW - b) ** 1.5)
    return m / DX    # per unit area of the particle's face (dx x 1 m)


# --------------------------------------------------------------------------
# 1. the block driven at 5 Hz
# --------------------------------------------------------------------------

DRIVE = "dsph/ground sine x 1.0 5.0 0.0"
REC = """
fix             rec all print 10 "$(time:%.10g) $(f_g[11]:%.12g) $(f_res[3]:%.12g) $(f_g[2]:%.12g) $(f_res[6]:%.12g) $(f_res[5]:%.12g)" file {tag}.dat screen no
dump            df face custom 10 {tag}_face.dump id y f_res[2] f_res[4]
dump_modify     df sort id format float %.12g
"""


def drive(tag, am="yes", np_=1):
    cwd = os.path.join(tmp, tag)
    os.makedirs(cwd)
    out = run(block(DRIVE, "added_mass {} hydrostatic no".format(am), 5e-5, 2000,
                    extra=REC.format(tag=tag)), cwd=cwd, np=np_)
    return out, series(os.path.join(cwd, tag + ".dat")), cwd


out, s, cwd = drive("drive")
t, ag, fd, rx, md, masum = s.T
sel = ag != 0.0
check(abs(masum[-1] / MA_WESTERGAARD - 1.0) < 1e-12,
      "lumped added mass {:.9g} kg = (7/12) rho_w H_w^2 = {:.9g} kg per metre".format(
          masum[-1], MA_WESTERGAARD), out)
cF = gain(fd[sel], ag[sel])
check(abs(-cF / MA_WESTERGAARD - 1.0) < TOL_FORCE,
      "hydrodynamic force / a_g = {:.6g} kg, Westergaard -(7/12) rho_w H_w^2 = {:.6g} kg ({:+.2e}, tolerance {})"
      .format(cF, -MA_WESTERGAARD, -cF / MA_WESTERGAARD - 1.0, TOL_FORCE), out)
zres = gain(md[sel], ag[sel]) / cF
check(abs(zres / (0.4 * HW) - 1.0) < TOL_RESULTANT,
      "resultant of the hydrodynamic force at {:.4f} m, Westergaard 0.4 H_w = {:.4f} m ({:+.2e}, tolerance {})"
      .format(zres, 0.4 * HW, zres / (0.4 * HW) - 1.0, TOL_RESULTANT))
cR = gain(-rx[sel], ag[sel])
check(abs((cR - M_BLOCK) / MA_WESTERGAARD - 1.0) < TOL_REACTION,
      "ground reaction / a_g = {:.6g} kg = block {:.6g} kg + water {:.6g} kg (Westergaard {:.6g} kg, {:+.2e}, tolerance {})"
      .format(cR, M_BLOCK, cR - M_BLOCK, MA_WESTERGAARD, (cR - M_BLOCK) / MA_WESTERGAARD - 1.0, TOL_REACTION), out)

rows = face_frames(os.path.join(cwd, "drive_face.dump"))
agf = ag[: len(next(iter(rows.values()))[2])]
if len(rows) != 20:
    fail("expected 20 face particles in the dump, got {}".format(len(rows)))
worst, nwet = 0.0, 0
for i, (y, ma, fdi) in sorted(rows.items(), key=lambda kv: kv[1][0]):
    fdi = np.array(fdi)
    mam = strip_mean_mass(y)
    if mam == 0.0:
        if np.any(fdi != 0.0) or any(m != 0.0 for m in ma):
            fail("particle {} at y = {} above the water carries a force".format(i, y))
        continue
    nwet += 1
    p_per_a = -gain(fdi[agf != 0], agf[agf != 0]) / DX
    worst = max(worst, abs(p_per_a / mam - 1.0))
check(nwet == 16 and worst < TOL_PRESSURE,
      "pressure of each of the {} wet face particles against Westergaard's parabola (strip mean): "
      "largest difference {:.2e} (tolerance {})".format(nwet, worst, TOL_PRESSURE))

_, s0, _ = drive("drive_no_am", am="no")
cR0 = gain(-s0[:, 3][s0[:, 1] != 0], s0[:, 1][s0[:, 1] != 0])
check(abs(cR0 - M_BLOCK) < 0.01 * MA_WESTERGAARD and np.all(s0[:, 2] == 0.0),
      "control, added_mass no: ground reaction / a_g = {:.6g} kg, the block alone ({:.6g} kg)"
      .format(cR0, M_BLOCK))

out2, s2, _ = drive("drive_np2", np_=2)
check(np.allclose(s2[:, 2], fd, rtol=1e-8, atol=1e-8 * MA_WESTERGAARD)
      and np.allclose(s2[:, 3], rx, rtol=1e-8, atol=1e-8 * MA_WESTERGAARD),
      "2 MPI ranks: the same hydrodynamic force and ground reaction at every sample", out2)


# --------------------------------------------------------------------------
# 2. hydrostatic force, block held and damped to rest
# --------------------------------------------------------------------------

# damping defined before the reservoir, so that it acts on particle + added mass
out = run(block("setforce 0.0 0.0 0.0", "", 5e-5, 3000,
                before="fix             damp block viscous {}".format(1500.0 * M_PARTICLE),
                after_run='print "HYDRO R={} F={} M={} KE=$(ke:%.6g)"'.format(
                    "$(f_g[1]:%.12g)", "$(f_res[4]:%.12g)", "$(f_res[7]:%.12g)")), cwd=tmp)
line = [l for l in out.splitlines() if l.startswith("HYDRO ")]
if not line:
    fail("no HYDRO line", out)
h = {k: float(v) for k, v in (tok.split("=") for tok in line[-1].split()[1:])}
check(abs(h["F"] / FH_HYDROSTATIC - 1.0) < 1e-12,
      "lumped hydrostatic force {:.9g} N = rho_w g H_w^2/2 = {:.9g} N per metre".format(
          h["F"], FH_HYDROSTATIC), out)
check(abs(h["R"] / FH_HYDROSTATIC - 1.0) < TOL_HYDRO_REACTION,
      "at rest (KE {:.2g} J) the ground holds the block with {:.10g} N, rho_w g H_w^2/2 = {:.10g} N ({:+.2e}, tolerance {})"
      .format(h["KE"], h["R"], FH_HYDROSTATIC, h["R"] / FH_HYDROSTATIC - 1.0, TOL_HYDRO_REACTION), out)
check(abs(h["M"] / h["F"] / (HW / 3.0) - 1.0) < TOL_HYDRO_RESULTANT,
      "resultant of the hydrostatic force at {:.4f} m, H_w/3 = {:.4f} m ({:+.2e}, tolerance {})".format(
          h["M"] / h["F"], HW / 3.0, h["M"] / h["F"] / (HW / 3.0) - 1.0, TOL_HYDRO_RESULTANT))


# --------------------------------------------------------------------------
# 3. energy balance with the water's kinetic energy
# --------------------------------------------------------------------------

TOL_ENERGY = 5.5e-4    # 5 x the measured 1.1e-4
out = run(block("setforce 0.0 0.0 0.0", "", 2.5e-5, 1200,
                extra="compute e all dsph/energy\nthermo_style custom step c_e[1] c_e[2] c_e[4] f_res f_res[2]",
                after_run='print "BAL W={} KE={} EL={} KW={} EV={}"'.format(
                    "$(f_res:%.12g)", "$(c_e[1]:%.12g)", "$(c_e[2]:%.12g)", "$(f_res[2]:%.12g)",
                    "$(c_e[4]:%.12g)")), cwd=tmp)
line = [l for l in out.splitlines() if l.startswith("BAL ")]
if not line:
    fail("no BAL line", out)
b = {k: float(v) for k, v in (tok.split("=") for tok in line[-1].split()[1:])}
res = (b["W"] - (b["KE"] + b["EL"] + b["KW"] + b["EV"])) / b["W"]
check(b["W"] > 0.0 and abs(res) < TOL_ENERGY,
      "W_h = {:.8g} J = KE {:.4g} + E_el {:.4g} + KE_water {:.4g} + E_visc {:.4g} J, residual {:.2e} of W_h (tolerance {})"
      .format(b["W"], b["KE"], b["EL"], b["KW"], b["EV"], res, TOL_ENERGY), out)
check(b["KW"] / b["W"] > 5 * TOL_ENERGY,
      "the water's kinetic energy ({:.2e} of W_h) is needed to close the balance".format(b["KW"] / b["W"]))


# --------------------------------------------------------------------------
# 4. restart
# --------------------------------------------------------------------------

REPORT = 'print "RES W=$(f_res:%.14g) KW=$(f_res[2]:%.14g) FD=$(f_res[3]:%.14g) FH=$(f_res[4]:%.14g)"'
full = run(block(DRIVE, "", 5e-5, 400, after_run=REPORT), cwd=tmp)
run(block(DRIVE, "", 5e-5, 200, after_run="write_restart res.restart"), cwd=tmp)
cont = run("""
read_restart    res.restart
pair_style      dsph/solid 0.5 artstress off
pair_coeff      * * {solids} gk_rock_elastic
neighbor        0.15 bin
neigh_modify    every 1 delay 0 check yes
fix             int all dsph/integrate
fix             g ground {drive}
fix             res face dsph/reservoir depth {hw} normal -x
run             200
{report}
""".format(solids=SOLIDS, drive=DRIVE, hw=HW, report=REPORT), cwd=tmp)


def kv(out, tag):
    line = [l for l in out.splitlines() if l.startswith(tag + " ")]
    if not line:
        fail("no {} line".format(tag), out)
    return {k: float(v) for k, v in (tok.split("=") for tok in line[-1].split()[1:])}


rf, rc = kv(full, "RES"), kv(cont, "RES")
check(all(abs(rf[k] - rc[k]) <= 1e-9 * abs(rf[k]) for k in rf) and rf["W"] != 0.0,
      "restart continues: W_h {:.10g} vs {:.10g} J, KE_water {:.6g} vs {:.6g} J, F_d {:.6g} vs {:.6g} N"
      .format(rc["W"], rf["W"], rc["KW"], rf["KW"], rc["FD"], rf["FD"]), cont)


# --------------------------------------------------------------------------
# 5. errors
# --------------------------------------------------------------------------

HEAD = block(DRIVE, "", 5e-5, 0).split("fix             res")[0]
cases = [
    ("no depth", "normal -x", "keyword depth (water depth H_w [m]) is required"),
    ("no normal", "depth 5", "keyword normal (outward normal of the face) is required"),
    ("depth <= 0", "depth -1 normal -x", "depth (water depth H_w) must be > 0 m, got -1"),
    ("depth text", "depth deep normal -x", "Fix dsph/reservoir: argument depth: 'deep' is not a number"),
    ("depth inf", "depth inf normal -x", "argument depth: 'inf' is not a finite number"),
    ("normal value", "depth 5 normal x", "normal must be one of -x, +x, -y, +y, -z, +z"),
    ("normal along up", "depth 5 normal +y", "normal +y is along the vertical axis up y"),
    ("normal z in 2d", "depth 5 normal -z", "normal -z is not allowed in a 2d simulation"),
    ("up z in 2d", "depth 5 normal -x up z", "up z is not allowed in a 2d simulation"),
    ("up value", "depth 5 normal -x up w", "up must be x, y or z"),
    ("rho_w", "depth 5 normal -x rho_w 0", "rho_w (water density) must be > 0 kg/m^3, got 0"),
    ("g", "depth 5 normal -x g -9.81", "g must be >= 0 m/s^2, got -9.81"),
    ("spacing", "depth 5 normal -x spacing 0", "spacing must be > 0 m, got 0"),
    ("lumping", "depth 5 normal -x lumping trapezoid", "lumping must be strip or point, got 'trapezoid'"),
    ("yes/no", "depth 5 normal -x hydrostatic on", "hydrostatic must be yes or no, got 'on'"),
    ("added_mass yes/no", "depth 5 normal -x added_mass 1", "added_mass must be yes or no, got '1'"),
    ("missing value", "depth 5 normal -x bottom", "keyword bottom needs the elevation of the reservoir bottom"),
    ("unknown keyword", "depth 5 normal -x width 2",
     "unknown keyword 'width' (allowed: depth, normal, bottom, rho_w, g, up, spacing, lumping, hydrostatic, added_mass)"),
]
for what, args, expected in cases:
    o = run(HEAD + "fix res face dsph/reservoir {}\nrun 0\n".format(args), cwd=tmp, expect_fail=True)
    check(expected in o, "error for {}: '{}'".format(what, expected), o)

o = run(HEAD.replace("units           si", "units           metal").replace(
    "pair_style", "#").replace("pair_coeff", "#") + "fix res face dsph/reservoir depth 5 normal -x\n",
    cwd=tmp, expect_fail=True)
check("requires units si" in o, "error for units other than si", o)

# warnings: a group that is not one layer along the face; a force fix after it
o = run(HEAD.replace("INF 0.5 INF", "INF 1.0 INF") + "fix res face dsph/reservoir depth 7.75 normal -x\nrun 0\n", cwd=tmp)
check("cover 15.5 m of the water depth 7.75 m" in o, "warning: a face group two particles thick covers the depth twice", o)
o = run(HEAD + "fix res face dsph/reservoir depth 7.75 normal -x\nfix push face addforce 1.0 0.0 0.0\nrun 0\n", cwd=tmp)
check("fix push (addforce) is defined after it" in o, "warning: a force fix defined after the reservoir", o)
o = run(HEAD.replace("group           face region fr", "group           face union ground") +
        "fix res face dsph/reservoir depth 7.75 normal -x\nrun 0\n", cwd=tmp)
check("follow the prescribed motion of fix dsph/ground g" in o, "warning: face particles that the ground drives", o)
