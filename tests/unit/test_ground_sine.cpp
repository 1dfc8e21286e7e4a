// Unit tests of dsph_ground_sine.h: the sinusoidal ground motion of fix
// dsph/ground sine, from rest and steady, with the amplitude given as
// acceleration, velocity or displacement.

#include "dsph_ground_sine.h"

#include <gtest/gtest.h>

#include <cmath>

using DSPH::SineGroundMotion;

namespace {

const double PI = 3.14159265358979323846;

SineGroundMotion motion(SineGroundMotion::Amplitude kind, bool steady)
{
  SineGroundMotion m;
  m.amplitude = kind;
  m.steady = steady;
  m.set(0, 0.8, 2.5, 0.4);
  m.prepare();
  return m;
}

struct State {
  double a[3], v[3], u[3];
};

State at(const SineGroundMotion &m, double t)
{
  State s;
  for (int c = 0; c < 3; ++c) s.a[c] = s.v[c] = s.u[c] = -7.0;    // untouched unless driven
  m.evaluate(t, s.a, s.v, s.u);
  return s;
}

}    // namespace

TEST(GroundSine, OnlyTheGivenDirectionsAreDriven)
{
  SineGroundMotion m;
  m.set(1, 1.0, 3.0, 0.0);
  m.prepare();
  EXPECT_FALSE(m.active(0));
  EXPECT_TRUE(m.active(1));
  const State s = at(m, 0.1);
  EXPECT_EQ(s.a[0], -7.0);
  EXPECT_EQ(s.u[2], -7.0);
  EXPECT_NE(s.a[1], -7.0);
}

TEST(GroundSine, FromRestStartsAtRest)
{
  using Amp = SineGroundMotion::Amplitude;
  for (auto kind : {Amp::Acceleration, Amp::Velocity, Amp::Displacement}) {
    const State s = at(motion(kind, false), 0.0);
    EXPECT_NEAR(s.v[0], 0.0, 1e-14);
    EXPECT_NEAR(s.u[0], 0.0, 1e-14);
  }
}

TEST(GroundSine, SteadyDisplacementIsRelativeToTheStart)
{
  const State s = at(motion(SineGroundMotion::Amplitude::Acceleration, true), 0.0);
  EXPECT_NEAR(s.u[0], 0.0, 1e-14);
  EXPECT_NEAR(s.v[0], -0.8 / (2 * PI * 2.5) * std::cos(0.4), 1e-14);
}

TEST(GroundSine, TheGivenQuantityIsTheSinusoid)
{
  const double A = 0.8, w = 2 * PI * 2.5, phi = 0.4;
  for (double t : {0.0, 0.03, 0.17, 0.5}) {
    const double given = A * std::sin(w * t + phi);
    // steady motion: the named quantity is exactly A sin(w t + phi)
    EXPECT_NEAR(at(motion(SineGroundMotion::Amplitude::Acceleration, true), t).a[0], given, 1e-12);
    EXPECT_NEAR(at(motion(SineGroundMotion::Amplitude::Velocity, true), t).v[0], given, 1e-12);
    // displacement relative to t = 0
    EXPECT_NEAR(at(motion(SineGroundMotion::Amplitude::Displacement, true), t).u[0],
                given - A * std::sin(phi), 1e-12);
  }
}

TEST(GroundSine, VelocityAndDisplacementIntegrateTheAcceleration)
{
  // central differences of u and v against v and a, from rest and steady
  const double h = 1e-5;
  for (bool steady : {false, true}) {
    const SineGroundMotion m = motion(SineGroundMotion::Amplitude::Velocity, steady);
    for (double t : {0.05, 0.21, 0.73}) {
      const State lo = at(m, t - h), mid = at(m, t), hi = at(m, t + h);
      EXPECT_NEAR((hi.v[0] - lo.v[0]) / (2 * h), mid.a[0],
                  1e-5 * std::fabs(m.acceleration_amplitude(0)));
      EXPECT_NEAR((hi.u[0] - lo.u[0]) / (2 * h), mid.v[0], 1e-6);
    }
  }
}

TEST(GroundSine, DerivedAmplitudeAndPhase)
{
  const double w = 2 * PI * 2.5;
  const SineGroundMotion v = motion(SineGroundMotion::Amplitude::Velocity, false);
  EXPECT_DOUBLE_EQ(v.angular_frequency(0), w);
  EXPECT_DOUBLE_EQ(v.acceleration_amplitude(0), 0.8 * w);
  EXPECT_DOUBLE_EQ(v.acceleration_phase(0), 0.4 + 0.5 * PI);
  const SineGroundMotion u = motion(SineGroundMotion::Amplitude::Displacement, false);
  EXPECT_DOUBLE_EQ(u.acceleration_amplitude(0), 0.8 * w * w);
  EXPECT_DOUBLE_EQ(u.acceleration_phase(0), 0.4 + PI);
}
