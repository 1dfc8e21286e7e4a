// Unit tests of dsph_damaged_stress.h (the stress of damaged material, its
// energy, the release of a damage increment, friction) and of the crack-speed
// bound of dsph_damage.h, against closed forms. Tolerances are stated next to
// each check.

#include "dsph_damage.h"
#include "dsph_damaged_stress.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace {

const double K = 16.7e9, G = 8.1e9;    // Koyna concrete
const double kPi = 3.14159265358979323846;
using DSPH::Sym::XX;
using DSPH::Sym::XY;
using DSPH::Sym::YY;
using DSPH::Sym::ZZ;

double norm(const double s[6]) { return std::sqrt(DSPH::double_dot(s, s)); }

void random_deviator(std::mt19937 &gen, double scale, double s[6])
{
  std::uniform_real_distribution<double> u(-scale, scale);
  for (int k = 0; k < 6; ++k) s[k] = u(gen);
  const double m = (s[XX] + s[YY] + s[ZZ]) / 3.0;
  s[XX] -= m;
  s[YY] -= m;
  s[ZZ] -= m;
}

}    // namespace

// R_s = sqrt(V/pi) (disc of unit thickness) in 2D, (3V/(4 pi))^(1/3) in 3D;
// the bound C_g/R_s replaces larger rates only.
TEST(CrackSpeed, RadiusAndBound)
{
  EXPECT_NEAR(DSPH::particle_radius(1.0, 2), 1.0 / std::sqrt(kPi), 1e-15);
  EXPECT_NEAR(DSPH::particle_radius(1.0, 3), std::cbrt(3.0 / (4.0 * kPi)), 1e-15);
  // a sphere of radius 2 has V = 32 pi / 3
  EXPECT_NEAR(DSPH::particle_radius(32.0 * kPi / 3.0, 3), 2.0, 1e-14);
  const double cg = 1354.0, R = 0.5;
  EXPECT_EQ(DSPH::crack_speed_limited_rate(1000.0, cg, R), 1000.0);
  EXPECT_EQ(DSPH::crack_speed_limited_rate(1.0e6, cg, R), cg / R);
  EXPECT_EQ(DSPH::crack_speed_limited_rate(1.0e6, cg, 0.0), 1.0e6);    // no radius: no bound
}

// With the bound, D^(1/3) needs at least R_s/C_g to go from 0 to 1, whatever
// the step: integrating a rate far above the bound with any dt gives
// D^(1/3) = min(1, C_g t / R_s) exactly (to round-off, 1e-12).
TEST(CrackSpeed, GrowthTimeIndependentOfStep)
{
  const double cg = 1354.0, R = DSPH::particle_radius(1.0, 2);
  const double rate = DSPH::crack_speed_limited_rate(1.0e9, cg, R);
  for (double dt : {1.0e-6, 2.0e-5, 6.25e-5, 1.25e-4}) {
    double D = 0.0, t = 0.0;
    while (t + dt <= 2.0e-4 + 1e-15) {
      D = DSPH::advance_damage(D, rate, dt, 1.0, nullptr);
      t += dt;
    }
    EXPECT_NEAR(std::cbrt(D), std::min(1.0, cg * t / R), 1e-12) << "dt " << dt;
  }
}

// Undamaged: the acting stress is -P I + S in either model, and its energy
// P^2/(2K) + S:S/(4G) (to 1e-15 relative).
TEST(DamagedStress, UndamagedIsElastic)
{
  const double S[6] = {1.0e7, -4.0e6, -6.0e6, 2.0e6, 0.0, 0.0};
  const double Sr[6] = {5.0, 5.0, 5.0, 5.0, 5.0, 5.0};
  const double P = -3.0e6;
  for (auto model : {DSPH::DamagedStress::Principal, DSPH::DamagedStress::Degrade}) {
    double sig[6], ref[6];
    DSPH::acting_stress(model, P, S, Sr, 0.0, sig);
    DSPH::total_stress(P, S, ref);
    for (int k = 0; k < 6; ++k) EXPECT_EQ(sig[k], ref[k]);
    EXPECT_NEAR(DSPH::acting_energy_density(model, P, S, Sr, 0.0, K, G),
                DSPH::elastic_energy_density(P, S, K, G), 1e-15 * DSPH::elastic_energy_density(P, S, K, G));
  }
}

// Fully damaged (degrade): no tension (P < 0 acts as 0), the full pressure
// in compression, and only the rubble deviator.
TEST(DamagedStress, DegradeFullyDamaged)
{
  const double S[6] = {1.0e8, -5.0e7, -5.0e7, 3.0e7, 0.0, 0.0};
  const double Sr[6] = {1.0e6, -1.0e6, 0.0, 2.0e5, 0.0, 0.0};
  double sig[6];
  DSPH::degrade_stress(-2.0e7, S, Sr, 1.0, sig);    // tension: none
  for (int k = 0; k < 6; ++k) EXPECT_EQ(sig[k], Sr[k]);
  DSPH::degrade_stress(3.0e7, S, Sr, 1.0, sig);    // compression: all of it
  EXPECT_EQ(sig[XX], Sr[XX] - 3.0e7);
  EXPECT_EQ(sig[ZZ], Sr[ZZ] - 3.0e7);
  EXPECT_EQ(sig[XY], Sr[XY]);
}

// The energy is the potential of the acting stress at fixed D: a small
// strain increment de changes psi by sigma_d : de to first order. With
// dP = -K tr(de) and dS = 2G dev(de) (and dS_r the same) the check is a
// finite difference: |dpsi - sigma:de| / |sigma:de| < 1e-5 at |de| = 1e-9.
TEST(DamagedStress, EnergyIsPotentialOfActingStress)
{
  std::mt19937 gen(7);
  for (int trial = 0; trial < 200; ++trial) {
    double S[6], Sr[6], de[6];
    random_deviator(gen, 5.0e7, S);
    random_deviator(gen, 1.0e7, Sr);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int k = 0; k < 6; ++k) de[k] = 1e-9 * u(gen);
    const double P = 4.0e7 * u(gen), D = 0.5 * (1.0 + u(gen));
    const double tr = de[XX] + de[YY] + de[ZZ];
    double S2[6], Sr2[6];
    for (int k = 0; k < 6; ++k) {
      const double dev = de[k] - (k < 3 ? tr / 3.0 : 0.0);
      S2[k] = S[k] + 2.0 * G * dev;
      Sr2[k] = Sr[k] + 2.0 * G * dev;
    }
    const double P2 = P - K * tr;
    if (P * P2 <= 0.0) continue;    // the kink of max(P,0)
    double sig[6], mid[6];
    DSPH::degrade_stress(0.5 * (P + P2), S, Sr, D, sig);
    for (int k = 0; k < 6; ++k) {
      double a[6], b[6];
      DSPH::degrade_stress(P, S, Sr, D, a);
      DSPH::degrade_stress(P2, S2, Sr2, D, b);
      mid[k] = 0.5 * (a[k] + b[k]);
    }
    const double work = DSPH::double_dot(mid, de);
    const double dpsi = DSPH::degrade_energy_density(P2, S2, Sr2, D, K, G) -
        DSPH::degrade_energy_density(P, S, Sr, D, K, G);
    EXPECT_NEAR(dpsi, work, 1e-5 * std::fabs(work) + 1e-12) << "trial " << trial;
  }
}

// A damage increment never raises the energy: the release is >= 0 (to
// 1e-9 of the energy, round-off), and it equals psi(old) - psi(new).
TEST(DamagedStress, TransferReleasesEnergy)
{
  std::mt19937 gen(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 1000; ++trial) {
    double S[6], Sr[6];
    random_deviator(gen, 8.0e7, S);
    random_deviator(gen, 3.0e7, Sr);
    const double P = 6.0e7 * u(gen), mu = 0.5 * (1.0 + u(gen));
    const double D0 = trial % 4 == 0 ? 0.0 : 0.5 * (1.0 + u(gen));
    const double D1 = D0 + (1.0 - D0) * 0.5 * (1.0 + u(gen));
    DSPH::friction_project(Sr, P, mu, Sr);    // an admissible rubble state
    const double before = DSPH::degrade_energy_density(P, S, Sr, D0, K, G);
    const double rel = DSPH::degrade_transfer(P, S, Sr, D0, D1, mu, K, G);
    const double after = DSPH::degrade_energy_density(P, S, Sr, D1, K, G);
    EXPECT_GE(rel, -1e-9 * before) << "trial " << trial;
    EXPECT_NEAR(rel, before - after, 1e-9 * before);
    // the new rubble deviator is inside the cone
    EXPECT_LE(norm(Sr), DSPH::friction_limit_norm(P, mu) * (1.0 + 1e-12) + 1e-6);
  }
}

// Tension released in full: a particle in pure hydrostatic tension (P < 0,
// S = 0) that breaks completely releases P^2/(2K) (to 1e-14 relative).
TEST(DamagedStress, TensionReleasedOnBreaking)
{
  const double P = -2.0e8, S[6] = {0, 0, 0, 0, 0, 0};
  double Sr[6] = {0, 0, 0, 0, 0, 0};
  const double rel = DSPH::degrade_transfer(P, S, Sr, 0.0, 1.0, 0.6, K, G);
  EXPECT_NEAR(rel, P * P / (2.0 * K), 1e-14 * P * P / (2.0 * K));
}

// The friction cone: sqrt(J2) = |S|/sqrt(2) <= mu P; mu = 0 or P <= 0
// holds no shear at all.
TEST(DamagedStress, FrictionCone)
{
  const double mu = 0.6, P = 1.0e7;
  double S[6] = {3.0e7, -3.0e7, 0.0, 1.0e7, 0.0, 0.0}, out[6];
  DSPH::friction_project(S, P, mu, out);
  EXPECT_NEAR(norm(out) / std::sqrt(2.0), mu * P, 1e-9 * mu * P);
  for (int k = 0; k < 6; ++k) EXPECT_NEAR(out[k] / norm(out), S[k] / norm(S), 1e-15);
  DSPH::friction_project(S, -P, mu, out);
  EXPECT_EQ(norm(out), 0.0);
  DSPH::friction_project(S, P, 0.0, out);
  EXPECT_EQ(norm(out), 0.0);
  const double small[6] = {1.0e5, -1.0e5, 0.0, 0.0, 0.0, 0.0};
  DSPH::friction_project(small, P, mu, out);    // inside: unchanged
  for (int k = 0; k < 6; ++k) EXPECT_EQ(out[k], small[k]);
}

// Steady simple shear of rubble at the cone: each step adds 2G dg to S_xy
// and the return takes it back. The work per step is tau dg with
// tau = mu P (the stress the forces act with), and the booked friction
// must equal it to O(dg) (here 1e-6 relative), not exceed it by the
// trial's (2G dg)^2/(4G) as a booking of S_trial^2 - S^2 would.
TEST(DamagedStress, FrictionBooksTheWorkOfSliding)
{
  const double mu = 0.6, P = 1.0e7, tau = mu * P, dg = 1e-8;
  double Sr[6] = {0, 0, 0, tau, 0, 0};
  double booked = 0.0;
  const int n = 1000;
  for (int step = 0; step < n; ++step) {
    double old[6];
    for (int k = 0; k < 6; ++k) old[k] = Sr[k];
    Sr[XY] += 2.0 * G * 0.5 * dg;    // de_xy = dg/2
    booked += DSPH::friction_return(Sr, old, P, mu, G);
  }
  // work of the shear stress on the shear strain: tau * (2 de_xy) per step
  const double work = n * tau * dg;
  EXPECT_NEAR(booked, work, 1e-6 * work);
  EXPECT_NEAR(Sr[XY], tau, 1e-9 * tau);
}

// The principal model: tensile principal values scaled by (1 - D), the
// compressive ones kept; so in pure shear at D = 1 the compressive
// principal stress survives (the unbounded stress of broken material).
TEST(DamagedStress, PrincipalKeepsCompression)
{
  const double S[6] = {0, 0, 0, 1.0e8, 0, 0}, Sr[6] = {0, 0, 0, 0, 0, 0};
  double sig[6];
  DSPH::acting_stress(DSPH::DamagedStress::Principal, 0.0, S, Sr, 1.0, sig);
  // principal values +1e8 (scaled to 0) and -1e8 (kept): sigma = -1e8 e e^T
  // with e = (1, -1)/sqrt(2): xx = yy = -5e7, xy = +5e7
  EXPECT_NEAR(sig[XX], -5.0e7, 1e-6);
  EXPECT_NEAR(sig[YY], -5.0e7, 1e-6);
  EXPECT_NEAR(sig[XY], 5.0e7, 1e-6);
  DSPH::acting_stress(DSPH::DamagedStress::Degrade, 0.0, S, Sr, 1.0, sig);
  EXPECT_EQ(norm(sig), 0.0);
}
