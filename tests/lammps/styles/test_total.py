"""pair_style dsph/solid ... formulation total (total-Lagrangian SPH,
dsph_total_lagrangian.h; doc/pair_dsph_solid.rst).

1. Rigid rotation of a free 0.1 m block at 100 rad/s for 0.3 rad (the setup
   of test_corrected.py): the deformation gradient of a rotation is the
   rotation, St Venant-Kirchhoff gives no stress for it, and what is left is
   the physical stress that holds the spinning block together (scale
   rho w^2 a^2 = 6e4 Pa for half-width a = 0.05 m). Measured: largest von
   Mises stress of the run 3.8e4 Pa against 5.4e7 Pa with the plain
   formulation; asserted < 1 % of plain and < 1e5 Pa. Measured |dLz|/Lz
   6.2e-10 and |dE|/E 5e-9 (kinetic + stored energy); asserted < 1e-8.
2. Layouts: a randomly moving 2D block gives the serial energy to 1e-10
   relative on 2 ranks, with newton off and with a full list (ghost X0, V0,
   P M^-T and F by forward communication, M and G summed back).
3. A reference pair stretched beyond the neighbour list's reach (h = 1.001
   dx, skin 1e-4 dx, a soft block stretched by 0.36 %) stops the run with the
   error that asks for a larger skin.
4. Bad input: a damageable material, explicit visc or artstress, vgrad
   corrected, hourglass without formulation total, a negative hourglass.
5. The reference fields (d2_dsph_x0, d_dsph_nref) exist only once
   formulation total is used (a dump of d2_dsph_x0 is refused with the plain
   formulation), and they travel through restart files: 150 steps +
   write_restart, read_restart + 150 steps on 2 ranks give the energy of the
   300-step run to 1e-10 relative. A restart that lost the reference
   (reference = the positions at the restart) resets the stored energy:
   the 150-step energy is asserted to be more than 1 % of the total, so such
   a loss fails.
"""

import os
import tempfile
from lmprun import run, thermo, check, SOURCE_DIR
from dsph_inputs import spinning_block

pot = os.path.join(SOURCE_DIR, "potentials", "test_solids.dsph")

# --- 1. rigid rotation --------------------------------------------------------
ROT = spinning_block("""
pair_style dsph/solid 0.01 {args}
pair_coeff * * {pot} gk_rock_elastic
neighbor 0.003 bin
""", """
compute s all dsph/stress/atom
compute vm all reduce max c_s[2]
variable lz equal angmom(all,z)
variable etot equal ke+pe
thermo_style custom step c_vm v_lz v_etot ke pe
thermo_modify format float %.15g norm no
thermo 500
timestep 1.0e-6
run 3000
""")


def spin(args):
    rows = thermo(run(ROT.format(pot=pot, args=args)))[-1]
    vm = max(r["c_vm"] for r in rows)
    dlz = max(abs(r["v_lz"] - rows[0]["v_lz"]) for r in rows) / rows[0]["v_lz"]
    de = max(abs(r["v_etot"] - rows[0]["v_etot"]) for r in rows) / rows[0]["v_etot"]
    print("{}: von Mises max {:.4g} Pa, |dLz|/Lz {:.3g}, |dE|/E {:.3g}".format(args, vm, dlz, de))
    return vm, dlz, de


vm_pl, _, _ = spin("visc off artstress off")
vm_t, dlz_t, de_t = spin("formulation total")
check(vm_pl > 1e6, "rotation, plain formulation: von Mises {:.3g} Pa (the test can fail)".format(vm_pl))
check(vm_t < 0.01 * vm_pl and vm_t < 1e5, "rotation, formulation total: von Mises {:.3g} Pa < 1 % "
      "of plain and < 1e5 Pa (the centrifugal scale)".format(vm_t))
check(dlz_t < 1e-8, "rotation: |dLz|/Lz = {:.2e} < 1e-8".format(dlz_t))
check(de_t < 1e-8, "rotation: |dE|/E = {:.2e} < 1e-8".format(de_t))

# --- 2. ranks and layouts -----------------------------------------------------
BLOCK = """
units si
dimension 2
boundary f f p
newton {newton}
atom_modify map array
lattice sq 0.01
region box block -4 16 -4 12 -0.5 0.5
create_box 1 box
region body block 0 12 0 8 -0.5 0.5
create_atoms 1 region body
mass 1 {mass}
pair_style dsph/solid 0.01 hfac {hfac} formulation total neigh {neigh}
pair_coeff * * {pot} {mat}
neighbor {skin} bin
fix int all dsph/integrate
variable vx atom {vx}*(x-0.06)+0.3*sin(1234.5*x+2345.6*y)
variable vy atom 0.3*sin(4321.5*x+1543.2*y)
velocity all set v_vx v_vy NULL
thermo_style custom step ke pe
thermo_modify format float %.16g norm no
thermo 50
timestep 2.0e-7
run 300
"""


def block(np=1, newton="on", neigh="half", skin=0.003, vx=0.0, hfac=1.3, mat="steel_like",
          mass=0.78, expect_fail=False):
    out = run(BLOCK.format(pot=pot, newton=newton, neigh=neigh, skin=skin, vx=vx, hfac=hfac,
                           mat=mat, mass=mass), np=np,
              expect_fail=expect_fail)
    if expect_fail:
        return out
    last = thermo(out)[-1][-1]
    return last["KinEng"] + last["PotEng"]


e1 = block()
for label, kw in (("2 ranks", dict(np=2)), ("newton off", dict(newton="off")),
                  ("full list", dict(neigh="full"))):
    e = block(**kw)
    check(abs(e - e1) <= 1e-10 * abs(e1), "{}: energy {:.15g} vs serial {:.15g}".format(label, e, e1))

# --- 3. a reference pair leaves the neighbour list -----------------------------
# h = 1.001 dx: the lattice pairs at 2 dx are 0.1 % inside the support 2h;
# a uniaxial strain rate of 60/s stretches the soft plate_gms (c_L 65 m/s:
# the block hardly reacts in 60 us) by 0.36 % in 300 steps; the skin is
# 1e-4 dx
out = block(skin=1e-6, vx=60.0, hfac=1.001, mat="plate_gms", mass=0.1, expect_fail=True)
check("miss reference neighbours" in out and "Use a larger skin" in out,
      "stretched beyond the list: the missing-pair error", out)

# --- 4. bad input -------------------------------------------------------------
BAD = """
units si
dimension 2
boundary f f p
atom_modify map array
lattice sq 0.01
region box block 0 4 0 4 -0.5 0.5
create_box 1 box
create_atoms 1 box
mass 1 0.24
pair_style dsph/solid 0.01 {args}
pair_coeff * * {pot} {mat}
fix int all dsph/integrate
run 0
"""
for args, mat, msg in (
        ("formulation total", "gk_rock", "material gk_rock is damageable"),
        ("formulation total visc 1 1", "steel_like", "formulation total has no artificial viscosity"),
        ("formulation total artstress 0.3 4", "steel_like", "no artificial stress"),
        ("formulation total vgrad corrected", "steel_like", "vgrad corrected does not apply"),
        ("hourglass 0.1", "steel_like", "keyword hourglass is only used with formulation total"),
        ("formulation total hourglass -1", "steel_like", "hourglass alpha must be in [0, 100]")):
    out = run(BAD.format(args=args, mat=mat, pot=pot), expect_fail=True)
    check(msg in out, "'{}' with {} refused: {}".format(args, mat, msg), out)
# explicit off values are accepted
run(BAD.format(args="formulation total visc off artstress off vgrad plain hourglass 0", mat="steel_like",
               pot=pot))

# --- 5. reference fields only where used, and through restart files ---------
out = run(BAD.format(args="", mat="steel_like", pot=pot).replace(
    "run 0", "dump d all custom 1 x0.dump id d2_dsph_x0[1]\nrun 0"), expect_fail=True)
check("dsph_x0" in out and "ERROR" in out, "plain formulation: no d2_dsph_x0 to dump", out)

RESTART_TAIL = """
pair_style dsph/solid 0.01 hfac 1.3 formulation total
pair_coeff * * {pot} steel_like
neighbor 0.003 bin
fix int all dsph/integrate
thermo_style custom step ke pe
thermo_modify format float %.16g norm no
thermo 50
timestep 2.0e-7
run 150
write_dump all custom x0.dump id d2_dsph_x0[1] d2_dsph_x0[2] d_dsph_nref modify sort id
"""
d = tempfile.mkdtemp(prefix="dsph_total_restart_")
first = BLOCK.format(pot=pot, newton="on", neigh="half", skin=0.003, vx=0.0, hfac=1.3,
                     mat="steel_like", mass=0.78).replace("run 300", "run 150\nwrite_restart tl.restart")
half = thermo(run(first, np=2, cwd=d))[-1][-1]
out = run("units si\ndimension 2\natom_modify map array\nread_restart tl.restart\n" +
          RESTART_TAIL.format(pot=pot), np=2, cwd=d)
last = thermo(out)[-1][-1]
e_restart = last["KinEng"] + last["PotEng"]
check(half["PotEng"] > 0.01 * (half["KinEng"] + half["PotEng"]),
      "restart: stored energy {:.4g} J at step 150 (a lost reference would reset it)".format(half["PotEng"]))
check(abs(e_restart - e1) <= 1e-10 * abs(e1),
      "restart on 2 ranks: energy {:.15g} vs the 300-step run {:.15g}".format(e_restart, e1))
with open(os.path.join(d, "x0.dump")) as f:
    rows = [l.split() for l in f.read().split("ITEM: ATOMS")[1].splitlines()[1:] if l.strip()]
# atom 1 sits at the lattice origin of the body: its reference position is (0, 0)
check(len(rows) == 117 and abs(float(rows[0][1])) < 1e-12 and float(rows[0][3]) >= 2,
      "restart: reference positions and neighbour counts read back ({} atoms, atom 1 at "
      "X0 = ({}, {}), {} reference pairs)".format(len(rows), rows[0][1], rows[0][2], rows[0][3]))
