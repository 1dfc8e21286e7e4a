// DAMAGE-SPH: fix dsph/absorb -- Lysmer-Kuhlemeyer absorbing boundary.
//
// Where in the step (Verlet, with fix dsph/integrate):
//
//   initial_integrate  dsph/integrate: v_half = v_n + dt/2 f_n/m, x += dt v_half,
//                      v_eval = v_half
//                      this fix: E_abs += -dt/4 F_n . (v_n + v_half)
//                      (v_n stored at the end of the last step, v_half
//                      = v_n + dt/2 f_n/m computed here: independent of the
//                      order of the two fixes)
//   force              pair dsph/solid: forces at x_n+1 with the new state
//   post_force         this fix: F_n+1 = A t(v_eval - v_ref), t the
//                      Lysmer-Kuhlemeyer traction (dsph_absorb.h), added to f
//   final_integrate    dsph/integrate: v_n+1 = v_half + dt/2 f_n+1/m
//   end_of_step        this fix: E_abs += -dt/4 F_n+1 . (v_half + v_n+1)
//
// A force F acting in the two half kicks of the velocity Verlet scheme
// changes the kinetic energy by exactly dt/2 F . (v_before + v_after)/2
// per kick (v_after - v_before = dt/2 f/m, and the kinetic energy is
// quadratic), whatever the other forces; so the energy booked here is the
// part of the change of sum 1/2 m v^2 that the boundary forces make, to
// rounding, and the balance of compute dsph/energy closes as well as it
// does without the boundary. The work of the reference motion is booked
// with the reference velocity the force was computed with:
// W_ref += dt/2 F . v_ref per kick; E_abs + W_ref is what the dashpots
// dissipate, sum over the kicks of -dt/2 F . (v_mean - v_ref) >= 0 up to
// O(dt^2).

#include "fix_dsph_absorb.h"

#include "dsph_absorb.h"
#include "dsph_state.h"
#include "dsph_model.h"
#include "fix_dsph_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_args.h"
#include "dsph_compat.h"
#include "dsph_restart.h"
#include "error.h"
#include "force.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cmath>
#include <cstring>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int NVECTOR = 6;    // absorbed, dissipated, reference work, force (3)
constexpr double RESTART_TAG = 20260201.0;
const char *const CMD = "Fix dsph/absorb";
const char *const USAGE = "fix ID group dsph/absorb normal nx ny nz [ref fix-ID] [area A]";
}    // namespace

/* ---------------------------------------------------------------------- */

FixDSPHAbsorb::FixDSPHAbsorb(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), area(0.0), area_used(0.0), ref_fix(nullptr),
    fbound(nullptr), dt_force(0.0), have_force(0), logged(0)
{
  normal[0] = normal[1] = normal[2] = 0.0;
  vref[0] = vref[1] = vref[2] = 0.0;
  ftotal[0] = ftotal[1] = ftotal[2] = 0.0;
  sums_local[0] = sums_local[1] = 0.0;
  if (narg < 4) error->all(FLERR, "Illegal fix dsph/absorb command: expected '{}'", USAGE);

  bool have_normal = false, have_area = false;
  int iarg = 3;
  while (iarg < narg) {
    const std::string kw = arg[iarg];
    if (kw == "normal") {
      if (have_normal) error->all(FLERR, "{}: keyword normal given twice", CMD);
      DSPHArgs::need(error, FLERR, CMD, narg, arg, iarg, 3,
                     fmt::format("three numbers nx ny nz (the outward normal of the boundary), "
                                 "got {}", narg - iarg - 1));
      static const char *const names[3] = {"normal nx", "normal ny", "normal nz"};
      for (int k = 0; k < 3; ++k)
        normal[k] = DSPHArgs::number(error, FLERR, CMD, names[k], arg[iarg + 1 + k]);
      have_normal = true;
      iarg += 4;
    } else if (kw == "ref") {
      DSPHArgs::need(error, FLERR, CMD, narg, arg, iarg, 1,
                     "the ID of a fix dsph/ground (or none)");
      ref_id = arg[iarg + 1];
      if (ref_id == "none") ref_id.clear();
      iarg += 2;
    } else if (kw == "area") {
      if (have_area) error->all(FLERR, "{}: keyword area given twice", CMD);
      area = DSPHArgs::keyword_number(error, FLERR, CMD, narg, arg, iarg,
                                      "a value (boundary area per particle, m^2)");
      if (!(area > 0.0))
        error->all(FLERR, "{}: argument area: must be > 0 (boundary area per particle, m^2), got {}",
                   CMD, arg[iarg + 1]);
      have_area = true;
      iarg += 2;
    } else
      error->all(FLERR, "{}: unknown keyword '{}' (allowed: normal, ref, area); usage: {}", CMD,
                 kw, USAGE);
  }
  if (!have_normal)
    error->all(FLERR, "{}: keyword normal nx ny nz (the outward normal of the boundary) is "
               "required; usage: {}", CMD, USAGE);
  const double len =
      std::sqrt(normal[0] * normal[0] + normal[1] * normal[1] + normal[2] * normal[2]);
  if (!(len > 0.0) || !std::isfinite(len))
    error->all(FLERR, "{}: argument normal: the vector ({} {} {}) has no direction (length 0)",
               CMD, normal[0], normal[1], normal[2]);
  if (domain->dimension == 2 && normal[2] != 0.0)
    error->all(FLERR, "{}: argument normal nz: must be 0 in a 2d simulation, got {}", CMD,
               normal[2]);
  for (int k = 0; k < 3; ++k) normal[k] /= len;

  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extscalar = 1;
  extvector = 1;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;
  restart_global = 1;
  nevery = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  for (int i = 0; i < atom->nmax; ++i) fbound[i][0] = fbound[i][1] = fbound[i][2] = 0.0;
}

FixDSPHAbsorb::~FixDSPHAbsorb()
{
  atom->delete_callback(id, Atom::GROW);
  memory->destroy(fbound);
}

int FixDSPHAbsorb::setmask()
{
  return INITIAL_INTEGRATE | POST_FORCE | END_OF_STEP;
}

/* ---------------------------------------------------------------------- */

void FixDSPHAbsorb::init()
{
  if (!force->pair_match("dsph/solid", 0))
    error->all(FLERR, "{} {} requires pair_style dsph/solid (alone or in hybrid)", CMD, id);
  if (!DSPHCompat::find_fix_by_style(modify, "dsph/integrate"))
    error->all(FLERR, "{} {} requires fix dsph/integrate", CMD, id);
  if (!state.bind(atom))
    error->all(FLERR, "{} {}: the per-particle state of dsph/solid is missing", CMD, id);
  // published by pair_style dsph/solid's init, which comes first
  model = FixDSPHState::model_of(modify);
  if (!model) error->all(FLERR, "{} {}: the materials of pair_style dsph/solid are missing", CMD, id);

  ref_fix = nullptr;
  if (!ref_id.empty()) {
    ref_fix = DSPHCompat::find_fix_by_id(modify, ref_id);
    if (!ref_fix)
      error->all(FLERR, "{} {}: argument ref: fix ID {} does not exist (a fix dsph/ground is "
                 "expected)", CMD, id, ref_id);
    int dim = 0;
    if (strcmp(ref_fix->style, "dsph/ground") != 0 || !ref_fix->extract("v_eval", dim) ||
        dim != 1)
      error->all(FLERR, "{} {}: argument ref: fix {} is of style {}; ref must name a fix "
                 "dsph/ground", CMD, id, ref_id, ref_fix->style);
  }

  // material per atom type
  const int ntypes = atom->ntypes;
  cp_type.assign(ntypes + 1, 0.0);
  cs_type.assign(ntypes + 1, 0.0);
  rho0_type.assign(ntypes + 1, 0.0);
  for (int t = 1; t <= ntypes; ++t) {
    if (!model->handles_type(t)) continue;
    const DSPH::Material &mat = model->material_of_type(t);
    rho0_type[t] = mat.rho0;
    cp_type[t] = mat.longitudinal_speed();
    cs_type[t] = std::sqrt(mat.G / mat.rho0);
  }

  check_group();
  const double dx = model->dx;
  area_used = (area > 0.0) ? area : (domain->dimension == 2 ? dx * 1.0 : dx * dx);
  report();
}

// the group: dsph/solid particles, none of them with prescribed motion
void FixDSPHAbsorb::check_group()
{
  std::vector<Fix *> grounds;
  for (Fix *fix : DSPHCompat::fix_list(modify))
    if (strcmp(fix->style, "dsph/ground") == 0) grounds.push_back(fix);
  int *mask = atom->mask, *type = atom->type;
  bigint local[2] = {0, 0}, all[2] = {0, 0};
  int badtype = 0, badground = -1;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (!model->handles_type(type[i])) {
      ++local[0];
      badtype = type[i];
    }
    for (std::size_t g = 0; g < grounds.size(); ++g)
      if (mask[i] & grounds[g]->groupbit) {
        ++local[1];
        badground = (int) g;
      }
  }
  MPI_Allreduce(local, all, 2, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all[0] > 0) {
    int t = 0;
    MPI_Allreduce(&badtype, &t, 1, MPI_INT, MPI_MAX, world);
    error->all(FLERR, "{} {}: {} atom(s) of group {} (e.g. type {}) are not dsph/solid particles "
               "(type mapped to NULL in pair_coeff); the boundary needs their material",
               CMD, id, all[0], group->names[igroup], t);
  }
  if (all[1] > 0) {
    int g = -1;
    MPI_Allreduce(&badground, &g, 1, MPI_INT, MPI_MAX, world);
    error->all(FLERR, "{} {}: {} atom(s) of group {} are in the group of fix dsph/ground {}, "
               "whose motion is prescribed; the absorbing boundary acts on integrated "
               "particles (use ref {} to take the ground velocity as reference)",
               CMD, id, all[1], group->names[igroup], grounds[g]->id, grounds[g]->id);
  }
}

// a warning for an empty group; the first time also the boundary in numbers for the log
void FixDSPHAbsorb::report()
{
  const int ntypes = atom->ntypes;
  const bigint n = group->count(igroup);
  if (n == 0 && comm->me == 0)
    error->warning(FLERR, "{} {}: group {} has no atoms, the fix does nothing", CMD, id,
                   group->names[igroup]);
  if (comm->me == 0 && !logged) {
    std::string msg = fmt::format(
        "fix {} dsph/absorb: {} particles, outward normal ({:.6g} {:.6g} {:.6g}), area {:.6g} "
        "m^2 per particle ({}), reference velocity {}\n",
        id, n, normal[0], normal[1], normal[2], area_used,
        area > 0.0 ? "keyword area" : (domain->dimension == 2 ? "dx x 1 m" : "dx^2"),
        ref_fix ? std::string("of fix dsph/ground ") + ref_id : std::string("0"));
    for (int t = 1; t <= ntypes; ++t)
      if (model->handles_type(t))
        msg += fmt::format("  type {}: c_p = {:.6g} m/s, c_s = {:.6g} m/s, rho0 c_p = {:.6g}, "
                           "rho0 c_s = {:.6g} kg/(m^2 s)\n",
                           t, cp_type[t], cs_type[t], rho0_type[t] * cp_type[t],
                           rho0_type[t] * cs_type[t]);
    utils::logmesg(lmp, msg);
  }
  logged = 1;
}

/* ---------------------------------------------------------------------- */

void FixDSPHAbsorb::current_vref(double *v)
{
  v[0] = v[1] = v[2] = 0.0;
  if (!ref_fix) return;
  int dim = 0;
  auto *vg = static_cast<double *>(ref_fix->extract("v_eval", dim));
  if (!vg || dim != 1)
    error->all(FLERR, "{} {}: fix {} no longer provides its ground velocity", CMD, id, ref_id);
  for (int k = 0; k < 3; ++k) v[k] = vg[k];
}

void FixDSPHAbsorb::store_start_velocity()
{
  double **v = atom->v;
  const int nlocal = atom->nlocal;
  vstart.resize(3 * (std::size_t) nlocal);
  for (int i = 0; i < nlocal; ++i)
    for (int k = 0; k < 3; ++k) vstart[3 * i + k] = v[i][k];
}

void FixDSPHAbsorb::setup(int vflag)
{
  post_force(vflag);
  store_start_velocity();
  have_force = 1;
}

/* ----------------------------------------------------------------------
   first half kick of the step: the force of the last post_force
------------------------------------------------------------------------- */

void FixDSPHAbsorb::initial_integrate(int)
{
  if (!have_force) return;
  have_force = 0;
  const int nlocal = atom->nlocal;
  if ((int) (vstart.size() / 3) != nlocal)
    error->one(FLERR, "{} {}: the atoms changed between the end of a step and the next "
               "(internal error)", CMD, id);
  const double dt = update->dt, dth = 0.5 * dt;
  double **f = atom->f;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *mask = atom->mask, *type = atom->type;
  double pv = 0.0, pr = 0.0;
  for (int i = 0; i < nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    const double dtfm = dth / (rmass ? rmass[i] : mass[type[i]]);
    for (int k = 0; k < 3; ++k) {
      const double v0 = vstart[3 * i + k];
      pv += fbound[i][k] * (2.0 * v0 + dtfm * f[i][k]);
      pr += fbound[i][k] * vref[k];
    }
  }
  sums_local[0] -= 0.25 * dt * pv;
  sums_local[1] += 0.5 * dt * pr;
}

/* ----------------------------------------------------------------------
   the boundary forces, with the velocity the pair style evaluates the
   rates and the viscosity with (v_eval: the half-step velocity in a step,
   at setup the one of the last step or v)
------------------------------------------------------------------------- */

void FixDSPHAbsorb::post_force(int)
{
  current_vref(vref);
  dt_force = update->dt;
  double **f = atom->f;
  double **ve = state.tensor(DSPHState::V_EVAL);
  const double *rho = state.scalar(DSPHState::RHO);
  int *mask = atom->mask, *type = atom->type;
  const int nlocal = atom->nlocal;
  const bool two_d = domain->dimension == 2;
  for (int i = 0; i < nlocal; ++i) {
    double *F = fbound[i];
    F[0] = F[1] = F[2] = 0.0;
    if (!(mask[i] & groupbit)) continue;
    const int t = type[i];
    const double vrel[3] = {ve[i][0] - vref[0], ve[i][1] - vref[1], ve[i][2] - vref[2]};
    const double r = rho[i] > 0.0 ? rho[i] : rho0_type[t];
    double trac[3];
    DSPH::lk_traction(normal, vrel, r, cp_type[t], cs_type[t], trac);
    for (int k = 0; k < 3; ++k) F[k] = area_used * trac[k];
    if (two_d) F[2] = 0.0;
    for (int k = 0; k < 3; ++k) f[i][k] += F[k];
  }
}

/* ----------------------------------------------------------------------
   second half kick, done by final_integrate: v_eval is still v_half
------------------------------------------------------------------------- */

void FixDSPHAbsorb::end_of_step()
{
  double **v = atom->v;
  double **ve = state.tensor(DSPHState::V_EVAL);
  int *mask = atom->mask;
  double pv = 0.0, pr = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    for (int k = 0; k < 3; ++k) {
      pv += fbound[i][k] * (ve[i][k] + v[i][k]);
      pr += fbound[i][k] * vref[k];
    }
  }
  sums_local[0] -= 0.25 * dt_force * pv;
  sums_local[1] += 0.5 * dt_force * pr;
  store_start_velocity();
  have_force = 1;
}

/* ---------------------------------------------------------------------- */

double FixDSPHAbsorb::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&sums_local[0], &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// 0: absorbed; 1: dissipated by the dashpots; 2: work of the reference
// motion; 3-5: total boundary force on the body
double FixDSPHAbsorb::compute_vector(int n)
{
  if (n >= 0 && n <= 2) {
    double all[2];
    MPI_Allreduce(sums_local, all, 2, MPI_DOUBLE, MPI_SUM, world);
    if (n == 0) return all[0];
    if (n == 1) return all[0] + all[1];
    return all[1];
  }
  if (n >= 3 && n <= 5) {
    int *mask = atom->mask;
    double s = 0.0, all = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)
      if (mask[i] & groupbit) s += fbound[i][n - 3];
    MPI_Allreduce(&s, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  }
  return 0.0;
}

/* ---------------------------------------------------------------------- */

void FixDSPHAbsorb::grow_arrays(int nmax)
{
  memory->grow(fbound, nmax, 3, "dsph/absorb:fbound");
  array_atom = fbound;
}

void FixDSPHAbsorb::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < 3; ++k) fbound[j][k] = fbound[i][k];
}

void FixDSPHAbsorb::set_arrays(int i)
{
  fbound[i][0] = fbound[i][1] = fbound[i][2] = 0.0;
}

void FixDSPHAbsorb::write_restart(FILE *fp)
{
  double totals[2];
  MPI_Allreduce(sums_local, totals, 2, MPI_DOUBLE, MPI_SUM, world);
  const std::vector<double> parts = DSPHRestart::gather_partials(world, sums_local, 2);
  if (comm->me == 0) {
    std::vector<double> list = {RESTART_TAG, totals[0], totals[1]};
    list.insert(list.end(), parts.begin(), parts.end());
    int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixDSPHAbsorb::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[0] != RESTART_TAG)
    error->all(FLERR, "{} {}: restart file was written by an incompatible version", CMD, id);
  DSPHRestart::restore_partials(world, list + 3, 2, list + 1, sums_local);
}

double FixDSPHAbsorb::memory_usage()
{
  return (double) atom->nmax * 3 * sizeof(double) + (double) vstart.capacity() * sizeof(double);
}
