#include "dsph_absorb.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace DSPH;

namespace {
// steel_like of potentials/test_solids.dsph
constexpr double RHO = 7800.0, K = 160.0e9, G = 80.0e9;
const double CP = std::sqrt((K + 4.0 * G / 3.0) / RHO), CS = std::sqrt(G / RHO);
const double DEG = M_PI / 180.0;

// Aki & Richards (2002), Quantitative Seismology, eq. 5.27: P incident on a
// free surface, with p = sin(i)/alpha
void free_surface_p(double i, double &pp, double &ps)
{
  const double alpha = CP, beta = CS, p = std::sin(i) / alpha;
  const double ci = std::cos(i) / alpha, cj = std::sqrt(1.0 / (beta * beta) - p * p);
  const double q = 1.0 / (beta * beta) - 2.0 * p * p;
  const double den = q * q + 4.0 * p * p * ci * cj;
  pp = (-q * q + 4.0 * p * p * ci * cj) / den;
  ps = 4.0 * (alpha / beta) * p * ci * q / den;
}
}    // namespace

TEST(Absorb, TractionFormula)
{
  const double n[3] = {0.6, 0.8, 0.0};
  const double v[3] = {1.0, -2.0, 0.5};
  double t[3];
  lk_traction(n, v, RHO, CP, CS, t);
  // v.n = 0.6 - 1.6 = -1: v_n = (-0.6, -0.8, 0), v_t = (1.6, -1.2, 0.5)
  EXPECT_NEAR(t[0], -RHO * (CP * -0.6 + CS * 1.6), 1e-9 * RHO * CP);
  EXPECT_NEAR(t[1], -RHO * (CP * -0.8 + CS * -1.2), 1e-9 * RHO * CP);
  EXPECT_NEAR(t[2], -RHO * CS * 0.5, 1e-9 * RHO * CP);
  // the traction opposes the relative velocity: it dissipates
  EXPECT_LT(t[0] * v[0] + t[1] * v[1] + t[2] * v[2], 0.0);
  // a, b scale the two parts
  lk_traction(n, v, RHO, CP, CS, t, 2.0, 0.0);
  EXPECT_NEAR(t[0], -RHO * 2.0 * CP * -0.6, 1e-9 * RHO * CP);
  EXPECT_NEAR(t[2], 0.0, 1e-9);
}

TEST(Absorb, NormalIncidenceIsAbsorbed)
{
  for (bool p : {true, false}) {
    const LKReflection r = p ? lk_reflection_p(0.0, RHO, K, G) : lk_reflection_sv(0.0, RHO, K, G);
    EXPECT_NEAR(std::abs(r.same), 0.0, 1e-14);
    EXPECT_NEAR(std::abs(r.other), 0.0, 1e-14);
    EXPECT_NEAR(r.energy_absorbed, 1.0, 1e-13);
  }
}

TEST(Absorb, EnergyIsConserved)
{
  // reflected P + reflected SV + dissipated in the dashpots = incident, the
  // dissipation computed from the boundary velocity, independently of the
  // reflected fluxes; also beyond the critical angle of SV incidence
  for (double a : {0.0, 0.5, 1.0, 3.0})
    for (int deg = 0; deg < 90; deg += 3) {
      const LKReflection rp = lk_reflection_p(deg * DEG, RHO, K, G, a, a);
      const LKReflection rs = lk_reflection_sv(deg * DEG, RHO, K, G, a, a);
      EXPECT_NEAR(rp.energy_same + rp.energy_other + rp.energy_absorbed, 1.0, 1e-12) << deg;
      EXPECT_NEAR(rs.energy_same + rs.energy_other + rs.energy_absorbed, 1.0, 1e-12) << deg;
      EXPECT_GE(rp.energy_absorbed, -1e-15);
      EXPECT_GE(rs.energy_absorbed, -1e-15);
    }
}

TEST(Absorb, FreeSurfaceIsAkiRichards)
{
  for (int deg = 1; deg < 90; deg += 4) {
    const double i = deg * DEG;
    double pp, ps;
    free_surface_p(i, pp, ps);
    const LKReflection r = lk_reflection_p(i, RHO, K, G, 0.0, 0.0);
    EXPECT_NEAR(r.energy_absorbed, 0.0, 1e-13);
    EXPECT_NEAR(r.energy_same, pp * pp, 1e-12) << deg;
    const double j = std::asin(std::sin(i) * CS / CP);
    EXPECT_NEAR(r.energy_other, ps * ps * CS * std::cos(j) / (CP * std::cos(i)), 1e-12) << deg;
    EXPECT_NEAR(r.angle_other, j, 1e-14);
    // amplitude ratios, with this header's polarisations: the same up to
    // the sign convention of the SV polarisation
    EXPECT_NEAR(r.same.real(), pp, 1e-12) << deg;
    EXPECT_NEAR(std::abs(r.other), std::abs(ps), 1e-12) << deg;
  }
}

TEST(Absorb, FreeSurfaceSVIncidence)
{
  // Aki & Richards eq. 5.27: SS = -PP at the same ray parameter p, below
  // the critical angle (here +PP: this header turns the polarisation of
  // every SV wave by +90 degrees from its direction, Aki & Richards fix it
  // relative to the vertical); beyond it the free surface reflects all as SV
  const double crit = std::asin(CS / CP);
  for (int deg = 1; deg < 90; deg += 4) {
    const double j = deg * DEG;
    const LKReflection r = lk_reflection_sv(j, RHO, K, G, 0.0, 0.0);
    EXPECT_NEAR(r.energy_absorbed, 0.0, 1e-13);
    if (j < crit) {
      const double i = std::asin(std::sin(j) * CP / CS);
      double pp, ps;
      free_surface_p(i, pp, ps);
      EXPECT_FALSE(r.evanescent);
      EXPECT_NEAR(r.energy_same, pp * pp, 1e-12) << deg;
      EXPECT_NEAR(r.same.real(), pp, 1e-12) << deg;
    } else {
      EXPECT_TRUE(r.evanescent);
      EXPECT_NEAR(std::abs(r.same), 1.0, 1e-12) << deg;
      EXPECT_EQ(r.energy_other, 0.0);
    }
  }
}

TEST(Absorb, RigidBoundaryReflectsAll)
{
  for (int deg = 0; deg < 90; deg += 10) {
    const LKReflection r = lk_reflection_p(deg * DEG, RHO, K, G, 1e9, 1e9);
    EXPECT_NEAR(r.energy_reflected(), 1.0, 1e-6) << deg;
  }
}

TEST(Absorb, ObliqueIncidenceValues)
{
  // the numbers quoted in doc/validation/absorb.md (steel_like, nu = 0.286)
  const LKReflection p30 = lk_reflection_p(30 * DEG, RHO, K, G);
  const LKReflection p60 = lk_reflection_p(60 * DEG, RHO, K, G);
  const LKReflection s30 = lk_reflection_sv(30 * DEG, RHO, K, G);
  const LKReflection s60 = lk_reflection_sv(60 * DEG, RHO, K, G);
  EXPECT_FALSE(p60.evanescent);
  EXPECT_FALSE(s30.evanescent);
  EXPECT_TRUE(s60.evanescent);    // critical angle asin(c_s/c_p) = 33.2 deg
  // energy fractions reflected as the incident kind and as the other (the
  // table of the report; tests/lammps/examples/test_absorb.py recomputes them)
  EXPECT_NEAR(p30.energy_same, 1.5948e-5, 1e-3 * 1.5948e-5);
  EXPECT_NEAR(p30.energy_other, 1.6181e-4, 1e-3 * 1.6181e-4);
  EXPECT_NEAR(p60.energy_same, 2.5178e-2, 1e-3 * 2.5178e-2);
  EXPECT_NEAR(p60.energy_other, 1.5103e-2, 1e-3 * 1.5103e-2);
  EXPECT_NEAR(s30.energy_same, 1.3947e-2, 1e-3 * 1.3947e-2);
  EXPECT_NEAR(s30.energy_other, 2.0662e-2, 1e-3 * 2.0662e-2);
  EXPECT_NEAR(s60.energy_same, 1.1196e-1, 1e-3 * 1.1196e-1);
  EXPECT_EQ(s60.energy_other, 0.0);
  // Snell: the converted SV of a P wave at 60 degrees leaves at asin(sin 60 c_s/c_p)
  EXPECT_NEAR(p60.angle_other, std::asin(std::sin(60 * DEG) * CS / CP), 1e-14);
  // reflection grows with the angle, and more so for SV
  EXPECT_LT(p30.energy_reflected(), p60.energy_reflected());
  EXPECT_LT(s30.energy_reflected(), s60.energy_reflected());
  EXPECT_LT(p30.energy_reflected(), 0.05);
  // grazing incidence: everything comes back
  EXPECT_NEAR(lk_reflection_p(89.999 * DEG, RHO, K, G).energy_reflected(), 1.0, 1e-3);
}
