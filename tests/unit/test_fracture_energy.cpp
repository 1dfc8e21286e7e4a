// Elastic energy of the acting stress and the fracture release
// (dsph_fracture_energy.h) against closed forms.
#include "dsph_fracture_energy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace DSPH;

namespace {
const double K = 16.7e9, G = 8.1e9;    // concrete of the Koyna scene (nu = 0.29)
double urand() { return 2.0 * std::rand() / RAND_MAX - 1.0; }
}    // namespace

// Undamaged: the same as the P, S form used everywhere else.
TEST(FractureEnergy, UndamagedEqualsPSForm)
{
  const double S[6] = {1.0e6, -3.0e5, -7.0e5, 2.0e5, 0.0, 0.0};
  const double P = -4.0e6;
  const double ref = P * P / (2 * K) + double_dot(S, S) / (4 * G);
  EXPECT_DOUBLE_EQ(damaged_energy_density(P, S, 0.0, K, G), ref);
  double sig[6];
  total_stress(P, S, sig);
  EXPECT_NEAR(stress_energy_density(sig, K, G), ref, 1e-12 * ref);
}

// Uniaxial tension s: psi = s^2/(2E) undamaged, (1-D)^2 s^2/(2E) damaged.
TEST(FractureEnergy, UniaxialTensionScalesWithOneMinusDSquared)
{
  const double E = 9 * K * G / (3 * K + G), s = 5.0e6;
  const double sig[6] = {s, 0, 0, 0, 0, 0};
  const double P = -s / 3.0;
  const double S[6] = {2 * s / 3, -s / 3, -s / 3, 0, 0, 0};
  EXPECT_NEAR(stress_energy_density(sig, K, G), s * s / (2 * E), 1e-12 * s * s / E);
  for (double D : {0.0, 0.3, 0.9, 1.0})
    EXPECT_NEAR(damaged_energy_density(P, S, D, K, G), (1 - D) * (1 - D) * s * s / (2 * E),
                1e-9 * s * s / E) << "D = " << D;
  EXPECT_NEAR(fracture_release_density(P, S, 0.3, 0.9, K, G),
              (0.49 - 0.01) * s * s / (2 * E), 1e-9 * s * s / E);
}

// Pure compression carries its full energy at any D: no release.
TEST(FractureEnergy, CompressionReleasesNothing)
{
  const double S[6] = {-1.0e6, 4.0e5, 6.0e5, 1.0e5, 0, 0};
  const double P = 8.0e6;    // all principal values negative
  EXPECT_DOUBLE_EQ(fracture_release_density(P, S, 0.0, 1.0, K, G), 0.0);
}

// The release is >= 0 for random stress states and increments (nu >= 0),
// including mixed tension/compression, where the quadratic form couples them.
TEST(FractureEnergy, ReleaseNeverNegative)
{
  std::srand(7);
  int mixed = 0;
  for (int n = 0; n < 20000; ++n) {
    double sig[6];
    for (int k = 0; k < 6; ++k) sig[k] = 1.0e7 * urand();
    if (n % 2) sig[4] = sig[5] = 0.0;    // plane strain
    const double P = -(sig[0] + sig[1] + sig[2]) / 3.0;
    double S[6];
    for (int k = 0; k < 6; ++k) S[k] = sig[k] + (k < 3 ? P : 0.0);
    double ev[3], evec[3][3];
    principal_stress(sig, ev, evec);
    if (ev[0] > 0 && ev[2] < 0) ++mixed;
    const double a = 0.5 * (urand() + 1), b = 0.5 * (urand() + 1);
    const double lo = std::fmin(a, b), hi = std::fmax(a, b);
    const double rel = fracture_release_density(P, S, lo, hi, K, G);
    ASSERT_GE(rel, -1e-9 * stress_energy_density(sig, K, G)) << "sample " << n;
  }
  EXPECT_GT(mixed, 5000);
}

// With nu < 0 (3K < 2G) the coupling has the other sign and a release can
// be negative: the guarantee really rests on nu >= 0.
TEST(FractureEnergy, NegativePoissonCanStoreEnergy)
{
  const double Kn = 1.0e9, Gn = 3.0e9;
  // tension along x, strong compression along y and z
  const double sig[6] = {1.0e6, -5.0e6, -5.0e6, 0, 0, 0};
  const double P = -(sig[0] + sig[1] + sig[2]) / 3.0;
  double S[6];
  for (int k = 0; k < 6; ++k) S[k] = sig[k] + (k < 3 ? P : 0.0);
  EXPECT_LT(fracture_release_density(P, S, 0.0, 1.0, Kn, Gn), 0.0);
}
