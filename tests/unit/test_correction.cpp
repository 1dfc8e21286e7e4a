// Kernel-gradient correction (dsph_correction.h) and the energy identity of
// the corrected formulation of pair_style dsph/solid: with
//   g~_ij = B_i^-T grad_i W_ij,  L~_i = sum_j V_j (v_j - v_i) (x) g~_ij,
//   F_i = sum_j V_i V_j (sigma_i B_i^-T + sigma_j B_j^-T) . grad_i W_ij
// the forces do exactly the negative of the internal power,
//   sum_i F_i . v_i = -sum_i V_i sigma_i : L~_i,
// for any velocities, stresses and volumes, also with particles that keep the
// plain gradient (C = I); sum F = 0 and, with B at the same positions, the
// torque vanishes.
#include "dsph_correction.h"
#include "dsph_kernel.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <vector>

using namespace DSPH;

namespace {

double urand() { return 2.0 * std::rand() / RAND_MAX - 1.0; }

void matmul(const double a[9], const double b[9], double c[9])
{
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      c[3 * i + j] = 0.0;
      for (int k = 0; k < 3; ++k) c[3 * i + j] += a[3 * i + k] * b[3 * k + j];
    }
}

TEST(Correction, InverseOfAKnownMatrix)
{
  double B[9] = {2.0, 0.5, 0.1, -0.3, 1.5, 0.2, 0.05, 0.4, 0.9};
  const double B0[9] = {2.0, 0.5, 0.1, -0.3, 1.5, 0.2, 0.05, 0.4, 0.9};
  double inv[9], prod[9];
  ASSERT_TRUE(moment_inverse(B, 3, inv));
  matmul(B0, inv, prod);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(prod[k], (k % 4 == 0) ? 1.0 : 0.0, 1e-14) << k;
}

TEST(Correction, PlaneMomentGetsUnitZz)
{
  // in 2D the moment has no z row; B[8] is set to 1 before inverting
  double B[9] = {1.1, 0.2, 0.0, 0.1, 0.9, 0.0, 0.0, 0.0, 0.0};
  double inv[9];
  ASSERT_TRUE(moment_inverse(B, 2, inv));
  EXPECT_EQ(B[8], 1.0);
  EXPECT_DOUBLE_EQ(inv[8], 1.0);
  const double det = 1.1 * 0.9 - 0.2 * 0.1;
  EXPECT_NEAR(inv[0], 0.9 / det, 1e-15);
  EXPECT_NEAR(inv[1], -0.2 / det, 1e-15);
  EXPECT_NEAR(inv[3], -0.1 / det, 1e-15);
  EXPECT_NEAR(inv[4], 1.1 / det, 1e-15);
}

TEST(Correction, SingularMomentKeepsThePlainGradient)
{
  // two particles on a line: B has rank 1
  double B[9] = {1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0};
  double C[9] = {7, 7, 7, 7, 7, 7, 7, 7, 7};
  EXPECT_FALSE(moment_correction(B, 2, C));
  for (int k = 0; k < 9; ++k) EXPECT_EQ(C[k], (k % 4 == 0) ? 1.0 : 0.0) << k;
  // just above the threshold: inverted
  double B2[9] = {1.0, 0.0, 0.0, 0.0, 2.0 * kMomentDetMin, 0.0, 0.0, 0.0, 0.0};
  EXPECT_TRUE(moment_correction(B2, 2, C));
  EXPECT_NEAR(C[4], 0.5 / kMomentDetMin, 1e-9);
}

TEST(Correction, CorrectionIsTheTransposedInverse)
{
  double B[9] = {1.2, 0.3, -0.1, 0.05, 0.8, 0.2, 0.1, -0.2, 1.1};
  double Bc[9], inv[9], C[9];
  for (int k = 0; k < 9; ++k) Bc[k] = B[k];
  ASSERT_TRUE(moment_inverse(Bc, 3, inv));
  ASSERT_TRUE(moment_correction(B, 3, C));
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) EXPECT_EQ(C[3 * a + b], inv[3 * b + a]);
  // L B^-1 with right_multiply against a direct product
  double L[9] = {0.1, -2.0, 0.3, 0.7, 0.2, -0.4, 1.0, 0.0, 0.5}, ref[9];
  matmul(L, inv, ref);
  right_multiply(L, inv);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(L[k], ref[k], 1e-15);
}

TEST(Correction, StressTimesCorrection)
{
  const double sig[6] = {1.0, 2.0, 3.0, 0.4, 0.5, 0.6};
  const double S[9] = {1.0, 0.4, 0.5, 0.4, 2.0, 0.6, 0.5, 0.6, 3.0};
  const double C[9] = {0.9, 0.1, 0.0, -0.2, 1.1, 0.3, 0.05, 0.0, 1.0};
  double A[9], ref[9];
  stress_times_correction(sig, C, 2.5, A);
  matmul(S, C, ref);
  for (int k = 0; k < 9; ++k) EXPECT_NEAR(A[k], 2.5 * ref[k], 1e-14) << k;
}

// Every particle of an intact lattice block, corners included, is above the
// threshold of the corrected formulation (cubic spline, h up to 2 dx).
double corner_det(int dim, double hfac)
{
  Kernel<CubicSpline> W(dim, hfac);
  double B[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  const int R = 5, nz = (dim == 3) ? R : 0;
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= R; ++j)
      for (int i = 0; i <= R; ++i) {
        const double d[3] = {double(i), double(j), double(k)};    // x_j - x_i, unit volumes
        const double r = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
        if (r == 0.0 || r >= 2.0 * hfac) continue;
        const double dwr = W.dwdr(r) / r;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) B[3 * a + b] += d[a] * (-dwr * d[b]);
      }
  if (dim == 2) B[8] = 1.0;
  return B[0] * (B[4] * B[8] - B[5] * B[7]) - B[1] * (B[3] * B[8] - B[5] * B[6]) +
      B[2] * (B[3] * B[7] - B[4] * B[6]);
}

// -W'(r)/r of the cubic spline (Monaghan & Lattanzio), written out here
// from its textbook form rather than taken from dsph_kernel.h
double spline_g(int dim, double h, double r)
{
  const double pi = 3.14159265358979323846;
  const double sigma = dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
  const double q = r / h;
  const double dwdq = q < 1.0 ? -3.0 * q + 2.25 * q * q : (q < 2.0 ? -0.75 * (2.0 - q) * (2.0 - q) : 0.0);
  return -sigma * dwdq / h / r;
}

TEST(Correction, LatticeCornersAreCorrected)
{
  // measured: 2D 0.173 (h = dx) ... 0.093 (2 dx); 3D 0.044 ... 0.0074
  for (double hf : {1.0, 1.25, 1.6, 2.0}) {
    EXPECT_GT(corner_det(2, hf), 5.0 * moment_det_min_formulation(2)) << hf;
    EXPECT_GT(corner_det(3, hf), 5.0 * moment_det_min_formulation(3)) << hf;
  }
  // The corner particle's moment by hand, neighbour by neighbour. 2D,
  // h = 1.25 dx (support r < 2.5 dx): (1,0), (2,0), (1,1), (2,1) and their
  // mirrors in x = y; B = [[a, b], [b, a]], det = a^2 - b^2.
  {
    const double h = 1.25, g1 = spline_g(2, h, 1.0), g2 = spline_g(2, h, 2.0),
                 g11 = spline_g(2, h, std::sqrt(2.0)), g21 = spline_g(2, h, std::sqrt(5.0));
    const double a = g1 * 1.0 + g2 * 4.0 + g11 * 1.0 + g21 * (4.0 + 1.0);
    const double b = g11 * 1.0 + g21 * 2.0 * 2.0;
    EXPECT_NEAR(corner_det(2, h), a * a - b * b, 1e-12 * a * a);
  }
  // 3D, h = dx (support r < 2 dx): (1,0,0), (1,1,0), (1,1,1) and their
  // permutations; B = a I + b (J - I) with J all ones, det = (a - b)^2 (a + 2b).
  {
    const double h = 1.0, g1 = spline_g(3, h, 1.0), g2 = spline_g(3, h, std::sqrt(2.0)),
                 g3 = spline_g(3, h, std::sqrt(3.0));
    const double a = g1 + 2.0 * g2 + g3, b = g2 + g3;
    EXPECT_NEAR(corner_det(3, h), (a - b) * (a - b) * (a + 2.0 * b), 1e-12 * a * a * a);
  }
}

// A cloud of particles around a perturbed lattice: the corrected operators
// summed as in pair_style dsph/solid, with particle 0 forced to the plain
// gradient (C = I), as a particle with a singular moment would be.
struct Cloud {
  int dim, n;
  std::vector<double> x, v, vol, sig, C;
  double h;
  Cloud(int dim_, int side) : dim(dim_), h(1.25)
  {
    std::srand(12345);
    const int nz = (dim == 3) ? side : 1;
    n = side * side * nz;
    for (int k = 0; k < nz; ++k)
      for (int j = 0; j < side; ++j)
        for (int i = 0; i < side; ++i) {
          x.push_back(i + 0.2 * urand());
          x.push_back(j + 0.2 * urand());
          x.push_back(dim == 3 ? k + 0.2 * urand() : 0.0);
        }
    for (int i = 0; i < n; ++i) {
      vol.push_back(1.0 + 0.3 * urand());
      for (int d = 0; d < 3; ++d) v.push_back((d < dim) ? urand() : 0.0);
      double s[6];
      for (int c = 0; c < 6; ++c) s[c] = urand();
      if (dim == 2) s[4] = s[5] = 0.0;    // plane strain: no xz, yz (zz stays)
      sig.insert(sig.end(), s, s + 6);
    }
    C.assign(9 * n, 0.0);
    Kernel<CubicSpline> W(dim, h);
    for (int i = 0; i < n; ++i) {
      double B[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
      for (int j = 0; j < n; ++j) {
        double g[3];
        if (!grad(W, i, j, g)) continue;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b) B[3 * a + b] += vol[j] * (x[3 * j + a] - x[3 * i + a]) * g[b];
      }
      if (i == 0)
        for (int k = 0; k < 9; ++k) C[9 * i + k] = (k % 4 == 0) ? 1.0 : 0.0;
      else
        EXPECT_TRUE(moment_correction(B, dim, &C[9 * i]));
    }
  }
  bool grad(const Kernel<CubicSpline> &W, int i, int j, double g[3]) const
  {
    if (i == j) return false;
    double d[3], r2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      d[a] = x[3 * i + a] - x[3 * j + a];
      r2 += d[a] * d[a];
    }
    if (r2 >= 4.0 * h * h) return false;
    const double r = std::sqrt(r2), dwr = W.dwdr(r) / r;
    for (int a = 0; a < 3; ++a) g[a] = dwr * d[a];
    return true;
  }
  // corrected velocity gradient of the velocity field u
  void gradient(const std::vector<double> &u, int i, double L[9]) const
  {
    Kernel<CubicSpline> W(dim, h);
    for (int k = 0; k < 9; ++k) L[k] = 0.0;
    for (int j = 0; j < n; ++j) {
      double g[3];
      if (!grad(W, i, j, g)) continue;
      double gt[3];
      for (int a = 0; a < 3; ++a)
        gt[a] = C[9 * i + 3 * a] * g[0] + C[9 * i + 3 * a + 1] * g[1] + C[9 * i + 3 * a + 2] * g[2];
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) L[3 * a + b] += vol[j] * (u[3 * j + a] - u[3 * i + a]) * gt[b];
    }
  }
  void forces(std::vector<double> &F) const
  {
    Kernel<CubicSpline> W(dim, h);
    F.assign(3 * n, 0.0);
    std::vector<double> A(9 * n);
    for (int i = 0; i < n; ++i) stress_times_correction(&sig[6 * i], &C[9 * i], 1.0, &A[9 * i]);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        double g[3];
        if (!grad(W, i, j, g)) continue;
        for (int a = 0; a < 3; ++a)
          for (int b = 0; b < 3; ++b)
            F[3 * i + a] += vol[i] * vol[j] * (A[9 * i + 3 * a + b] + A[9 * j + 3 * a + b]) * g[b];
      }
  }
};

void energy_identity(int dim, int side)
{
  Cloud c(dim, side);
  std::vector<double> F;
  c.forces(F);
  double work = 0.0, power = 0.0, scale = 0.0, fsum[3] = {0, 0, 0};
  for (int i = 0; i < c.n; ++i) {
    double L[9];
    c.gradient(c.v, i, L);
    const double *s = &c.sig[6 * i];
    const double S[9] = {s[0], s[3], s[4], s[3], s[1], s[5], s[4], s[5], s[2]};
    for (int k = 0; k < 9; ++k) {
      power += c.vol[i] * S[k] * L[k];
      scale += std::fabs(c.vol[i] * S[k] * L[k]);
    }
    for (int a = 0; a < 3; ++a) {
      work += F[3 * i + a] * c.v[3 * i + a];
      fsum[a] += F[3 * i + a];
    }
  }
  EXPECT_NEAR(work, -power, 1e-12 * scale) << "dim " << dim;
  EXPECT_GT(std::fabs(power), 1e-3 * scale);    // the identity is not 0 = 0
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(fsum[a], 0.0, 1e-12 * scale) << a;
}

TEST(Correction, ForcesDoMinusTheInternalPower2D) { energy_identity(2, 7); }
TEST(Correction, ForcesDoMinusTheInternalPower3D) { energy_identity(3, 5); }

// The corrected gradient is exact for a linear field (except at particle 0,
// which keeps the plain gradient), and the torque of the forces vanishes
// when particle 0 is corrected too.
void linear_field_and_torque(int dim, int side)
{
  Cloud c(dim, side);
  const double G[9] = {0.3, -1.2, 0.4, 0.8, -0.5, 0.1, 0.2, 0.7, 0.6};
  std::vector<double> u(3 * c.n, 0.0);
  for (int i = 0; i < c.n; ++i)
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) u[3 * i + a] += G[3 * a + b] * c.x[3 * i + b];
  for (int i = 1; i < c.n; ++i) {
    double L[9];
    c.gradient(u, i, L);
    for (int a = 0; a < dim; ++a)
      for (int b = 0; b < dim; ++b) EXPECT_NEAR(L[3 * a + b], G[3 * a + b], 1e-12) << i;
  }
  // correct particle 0 as well: then every rigid rotation is strain-free and
  // sum_i x_i x F_i = 0
  Kernel<CubicSpline> W(dim, c.h);
  double B[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (int j = 0; j < c.n; ++j) {
    double g[3];
    if (!c.grad(W, 0, j, g)) continue;
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) B[3 * a + b] += c.vol[j] * (c.x[3 * j + a] - c.x[a]) * g[b];
  }
  ASSERT_TRUE(moment_correction(B, dim, &c.C[0]));
  std::vector<double> F;
  c.forces(F);
  double torque[3] = {0, 0, 0}, scale = 0.0;
  for (int i = 0; i < c.n; ++i) {
    const double *r = &c.x[3 * i], *f = &F[3 * i];
    torque[0] += r[1] * f[2] - r[2] * f[1];
    torque[1] += r[2] * f[0] - r[0] * f[2];
    torque[2] += r[0] * f[1] - r[1] * f[0];
    scale += std::fabs(r[0] * f[1]) + std::fabs(r[1] * f[0]);
  }
  EXPECT_GT(scale, 1.0);
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(torque[a], 0.0, 1e-12 * scale) << "dim " << dim << " " << a;
}

TEST(Correction, LinearFieldExactAndNoTorque2D) { linear_field_and_torque(2, 7); }
TEST(Correction, LinearFieldExactAndNoTorque3D) { linear_field_and_torque(3, 5); }

}    // namespace
