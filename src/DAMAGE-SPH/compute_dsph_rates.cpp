// DAMAGE-SPH: compute DSPH/RATES -- the rate pass of a dsph/solid step.

#include "compute_dsph_rates.h"

#include "fix_dsph_state.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_compat.h"
#include "dsph_correction.h"
#include "dsph_model.h"
#include "dsph_pair_loop.h"
#include "error.h"
#include "force.h"
#include "memory.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <algorithm>

using namespace LAMMPS_NS;
using namespace DSPHState;

namespace {
// the gradient's weights: m_j/rho_j (plain, corrected: with the kernel
// moment summed too) or m_j, divided by rho_i afterwards (adjoint)
enum { GRAD_PLAIN, GRAD_MOMENT, GRAD_ADJOINT };
// forward: v_eval (2 values in 2D) and rho; reverse: drho, velocity
// gradient (9), kernel moment (9)
constexpr int NFORWARD = 4;
constexpr int NREVERSE = 19;
// in 2D only the in-plane (xx xy yx yy) block of the 3x3 sums is nonzero
const int kInPlane[4] = {0, 1, 3, 4};
}    // namespace

ComputeDSPHRates::ComputeDSPHRates(LAMMPS *lmp, int narg, char **arg) : Compute(lmp, narg, arg)
{
  if (narg != 3)
    error->all(FLERR, "Compute DSPH/RATES takes no arguments (it is created by fix dsph/integrate)");
  comm_forward = NFORWARD;
  comm_reverse = NREVERSE;
}

ComputeDSPHRates::~ComputeDSPHRates()
{
  destroy();
}

void ComputeDSPHRates::init()
{
  // without a model or a state fix dsph/integrate's init stops the run
  // with the message that says what is missing
  store = FixDSPHState::of(modify);
  if (!store || !store->model.set() || !state.bind(atom)) return;
  model = &store->model;
  DSPHCompat::request_neighbor_list(this, neighbor, instance_me, model->full_list);
}

void ComputeDSPHRates::init_list(int, NeighList *ptr)
{
  list = ptr;
}

void ComputeDSPHRates::destroy()
{
  DSPHCompat::destroy_rows(memory, xhalf);
  DSPHCompat::destroy_rows(memory, vgrad);
  DSPHCompat::destroy_rows(memory, vmoment);
  memory->destroy(pmass);
  memory->destroy(pvol);
  memory->destroy(pmat);
}

void ComputeDSPHRates::grow(int n)
{
  destroy();
  nmax = n;
  DSPHCompat::create_rows(memory, xhalf, nmax, "dsph/rates:xhalf");
  DSPHCompat::create_rows(memory, vgrad, nmax, "dsph/rates:vgrad");
  // the kernel moment only where the gradient is corrected (72 bytes per
  // particle otherwise unused)
  if (model->needs_moment()) DSPHCompat::create_rows(memory, vmoment, nmax, "dsph/rates:vmoment");
  memory->create(pmass, nmax, "dsph/rates:pmass");
  memory->create(pvol, nmax, "dsph/rates:pvol");
  memory->create(pmat, nmax, "dsph/rates:pmat");
}

/* ----------------------------------------------------------------------
   density rate and velocity gradient at the half-step state
------------------------------------------------------------------------- */

void ComputeDSPHRates::rate_pass()
{
  if (atom->nmax > nmax || (model->needs_moment() && !vmoment)) grow(std::max(atom->nmax, nmax));
  // the ghosts still hold the rho of the last force pass if that was the
  // previous step and the ghosts have not been rebuilt since (only fix
  // dsph/integrate changes rho, after this pass)
  send_rho = !(store->state_sent_step == update->ntimestep - 1 &&
               store->state_sent_build == neighbor->lastcall);
  DSPHCompat::forward_comm(comm, this);
  store->veval_sent = true;

  // per particle once, not per pair: mass, volume m/rho and the half-step
  // position x - dt/2 v_eval (the gradients belong there, see run())
  const int nall = atom->nlocal + atom->nghost;
  const bool moment = model->needs_moment();
  double *drho = state.scalar(DRHO), *rho = state.scalar(RHO);
  double **ve = state.tensor(V_EVAL), **x = atom->x;
  double *rmass = atom->rmass, *mass = atom->mass;
  int *type = atom->type;
  const int *material_of = model->material_of.data();    // per type, -1 for none
  const double hdt = 0.5 * update->dt;
  for (int i = 0; i < nall; ++i) {
    drho[i] = 0.0;
    for (int k = 0; k < 9; ++k) vgrad[i][k] = 0.0;
    if (moment)
      for (int k = 0; k < 9; ++k) vmoment[i][k] = 0.0;
    pmat[i] = material_of[type[i]];
    if (pmat[i] < 0) continue;
    pmass[i] = rmass ? rmass[i] : mass[type[i]];
    pvol[i] = pmass[i] / rho[i];
    for (int k = 0; k < 3; ++k) xhalf[i][k] = x[i][k] - hdt * ve[i][k];
  }

  const int listkind = model->full_list ? DSPH::FULL_LIST
      : force->newton_pair                ? DSPH::HALF_NEWTON_ON
                                          : DSPH::HALF_NEWTON_OFF;
  const int grad = moment ? GRAD_MOMENT
      : (model->vgrad == DSPH::VelocityGradient::Adjoint) ? GRAD_ADJOINT
                                                          : GRAD_PLAIN;
  DSPH::dispatch(*this, DSPH::Choice<2>((int) model->kernel),
                 DSPH::Choice<2>(domain->dimension - 2), DSPH::Choice<3>(listkind),
                 DSPH::Choice<3>(grad));
  if (listkind == DSPH::HALF_NEWTON_ON) DSPHCompat::reverse_comm(comm, this);
  finish_gradient();
}

namespace {
// L_i -= sum_j w_j (v_i - v_j) (x) grad_i W, drho_i = sum_j m_j (v_i - v_j).grad_i W,
// with w_j = m_j/rho_j (m_j for the adjoint gradient), and B_i the same
// sum with x_j - x_i in place of the velocity difference
template <class Shape, int DIM, int GRAD> struct RatePass {
  const DSPH::Kernel<Shape> kernel;
  double **ve;
  DSPH::Rows<9> vgrad, vmoment;
  double *drho;
  const double *pmass, *pvol;
  double vxi, vyi, vzi, mi, ci, drho_i;
  double *Li;

  DSPH_ALWAYS_INLINE void begin(int i)
  {
    vxi = ve[i][0];
    vyi = ve[i][1];
    vzi = (DIM == 3) ? ve[i][2] : 0.0;
    mi = pmass[i];
    ci = (GRAD == GRAD_ADJOINT) ? -mi : -pvol[i];
    drho_i = 0.0;
    Li = vgrad[i];
  }
  DSPH_ALWAYS_INLINE void pair(int i, int j, double dxij, double dyij, double dzij, double,
                               double r, bool jown)
  {
    const double dvx = vxi - ve[j][0], dvy = vyi - ve[j][1];
    const double dvz = (DIM == 3) ? vzi - ve[j][2] : 0.0;
    const double dwr = kernel.dwdr(r) / r;
    const double gx = dwr * dxij, gy = dwr * dyij, gz = dwr * dzij;    // grad_i W_ij
    const double dvg = dvx * gx + dvy * gy + ((DIM == 3) ? dvz * gz : 0.0);
    const double mj = pmass[j];
    const double cj = (GRAD == GRAD_ADJOINT) ? -mj : -pvol[j];
    drho_i += mj * dvg;
    DSPH::add_outer<DIM>(Li, cj, dvx, dvy, dvz, gx, gy, gz);
    if (GRAD == GRAD_MOMENT) DSPH::add_outer<DIM>(vmoment[i], cj, dxij, dyij, dzij, gx, gy, gz);
    if (jown) {
      drho[j] += mi * dvg;
      DSPH::add_outer<DIM>(vgrad[j], ci, dvx, dvy, dvz, gx, gy, gz);
      if (GRAD == GRAD_MOMENT) DSPH::add_outer<DIM>(vmoment[j], ci, dxij, dyij, dzij, gx, gy, gz);
    }
  }
  DSPH_ALWAYS_INLINE void end(int i) { drho[i] += drho_i; }
};
}    // namespace

// the half-step velocity belongs to the half-step positions x - dt/2 v:
// gradients taken there keep a rigid rotation free of strain rate
template <int SHAPE, int DIM_2, int LIST, int GRAD> void ComputeDSPHRates::run()
{
  constexpr int DIM = DIM_2 + 2;
  RatePass<DSPH::ShapeOf<SHAPE>, DIM, GRAD> pass{
      DSPH::Kernel<DSPH::ShapeOf<SHAPE>>(DIM, model->h), state.tensor(V_EVAL), vgrad, vmoment,
      state.scalar(DRHO), pmass, pvol, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, nullptr};
  const DSPH::NeighView nl{list->inum, list->ilist, list->numneigh, list->firstneigh, NEIGHMASK};
  const double cut = model->cutoff();
  DSPH::visit_pairs<DIM, LIST>(nl, pmat, xhalf, cut * cut, atom->nlocal, pass);
}

/* ----------------------------------------------------------------------
   per owned particle: the adjoint gradient divided by the particle's own
   density; the corrected one right-multiplied by B^-1, exact for any
   linear velocity field also where the kernel is cut (Randles & Libersky
   1996; Bonet & Lok 1999); a particle with too few neighbours to invert B
   keeps the plain gradient
------------------------------------------------------------------------- */

void ComputeDSPHRates::finish_gradient()
{
  double *drho = state.scalar(DRHO), *rho = state.scalar(RHO);
  const bool adjoint = model->vgrad == DSPH::VelocityGradient::Adjoint;
  const bool moment = model->needs_moment();
  const bool form = model->formulation_corrected;
  if (!adjoint && !moment) return;
  const int dim = domain->dimension;
  // formulation corrected: a stricter threshold (see dsph_correction.h)
  const double det_min = form ? DSPH::moment_det_min_formulation(dim) : DSPH::kMomentDetMin;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (pmat[i] < 0) continue;
    if (adjoint) {
      const double inv_rho = 1.0 / rho[i];
      for (int k = 0; k < 9; ++k) vgrad[i][k] *= inv_rho;
    }
    if (moment) {
      double inv[9];
      if (DSPH::moment_inverse(vmoment[i], dim, inv, det_min)) DSPH::right_multiply(vgrad[i], inv);
      // formulation corrected: the density rate of the corrected gradient,
      // so that the pressure work is the adjoint of the pressure force
      if (form) drho[i] = -rho[i] * (vgrad[i][0] + vgrad[i][4] + vgrad[i][8]);
    }
  }
}

/* ---------------------------------------------------------------------- */

int ComputeDSPHRates::pack_forward_comm(int n, int *list, double *buf, int pbc_flag, int *pbc)
{
  double *rho = state.scalar(RHO);
  double **ve = state.tensor(V_EVAL);
  const GhostVelocity velocity(domain, atom->mask, pbc_flag, pbc);
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    m += velocity.pack(ve[j], j, buf + m);
    if (send_rho) buf[m++] = rho[j];
  }
  return m;
}

void ComputeDSPHRates::unpack_forward_comm(int n, int first, double *buf)
{
  double *rho = state.scalar(RHO);
  double **ve = state.tensor(V_EVAL);
  const bool d3 = domain->dimension == 3;
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    ve[i][0] = buf[m++];
    ve[i][1] = buf[m++];
    ve[i][2] = d3 ? buf[m++] : 0.0;
    if (send_rho) rho[i] = buf[m++];
  }
}

int ComputeDSPHRates::pack_reverse_comm(int n, int first, double *buf)
{
  double *drho = state.scalar(DRHO);
  const bool d3 = domain->dimension == 3;
  const bool moment = model->needs_moment();
  const int nc = d3 ? 9 : 4;
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    buf[m++] = drho[i];
    for (int k = 0; k < nc; ++k) buf[m++] = vgrad[i][d3 ? k : kInPlane[k]];
    if (moment)
      for (int k = 0; k < nc; ++k) buf[m++] = vmoment[i][d3 ? k : kInPlane[k]];
  }
  return m;
}

void ComputeDSPHRates::unpack_reverse_comm(int n, int *list, double *buf)
{
  double *drho = state.scalar(DRHO);
  const bool d3 = domain->dimension == 3;
  const bool moment = model->needs_moment();
  const int nc = d3 ? 9 : 4;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    drho[j] += buf[m++];
    for (int c = 0; c < nc; ++c) vgrad[j][d3 ? c : kInPlane[c]] += buf[m++];
    if (moment)
      for (int c = 0; c < nc; ++c) vmoment[j][d3 ? c : kInPlane[c]] += buf[m++];
  }
}

double ComputeDSPHRates::memory_usage()
{
  // xhalf (3), vgrad (9), vmoment (9, corrected gradient only), pmass,
  // pvol; pmat
  return (double) nmax * ((14 + (vmoment ? 9 : 0)) * sizeof(double) + sizeof(int));
}
