// DAMAGE-SPH: fix dsph/ground -- prescribed ground motion and the work it does.
//
// Where in the step (Verlet; fix dsph/integrate leaves this fix's group
// alone, so the order in which the two are defined does not matter):
//
//   initial_integrate  dsph/integrate: v_half = v + dt/2 a, x += dt v_half,
//                      v_eval = v_half for the particles not in this group
//                      this fix:  du = u_g(t_n+1) - u_g(t_n)
//                                 W_old = sum_g f_g . du  (f is still the
//                                 complete force of the previous step)
//                                 x = x_ref + u_g(t_n+1), v = v_g(t_n+1),
//                                 v_eval = du / dt for the group
//   force              pair dsph/solid: rates with v_eval (the half-step
//                      velocity; for the ground the one consistent with its
//                      displacement), forces at the new positions and state
//   post_force         other fixes (gravity, ...) complete f
//   final_integrate    dsph/integrate: v = v_half + dt/2 a (not this group)
//                      this fix:  v = v_g(t_n+1); W_new = sum_g f_g . du
//                                 W += 1/2 M_g (|v_g(t_n+1)|^2 - |v_g(t_n)|^2)
//                                      - (W_old + W_new) / 2
//
// The constraint injects the power P = sum_g (m_g a_g - f_g) . v_g.  Its
// inertial part integrates exactly to the change of the ground layer's
// kinetic energy (all ground particles share v_g); the force part is the
// work of the step-averaged force over the exact displacement of the step.
// With it W = d(KE + E_elastic + PE) + E_dissipated holds to the accuracy
// of the time integration (doc/validation/forcing.md).

#include "fix_dsph_ground.h"

#include "dsph_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_compat.h"
#include "dsph_restart.h"
#include "error.h"
#include "fix_dsph_ground_kinds.h"
#include "group.h"
#include "memory.h"
#include "modify.h"
#include "update.h"

#include <cstring>
#include <vector>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
constexpr int NVECTOR = 13;    // W, R(3), u(3), v(3), a(3)
constexpr double RESTART_TAG = 20260102.0;    // record with per-rank partial sums
}    // namespace

/* ---------------------------------------------------------------------- */

FixDSPHGround::FixDSPHGround(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), style(-1), motion(nullptr), warned_end(0), xref(nullptr),
    time_fix(0.0), work_local(0.0), work_old(0.0), time_old(0.0), stepped(0), integrator(nullptr)
{
  for (int c = 0; c < 3; ++c) step_du[c] = step_vhalf[c] = vel_eval[c] = 0.0;
  parse_args(narg, arg);
  motion->prepare(domain->dimension);

  // outputs
  scalar_flag = 1;
  vector_flag = 1;
  size_vector = NVECTOR;
  global_freq = 1;
  extscalar = 1;
  extvector = -1;
  extlist = new int[NVECTOR];
  for (int k = 0; k < NVECTOR; ++k) extlist[k] = (k < 4) ? 1 : 0;
  peratom_flag = 1;
  size_peratom_cols = 3;
  peratom_freq = 1;

  restart_global = 1;
  restart_peratom = 1;
  create_attribute = 1;

  grow_arrays(atom->nmax);
  atom->add_callback(Atom::GROW);
  atom->add_callback(Atom::RESTART);
  for (int i = 0; i < atom->nlocal; ++i) reference_position(i);

  // what the motion is, in numbers, for the log
  if (comm->me == 0)
    utils::logmesg(lmp, fmt::format("fix {} dsph/ground: ", id) + motion->describe());
}

/* ----------------------------------------------------------------------
   style and its arguments, then the style's keywords
------------------------------------------------------------------------- */

void FixDSPHGround::parse_args(int narg, char **arg)
{
  const char *usage =
      "fix ID group dsph/ground sine x|y|z A f phi [x|y|z A f phi ...] "
      "[amplitude acceleration|velocity|displacement] [start rest|steady]  or  "
      "fix ID group dsph/ground file path [format at2|columns] [scale s] "
      "[baseline none|linear] [map x|y|z ...]";
  if (narg < 4) error->all(FLERR, "Illegal fix dsph/ground command: expected '{}'", usage);
  style = DSPHGround::style_index(arg[3]);
  if (style < 0)
    error->all(FLERR, "Fix dsph/ground: unknown style '{}' (allowed: sine, file); usage: {}",
               arg[3], usage);
  motion = DSPHGround::create(lmp, style);

  int iarg = motion->parse_args(narg, arg, 4);
  const char *stylename = DSPHGround::style_name(style);
  while (iarg < narg) {
    const int owner = DSPHGround::keyword_style(arg[iarg]);
    if (owner == style)
      iarg = motion->parse_keyword(narg, arg, iarg);
    else if (owner >= 0)
      error->all(FLERR,
                 "Fix dsph/ground: keyword {} is not allowed with style {} (it is for style {})",
                 arg[iarg], stylename, DSPHGround::style_name(owner));
    else
      error->all(FLERR, "Fix dsph/ground: unknown keyword '{}' for style {} (allowed: {})",
                 arg[iarg], stylename, DSPHGround::keyword_list(style));
  }
}

/* ---------------------------------------------------------------------- */

FixDSPHGround::~FixDSPHGround()
{
  atom->delete_callback(id, Atom::GROW);
  atom->delete_callback(id, Atom::RESTART);
  memory->destroy(xref);
  delete motion;
  delete[] extlist;
  extlist = nullptr;
}

int FixDSPHGround::setmask()
{
  // PRE_EXCHANGE / PRE_FORCE only so that LAMMPS calls their setup_ variants
  return INITIAL_INTEGRATE | FINAL_INTEGRATE | PRE_EXCHANGE | PRE_FORCE;
}

/* ----------------------------------------------------------------------
   a, v and u = x - x_ref of the ground at time t since the fix was defined
------------------------------------------------------------------------- */

void FixDSPHGround::ground_state(double t, double *a, double *v, double *u) const
{
  for (int c = 0; c < 3; ++c) a[c] = v[c] = u[c] = 0.0;
  motion->evaluate(t, a, v, u);
}

/* ---------------------------------------------------------------------- */

void FixDSPHGround::init()
{
  integrator = DSPHCompat::find_fix_by_style(modify, "dsph/integrate");
  if (!integrator)
    error->all(FLERR, "Fix dsph/ground {} requires fix dsph/integrate", id);
  if (!state.bind(atom))
    error->all(FLERR, "Fix dsph/ground {}: the per-particle state of dsph/solid is missing", id);

  const bigint n = group->count(igroup);
  if (n == 0 && comm->me == 0)
    error->warning(FLERR, "Fix dsph/ground {}: group {} has no atoms, the fix does nothing", id,
                   group->names[igroup]);

  // ground particles must be integrated by dsph/integrate, or their density
  // and stress would not evolve
  bigint nout = 0, all = 0;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if ((mask[i] & groupbit) && !(mask[i] & integrator->groupbit)) ++nout;
  MPI_Allreduce(&nout, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all > 0 && comm->me == 0)
    error->warning(FLERR,
                   "Fix dsph/ground {}: {} atom(s) of group {} are not in the group of fix "
                   "dsph/integrate {}: their density and stress do not evolve",
                   id, all, group->names[igroup], integrator->id);
}

/* ----------------------------------------------------------------------
   put the group at the prescribed state before the setup force computation
------------------------------------------------------------------------- */

void FixDSPHGround::setup_pre_exchange()
{
  set_state(true);
}

void FixDSPHGround::setup_pre_force(int)
{
  // before the first step v_eval is the ground velocity at t = 0 (what
  // dsph/integrate's setup_pre_force copies from v, set here in case it did
  // not); later it is the half-step velocity of the last step, which
  // dsph/integrate keeps between runs and in restart files
  if (time_fix != 0.0) return;
  double a[3], v[3], u[3];
  ground_state(time_fix, a, v, u);
  double **ve = state.tensor(DSPHState::V_EVAL);
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; ++k) ve[i][k] = v[k];
}

void FixDSPHGround::setup(int) {}

void FixDSPHGround::set_state(bool positions)
{
  double a[3], vg[3], u[3];
  ground_state(time_fix, a, vg, u);
  double **x = atom->x, **v = atom->v;
  int *mask = atom->mask;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    if (positions) {
      double xn[3] = {xref[i][0] + u[0], xref[i][1] + u[1], xref[i][2] + u[2]};
      domain->remap_near(xn, x[i]);
      x[i][0] = xn[0];
      x[i][1] = xn[1];
      x[i][2] = xn[2];
    }
    for (int k = 0; k < 3; ++k) v[i][k] = vg[k];
  }
}

/* ---------------------------------------------------------------------- */

void FixDSPHGround::initial_integrate(int)
{
  const double dt = update->dt;
  double a[3], vo[3], uo[3], vn[3], un[3];
  ground_state(time_fix, a, vo, uo);
  ground_state(time_fix + dt, a, vn, un);
  for (int k = 0; k < 3; ++k) {
    step_du[k] = un[k] - uo[k];
    step_vhalf[k] = step_du[k] / dt;
  }
  // work of the forces on the ground over the step's displacement, with the
  // forces of the start of the step: f is still the complete force of the
  // previous step (or of the setup)
  double **f = atom->f;
  int *mask = atom->mask;
  double p = 0.0;
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      p += f[i][0] * step_du[0] + f[i][1] * step_du[1] + f[i][2] * step_du[2];
  work_old = p;
  time_old = time_fix;
  stepped = 1;

  time_fix += dt;
  set_state(true);
  // the velocity dsph/solid evaluates the rates with: the half-step velocity
  // of dsph/integrate's scheme, consistent with the prescribed displacement
  double **ve = state.tensor(DSPHState::V_EVAL);
  for (int i = 0; i < atom->nlocal; ++i)
    if (mask[i] & groupbit)
      for (int k = 0; k < 3; ++k) ve[i][k] = step_vhalf[k];

  if (!warned_end && time_fix > motion->end_time()) {
    warned_end = 1;
    if (comm->me == 0) error->warning(FLERR, "Fix dsph/ground {}: {}", id, motion->end_message(vn));
  }
}

void FixDSPHGround::final_integrate()
{
  set_state(false);

  double a[3], vn[3], vo[3], u[3];
  ground_state(time_fix, a, vn, u);
  ground_state(time_old, a, vo, u);
  double **f = atom->f;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *mask = atom->mask, *type = atom->type;
  double p = 0.0, m = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (!(mask[i] & groupbit)) continue;
    p += f[i][0] * step_du[0] + f[i][1] * step_du[1] + f[i][2] * step_du[2];
    m += rmass ? rmass[i] : mass[type[i]];
  }
  const double dke = 0.5 * m *
      ((vn[0] * vn[0] + vn[1] * vn[1] + vn[2] * vn[2]) - (vo[0] * vo[0] + vo[1] * vo[1] + vo[2] * vo[2]));
  work_local += dke - 0.5 * (work_old + p);
}

/* ---------------------------------------------------------------------- */

double FixDSPHGround::compute_scalar()
{
  double all = 0.0;
  MPI_Allreduce(&work_local, &all, 1, MPI_DOUBLE, MPI_SUM, world);
  return all;
}

// 0: work; 1-3: sum of atom->f over the group (force the rest of the system,
// and body forces, exert on the ground layer); 4-6: displacement x - x_ref;
// 7-9: velocity; 10-12: acceleration of the ground
double FixDSPHGround::compute_vector(int n)
{
  if (n == 0) return compute_scalar();
  if (n >= 1 && n <= 3) {
    double **f = atom->f;
    int *mask = atom->mask;
    double s = 0.0, all = 0.0;
    for (int i = 0; i < atom->nlocal; ++i)
      if (mask[i] & groupbit) s += f[i][n - 1];
    MPI_Allreduce(&s, &all, 1, MPI_DOUBLE, MPI_SUM, world);
    return all;
  }
  double a[3], v[3], u[3];
  ground_state(time_fix, a, v, u);
  if (n >= 4 && n <= 6) return u[n - 4];
  if (n >= 7 && n <= 9) return v[n - 7];
  if (n >= 10 && n <= 12) return a[n - 10];
  return 0.0;
}

/* ----------------------------------------------------------------------
   the velocity of the ground in the current step, as dsph/solid sees it
   (v_eval of the ground particles): du/dt of the step; before the first
   step v_g(0); after read_restart, before the first step of the new
   instance, du/dt of the last step (u(t) - u(t - dt))/dt with the current dt
------------------------------------------------------------------------- */

void *FixDSPHGround::extract(const char *name, int &dim)
{
  if (strcmp(name, "v_eval") != 0) return nullptr;
  dim = 1;
  if (stepped) {
    for (int k = 0; k < 3; ++k) vel_eval[k] = step_vhalf[k];
  } else if (time_fix == 0.0 || time_fix < update->dt) {
    double a[3], u[3];
    ground_state(time_fix, a, vel_eval, u);
  } else {
    const double dt = update->dt;
    double a[3], v[3], un[3], uo[3];
    ground_state(time_fix, a, v, un);
    ground_state(time_fix - dt, a, v, uo);
    for (int k = 0; k < 3; ++k) vel_eval[k] = (un[k] - uo[k]) / dt;
  }
  return vel_eval;
}

/* ----------------------------------------------------------------------
   per-atom reference positions (unwrapped position at t = 0)
------------------------------------------------------------------------- */

void FixDSPHGround::reference_position(int i)
{
  if (!(atom->mask[i] & groupbit)) {
    xref[i][0] = xref[i][1] = xref[i][2] = 0.0;
    return;
  }
  domain->unmap(atom->x[i], atom->image[i], xref[i]);
  // an atom created later joins the ground where it is now
  double a[3], v[3], u[3];
  ground_state(time_fix, a, v, u);
  for (int k = 0; k < 3; ++k) xref[i][k] -= u[k];
}

void FixDSPHGround::grow_arrays(int nmax)
{
  memory->grow(xref, nmax, 3, "dsph/ground:xref");
  array_atom = xref;
}

void FixDSPHGround::copy_arrays(int i, int j, int)
{
  for (int k = 0; k < 3; ++k) xref[j][k] = xref[i][k];
}

void FixDSPHGround::set_arrays(int i)
{
  reference_position(i);
}

int FixDSPHGround::pack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; ++k) buf[k] = xref[i][k];
  return 3;
}

int FixDSPHGround::unpack_exchange(int i, double *buf)
{
  for (int k = 0; k < 3; ++k) xref[i][k] = buf[k];
  return 3;
}

int FixDSPHGround::pack_restart(int i, double *buf)
{
  buf[0] = 4;
  for (int k = 0; k < 3; ++k) buf[k + 1] = xref[i][k];
  return 4;
}

void FixDSPHGround::unpack_restart(int nlocal, int nth)
{
  double **extra = atom->extra;
  int m = 0;
  for (int i = 0; i < nth; ++i) m += static_cast<int>(extra[nlocal][m]);
  if (static_cast<int>(extra[nlocal][m]) != 4)
    error->one(FLERR, "Fix dsph/ground {}: per-atom restart data has {} values, expected 3", id,
               static_cast<int>(extra[nlocal][m]) - 1);
  for (int k = 0; k < 3; ++k) xref[nlocal][k] = extra[nlocal][m + 1 + k];
}

int FixDSPHGround::size_restart(int)
{
  return 4;
}

int FixDSPHGround::maxsize_restart()
{
  return 4;
}

void FixDSPHGround::write_restart(FILE *fp)
{
  const double work = compute_scalar();
  const std::vector<double> parts = DSPHRestart::gather_partials(world, &work_local, 1);
  if (comm->me == 0) {
    std::vector<double> list = {RESTART_TAG, time_fix, work, (double) style};
    list.insert(list.end(), parts.begin(), parts.end());
    int size = static_cast<int>(list.size() * sizeof(double));
    fwrite(&size, sizeof(int), 1, fp);
    fwrite(list.data(), sizeof(double), list.size(), fp);
  }
}

void FixDSPHGround::restart(char *buf)
{
  auto *list = (double *) buf;
  if (list[0] != RESTART_TAG)
    error->all(FLERR, "Fix dsph/ground {}: restart file was written by an incompatible version", id);
  time_fix = list[1];
  DSPHRestart::restore_partials(world, list + 4, 1, &list[2], &work_local);
  if (static_cast<int>(list[3]) != style && comm->me == 0)
    error->warning(FLERR,
                   "Fix dsph/ground {}: the restart file was written with style {}, the input "
                   "now gives style {}; the motion continues at t = {:.6g} s with the new style",
                   id, DSPHGround::style_name(static_cast<int>(list[3])),
                   DSPHGround::style_name(style), time_fix);
}

double FixDSPHGround::memory_usage()
{
  return (double) atom->nmax * 3 * sizeof(double);
}
