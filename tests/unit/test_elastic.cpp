#include "dsph_elastic.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>

using namespace DSPH;

namespace {

double urand() { return 2.0 * std::rand() / RAND_MAX - 1.0; }

double det_sym(const double s[6])
{
  double m[3][3];
  sym_to_matrix(s, m);
  return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
      m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
      m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
}

// Spin tensor of angular velocity w: Omega v = w x v (rigid rotation v = w x x).
void spin_of(const double w[3], double L[3][3])
{
  L[0][0] = L[1][1] = L[2][2] = 0.0;
  L[0][1] = -w[2];
  L[0][2] = w[1];
  L[1][2] = -w[0];
  L[1][0] = w[2];
  L[2][0] = -w[1];
  L[2][1] = w[0];
}

}    // namespace

TEST(Elastic, PureSpinIsTracelessAndKeepsInvariants)
{
  std::srand(7);
  for (int t = 0; t < 50; ++t) {
    double w[3] = {urand(), urand(), urand()}, L[3][3], S[6], dS[6];
    spin_of(w, L);
    for (int k = 0; k < 6; ++k) S[k] = urand();
    deviatoric_stress_rate(L, S, 1e3 /* G irrelevant: no strain */, dS);
    EXPECT_NEAR(dS[0] + dS[1] + dS[2], 0.0, 1e-14);
    // d(S:S)/dt = 2 S:dS and d(det S)/dt = cof(S):dS vanish for a rotation
    EXPECT_NEAR(double_dot(S, dS), 0.0, 1e-14);
    const double h = 1e-7;
    double Sp[6], Sm[6];
    for (int k = 0; k < 6; ++k) {
      Sp[k] = S[k] + h * dS[k];
      Sm[k] = S[k] - h * dS[k];
    }
    EXPECT_NEAR((det_sym(Sp) - det_sym(Sm)) / (2 * h), 0.0, 1e-7);
  }
}

TEST(Elastic, PureSpinRotatesStressAsRSRt)
{
  const double w[3] = {0.3, -0.7, 0.5};
  const double S0[6] = {1.0, -0.4, -0.6, 0.25, -0.35, 0.8};
  double L[3][3];
  spin_of(w, L);
  const double T = 2.0;
  const int nstep = 2000;
  const double dt = T / nstep;
  double S[6];
  for (int k = 0; k < 6; ++k) S[k] = S0[k];
  // classical RK4 on dS/dt = f(S)
  for (int n = 0; n < nstep; ++n) {
    double k1[6], k2[6], k3[6], k4[6], tmp[6];
    deviatoric_stress_rate(L, S, 1.0, k1);
    for (int k = 0; k < 6; ++k) tmp[k] = S[k] + 0.5 * dt * k1[k];
    deviatoric_stress_rate(L, tmp, 1.0, k2);
    for (int k = 0; k < 6; ++k) tmp[k] = S[k] + 0.5 * dt * k2[k];
    deviatoric_stress_rate(L, tmp, 1.0, k3);
    for (int k = 0; k < 6; ++k) tmp[k] = S[k] + dt * k3[k];
    deviatoric_stress_rate(L, tmp, 1.0, k4);
    for (int k = 0; k < 6; ++k) S[k] += dt / 6.0 * (k1[k] + 2 * k2[k] + 2 * k3[k] + k4[k]);
  }
  EXPECT_NEAR(double_dot(S, S), double_dot(S0, S0), 1e-6);
  EXPECT_NEAR(det_sym(S), det_sym(S0), 1e-6);

  // Rodrigues: R = exp(Omega T) = I + sin(th) K + (1 - cos(th)) K^2, K = Omega/|w|
  const double wn = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
  const double th = wn * T;
  double R[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double k2 = 0.0;
      for (int c = 0; c < 3; ++c) k2 += L[a][c] * L[c][b];
      R[a][b] = (a == b) + std::sin(th) * L[a][b] / wn + (1 - std::cos(th)) * k2 / (wn * wn);
    }
  double m0[3][3], ms[3][3];
  sym_to_matrix(S0, m0);
  sym_to_matrix(S, ms);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      double rsr = 0.0;
      for (int c = 0; c < 3; ++c)
        for (int d = 0; d < 3; ++d) rsr += R[a][c] * m0[c][d] * R[b][d];
      EXPECT_NEAR(ms[a][b], rsr, 1e-8) << a << b;
    }
}

TEST(Elastic, UniaxialStrainRate)
{
  const double G = 2.5, e = 0.01;
  const double L[3][3] = {{e, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  const double S[6] = {0, 0, 0, 0, 0, 0};
  double dS[6];
  deviatoric_stress_rate(L, S, G, dS);
  EXPECT_NEAR(dS[0], 4.0 * G / 3.0 * e, 1e-15);
  EXPECT_NEAR(dS[1], -2.0 * G / 3.0 * e, 1e-15);
  EXPECT_NEAR(dS[2], -2.0 * G / 3.0 * e, 1e-15);
  for (int k = 3; k < 6; ++k) EXPECT_EQ(dS[k], 0.0);
}

TEST(Elastic, SimpleShearFromRest)
{
  // v_x = gamma y: eps_xy = gamma/2, so dS_xy = G gamma; spin acts on S = 0 only
  const double G = 3.0, g = 0.2;
  const double L[3][3] = {{0, g, 0}, {0, 0, 0}, {0, 0, 0}};
  const double S[6] = {0, 0, 0, 0, 0, 0};
  double dS[6];
  deviatoric_stress_rate(L, S, G, dS);
  EXPECT_NEAR(dS[3], G * g, 1e-15);
  for (int k : {0, 1, 2, 4, 5}) EXPECT_EQ(dS[k], 0.0);
  // with a pre-stress S_xx = s the Jaumann term gives dS_xy += -s * Omega_xy = -s g/2
  // (Omega S - S Omega)_xy = Om_xy S_yy - S_xx Om_xy
  const double s = 4.0;
  const double S1[6] = {s, 0, 0, 0, 0, 0};
  deviatoric_stress_rate(L, S1, G, dS);
  EXPECT_NEAR(dS[3], G * g - s * 0.5 * g, 1e-14);
  EXPECT_NEAR(dS[0], 0.0, 1e-15);
}

TEST(Elastic, PlaneStrainZZ)
{
  std::srand(3);
  for (int t = 0; t < 20; ++t) {
    const double G = 1.7;
    double L[3][3] = {{urand(), urand(), 0}, {urand(), urand(), 0}, {0, 0, 0}};
    const double S[6] = {urand(), urand(), urand(), urand(), 0, 0};
    double dS[6];
    deviatoric_stress_rate(L, S, G, dS);
    EXPECT_NEAR(dS[2], -2.0 * G * (L[0][0] + L[1][1]) / 3.0, 1e-14);
    EXPECT_EQ(dS[4], 0.0);
    EXPECT_EQ(dS[5], 0.0);
    EXPECT_NEAR(dS[0] + dS[1] + dS[2], 0.0, 1e-14);
  }
}

TEST(Elastic, TotalStressPressureEnergy)
{
  const double S[6] = {1.0, -2.0, 1.0, 0.5, 0.0, -0.25};
  double sig[6];
  total_stress(2.0, S, sig);
  const double expect[6] = {-1.0, -4.0, -1.0, 0.5, 0.0, -0.25};
  for (int k = 0; k < 6; ++k) EXPECT_EQ(sig[k], expect[k]);

  EXPECT_DOUBLE_EQ(double_dot(S, S), 1 + 4 + 1 + 2 * (0.25 + 0.0625));
  // P^2/(2K) + S:S/(4G) with P = 2, K = 5, G = 3
  EXPECT_DOUBLE_EQ(elastic_energy_density(2.0, S, 5.0, 3.0), 0.4 + 6.625 / 12.0);

  EXPECT_NEAR(pressure_linear(1.1, 1.0, 100.0), 10.0, 1e-12);
  EXPECT_DOUBLE_EQ(pressure_linear(2.0, 2.5, 50.0), -10.0);
  EXPECT_DOUBLE_EQ(longitudinal_sound_speed(3.0, 1.5, 2.0), std::sqrt(2.5));
}

TEST(Elastic, VonMises)
{
  for (double s : {3.0, -7.5}) {
    const double uni[6] = {s, 0, 0, 0, 0, 0};
    EXPECT_NEAR(von_mises(uni), std::fabs(s), 1e-14);
    // hydrostatic part does not matter
    const double shifted[6] = {s + 11.0, 11.0, 11.0, 0, 0, 0};
    EXPECT_NEAR(von_mises(shifted), std::fabs(s), 1e-13);
    // uniaxial along z (plane-strain sigma_zz counts)
    const double unz[6] = {0, 0, s, 0, 0, 0};
    EXPECT_NEAR(von_mises(unz), std::fabs(s), 1e-14);
  }
  const double tau = 2.0;
  for (int k = 3; k < 6; ++k) {
    double shear[6] = {0, 0, 0, 0, 0, 0};
    shear[k] = tau;
    EXPECT_NEAR(von_mises(shear), std::sqrt(3.0) * tau, 1e-14);
  }
}

// The plane-strain specialisation gives the general rate exactly (==, not
// near) for any in-plane velocity gradient and plane stress state, so 2D
// runs are unchanged by it.
TEST(Elastic, PlaneStrainRateEqualsGeneral)
{
  std::srand(7);
  for (int t = 0; t < 1000; ++t) {
    const double L[3][3] = {{urand(), urand(), 0.0}, {urand(), urand(), 0.0}, {0.0, 0.0, 0.0}};
    const double S[6] = {1e6 * urand(), 1e6 * urand(), 1e6 * urand(), 1e6 * urand(), 0.0, 0.0};
    double a[6], b[6];
    deviatoric_stress_rate(L, S, 8.1e9, a);
    deviatoric_stress_rate_plane(L, S, 8.1e9, b);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(a[k], b[k]) << "component " << k << " trial " << t;
  }
}
