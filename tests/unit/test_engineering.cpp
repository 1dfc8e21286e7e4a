// Unit tests of dsph_engineering.h (Grady-Kipp k, m, C_g from a tensile
// strength at a strain rate and its rate sensitivity) against closed forms
// and a step-by-step integration of the damage law of dsph_damage.h.
// Every tolerance is stated next to its check.

#include "dsph_engineering.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

namespace {

// Koyna concrete, the engineering values of the finite-element literature
DSPH::EngineeringData koyna(double n = 1.0 / 3.0)
{
  DSPH::EngineeringData d;
  d.E = 31.0e9;
  d.nu = 0.2;
  d.rho = 2643.0;
  d.ft = 2.9e6;
  d.rate = 1.0;
  d.rate_exponent = n;
  return d;
}

double pwave(const DSPH::GradyKippMaterial &g)
{
  return g.K + 4.0 * g.G / 3.0;
}

// the largest stress M r t (1 - D) of a uniaxial effective-strain history
// r t, D from advance_damage with the threshold eps_min (the integrator's
// law, not the closed form): midpoint rule, nsteps up to 3 t_guess
double integrated_peak(const DSPH::GradyKippMaterial &g, double r, double eps_min, double t_guess)
{
  const int nsteps = 200000;
  const double dt = 3.0 * t_guess / nsteps;
  const double alpha = DSPH::grady_kipp_alpha(g.cg, g.k, g.m);
  double D = 0.0, peak = 0.0;
  for (int i = 0; i < nsteps; ++i) {
    const double rate = DSPH::damage_cuberoot_rate(r * (i + 0.5) * dt, eps_min, alpha, g.m);
    D = DSPH::advance_damage(D, rate, dt, 0.0, nullptr);
    peak = std::max(peak, pwave(g) * r * (i + 1) * dt * (1.0 - D));
    if (D >= 1.0) break;
  }
  return peak;
}

}  // namespace

TEST(Engineering, ModuliFromYoungAndPoisson)
{
  const auto g = DSPH::grady_kipp_from_engineering(koyna());
  ASSERT_TRUE(g.valid());
  // E = 9KG/(3K+G), nu = (3K-2G)/(2(3K+G)): back to the input to 1e-14
  EXPECT_NEAR(9.0 * g.K * g.G / (3.0 * g.K + g.G), 31.0e9, 31.0e9 * 1e-14);
  EXPECT_NEAR((3.0 * g.K - 2.0 * g.G) / (2.0 * (3.0 * g.K + g.G)), 0.2, 1e-14);
  EXPECT_DOUBLE_EQ(g.rho0, 2643.0);
  // C_g defaults to 0.4 c_L
  EXPECT_NEAR(g.cg, 0.4 * std::sqrt(pwave(g) / 2643.0), 1e-12 * g.cg);
}

TEST(Engineering, WeibullMFromRateExponent)
{
  // n = 3/(m+3): n = 1/3 gives m = 6, n = 0.24 the m = 9.5 of koyna.dsph
  EXPECT_NEAR(DSPH::weibull_m_from_rate_exponent(1.0 / 3.0), 6.0, 1e-14);
  EXPECT_NEAR(DSPH::weibull_m_from_rate_exponent(0.24), 9.5, 1e-13);
  for (double m : {2.0, 6.0, 9.5, 30.0})
    EXPECT_NEAR(DSPH::weibull_m_from_rate_exponent(DSPH::rate_exponent_from_weibull_m(m)), m,
                1e-12 * m);
}

TEST(Engineering, RoundTripPeakStressIsTheStrength)
{
  for (double n : {0.2, 0.24, 1.0 / 3.0, 0.5}) {
    const auto d = koyna(n);
    const auto g = DSPH::grady_kipp_from_engineering(d);
    ASSERT_TRUE(g.valid());
    const double M = pwave(g), r = d.E * d.rate / M;
    const double alpha = DSPH::grady_kipp_alpha(g.cg, g.k, g.m);
    // closed form of dsph_damage.h: the peak of M r t (1 - D) is f_t (1e-12)
    EXPECT_NEAR(DSPH::grady_kipp_peak_stress(M, alpha, g.m, r), d.ft, 1e-12 * d.ft) << "n " << n;
    // at 10 and 1000 times the rate the strength is f_t 10^n, f_t 1000^n
    for (double f : {10.0, 1000.0})
      EXPECT_NEAR(DSPH::grady_kipp_peak_stress(M, alpha, g.m, f * r), d.ft * std::pow(f, n),
                  1e-12 * d.ft * std::pow(f, n))
          << "n " << n << " rate x " << f;
  }
}

TEST(Engineering, IntegratedDamageLawPeaksAtTheStrength)
{
  // the integrator's step law without a threshold: the peak of the stepped
  // history is f_t to 1e-4 (200000 steps over 3 t_p: measured 1e-10)
  const auto d = koyna();
  const auto g = DSPH::grady_kipp_from_engineering(d);
  const double M = pwave(g), r = d.E * d.rate / M;
  const double tp = d.ft * (g.m + 4.0) / (M * r * (g.m + 3.0));
  EXPECT_NEAR(integrated_peak(g, r, 0.0, tp), d.ft, 1e-4 * d.ft);
}

TEST(Engineering, ThresholdAndSizeEffect)
{
  const auto d = koyna();
  const auto g = DSPH::grady_kipp_from_engineering(d);
  const double M = pwave(g);
  // eps_min = (k V)^(-1/m): the closed form, and V^(-1/m) between sizes
  for (double V : {0.25, 1.0, 4.0}) {
    const double th = DSPH::threshold_stress(g, V);
    EXPECT_NEAR(th, M * std::pow(g.k * V, -1.0 / g.m), 1e-13 * th);
    EXPECT_NEAR(DSPH::threshold_stress(g, V / 4.0) / th, std::pow(4.0, 1.0 / g.m), 1e-13);
  }
  // the strength belongs to a threshold crossed early: at dx = 1 m (V = 1
  // m^3 per m of thickness) sigma_th = 0.38 f_t, and with that threshold
  // the stepped peak stays within 5 % of f_t (measured +1.4 %)
  const double th = DSPH::threshold_stress(g, 1.0);
  EXPECT_LT(th, d.ft);
  const double r = d.E * d.rate / M;
  const double tp = d.ft * (g.m + 4.0) / (M * r * (g.m + 3.0));
  const double peak = integrated_peak(g, r, th / M, tp);
  EXPECT_GE(peak, d.ft * (1.0 - 1e-4));    // a threshold only delays damage
  EXPECT_LT(peak, 1.05 * d.ft);
}

TEST(Engineering, DataOutsideTheModelGiveNoMaterial)
{
  for (int which = 0; which < 6; ++which) {
    auto d = koyna();
    if (which == 0) d.rate_exponent = 1.0;
    if (which == 1) d.rate_exponent = 0.0;
    if (which == 2) d.nu = 0.5;
    if (which == 3) d.ft = 0.0;
    if (which == 4) d.rate = -1.0;
    if (which == 5) d.E = 0.0;
    EXPECT_FALSE(DSPH::grady_kipp_from_engineering(d).valid()) << "case " << which;
  }
}
