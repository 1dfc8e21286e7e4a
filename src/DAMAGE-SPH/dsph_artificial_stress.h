// Artificial stress against the SPH tensile instability (Monaghan 2000;
// Gray, Monaghan & Swift 2001). Only tensile principal components get a
// repulsive correction, so compressed material is left untouched. The pair
// term is (R_a + R_b) f_ab^n with f_ab = W(r)/W(dx).
#ifndef DSPH_ARTIFICIAL_STRESS_H
#define DSPH_ARTIFICIAL_STRESS_H

#include "dsph_principal.h"

#include <cmath>

namespace DSPH {

namespace detail {
// the 3D part of artificial_stress (R zeroed by the caller), apart so that
// the 2D path stays small enough to be inlined into the per-particle loop
inline void artificial_stress_3d(const double sigma[6], double c0, double R[6])
{
  double eval[3], evec[3][3];
  if (sigma[Sym::XZ] == 0.0 && sigma[Sym::YZ] == 0.0) {
    principal_stress_plane(sigma, eval, evec);
  } else {
    // closed-form 3x3: the eigenvalues first; clearly without tension R = 0,
    // clearly all in tension R = c0 sigma (the margin covers the error of
    // the trigonometric roots near a repeated eigenvalue), else the
    // eigenvectors too
    double l[3];
    principal_values_direct(sigma, l);
    const double tol = 1e-6 * std::fmax(std::fabs(l[0]), std::fabs(l[2]));
    if (l[2] < -tol) return;
    if (l[0] > tol) {
      for (int k = 0; k < 6; ++k) R[k] = c0 * sigma[k];
      return;
    }
    principal_stress_direct(sigma, l, eval, evec);
  }
  for (int k = 0; k < 3; ++k) {
    if (!(eval[k] > 0.0)) continue;
    const double r = c0 * eval[k];
    const double *e = evec[k];
    R[Sym::XX] += r * e[0] * e[0];
    R[Sym::YY] += r * e[1] * e[1];
    R[Sym::XY] += r * e[0] * e[1];
    R[Sym::ZZ] += r * e[2] * e[2];
    R[Sym::XZ] += r * e[0] * e[2];
    R[Sym::YZ] += r * e[1] * e[2];
  }
}
}    // namespace detail

// R_ii = -eps sigma_ii / rho^2 for tensile principal sigma_ii, 0 otherwise,
// rotated back to xyz. dim == 2 uses only the in-plane block (the z
// direction has no particles to clump); dim == 1 only xx.
inline void artificial_stress(const double sigma[6], double rho, double eps, int dim, double R[6])
{
  for (int k = 0; k < 6; ++k) R[k] = 0.0;
  const double c0 = -eps / (rho * rho);
  if (dim == 1) {
    if (sigma[Sym::XX] > 0.0) R[Sym::XX] = c0 * sigma[Sym::XX];
    return;
  }
  if (dim == 2) {
    // closed form, no eigenvectors: with l1 >= l2 the in-plane principal
    // values, sum_{l>0} l e e^T is the whole in-plane tensor if l2 > 0, and
    // l1 (A - l2 I) / (l1 - l2) if only l1 > 0
    const double xx = sigma[Sym::XX], yy = sigma[Sym::YY], xy = sigma[Sym::XY];
    const double m = 0.5 * (xx + yy), d = 0.5 * (xx - yy);
    const double r = std::sqrt(d * d + xy * xy);
    const double l1 = m + r, l2 = m - r;
    if (!(l1 > 0.0)) return;
    if (l2 > 0.0) {
      R[Sym::XX] = c0 * xx;
      R[Sym::YY] = c0 * yy;
      R[Sym::XY] = c0 * xy;
      return;
    }
    const double f = c0 * l1 / (2.0 * r);
    R[Sym::XX] = f * (r + d);
    R[Sym::YY] = f * (r - d);
    R[Sym::XY] = f * xy;
    return;
  }
  detail::artificial_stress_3d(sigma, c0, R);
}

// x^n (n >= 0) by repeated squaring: called per pair, so no std::pow
inline double int_power(double x, int n)
{
  double result = 1.0;
  while (n > 0) {
    if (n & 1) result *= x;
    x *= x;
    n >>= 1;
  }
  return result;
}

// (w / w_dx)^n. Needs w_dx = W(dx) > 0, i.e. dx inside the kernel support.
inline double artificial_stress_factor(double w, double w_dx, int n)
{
  return int_power(w / w_dx, n);
}

// Shifted form: the lattice spacing a particle's density implies,
// dx (rho0/rho)^(1/dim) for a uniformly strained lattice of spacing dx.
inline double artificial_stress_mean_spacing(double dx, double rho_over_rho0, int dim)
{
  if (dim == 3) return dx / std::cbrt(rho_over_rho0);
  if (dim == 2) return dx / std::sqrt(rho_over_rho0);
  return dx / rho_over_rho0;
}

// f^n less its value at the pair's mean spacing, f_ref^n (the mean of the two
// particles' (W(d_mean)/W(dx))^n), never negative: a smoothly strained
// lattice gets almost no artificial stress (hence almost no work by it),
// a pair closer than its neighbourhood is pushed apart as by f^n itself.
inline double artificial_stress_factor_shifted(double fn, double fref_a, double fref_b)
{
  const double f = fn - 0.5 * (fref_a + fref_b);
  return f > 0.0 ? f : 0.0;
}

}    // namespace DSPH

#endif
