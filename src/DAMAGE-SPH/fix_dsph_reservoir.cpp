// DAMAGE-SPH: fix dsph/reservoir -- Westergaard added mass and hydrostatic
// pressure of a reservoir on a vertical face.
//
// Face particle i (mass m, added mass M_a, hydrostatic force F_h, both
// lumped from its strip of face, dsph_westergaard.h), face normal n out of
// the body into the water. The water pushes on the face with
//
//   -(F_h + M_a a_n) n,      a_n = a . n  (absolute acceleration),
//
// so the normal equation of motion is (m + M_a) a_n = f_n - F_h, with f_n
// the normal component of every other force (pair, gravity, fixes before
// this one). post_force solves it for a_n and leaves in atom->f the force
// that gives the particle that acceleration with its own mass:
//
//   a_n = (f_n - F_h) / (m + M_a),   F_d = M_a a_n,   f_n <- f_n - F_h - F_d = m a_n.
//
// Velocity Verlet (fix dsph/integrate, or any integrator using a = f/m) then
// integrates the semi-discrete system whose normal mass is m + M_a: no
// lagged acceleration, nothing added to the stable step. F_d is the
// hydrodynamic force of the step, output per atom and summed.
//
// Energy: the hydrostatic force is constant per particle, its work is
// W_h = -sum F_h n . (x - x_0) (exact, scalar); the hydrodynamic force does
// the work -d(1/2 sum M_a v_n^2), the kinetic energy of the water (vector).

#include "fix_dsph_reservoir.h"

#include "fix_dsph_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_args.h"
#include "dsph_compat.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>
#include <string>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;
using DSPH::Westergaard::Lumping;

namespace {
constexpr int NVECTOR = 7;    // W_h, KE_water, F_d, F_h, sum M_a, moments of F_d and F_h
constexpr int NREF = 2, NOUT = 4;
const char *const axis_names[3] = {"x", "y", "z"};
const char *const CMD = "Fix dsph/reservoir";
const char *const USAGE =
    "fix ID group dsph/reservoir depth H normal -x|+x|-y|+y|-z|+z [bottom z_b] [rho_w rho] "
    "[g g] [up x|y|z] [spacing s] [lumping strip|point] [hydrostatic yes|no] "
    "[added_mass yes|no]";
}    // namespace

/* ---------------------------------------------------------------------- */

FixDSPHReservoir::FixDSPHReservoir(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), depth(-1.0), bottom(0.0), rho_w(1000.0), gravity(9.81), axis(-1),
    sign(0), up(-1), spacing(-1.0), spacing_given(0), lumping(Lumping::Strip),
    hydrostatic_on(1), added_mass_on(1), reported(0), ref(nullptr), out(nullptr)
{
  if (narg < 4) error->all(FLERR, "Illegal fix dsph/reservoir command: expected '{}'", USAGE);
  for (int iarg = 3; iarg < narg; iarg += 2) parse_keyword(narg, arg, iarg);
  check_model();

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = NOUT;
  peratom_freq = 1;
  restart_peratom = 1;
  create_attribute = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) reference(i);
}

/* ----------------------------------------------------------------------
   keyword arg[iarg] and its value
------------------------------------------------------------------------- */

void FixDSPHReservoir::parse_keyword(int narg, char **arg, int iarg)
{
  const std::string kw = arg[iarg];
  if (kw == "depth") {
    depth = DSPHArgs::keyword_number(error, FLERR, CMD, narg, arg, iarg,
                                     "the water depth H_w [m]");
    if (!(depth > 0.0))
      error->all(FLERR, "{}: depth (water depth H_w) must be > 0 m, got {}", CMD, arg[iarg + 1]);
  } else if (kw == "normal") {
    DSPHArgs::need(error, FLERR, CMD, narg, arg, iarg, 1, "one of -x, +x, -y, +y, -z, +z");
    const std::string v = arg[iarg + 1];
    const int a = v.size() == 2 ? DSPH::axis_index(v.substr(1)) : -1;
    if (a < 0 || (v[0] != '-' && v[0] != '+'))
      error->all(FLERR,
                 "{}: normal must be one of -x, +x, -y, +y, -z, +z (the outward normal of the "
                 "face, pointing into the water), got '{}'", CMD, v);
    axis = a;
    sign = (v[0] == '-') ? -1 : 1;
  } else if (kw == "bottom") {
    bottom = DSPHArgs::keyword_number(error, FLERR, CMD, narg, arg, iarg,
                                      "the elevation of the reservoir bottom [m]");
  } else if (kw == "rho_w") {
    rho_w = DSPHArgs::keyword_number(error, FLERR, CMD, narg, arg, iarg,
                                     "the water density [kg/m^3]");
    if (!(rho_w > 0.0))
      error->all(FLERR, "{}: rho_w (water density) must be > 0 kg/m^3, got {}", CMD, arg[iarg + 1]);
  } else if (kw == "g") {
    gravity = DSPHArgs::keyword_number(error, FLERR, CMD, narg, arg, iarg,
                                       "the gravitational acceleration [m/s^2]");
    if (!(gravity >= 0.0))
      error->all(FLERR, "{}: g must be >= 0 m/s^2, got {}", CMD, arg[iarg + 1]);
  } else if (kw == "up") {
    DSPHArgs::need(error, FLERR, CMD, narg, arg, iarg, 1, "x, y or z");
    up = DSPH::axis_index(arg[iarg + 1]);
    if (up < 0)
      error->all(FLERR, "{}: up must be x, y or z (the vertical axis), got '{}'", CMD,
                 arg[iarg + 1]);
  } else if (kw == "spacing") {
    spacing = DSPHArgs::keyword_number(error, FLERR, CMD, narg, arg, iarg,
                                       "the particle spacing of the face [m]");
    if (!(spacing > 0.0))
      error->all(FLERR, "{}: spacing must be > 0 m, got {}", CMD, arg[iarg + 1]);
    spacing_given = 1;
  } else if (kw == "lumping") {
    const int k = DSPHArgs::keyword_choice(error, FLERR, CMD, narg, arg, iarg, {"strip", "point"});
    lumping = (k == 0) ? Lumping::Strip : Lumping::Point;
  } else if (kw == "hydrostatic") {
    hydrostatic_on = DSPHArgs::keyword_yes_no(error, FLERR, CMD, narg, arg, iarg) ? 1 : 0;
  } else if (kw == "added_mass") {
    added_mass_on = DSPHArgs::keyword_yes_no(error, FLERR, CMD, narg, arg, iarg) ? 1 : 0;
  } else
    error->all(FLERR,
               "{}: unknown keyword '{}' (allowed: depth, normal, bottom, rho_w, g, up, "
               "spacing, lumping, hydrostatic, added_mass); usage: {}", CMD, kw, USAGE);
}

// what the keywords must give together
void FixDSPHReservoir::check_model()
{
  const int dim = domain->dimension;
  if (depth < 0.0)
    error->all(FLERR, "{}: keyword depth (water depth H_w [m]) is required; usage: {}", CMD,
               USAGE);
  if (axis < 0)
    error->all(FLERR, "{}: keyword normal (outward normal of the face) is required; usage: {}",
               CMD, USAGE);
  if (up < 0) up = (dim == 2) ? 1 : 2;
  if (dim == 2 && up == 2)
    error->all(FLERR, "{}: up z is not allowed in a 2d simulation (allowed: x, y)", CMD);
  if (dim == 2 && axis == 2)
    error->all(FLERR, "{}: normal {}z is not allowed in a 2d simulation (allowed: -x, +x, -y, +y)",
               CMD, sign < 0 ? "-" : "+");
  if (axis == up)
    error->all(FLERR,
               "{}: normal {}{} is along the vertical axis up {}: the face must be vertical "
               "(normal perpendicular to up)", CMD, sign < 0 ? "-" : "+", axis_names[axis],
               axis_names[up]);
  if (strcmp(update->unit_style, "si") != 0)
    error->all(FLERR, "{}: requires units si (depth, rho_w and g are in SI), got units {}", CMD,
               update->unit_style);
  if (!hydrostatic_on && !added_mass_on && comm->me == 0)
    error->warning(FLERR, "{} {}: hydrostatic no and added_mass no: the fix does nothing", CMD, id);
}

FixDSPHReservoir::~FixDSPHReservoir()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(ref);
  memory->destroy(out);
}

int FixDSPHReservoir::setmask()
{
  return POST_FORCE;
}

/* ---------------------------------------------------------------------- */

double FixDSPHReservoir::strip_width() const
{
  return domain->dimension == 2 ? 1.0 : spacing;
}

double FixDSPHReservoir::height(int i) const
{
  return ref[i][0] - bottom;
}

double FixDSPHReservoir::added_mass(int i) const
{
  if (!added_mass_on) return 0.0;
  return DSPH::Westergaard::particle_added_mass(rho_w, depth, height(i), spacing, strip_width(),
                                                lumping);
}

double FixDSPHReservoir::hydrostatic_force(int i) const
{
  if (!hydrostatic_on) return 0.0;
  return DSPH::Westergaard::particle_hydrostatic_force(rho_w, gravity, depth, height(i), spacing,
                                                       strip_width(), lumping);
}

double FixDSPHReservoir::reduce(double local) const
{
  double all = 0.0;
  MPI_Allreduce(&local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

/* ---------------------------------------------------------------------- */

void FixDSPHReservoir::init()
{
  if (!spacing_given) {
    const DSPH::SolidModel *model = FixDSPHState::model_of(modify);
    if (!force->pair_match("dsph/solid", 1) || !model)
      error->all(FLERR,
                 "{} {}: no keyword spacing and no pair_style dsph/solid to take the particle "
                 "spacing dx from", CMD, id);
    spacing = model->dx;
  }

  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  auto overlap = [&](int otherbit) {
    bigint n = 0, all = 0;
    for (int i = 0; i < nlocal; ++i)
      if ((mask[i] & groupbit) && (mask[i] & otherbit)) ++n;
    MPI_Allreduce(&n, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    return all;
  };

  // forces added after this fix are not shared with the added mass; ground
  // particles have a prescribed motion the added mass cannot change
  bool after = false;
  for (Fix *fix : DSPHCompat::fix_list(modify)) {
    if (fix == this) {
      after = true;
      continue;
    }
    if (strcmp(fix->style, "dsph/ground") == 0) {
      const bigint n = overlap(fix->groupbit);
      if (n > 0 && comm->me == 0)
        error->warning(FLERR,
                       "{} {}: {} atom(s) of group {} follow the prescribed motion of fix "
                       "dsph/ground {}: the added mass does not change their motion and their "
                       "hydrodynamic force (f_{}[4]) is not the water's",
                       CMD, id, n, group->names[igroup], fix->id, id);
    } else if (after && (fix->setmask() & POST_FORCE)) {
      const bigint n = overlap(fix->groupbit);
      if (n > 0 && comm->me == 0)
        error->warning(FLERR,
                       "{} {}: fix {} ({}) is defined after it and adds forces to {} atom(s) of "
                       "group {}: their normal part acts on the particle mass alone, not on "
                       "particle + added mass; define fix {} before fix {}",
                       CMD, id, fix->id, fix->style, n, group->names[igroup], fix->id, id);
    }
  }

  if (reported) return;
  reported = 1;
  report();
}

// what the face carries, in numbers, against the closed forms
void FixDSPHReservoir::report()
{
  int *mask = atom->mask;
  const int nlocal = atom->nlocal;
  double loc[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    loc[0] += 1.0;
    const double wet = DSPH::Westergaard::wetted_length(depth, height(i), spacing);
    if (wet > 0.0) loc[1] += 1.0;
    loc[2] += wet;
    loc[3] += added_mass(i);
    loc[4] += hydrostatic_force(i);
  }
  double all[5];
  MPI_Allreduce(loc, all, 5, MPI_DOUBLE, MPI_SUM, world);
  if (comm->me == 0) {
    std::string msg = fmt::format(
        "fix {} dsph/reservoir: water depth {:.6g} m above bottom {:.6g} m ({} = {:.6g} to "
        "{:.6g} m), rho_w {:.6g} kg/m^3, g {:.6g} m/s^2, face normal {}{}, spacing {:.6g} m, "
        "lumping {}, added mass {}, hydrostatic {}\n",
        id, depth, bottom, axis_names[up], bottom, bottom + depth, rho_w, gravity,
        sign < 0 ? "-" : "+", axis_names[axis], spacing,
        lumping == Lumping::Strip ? "strip" : "point", added_mass_on ? "yes" : "no",
        hydrostatic_on ? "yes" : "no");
    msg += fmt::format("  {:.0f} particle(s) in group {}, {:.0f} of them below the water level; "
                       "their strips cover {:.6g} m of the water column\n",
                       all[0], group->names[igroup], all[1], all[2]);
    if (domain->dimension == 2)
      msg += fmt::format(
          "  added mass {:.6g} kg (Westergaard (7/12) rho_w H^2 x 1 m: {:.6g} kg), hydrostatic "
          "force {:.6g} N (rho_w g H^2/2 x 1 m: {:.6g} N)\n",
          all[3], DSPH::Westergaard::total_added_mass(rho_w, depth), all[4],
          DSPH::Westergaard::hydrostatic_force(rho_w, gravity, depth));
    else
      msg += fmt::format("  added mass {:.6g} kg, hydrostatic force {:.6g} N\n", all[3], all[4]);
    utils::logmesg(lmp, msg);
    // one layer of particles along the whole wet face covers the depth once
    if (domain->dimension == 2 && std::fabs(all[2] - depth) > 0.5 * spacing)
      error->warning(FLERR,
                     "{} {}: the strips of the particles of group {} cover {:.6g} m of the "
                     "water depth {:.6g} m: the group should be one layer of particles along "
                     "the whole wet face (those within one spacing of it)",
                     CMD, id, group->names[igroup], all[2], depth);
  }
}

void FixDSPHReservoir::setup(int vflag)
{
  post_force(vflag);
}

/* ----------------------------------------------------------------------
   normal equation of motion of the face particles with the added mass
------------------------------------------------------------------------- */

void FixDSPHReservoir::post_force(int)
{
  double **f = atom->f;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *mask = atom->mask, *type = atom->type;
  const double s = sign;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double m = rmass ? rmass[i] : mass[type[i]];
    const double ma = added_mass(i), fh = hydrostatic_force(i);
    const double fn = s * f[i][axis];
    const double an = (fn - fh) / (m + ma);
    const double fd = ma * an;
    f[i][axis] = s * (m * an);
    out[i][0] = height(i);
    out[i][1] = ma;
    out[i][2] = fh;
    out[i][3] = fd;
  }
}

/* ---------------------------------------------------------------------- */

// work done on the body by the hydrostatic force since the atoms joined the
// face: -sum F_h n . (x - x_0)
double FixDSPHReservoir::compute_scalar()
{
  double **x = atom->x;
  imageint *image = atom->image;
  int *mask = atom->mask;
  double w = 0.0;
  if (hydrostatic_on)
    for (int i = 0; i < atom->nlocal; ++i) {
      if (!(mask[i] & groupbit)) continue;
      double xu[3];
      domain->unmap(x[i], image[i], xu);
      w -= hydrostatic_force(i) * sign * (xu[axis] - ref[i][1]);
    }
  return reduce(w);
}

// 1: W_h [J]; 2: kinetic energy of the water 1/2 sum M_a v_n^2 [J];
// 3: hydrodynamic force sum F_d [N]; 4: hydrostatic force sum F_h [N];
// 5: added mass sum M_a [kg]; 6, 7: moments sum F_d z, sum F_h z about the
// reservoir bottom [N m] (forces positive pushing the face away from the water)
double FixDSPHReservoir::compute_vector(int n)
{
  if (n == 0) return compute_scalar();
  double **v = atom->v;
  int *mask = atom->mask;
  double s = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    switch (n) {
      case 1: {
        const double vn = v[i][axis];
        s += 0.5 * added_mass(i) * vn * vn;
        break;
      }
      case 2: s += out[i][3]; break;
      case 3: s += hydrostatic_force(i); break;
      case 4: s += added_mass(i); break;
      case 5: s += out[i][3] * height(i); break;
      case 6: s += hydrostatic_force(i) * height(i); break;
      default: break;
    }
  }
  return reduce(s) * (n == 1 ? force->mvv2e : 1.0);
}

/* ----------------------------------------------------------------------
   per-atom reference coordinates
------------------------------------------------------------------------- */

void FixDSPHReservoir::reference(int i)
{
  for (int k = 0; k < NOUT; ++k) out[i][k] = 0.0;
  if (!(atom->mask[i] & groupbit)) {
    ref[i][0] = ref[i][1] = 0.0;
    return;
  }
  double xu[3];
  domain->unmap(atom->x[i], atom->image[i], xu);
  ref[i][0] = xu[up];
  ref[i][1] = xu[axis];
}

void FixDSPHReservoir::grow_arrays(int nmax)
{
  memory->grow(ref, nmax, NREF, "dsph/reservoir:ref");
  memory->grow(out, nmax, NOUT, "dsph/reservoir:out");
  array_atom = out;
}

void FixDSPHReservoir::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < NREF; ++k) ref[j][k] = ref[i][k];
  for (int k = 0; k < NOUT; ++k) out[j][k] = out[i][k];
}

void FixDSPHReservoir::set_arrays(int i)
{
  reference(i);
}

int FixDSPHReservoir::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < NREF; ++k) buf[k] = ref[i][k];
  for (int k = 0; k < NOUT; ++k) buf[NREF + k] = out[i][k];
  return NREF + NOUT;
}

int FixDSPHReservoir::unpack_exchange(int i, double *buf)
{
  for (int k = 0; k < NREF; ++k) ref[i][k] = buf[k];
  for (int k = 0; k < NOUT; ++k) out[i][k] = buf[NREF + k];
  return NREF + NOUT;
}

int FixDSPHReservoir::pack_restart(int i, double *buf)
{
  buf[0] = NREF + 1;
  for (int k = 0; k < NREF; ++k) buf[k + 1] = ref[i][k];
  return NREF + 1;
}

void FixDSPHReservoir::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != NREF + 1)
    error->one(FLERR, "{} {}: per-atom restart data has {} values, expected {}", CMD, id,
               static_cast<int>(extra[nlocal][m]) - 1, NREF);
  for (int k = 0; k < NREF; ++k) ref[nlocal][k] = extra[nlocal][m + 1 + k];
}

int FixDSPHReservoir::size_restart(int)
{
  return NREF + 1;
}

int FixDSPHReservoir::maxsize_restart()
{
  return NREF + 1;
}

double FixDSPHReservoir::memory_usage()
{
  return (double) atom->nmax * (NREF + NOUT) * sizeof(double);
}
