#include "dsph_artificial_stress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace DSPH;

namespace {

double urand() { return 2.0 * std::rand() / RAND_MAX - 1.0; }

void random_unit(double n[3], bool in_plane)
{
  double len;
  do {
    n[0] = urand();
    n[1] = urand();
    n[2] = in_plane ? 0.0 : urand();
    len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  } while (len < 0.1);
  for (int d = 0; d < 3; ++d) n[d] /= len;
}

// s += l n n^T
void add_dyad(double s[6], double l, const double n[3])
{
  s[0] += l * n[0] * n[0];
  s[1] += l * n[1] * n[1];
  s[2] += l * n[2] * n[2];
  s[3] += l * n[0] * n[1];
  s[4] += l * n[0] * n[2];
  s[5] += l * n[1] * n[2];
}

// Orthonormal triad with e0 random (in plane if asked) and e2 = z then.
void random_frame(double e[3][3], bool in_plane)
{
  random_unit(e[0], in_plane);
  double t[3];
  if (in_plane) {
    t[0] = -e[0][1];
    t[1] = e[0][0];
    t[2] = 0.0;
  } else {
    double a[3] = {1, 0, 0};
    if (std::fabs(e[0][0]) > 0.9) a[0] = 0, a[1] = 1;
    t[0] = e[0][1] * a[2] - e[0][2] * a[1];
    t[1] = e[0][2] * a[0] - e[0][0] * a[2];
    t[2] = e[0][0] * a[1] - e[0][1] * a[0];
    const double l = std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2]);
    for (double &x : t) x /= l;
  }
  for (int d = 0; d < 3; ++d) e[1][d] = t[d];
  e[2][0] = e[0][1] * e[1][2] - e[0][2] * e[1][1];
  e[2][1] = e[0][2] * e[1][0] - e[0][0] * e[1][2];
  e[2][2] = e[0][0] * e[1][1] - e[0][1] * e[1][0];
}

}    // namespace

TEST(ArtificialStress, CompressiveGivesZero)
{
  std::srand(21);
  for (int t = 0; t < 200; ++t) {
    for (int dim : {2, 3}) {
      double e[3][3], s[6] = {0, 0, 0, 0, 0, 0}, R[6];
      random_frame(e, dim == 2);
      for (int k = 0; k < 3; ++k) add_dyad(s, -0.1 - std::fabs(urand()), e[k]);
      artificial_stress(s, 2.0, 0.3, dim, R);
      for (int k = 0; k < 6; ++k) EXPECT_EQ(R[k], 0.0) << "dim " << dim;
    }
  }
  const double s1[6] = {-1, 5, 5, 1, 1, 1};
  double R[6];
  artificial_stress(s1, 1.0, 0.3, 1, R);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(R[k], 0.0);
}

TEST(ArtificialStress, UniaxialTensionAlongRotatedAxis)
{
  std::srand(23);
  const double rho = 2.5, eps = 0.3;
  for (int t = 0; t < 200; ++t) {
    for (int dim : {2, 3}) {
      double n[3], s[6] = {0, 0, 0, 0, 0, 0}, R[6], expect[6] = {0, 0, 0, 0, 0, 0};
      random_unit(n, dim == 2);
      const double sig = 1.0 + 10.0 * std::fabs(urand());
      add_dyad(s, sig, n);
      add_dyad(expect, -eps * sig / (rho * rho), n);
      artificial_stress(s, rho, eps, dim, R);
      for (int k = 0; k < 6; ++k) EXPECT_NEAR(R[k], expect[k], 1e-13 * sig) << "dim " << dim << " k " << k;
    }
  }
}

TEST(ArtificialStress, MixedSpectrumKeepsOnlyTensileParts)
{
  std::srand(29);
  const double rho = 0.8, eps = 0.2;
  for (int t = 0; t < 200; ++t) {
    double e[3][3], s[6] = {0, 0, 0, 0, 0, 0}, R[6], expect[6] = {0, 0, 0, 0, 0, 0};
    random_frame(e, false);
    const double l[3] = {3.0, -1.0, 2.0};
    for (int k = 0; k < 3; ++k) {
      add_dyad(s, l[k], e[k]);
      if (l[k] > 0) add_dyad(expect, -eps * l[k] / (rho * rho), e[k]);
    }
    artificial_stress(s, rho, eps, 3, R);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(R[k], expect[k], 1e-12);
  }
}

TEST(ArtificialStress, TwoDIgnoresZZ)
{
  // strongly tensile sigma_zz (plane strain) must not contribute in 2D
  const double s[6] = {-1.0, -2.0, 50.0, 0.3, 0.0, 0.0};
  double R[6];
  artificial_stress(s, 1.0, 0.3, 2, R);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(R[k], 0.0);
  // in 3D the same tensor does get R_zz = -eps sigma_zz / rho^2
  artificial_stress(s, 1.0, 0.3, 3, R);
  EXPECT_NEAR(R[2], -15.0, 1e-13);
  EXPECT_NEAR(R[0], 0.0, 1e-15);
  // in-plane tension along x with tensile zz and (ignored) out-of-plane shear
  const double s2[6] = {4.0, -1.0, 7.0, 0.0, 0.5, 0.5};
  artificial_stress(s2, 2.0, 0.3, 2, R);
  EXPECT_NEAR(R[0], -0.3 * 4.0 / 4.0, 1e-15);
  for (int k = 1; k < 6; ++k) EXPECT_EQ(R[k], 0.0);
}

TEST(ArtificialStress, OneD)
{
  const double s[6] = {6.0, 1.0, 1.0, 1.0, 1.0, 1.0};
  double R[6];
  artificial_stress(s, 2.0, 0.5, 1, R);
  EXPECT_DOUBLE_EQ(R[0], -0.5 * 6.0 / 4.0);
  for (int k = 1; k < 6; ++k) EXPECT_EQ(R[k], 0.0);
}

TEST(ArtificialStress, FactorIsIntegerPower)
{
  const double w = 0.7, wdx = 1.9;
  for (int n = 1; n <= 9; ++n)
    EXPECT_NEAR(artificial_stress_factor(w, wdx, n), std::pow(w / wdx, n), 1e-15) << n;
  const double x = w / wdx;
  EXPECT_NEAR(artificial_stress_factor(w, wdx, 4), x * x * x * x, 1e-16);
  EXPECT_EQ(artificial_stress_factor(2.0, 1.0, 4), 16.0);
  EXPECT_EQ(artificial_stress_factor(3.0, 3.0, 4), 1.0);    // f = 1 at r = dx
  EXPECT_EQ(artificial_stress_factor(0.0, 3.0, 4), 0.0);    // vanishes at the support edge
}

TEST(ArtificialStress, MeanSpacingOfUniformStrain)
{
  // a lattice of spacing dx stretched uniformly by s in every direction has
  // rho/rho0 = s^-dim and spacing s dx
  const double dx = 0.01;
  for (int dim = 1; dim <= 3; ++dim)
    for (double s : {0.9, 1.0, 1.05}) {
      const double ratio = std::pow(s, -dim);
      EXPECT_NEAR(artificial_stress_mean_spacing(dx, ratio, dim), s * dx, 1e-15) << dim << " " << s;
    }
}

TEST(ArtificialStress, ShiftedFactor)
{
  const int n = 4;
  const double wdx = 1.0, wref = 0.9;    // stretched: the mean spacing is beyond dx
  const double fref = artificial_stress_factor(wref, wdx, n);
  // a pair at the mean spacing gets nothing, farther apart nothing, closer a
  // repulsion that differs from the standard f^n only by the constant fref
  EXPECT_EQ(artificial_stress_factor_shifted(artificial_stress_factor(wref, wdx, n), fref, fref), 0.0);
  EXPECT_EQ(artificial_stress_factor_shifted(artificial_stress_factor(0.8, wdx, n), fref, fref), 0.0);
  const double fclose = artificial_stress_factor(1.6, wdx, n);
  EXPECT_NEAR(artificial_stress_factor_shifted(fclose, fref, fref), fclose - fref, 1e-15);
  // the pair uses the mean of the two references
  EXPECT_NEAR(artificial_stress_factor_shifted(fclose, 0.2, 0.6), fclose - 0.4, 1e-15);
  // vanishing references (very dilute): the standard factor
  EXPECT_EQ(artificial_stress_factor_shifted(fclose, 0.0, 0.0), fclose);
}
// 3D: the closed-form path (eigenvalues first, vectors only for mixed signs)
// against the tensile part from the Jacobi sweeps, for random tensors of
// every sign pattern and for near-degenerate spectra
TEST(ArtificialStress, ThreeDMatchesJacobi)
{
  std::srand(37);
  const double rho = 2.2, eps = 0.3;
  for (int t = 0; t < 3000; ++t) {
    double e[3][3], s[6] = {0, 0, 0, 0, 0, 0};
    random_frame(e, false);
    double l[3];
    for (double &x : l) x = urand();
    if (t % 4 == 1) l[1] = l[0] * (1.0 + 1e-11);           // nearly repeated
    if (t % 4 == 2) l[0] = l[1] = l[2] = std::fabs(l[0]);    // isotropic tension
    if (t % 4 == 3) l[2] = 1e-14 * l[0];                    // one nearly zero
    for (int k = 0; k < 3; ++k) add_dyad(s, l[k], e[k]);
    double R[6], expect[6] = {0, 0, 0, 0, 0, 0}, ej[3], vj[3][3];
    artificial_stress(s, rho, eps, 3, R);
    principal_stress_jacobi(s, ej, vj);
    for (int k = 0; k < 3; ++k)
      if (ej[k] > 0.0) add_dyad(expect, -eps * ej[k] / (rho * rho), vj[k]);
    for (int k = 0; k < 6; ++k) EXPECT_NEAR(R[k], expect[k], 1e-13) << t << " " << k;
  }
  // two and three equal principal stresses of either sign, exactly
  const double l2[][3] = {{1, 0, 0}, {-1, 0, 0}, {1, 1, -1}, {-1, -1, 1}, {1, 1, 1}, {2, 2, 0}};
  for (const auto &l : l2)
    for (int t = 0; t < 100; ++t) {
      double e[3][3], s[6] = {0, 0, 0, 0, 0, 0}, R[6], expect[6] = {0, 0, 0, 0, 0, 0};
      random_frame(e, false);
      for (int k = 0; k < 3; ++k) {
        add_dyad(s, l[k], e[k]);
        if (l[k] > 0) add_dyad(expect, -eps * l[k] / (rho * rho), e[k]);
      }
      artificial_stress(s, rho, eps, 3, R);
      for (int k = 0; k < 6; ++k) EXPECT_NEAR(R[k], expect[k], 1e-13) << l[0] << l[1] << l[2];
    }
}
