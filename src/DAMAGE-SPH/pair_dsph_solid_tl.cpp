// DAMAGE-SPH: pair_style dsph/solid formulation total -- the
// total-Lagrangian forces (dsph_total_lagrangian.h has the physics).
//
// The pairs are those of the reference support, |X_a - X_b| < 2h, taken
// from the ordinary neighbour list of the current configuration (cutoff 2h
// plus the neighbor skin). Each particle counts its reference pairs at the
// first force evaluation (dsph_nref of the state); a pair stretched beyond
// the list's reach afterwards would silently lose its force, so then the
// run stops with an error that asks for a larger skin.
//
// Per force evaluation:
//   1. ghosts get the reference position (as the offset X0 - x of the
//      unwrapped position, which neither periodic images nor remapping
//      change) and V0
//   2. pass 1: M and G of every particle (reverse comm with newton on)
//   3. per owned particle: F = G M^-1, P of St Venant-Kirchhoff, A = P M^-T,
//      and rho = rho0 / J, S = dev(sigma) written to the state (the
//      integrator's sanity check and the diagnostics read them); A and F
//      to the ghosts
//   4. pass 2: f_a = sum_b V0_a V0_b (A_a + A_b) grad_a W_ab and the
//      hourglass penalty

#include "pair_dsph_solid.h"

#include "atom.h"
#include "comm.h"
#include "domain.h"
#include "dsph_compat.h"
#include "dsph_correction.h"
#include "dsph_total_lagrangian.h"
#include "error.h"
#include "fix_dsph_state.h"
#include "force.h"
#include "neigh_list.h"
#include "neighbor.h"
#include "update.h"

#include <cmath>

using namespace LAMMPS_NS;
using namespace DSPHState;

namespace {
// a lattice pair exactly at the support radius 2h (W = 0 there) must be in
// or out of the reference support for good, whatever the rounding of the
// reference positions: the support is taken a hair smaller
constexpr double kSupportShrink = 1.0 - 1.0e-9;
// in 2D only the in-plane (xx xy yx yy) block of the 3x3 tensors is sent
const int kPlane[4] = {0, 1, 3, 4};

struct TLMomentRun {
  PairDSPHSolid &pair;
  template <int SHAPE, int DIM_2, int LIST> void run() { pair.tl_moment_pass<SHAPE, DIM_2, LIST>(); }
};
struct TLForceRun {
  PairDSPHSolid &pair;
  template <int SHAPE, int DIM_2, int LIST, int HG> void run()
  {
    pair.tl_force_pass<SHAPE, DIM_2, LIST, HG>();
  }
};
}    // namespace

/* ----------------------------------------------------------------------
   pass 1: M_a = sum_b V0_b (X_b - X_a) (x) grad_a W_ab and
   G_a = sum_b V0_b (x_b - x_a) (x) grad_a W_ab over the reference pairs
------------------------------------------------------------------------- */

template <class Shape, int DIM> struct PairDSPHSolid::TLMomentPass {
  const DSPH::Kernel<Shape> kernel;
  double **x;
  DSPH::Rows<9> m, g;
  double *found;
  const double *vol0;
  double xi = 0.0, yi = 0.0, zi = 0.0, v0i = 0.0;

  TLMomentPass(double h, PairDSPHSolid &p) :
      kernel(DIM, h), x(p.atom->x), m(p.tl_m), g(p.tl_g), found(p.tl_found),
      vol0(p.state.scalar(VOL0))
  {
  }

  DSPH_ALWAYS_INLINE void begin(int i)
  {
    xi = x[i][0];
    yi = x[i][1];
    zi = (DIM == 3) ? x[i][2] : 0.0;
    v0i = vol0[i];
  }
  // (dX, dY, dZ) = X_i - X_j, R = |X_i - X_j| < 2h
  DSPH_ALWAYS_INLINE void pair(int i, int j, double dX, double dY, double dZ, double, double R,
                               bool jown)
  {
    const double dwr = kernel.dwdr(R) / R;
    const double gx = dwr * dX, gy = dwr * dY, gz = dwr * dZ;    // grad_i W_ij (reference)
    const double ux = x[j][0] - xi, uy = x[j][1] - yi, uz = (DIM == 3) ? x[j][2] - zi : 0.0;
    DSPH::add_outer<DIM>(m[i], vol0[j], -dX, -dY, -dZ, gx, gy, gz);
    DSPH::add_outer<DIM>(g[i], vol0[j], ux, uy, uz, gx, gy, gz);
    found[i] += 1.0;
    if (jown) {
      // grad_j W_ji = -grad_i W_ij and X_i - X_j = -(X_j - X_i): the same products
      DSPH::add_outer<DIM>(m[j], v0i, -dX, -dY, -dZ, gx, gy, gz);
      DSPH::add_outer<DIM>(g[j], v0i, ux, uy, uz, gx, gy, gz);
      found[j] += 1.0;
    }
  }
  DSPH_ALWAYS_INLINE void end(int) {}
};

template <int SHAPE, int DIM_2, int LIST> void PairDSPHSolid::tl_moment_pass()
{
  constexpr int DIM = DIM_2 + 2;
  TLMomentPass<DSPH::ShapeOf<SHAPE>, DIM> pass(model.h, *this);
  // the pairs are visited at their reference positions (art: the work array
  // of the reference positions in the current periodic frame)
  DSPH::visit_pairs<DIM, LIST>(neigh_view(), pmat, art, tl_cutsq(), atom->nlocal,
                               pass);
}

/* ----------------------------------------------------------------------
   pass 2: f_a = sum_b V0_a V0_b (A_a + A_b) . grad_a W_ab with A = P M^-T,
   and the hourglass penalty f_a = k_ab e_ab (dsph_total_lagrangian.h)
------------------------------------------------------------------------- */

template <class Shape, int DIM, int HG> struct PairDSPHSolid::TLForcePass {
  PairDSPHSolid &p;
  const DSPH::Kernel<Shape> kernel;
  double **x, **f;
  DSPH::Rows<9> A, F;
  DSPH::Rows<6> X;    // the reference positions (columns 0-2)
  const double *vol0, *young;
  const int *pmat;
  const double alpha;
  const bool tally, eglobal, eatom, full, newton;
  const int nlocal;
  double ehg = 0.0;    // hourglass pseudo-energy of this rank
  double xi = 0.0, yi = 0.0, zi = 0.0, v0i = 0.0, fxi = 0.0, fyi = 0.0, fzi = 0.0;
  const double *ai = nullptr, *Fi = nullptr;

  TLForcePass(PairDSPHSolid &pair, int list, const double *young_of_material) :
      p(pair), kernel(DIM, pair.model.h), x(pair.atom->x), f(pair.atom->f), A(pair.amat),
      F(pair.tl_m), X(pair.art), vol0(pair.state.scalar(VOL0)), young(young_of_material),
      pmat(pair.pmat), alpha(pair.hourglass), tally(pair.vflag_either != 0),
      eglobal(pair.eflag_global != 0), eatom(pair.eflag_atom != 0),
      full(list == DSPH::FULL_LIST), newton(list == DSPH::HALF_NEWTON_ON),
      nlocal(pair.atom->nlocal)
  {
  }

  DSPH_ALWAYS_INLINE void begin(int i)
  {
    xi = x[i][0];
    yi = x[i][1];
    zi = (DIM == 3) ? x[i][2] : 0.0;
    v0i = vol0[i];
    ai = A[i];
    Fi = F[i];
    fxi = fyi = fzi = 0.0;
  }
  DSPH_ALWAYS_INLINE void end(int i)
  {
    f[i][0] += fxi;
    f[i][1] += fyi;
    if (DIM == 3) f[i][2] += fzi;
  }

  DSPH_ALWAYS_INLINE void pair(int i, int j, double dX, double dY, double dZ, double R2, double R,
                               bool jown)
  {
    double w = 0.0, dwdr;
    if (HG)
      kernel.w_and_dwdr(R, w, dwdr);
    else
      dwdr = kernel.dwdr(R);
    const double dwr = dwdr / R;
    const double gx = dwr * dX, gy = dwr * dY, gz = dwr * dZ;
    const double vv = v0i * vol0[j];
    const double *aj = A[j];
    double fx, fy, fz = 0.0;
    if (DIM == 3) {
      fx = vv * ((ai[0] + aj[0]) * gx + (ai[1] + aj[1]) * gy + (ai[2] + aj[2]) * gz);
      fy = vv * ((ai[3] + aj[3]) * gx + (ai[4] + aj[4]) * gy + (ai[5] + aj[5]) * gz);
      fz = vv * ((ai[6] + aj[6]) * gx + (ai[7] + aj[7]) * gy + (ai[8] + aj[8]) * gz);
    } else {
      fx = vv * ((ai[0] + aj[0]) * gx + (ai[1] + aj[1]) * gy);
      fy = vv * ((ai[3] + aj[3]) * gx + (ai[4] + aj[4]) * gy);
    }
    const double ux = x[j][0] - xi, uy = x[j][1] - yi, uz = (DIM == 3) ? x[j][2] - zi : 0.0;
    if (HG) {
      const double du[3] = {ux, uy, uz}, dXji[3] = {-dX, -dY, -dZ};
      double e[3];
      DSPH::TL::hourglass_error(Fi, F[j], du, dXji, e);
      if (DIM == 2) e[2] = 0.0;
      const double k = DSPH::TL::hourglass_stiffness(
          alpha, 0.5 * (young[pmat[i]] + young[pmat[j]]), v0i, vol0[j], w, R2);
      fx += k * e[0];
      fy += k * e[1];
      if (DIM == 3) fz += k * e[2];
      const double en = 0.5 * k * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
      if (eglobal) ehg += (full ? 0.5 : (newton || j < nlocal) ? 1.0 : 0.5) * en;
      if (eatom) {
        p.eatom[i] += 0.5 * en;
        if (jown) p.eatom[j] += 0.5 * en;
      }
    }
    fxi += fx;
    fyi += fy;
    if (DIM == 3) fzi += fz;
    if (jown) {
      f[j][0] -= fx;
      f[j][1] -= fy;
      if (DIM == 3) f[j][2] -= fz;
    }
    if (tally) {
      if (full)
        p.ev_tally_xyz_full(i, 0.0, 0.0, fx, fy, fz, -ux, -uy, -uz);
      else
        p.ev_tally_xyz(i, j, nlocal, newton, 0.0, 0.0, fx, fy, fz, -ux, -uy, -uz);
    }
  }
};

template <int SHAPE, int DIM_2, int LIST, int HG> void PairDSPHSolid::tl_force_pass()
{
  constexpr int DIM = DIM_2 + 2;
  std::vector<double> young;
  for (auto &m : model.materials) young.push_back(9.0 * m.K * m.G / (3.0 * m.K + m.G));
  TLForcePass<DSPH::ShapeOf<SHAPE>, DIM, HG> pass(*this, LIST, young.data());
  DSPH::visit_pairs<DIM, LIST>(neigh_view(), pmat, art, tl_cutsq(), atom->nlocal,
                               pass);
  if (eflag_global) eng_vdwl += pass.ehg;
}

/* ---------------------------------------------------------------------- */

double PairDSPHSolid::tl_cutsq() const
{
  const double r = kSupportShrink * cut_global;
  return r * r;
}

void PairDSPHSolid::tl_forces()
{
  const int nlocal = atom->nlocal, nall = nlocal + atom->nghost;
  double **xref = state.tensor(X0);
  int *type = atom->type;
  // the reference position as an offset from the unwrapped position
  // (stored in art, which formulation total does not otherwise use)
  for (int i = 0; i < nlocal; ++i) {
    double xu[3];
    domain->unmap(atom->x[i], atom->image[i], xu);
    for (int k = 0; k < 3; ++k) art[i][k] = xref[i][k] - xu[k];
  }
  comm_stage = TL_COMM_REF;
  DSPHCompat::forward_comm(comm, this);
  for (int i = 0; i < nall; ++i) {
    pmat[i] = map[type[i]];
    for (int k = 0; k < 3; ++k) art[i][k] += atom->x[i][k];
    for (int k = 0; k < 9; ++k) tl_m[i][k] = tl_g[i][k] = 0.0;
    tl_found[i] = 0.0;
  }
  const int kernel = (int) model.kernel, dim_2 = domain->dimension - 2, listkind = list_kind();
  TLMomentRun moment{*this};
  DSPH::dispatch(moment, DSPH::Choice<2>(kernel), DSPH::Choice<2>(dim_2), DSPH::Choice<3>(listkind));
  if (listkind == DSPH::HALF_NEWTON_ON) {
    reverse_stage = TL_REVERSE;
    DSPHCompat::reverse_comm(comm, this);
  }
  tl_check_pairs();
  tl_stresses();
  comm_stage = TL_COMM_STATE;
  DSPHCompat::forward_comm(comm, this);
  TLForceRun forces{*this};
  DSPH::dispatch(forces, DSPH::Choice<2>(kernel), DSPH::Choice<2>(dim_2), DSPH::Choice<3>(listkind),
                 DSPH::Choice<2>(hourglass > 0.0 ? 1 : 0));
  store->state_sent_step = -1;    // rho and S of the ghosts are not those of the state
  store->veval_sent = false;
}

// every reference pair counted at the first evaluation must still be in
// the neighbour list
void PairDSPHSolid::tl_check_pairs()
{
  double *nref = state.scalar(NREF);
  tagint first = 0;
  bigint missing = 0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (pmat[i] < 0) continue;
    if (nref[i] <= 0.0) {
      nref[i] = tl_found[i];
    } else if (tl_found[i] < nref[i]) {
      if (!missing || atom->tag[i] < first) first = atom->tag[i];
      ++missing;
    }
  }
  bigint all = 0;
  MPI_Allreduce(&missing, &all, 1, MPI_LMP_BIGINT, MPI_SUM, world);
  if (all == 0) return;
  tagint tag = 0, mine = missing ? first : MAXTAGINT;
  MPI_Allreduce(&mine, &tag, 1, MPI_LMP_TAGINT, MPI_MIN, world);
  error->all(FLERR,
             "Pair style dsph/solid: formulation total: at step {} {} particles (first: atom {}) "
             "miss reference neighbours (pairs closer than 2h = {:.6g} in the reference "
             "configuration) in the neighbour list: a pair stretched beyond the cutoff plus the "
             "neighbor skin {:.6g}. Use a larger skin (neighbor command)",
             update->ntimestep, all, tag, cut_global, neighbor->skin);
}

// F, the stress and the pair factor A = P M^-T of each owned particle;
// rho = rho0 / J and S = dev(sigma) into the state
void PairDSPHSolid::tl_stresses()
{
  const int dim = domain->dimension;
  double *rho = state.scalar(RHO), *vol0 = state.scalar(VOL0);
  double **S = state.tensor(STRESS);
  nsingular = 0;
  double epot = 0.0;
  for (int i = 0; i < atom->nlocal; ++i) {
    if (pmat[i] < 0) continue;
    const DSPH::Material &mat = model.materials[pmat[i]];
    double M[9], C[9], Minv[9], F[9], P[9];
    for (int k = 0; k < 9; ++k) M[k] = tl_m[i][k];
    if (DSPH::moment_correction(M, dim, C, DSPH::moment_det_min_formulation(dim))) {
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) Minv[3 * a + b] = C[3 * b + a];
    } else {
      ++nsingular;
      for (int k = 0; k < 9; ++k) Minv[k] = C[k];    // the identity
    }
    DSPH::TL::deformation_gradient(tl_g[i], Minv, dim, F);
    const double lambda = DSPH::TL::lame_lambda(mat.K, mat.G);
    DSPH::TL::svk_pk1(F, lambda, mat.G, P);
    DSPH::TL::pk1_times_correction(P, C, amat[i]);
    for (int k = 0; k < 9; ++k) tl_m[i][k] = F[k];
    double sig[6] = {0, 0, 0, 0, 0, 0};
    const double J = DSPH::TL::cauchy_of_pk1(P, F, sig);
    // an inverted particle (J <= 0) leaves the density band: the
    // integrator's sanity check stops the run there
    rho[i] = (J > 0.0) ? mat.rho0 / J : -mat.rho0;
    const double p = (sig[0] + sig[1] + sig[2]) / 3.0;
    for (int k = 0; k < 6; ++k) S[i][k] = sig[k] - (k < 3 ? p : 0.0);
    if (eflag_either) {
      const double e = vol0[i] * DSPH::TL::svk_energy_density(F, lambda, mat.G);
      epot += e;
      if (eflag_atom) eatom[i] += e;
    }
  }
  if (eflag_global) eng_vdwl += epot;
}

/* ---------------------------------------------------------------------- */

int PairDSPHSolid::tl_pack_forward(int n, int *list, double *buf, int, int *)
{
  const bool d3 = domain->dimension == 3;
  double *vol0 = state.scalar(VOL0);
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    if (comm_stage == TL_COMM_REF) {
      // the offset X0 - x is the same for every periodic image
      buf[m++] = art[j][0];
      buf[m++] = art[j][1];
      if (d3) buf[m++] = art[j][2];
      buf[m++] = vol0[j];
    } else {
      for (int c = 0; c < (d3 ? 9 : 4); ++c) buf[m++] = amat[j][d3 ? c : kPlane[c]];
      for (int c = 0; c < (d3 ? 9 : 4); ++c) buf[m++] = tl_m[j][d3 ? c : kPlane[c]];
    }
  }
  return m;
}

void PairDSPHSolid::tl_unpack_forward(int n, int first, double *buf)
{
  const bool d3 = domain->dimension == 3;
  double *vol0 = state.scalar(VOL0);
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    if (comm_stage == TL_COMM_REF) {
      art[i][0] = buf[m++];
      art[i][1] = buf[m++];
      art[i][2] = d3 ? buf[m++] : 0.0;
      vol0[i] = buf[m++];
    } else {
      if (!d3)
        for (int c = 0; c < 9; ++c) amat[i][c] = tl_m[i][c] = 0.0;
      for (int c = 0; c < (d3 ? 9 : 4); ++c) amat[i][d3 ? c : kPlane[c]] = buf[m++];
      for (int c = 0; c < (d3 ? 9 : 4); ++c) tl_m[i][d3 ? c : kPlane[c]] = buf[m++];
      if (!d3) tl_m[i][8] = 1.0;
    }
  }
}

int PairDSPHSolid::tl_pack_reverse(int n, int first, double *buf)
{
  const bool d3 = domain->dimension == 3;
  int m = 0;
  for (int i = first; i < first + n; ++i) {
    for (int c = 0; c < (d3 ? 9 : 4); ++c) buf[m++] = tl_m[i][d3 ? c : kPlane[c]];
    for (int c = 0; c < (d3 ? 9 : 4); ++c) buf[m++] = tl_g[i][d3 ? c : kPlane[c]];
    buf[m++] = tl_found[i];
  }
  return m;
}

void PairDSPHSolid::tl_unpack_reverse(int n, int *list, double *buf)
{
  const bool d3 = domain->dimension == 3;
  int m = 0;
  for (int k = 0; k < n; ++k) {
    const int j = list[k];
    for (int c = 0; c < (d3 ? 9 : 4); ++c) tl_m[j][d3 ? c : kPlane[c]] += buf[m++];
    for (int c = 0; c < (d3 ? 9 : 4); ++c) tl_g[j][d3 ? c : kPlane[c]] += buf[m++];
    tl_found[j] += buf[m++];
  }
}
