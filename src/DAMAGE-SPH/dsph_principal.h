// Principal stresses of a symmetric tensor double[6] (xx, yy, zz, xy, xz, yz).
// Cyclic Jacobi rotations: accurate to rounding for any spectrum (also
// degenerate ones), no allocation, bounded work. Plane-strain tensors
// (xz = yz = 0, every particle of a 2D run) take a closed-form 2x2 path.
// principal_stress_direct is a closed form for 3x3 (below), several times
// cheaper than the sweeps, to the same accuracy; principal_stress and
// max_principal use it for 3D tensors, the sweeps stay as the reference.
#ifndef DSPH_PRINCIPAL_H
#define DSPH_PRINCIPAL_H

#include "dsph_elastic.h"

#include <Eigen/Eigenvalues>

#include <cmath>

namespace DSPH {

namespace detail {
// Orders eigenpairs by descending eigenvalue; v holds eigenvectors as columns.
inline void sort_eigen_descending(const double lam[3], const double v[3][3], double eval[3],
                                  double evec[3][3])
{
  int idx[3] = {0, 1, 2};
  for (int i = 0; i < 2; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (lam[idx[j]] > lam[idx[i]]) {
        const int t = idx[i];
        idx[i] = idx[j];
        idx[j] = t;
      }
  for (int k = 0; k < 3; ++k) {
    eval[k] = lam[idx[k]];
    for (int d = 0; d < 3; ++d) evec[k][d] = v[d][idx[k]];
  }
}
}    // namespace detail

// In-plane 2x2 block [[xx, xy], [xy, yy]]: eigenvalues m +- r and the
// eigenvector angle from atan2, so it never divides by a small gap.
inline void principal_2x2(double xx, double yy, double xy, double &l1, double &l2, double &c,
                          double &s)
{
  const double m = 0.5 * (xx + yy), d = 0.5 * (xx - yy);
  const double r = std::hypot(d, xy);
  l1 = m + r;    // >= l2
  l2 = m - r;
  const double th = 0.5 * std::atan2(xy, d);
  c = std::cos(th);
  s = std::sin(th);    // e1 = (c, s), e2 = (-s, c)
}

inline void principal_stress_plane(const double s[6], double eval[3], double evec[3][3])
{
  double l1, l2, c, sn;
  principal_2x2(s[Sym::XX], s[Sym::YY], s[Sym::XY], l1, l2, c, sn);
  const double lam[3] = {l1, l2, s[Sym::ZZ]};
  const double v[3][3] = {{c, -sn, 0.0}, {sn, c, 0.0}, {0.0, 0.0, 1.0}};
  detail::sort_eigen_descending(lam, v, eval, evec);
}

inline void principal_stress_jacobi(const double s[6], double eval[3], double evec[3][3])
{
  double a[3][3], v[3][3] = {{1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  sym_to_matrix(s, a);
  double norm2 = 0.0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) norm2 += a[i][j] * a[i][j];
  // off-diagonals below this are dropped: their effect is under rounding of |s|
  const double tol = 1e-18 * std::sqrt(norm2);
  static const int P[3] = {0, 0, 1}, Q[3] = {1, 2, 2};
  for (int sweep = 0; sweep < 50; ++sweep) {
    bool rotated = false;
    for (int k = 0; k < 3; ++k) {
      const int p = P[k], q = Q[k];
      const double apq = a[p][q];
      if (std::fabs(apq) <= tol) {
        a[p][q] = a[q][p] = 0.0;
        continue;
      }
      rotated = true;
      // rotation angle that zeroes a[p][q] (smaller root: stable, |angle| <= pi/4)
      const double theta = (a[q][q] - a[p][p]) / (2.0 * apq);
      const double t = std::fabs(theta) > 1e150
          ? 0.5 / theta
          : (theta >= 0 ? 1.0 : -1.0) / (std::fabs(theta) + std::sqrt(theta * theta + 1.0));
      const double c = 1.0 / std::sqrt(t * t + 1.0), sn = t * c;
      for (int i = 0; i < 3; ++i) {    // A <- A J
        const double aip = a[i][p], aiq = a[i][q];
        a[i][p] = c * aip - sn * aiq;
        a[i][q] = sn * aip + c * aiq;
      }
      for (int i = 0; i < 3; ++i) {    // A <- J^T A
        const double api = a[p][i], aqi = a[q][i];
        a[p][i] = c * api - sn * aqi;
        a[q][i] = sn * api + c * aqi;
      }
      a[p][q] = a[q][p] = 0.0;
      for (int i = 0; i < 3; ++i) {    // V <- V J
        const double vip = v[i][p], viq = v[i][q];
        v[i][p] = c * vip - sn * viq;
        v[i][q] = sn * vip + c * viq;
      }
    }
    if (!rotated) break;
  }
  const double lam[3] = {a[0][0], a[1][1], a[2][2]};
  detail::sort_eigen_descending(lam, v, eval, evec);
}

// Closed form for 3x3, the same result as principal_stress_jacobi to
// rounding of |s| (eigenvectors of a repeated eigenvalue: any orthonormal
// basis of its space), at a fraction of the cost. The trigonometric roots
// (Eigen's computeDirect) lose accuracy where two eigenvalues nearly
// coincide (errors up to ~1e-8 |s|), so only the eigenvalue farthest from
// the other two is taken from them: its eigenvector is the kernel of
// s - l I (largest cross product of two rows, well conditioned), and the
// other two eigenpairs come from the 2x2 block of s in the plane normal to
// it, solved in closed form.
inline void principal_values_direct(const double s[6], double l_ascending[3])
{
  Eigen::Matrix3d a;
  a << s[Sym::XX], s[Sym::XY], s[Sym::XZ],
       s[Sym::XY], s[Sym::YY], s[Sym::YZ],
       s[Sym::XZ], s[Sym::YZ], s[Sym::ZZ];
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> es;
  es.computeDirect(a, Eigen::EigenvaluesOnly);
  for (int k = 0; k < 3; ++k) l_ascending[k] = es.eigenvalues()(k);
}

// l: the eigenvalues of principal_values_direct(s), if the caller has them
inline void principal_stress_direct(const double s[6], const double l[3], double eval[3],
                                    double evec[3][3])
{
  const double lk = (l[2] - l[1] > l[1] - l[0]) ? l[2] : l[0];
  double a[3][3];
  sym_to_matrix(s, a);
  const double m[3][3] = {{a[0][0] - lk, a[0][1], a[0][2]},
                          {a[1][0], a[1][1] - lk, a[1][2]},
                          {a[2][0], a[2][1], a[2][2] - lk}};
  // e1: the largest of the three row cross products of s - lk I
  double e1[3] = {1.0, 0.0, 0.0}, best = 0.0;
  static const int P[3] = {0, 0, 1}, Q[3] = {1, 2, 2};
  for (int c = 0; c < 3; ++c) {
    const double *r = m[P[c]], *t = m[Q[c]];
    const double x[3] = {r[1] * t[2] - r[2] * t[1], r[2] * t[0] - r[0] * t[2],
                         r[0] * t[1] - r[1] * t[0]};
    const double n2 = x[0] * x[0] + x[1] * x[1] + x[2] * x[2];
    if (n2 > best) {
      best = n2;
      for (int d = 0; d < 3; ++d) e1[d] = x[d];
    }
  }
  if (best > 0.0) {    // else s = lk I: any basis
    const double inv = 1.0 / std::sqrt(best);
    for (double &x : e1) x *= inv;
  }
  // u, w: orthonormal basis of the plane normal to e1
  double u[3];
  if (std::fabs(e1[0]) > std::fabs(e1[2])) {
    const double inv = 1.0 / std::sqrt(e1[0] * e1[0] + e1[1] * e1[1]);
    u[0] = -e1[1] * inv; u[1] = e1[0] * inv; u[2] = 0.0;
  } else {
    const double inv = 1.0 / std::sqrt(e1[1] * e1[1] + e1[2] * e1[2]);
    u[0] = 0.0; u[1] = -e1[2] * inv; u[2] = e1[1] * inv;
  }
  const double w[3] = {e1[1] * u[2] - e1[2] * u[1], e1[2] * u[0] - e1[0] * u[2],
                       e1[0] * u[1] - e1[1] * u[0]};
  double au[3], aw[3], ae[3];
  for (int i = 0; i < 3; ++i) {
    au[i] = a[i][0] * u[0] + a[i][1] * u[1] + a[i][2] * u[2];
    aw[i] = a[i][0] * w[0] + a[i][1] * w[1] + a[i][2] * w[2];
    ae[i] = a[i][0] * e1[0] + a[i][1] * e1[1] + a[i][2] * e1[2];
  }
  const double puu = u[0] * au[0] + u[1] * au[1] + u[2] * au[2];
  const double pww = w[0] * aw[0] + w[1] * aw[1] + w[2] * aw[2];
  const double puw = u[0] * aw[0] + u[1] * aw[1] + u[2] * aw[2];
  // 2x2 [[puu, puw], [puw, pww]]: values mid +- r, the vector of mid + r from
  // the larger of its two closed forms (no division by a small gap)
  const double mid = 0.5 * (puu + pww), d = 0.5 * (puu - pww);
  const double r = std::sqrt(d * d + puw * puw);
  double c = 1.0, sn = 0.0;
  if (r > 0.0) {
    double x, y;
    if (d >= 0.0) { x = d + r; y = puw; } else { x = puw; y = r - d; }
    const double inv = 1.0 / std::sqrt(x * x + y * y);
    c = x * inv;
    sn = y * inv;
  }
  const double lam[3] = {e1[0] * ae[0] + e1[1] * ae[1] + e1[2] * ae[2], mid + r, mid - r};
  const double v[3][3] = {{e1[0], c * u[0] + sn * w[0], -sn * u[0] + c * w[0]},
                          {e1[1], c * u[1] + sn * w[1], -sn * u[1] + c * w[1]},
                          {e1[2], c * u[2] + sn * w[2], -sn * u[2] + c * w[2]}};
  detail::sort_eigen_descending(lam, v, eval, evec);
}

inline void principal_stress_direct(const double s[6], double eval[3], double evec[3][3])
{
  double l[3];
  principal_values_direct(s, l);
  principal_stress_direct(s, l, eval, evec);
}

// Eigenvalues descending; evec[k] is the unit eigenvector of eval[k].
inline void principal_stress(const double s[6], double eval[3], double evec[3][3])
{
  if (s[Sym::XZ] == 0.0 && s[Sym::YZ] == 0.0)
    principal_stress_plane(s, eval, evec);
  else
    principal_stress_direct(s, eval, evec);
}

inline double max_principal(const double s[6])
{
  if (s[Sym::XZ] == 0.0 && s[Sym::YZ] == 0.0) {
    const double m = 0.5 * (s[Sym::XX] + s[Sym::YY]);
    const double inplane = m + std::hypot(0.5 * (s[Sym::XX] - s[Sym::YY]), s[Sym::XY]);
    return inplane > s[Sym::ZZ] ? inplane : s[Sym::ZZ];
  }
  double eval[3], evec[3][3];
  principal_stress_direct(s, eval, evec);
  return eval[0];
}

// Damage acts on tension only: principal values > 0 are scaled by factor.
// Written as s + (factor - 1) sum_{l>0} l e e^T, so factor = 1 and purely
// compressive tensors come back bit-for-bit unchanged.
inline void scale_tensile_principal(const double s[6], double factor, double out[6])
{
  for (int k = 0; k < 6; ++k) out[k] = s[k];
  if (factor == 1.0) return;
  double eval[3], evec[3][3];
  principal_stress(s, eval, evec);
  for (int k = 0; k < 3; ++k) {
    if (!(eval[k] > 0.0)) continue;
    const double f = (factor - 1.0) * eval[k];
    const double *e = evec[k];
    out[Sym::XX] += f * e[0] * e[0];
    out[Sym::YY] += f * e[1] * e[1];
    out[Sym::ZZ] += f * e[2] * e[2];
    out[Sym::XY] += f * e[0] * e[1];
    out[Sym::XZ] += f * e[0] * e[2];
    out[Sym::YZ] += f * e[1] * e[2];
  }
}

}    // namespace DSPH

#endif
