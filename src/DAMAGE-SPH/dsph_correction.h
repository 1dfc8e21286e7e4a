// Kernel-gradient correction (LAMMPS-free): the kernel moment
//   B_i = sum_j V_j (x_j - x_i) (x) grad_i W_ij,
// its inverse, and the per-particle stress factor of the variationally
// consistent ("corrected") SPH formulation (Bonet & Lok 1999).
//
// With the corrected gradient g~_ij = B_i^-T grad_i W_ij the velocity gradient
//   L~_i = sum_j V_j (v_j - v_i) (x) g~_ij = L_i B_i^-1
// is exact for every linear velocity field. The internal power
//   P = sum_i V_i sigma_i : L~_i
// then fixes the forces by sum_k F_k . v_k = -P for every velocity field:
//   F_i = sum_j V_i V_j (sigma_i B_i^-T + sigma_j B_j^-T) . grad_i W_ij,
// antisymmetric in i, j whatever each particle's B (so a particle that keeps
// the plain gradient, B^-T = I, can sit next to corrected ones).
#ifndef DSPH_CORRECTION_H
#define DSPH_CORRECTION_H

#include <cmath>

namespace DSPH {

// |det B| at or below this: too few neighbours, the particle keeps the plain
// kernel gradient (B^-1 = I)
constexpr double kMomentDetMin = 1.0e-3;
// The same for the corrected formulation, where B^-T also scales the forces:
// |det B| <= 0.1^dim, i.e. (det B)^(1/dim), the geometric mean of B's
// eigenvalues, at most 0.1. With 1e-3 in 2D a particle pulled out of a
// surface of the colliding rings (entries of B^-1 up to 1e3) blew them up.
// On a square (cubic) lattice with the cubic spline, h = dx ... 2 dx, det B
// is 0.33-0.43 at a straight surface and 0.09-0.17 at a corner in 2D, and
// 0.23-0.38 (face), 0.04-0.13 (edge), 0.0074-0.044 (corner) in 3D: every
// particle of an intact body is corrected.
inline double moment_det_min_formulation(int dim) { return dim == 3 ? 1.0e-3 : 1.0e-2; }

// Inverse of the row-major 3x3 kernel moment B. In 2D (dim == 2) B[8] is set
// to 1 first (there is no z spread). Returns false, and leaves inv alone, when
// |det B| <= det_min.
inline bool moment_inverse(double B[9], int dim, double inv[9], double det_min = kMomentDetMin)
{
  if (dim == 2) B[8] = 1.0;
  const double det = B[0] * (B[4] * B[8] - B[5] * B[7]) - B[1] * (B[3] * B[8] - B[5] * B[6]) +
      B[2] * (B[3] * B[7] - B[4] * B[6]);
  if (!(std::fabs(det) > det_min)) return false;
  const double id = 1.0 / det;
  inv[0] = (B[4] * B[8] - B[5] * B[7]) * id;
  inv[1] = (B[2] * B[7] - B[1] * B[8]) * id;
  inv[2] = (B[1] * B[5] - B[2] * B[4]) * id;
  inv[3] = (B[5] * B[6] - B[3] * B[8]) * id;
  inv[4] = (B[0] * B[8] - B[2] * B[6]) * id;
  inv[5] = (B[2] * B[3] - B[0] * B[5]) * id;
  inv[6] = (B[3] * B[7] - B[4] * B[6]) * id;
  inv[7] = (B[1] * B[6] - B[0] * B[7]) * id;
  inv[8] = (B[0] * B[4] - B[1] * B[3]) * id;
  return true;
}

// L <- L B^-1 (row major 3x3)
inline void right_multiply(double L[9], const double inv[9])
{
  double out[9];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      out[3 * a + b] = L[3 * a] * inv[b] + L[3 * a + 1] * inv[3 + b] + L[3 * a + 2] * inv[6 + b];
  for (int k = 0; k < 9; ++k) L[k] = out[k];
}

// The correction factor C = B^-T of one particle (row major), the identity
// where B cannot be inverted. Returns whether B was inverted.
inline bool moment_correction(double B[9], int dim, double C[9], double det_min = kMomentDetMin)
{
  double inv[9];
  if (!moment_inverse(B, dim, inv, det_min)) {
    for (int k = 0; k < 9; ++k) C[k] = (k % 4 == 0) ? 1.0 : 0.0;
    return false;
  }
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) C[3 * a + b] = inv[3 * b + a];
  return true;
}

// A = c sigma C, row major 3x3, sigma symmetric in Voigt order
// (xx yy zz xy xz yz): the particle's factor of the corrected pair force,
// F_ij = V_j A_i g + V_i A_j g with c = V_i (or A = sigma C and V_i V_j per
// pair).
inline void stress_times_correction(const double sig[6], const double C[9], double c, double A[9])
{
  const double s[9] = {sig[0], sig[3], sig[4], sig[3], sig[1], sig[5], sig[4], sig[5], sig[2]};
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      A[3 * a + b] = c * (s[3 * a] * C[b] + s[3 * a + 1] * C[3 + b] + s[3 * a + 2] * C[6 + b]);
}

}    // namespace DSPH

#endif
