// Westergaard's added mass and the hydrostatic load (dsph_westergaard.h)
// against their closed-form integrals, and the lumping onto particles.
#include "dsph_westergaard.h"

#include <gtest/gtest.h>

#include <cmath>

using namespace DSPH::Westergaard;

namespace {
const double RHO = 1000.0, G = 9.81;
const double H_KOYNA = 91.75;    // Koyna reservoir depth at the 1967 earthquake

// composite Gauss-Legendre (5 points per panel) of f over [a, b]
template <class F> double quad(F f, double a, double b, int panels)
{
  static const double xg[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831,
                               0.9061798459386640};
  static const double wg[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889,
                               0.4786286704993665, 0.2369268850561891};
  double s = 0.0;
  const double h = (b - a) / panels;
  for (int p = 0; p < panels; ++p) {
    const double c = a + (p + 0.5) * h;
    for (int k = 0; k < 5; ++k) s += wg[k] * f(c + 0.5 * h * xg[k]);
  }
  return 0.5 * h * s;
}
}    // namespace

TEST(Westergaard, ParabolaValues)
{
  // bottom: (7/8) rho H; surface: 0; outside the water column: 0
  EXPECT_DOUBLE_EQ(added_mass_per_area(RHO, 10.0, 0.0), 0.875 * RHO * 10.0);
  EXPECT_DOUBLE_EQ(added_mass_per_area(RHO, 10.0, 10.0), 0.0);
  EXPECT_DOUBLE_EQ(added_mass_per_area(RHO, 10.0, 10.5), 0.0);
  EXPECT_DOUBLE_EQ(added_mass_per_area(RHO, 10.0, -0.5), 0.0);
  // half depth: (7/8) rho H / sqrt(2)
  EXPECT_NEAR(added_mass_per_area(RHO, 10.0, 5.0), 0.875 * RHO * 10.0 / std::sqrt(2.0), 1e-9);
  EXPECT_NEAR(pressure(RHO, 10.0, 2.0, 5.0), 2.0 * added_mass_per_area(RHO, 10.0, 5.0), 1e-9);
  EXPECT_DOUBLE_EQ(hydrostatic_pressure(RHO, G, 10.0, 0.0), RHO * G * 10.0);
  EXPECT_DOUBLE_EQ(hydrostatic_pressure(RHO, G, 10.0, 11.0), 0.0);
}

// The closed-form totals and moments against a numerical quadrature of the
// parabola (the sqrt edge at the surface is resolved by the substitution
// z = H - u^2 in the quadrature).
TEST(Westergaard, TotalsAgainstQuadrature)
{
  for (double H : {1.0, 10.0, H_KOYNA}) {
    auto fm = [&](double u) { return added_mass_per_area(RHO, H, H - u * u) * 2.0 * u; };
    auto fz = [&](double u) { return added_mass_per_area(RHO, H, H - u * u) * (H - u * u) * 2.0 * u; };
    const double su = std::sqrt(H);
    const double m = quad(fm, 0.0, su, 50), mz = quad(fz, 0.0, su, 50);
    EXPECT_NEAR(m / total_added_mass(RHO, H), 1.0, 1e-12) << "H = " << H;
    EXPECT_NEAR(mz / added_mass_moment(RHO, H), 1.0, 1e-12) << "H = " << H;
    EXPECT_NEAR(added_mass_moment(RHO, H) / total_added_mass(RHO, H), 0.4 * H, 1e-12 * H);
    EXPECT_NEAR(total_force(RHO, H, 3.0), 7.0 / 12.0 * RHO * 3.0 * H * H, 1e-9 * RHO * H * H);
    auto fh = [&](double z) { return hydrostatic_pressure(RHO, G, H, z); };
    EXPECT_NEAR(quad(fh, 0.0, H, 4) / hydrostatic_force(RHO, G, H), 1.0, 1e-13);
    EXPECT_NEAR(hydrostatic_moment(RHO, G, H) / hydrostatic_force(RHO, G, H), H / 3.0, 1e-12 * H);
  }
  // Koyna: 4.911e6 kg per metre of dam, 41.29 MN hydrostatic
  EXPECT_NEAR(total_added_mass(RHO, H_KOYNA), 4.9106e6, 0.0001e6);
  EXPECT_NEAR(hydrostatic_force(RHO, G, H_KOYNA), 4.1291e7, 0.0001e7);
}

TEST(Westergaard, StripIntegralsClipAndAdd)
{
  const double H = 7.75;
  // pieces add up, clipping outside [0, H]
  EXPECT_NEAR(added_mass_integral(RHO, H, -3.0, 2.0) + added_mass_integral(RHO, H, 2.0, 20.0),
              total_added_mass(RHO, H), 1e-9 * total_added_mass(RHO, H));
  EXPECT_DOUBLE_EQ(added_mass_integral(RHO, H, 8.0, 9.0), 0.0);
  EXPECT_DOUBLE_EQ(added_mass_integral(RHO, H, 3.0, 3.0), 0.0);
  EXPECT_DOUBLE_EQ(added_mass_integral(RHO, H, 3.0, 2.0), 0.0);    // reversed: nothing
  EXPECT_NEAR(hydrostatic_integral(RHO, G, H, -1.0, 4.0) + hydrostatic_integral(RHO, G, H, 4.0, 9.0),
              hydrostatic_force(RHO, G, H), 1e-9 * hydrostatic_force(RHO, G, H));
  // one strip against the quadrature of the parabola over it
  auto f = [&](double z) { return added_mass_per_area(RHO, H, z); };
  EXPECT_NEAR(added_mass_integral(RHO, H, 1.25, 1.75), quad(f, 1.25, 1.75, 20), 1e-9);
  EXPECT_DOUBLE_EQ(wetted_length(H, 7.75, 0.5), 0.25);
  EXPECT_DOUBLE_EQ(wetted_length(H, 8.5, 0.5), 0.0);
  EXPECT_DOUBLE_EQ(wetted_length(H, 0.25, 0.5), 0.5);
}

// Strip lumping: particles at (k + 1/2) s for k = 0, 1, ... below the water
// level give the totals exactly (to round-off), whatever s, also when H is
// not a multiple of s (the top strip is partly wet).
TEST(Westergaard, StripLumpingIsExact)
{
  for (double H : {7.75, 10.0, H_KOYNA}) {
    for (double s : {2.0, 1.0, 0.5, 0.3}) {
      double m = 0.0, mz = 0.0, fh = 0.0, wet = 0.0;
      for (int k = 0; (k + 0.5) * s - 0.5 * s < H + 2 * s; ++k) {
        const double zc = (k + 0.5) * s;
        const double mk = particle_added_mass(RHO, H, zc, s, 1.0, Lumping::Strip);
        m += mk;
        fh += particle_hydrostatic_force(RHO, G, H, zc, s, 1.0, Lumping::Strip);
        wet += wetted_length(H, zc, s);
        mz += mk * zc;
      }
      EXPECT_NEAR(m / total_added_mass(RHO, H), 1.0, 1e-12) << "H " << H << " s " << s;
      EXPECT_NEAR(fh / hydrostatic_force(RHO, G, H), 1.0, 1e-12) << "H " << H << " s " << s;
      EXPECT_NEAR(wet, H, 1e-12 * H);
      // the lumped moment (force at the particle centres) converges to 0.4 H
      EXPECT_NEAR(mz / m / H, 0.4, 0.5 * s / H) << "H " << H << " s " << s;
    }
  }
}

// Point lumping (midpoint rule): the relative error of the total is
// (3/2) zeta(-1/2, 1/2) N^-1.5 - N^-2/32 + ..., N = H/s: 0.69 % at N = 5
// strips, 0.26 % at N = 10 (point_sum_error); the two terms predict the
// measured error to 2e-4 of itself from N = 5 on.
TEST(Westergaard, PointLumpingConvergesWithKnownError)
{
  const double H = 10.0;
  double prev = 1.0;
  for (int N : {5, 10, 20, 40, 80, 160, 320, 640}) {
    const double s = H / N;
    double m = 0.0;
    for (int k = 0; k < N; ++k)
      m += particle_added_mass(RHO, H, (k + 0.5) * s, s, 1.0, Lumping::Point);
    const double err = m / total_added_mass(RHO, H) - 1.0;
    EXPECT_GT(err, 0.0) << "the midpoint sum of a concave profile is too large";
    EXPECT_LT(err, 0.01) << "N = " << N;
    EXPECT_LT(err, prev);
    prev = err;
    EXPECT_NEAR(err / point_sum_error(N), 1.0, 2e-4) << "N = " << N;
    // the s^1.5 term alone: within 0.35/sqrt(N) of itself
    const double c = point_sum_error(1) + 1.0 / 32.0;
    EXPECT_NEAR(err / (c * std::pow(N, -1.5)), 1.0, 0.35 / std::sqrt(static_cast<double>(N)));
  }
  EXPECT_NEAR(point_sum_error(10), 2.575e-3, 0.001e-3);
  EXPECT_NEAR(point_sum_error(1) + 1.0 / 32.0, 0.091333, 0.000001);
}

// Koyna's face at dx = 1 m: 92 particle rows from y = 0.5 to 91.5 m;
// point lumping misses the partial top strip, strip lumping does not.
TEST(Westergaard, KoynaFaceAtOneMetre)
{
  double strip = 0.0, point = 0.0;
  for (int k = 0; k < 103; ++k) {
    strip += particle_added_mass(RHO, H_KOYNA, k + 0.5, 1.0, 1.0, Lumping::Strip);
    point += particle_added_mass(RHO, H_KOYNA, k + 0.5, 1.0, 1.0, Lumping::Point);
  }
  const double exact = total_added_mass(RHO, H_KOYNA);
  EXPECT_NEAR(strip / exact, 1.0, 1e-12);
  EXPECT_LT(std::fabs(point / exact - 1.0), 0.01);
}
