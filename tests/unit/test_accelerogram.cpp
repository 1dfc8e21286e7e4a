// Unit tests of dsph_accelerogram.h: file readers, exact integration of the
// piecewise-linear acceleration, peaks, baseline correction, on analytic
// records and on the El Centro 1940 N-S record in data/accelerograms.

#include "dsph_accelerogram.h"
#include "expect_input_error.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

using namespace DSPH;

namespace {

const double PI = 3.14159265358979323846;

// The repository's copy of the record (data/accelerograms), found from the
// source directory CMake passes in, so a clone needs nothing beside it.
std::string find_record(const std::string &name, std::string &tried)
{
  const std::string path = std::string(DSPH_SOURCE_DIR) + "/data/accelerograms/" + name;
  tried += "\n  " + path;
  std::ifstream f(path.c_str());
  return f.good() ? path : std::string();
}

AccelerationRecord read_elcentro()
{
  std::string tried;
  const std::string path = find_record("elcentro_1940_ns.at2", tried);
  if (path.empty()) {
    ADD_FAILURE() << "test data elcentro_1940_ns.at2 not found. Tried:" << tried;
    return AccelerationRecord();
  }
  std::ifstream in(path.c_str());
  return read_peer_at2(in);
}

AccelerationRecord at2(const std::string &text)
{
  std::istringstream in(text);
  return read_peer_at2(in);
}

AccelerationRecord columns(const std::string &text)
{
  std::istringstream in(text);
  return read_acceleration_columns(in);
}

const std::string AT2_HEAD = "PEER STRONG MOTION DATABASE RECORD\n"
                             "TEST RECORD, COMPONENT 000\n"
                             "ACCELERATION TIME HISTORY IN UNITS OF G\n";

}    // namespace

// ---------------------------------------------------------------- readers

TEST(Accelerogram, ReadsAt2NgaHeader)
{
  const AccelerationRecord r = at2(AT2_HEAD + "NPTS=    5, DT=   .0100 SEC\n"
                                              "  .1000000E+00  .2000000E+00 -.3000000E+00\n"
                                              "  .4000000E-01 -.5000000E-02\n");
  ASSERT_EQ(r.size(), 5u);
  ASSERT_EQ(r.components(), 1);
  EXPECT_DOUBLE_EQ(r.units_to_si, STANDARD_GRAVITY);
  EXPECT_DOUBLE_EQ(r.time[4], 0.04);
  EXPECT_DOUBLE_EQ(r.accel[0][2], -0.3);
  EXPECT_DOUBLE_EQ(r.accel[0][4], -0.005);
  EXPECT_EQ(r.title, "PEER STRONG MOTION DATABASE RECORD");
}

TEST(Accelerogram, ReadsAt2OldPeerHeaderAndCrLf)
{
  const AccelerationRecord r = at2("Old PEER record\r\nline 2\r\nline 3\r\n"
                                   "    4    0.0050    NPTS, DT\r\n"
                                   "0.1 0.2\r\n0.3 0.4\r\n\r\n");
  ASSERT_EQ(r.size(), 4u);
  EXPECT_DOUBLE_EQ(r.time[3], 0.015);
  EXPECT_DOUBLE_EQ(r.accel[0][3], 0.4);
}

TEST(Accelerogram, ReadsAt2FortranDExponent)
{
  const AccelerationRecord r = at2(AT2_HEAD + "NPTS= 2 DT= 0.02\n1.5D-02 -2.0d-01\n");
  EXPECT_DOUBLE_EQ(r.accel[0][0], 0.015);
  EXPECT_DOUBLE_EQ(r.accel[0][1], -0.2);
}

TEST(Accelerogram, ReadsColumnsWithCommentsAndBlankLines)
{
  const AccelerationRecord r = columns("# time ax ay az\n"
                                       "\n"
                                       "0.0  0.1 0.2 0.3\n"
                                       "   # a comment line\n"
                                       "0.5  0.4 0.5 0.6   # trailing comment\n"
                                       "1.25 0.7 0.8 0.9\n");
  ASSERT_EQ(r.size(), 3u);
  ASSERT_EQ(r.components(), 3);
  EXPECT_DOUBLE_EQ(r.units_to_si, 1.0);
  EXPECT_DOUBLE_EQ(r.time[2], 1.25);
  EXPECT_DOUBLE_EQ(r.accel[1][1], 0.5);
  EXPECT_DOUBLE_EQ(r.accel[2][2], 0.9);
  EXPECT_EQ(r.title, "time ax ay az");
}

TEST(AccelerogramErrors, At2NptsTooLarge)
{
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  10, DT= .0200 SEC\n0.1 0.2 0.3 0.4\n0.5 0.6 0.7 0.8\n"); },
                     4, "expected 10 values), found 8");
}

TEST(AccelerogramErrors, At2NptsTooSmall)
{
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  3, DT= .0200 SEC\n0.1 0.2\n0.3 0.4\n"); }, 4,
                     "found 4 values");
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  3, DT= .0200 SEC\n0.1 0.2\n0.3 0.4\n"); }, 4,
                     "first extra value is on line 6");
}

TEST(AccelerogramErrors, At2NonNumberToken)
{
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  4, DT= .0200 SEC\n0.1 0.2\n0.3 0.4x\n"); }, 6,
                     "'0.4x'");
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  4, DT= .0200 SEC\n0.1 nan 0.3 0.4\n"); }, 5,
                     "'nan'");
}

TEST(AccelerogramErrors, At2MissingHeader)
{
  // too short for the 4 header lines
  expect_input_error([] { at2("title\nsecond line\n"); }, 3, "missing PEER .AT2 header");
  // samples where the header should be
  expect_input_error([] { at2("0.1 0.2\n0.3 0.4\n0.5 0.6\n0.7 0.8\n0.9 1.0\n"); }, 4, "NPTS");
  // keywords present but no values
  expect_input_error([] { at2(AT2_HEAD + "NPTS=, DT= SEC\n0.1\n"); }, 4, "cannot find");
}

TEST(AccelerogramErrors, At2BadDtAndNpts)
{
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  2, DT= 0.0 SEC\n0.1 0.2\n"); }, 4,
                     "DT must be > 0, found '0.0'");
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  2, DT= -0.01 SEC\n0.1 0.2\n"); }, 4,
                     "DT must be > 0");
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  2, DT= abc SEC\n0.1 0.2\n"); }, 4, "'abc'");
  expect_input_error([] { at2(AT2_HEAD + "NPTS=  2.5, DT= 0.01 SEC\n0.1 0.2\n"); }, 4,
                     "positive integer, found '2.5'");
}

TEST(AccelerogramErrors, ColumnsNonMonotoneTime)
{
  expect_input_error([] { columns("# t a\n0.0 1.0\n0.1 2.0\n\n0.1 3.0\n"); }, 5,
                     "t = 0.1 follows t = 0.1");
  expect_input_error([] { columns("0.0 1.0\n0.2 2.0\n0.15 3.0\n"); }, 3, "t = 0.15");
}

TEST(AccelerogramErrors, ColumnsInconsistentCount)
{
  expect_input_error([] { columns("0.0 1.0 2.0\n0.1 2.0 3.0\n# c\n0.2 3.0\n"); }, 4,
                     "found 2, expected 3");
  expect_input_error([] { columns("0.0 1.0 2.0 3.0 4.0\n"); }, 1, "found 5");
  expect_input_error([] { columns("0.0\n"); }, 1, "found 1");
}

TEST(AccelerogramErrors, ColumnsNonNumberAndEmpty)
{
  expect_input_error([] { columns("0.0 1.0\n0.1 1,5\n"); }, 2,
                     "column 2 (a_x): '1,5' is not a number");
  expect_input_error([] { columns("# only comments\n\n"); }, 2, "no data lines");
}

// ------------------------------------------------------ exact integration

TEST(GroundMotion, ConstantAccelerationIsExact)
{
  // uneven sampling and a record that does not start at t = 0
  const double a0 = 2.5, t0 = 1.0;
  std::vector<double> t = {1.0, 1.3, 2.0, 2.05, 4.0, 6.0};
  std::vector<std::vector<double>> a(1, std::vector<double>(t.size(), a0));
  GroundMotion gm(t, a);
  for (double tt = t0; tt <= 6.0; tt += 0.0137) {
    const double s = tt - t0;
    EXPECT_NEAR(gm.acceleration(0, tt), a0, 1e-13);
    EXPECT_NEAR(gm.velocity(0, tt), a0 * s, 1e-12);
    EXPECT_NEAR(gm.displacement(0, tt), 0.5 * a0 * s * s, 1e-12);
  }
  // before the record: at rest; after: coasting at the final velocity
  EXPECT_EQ(gm.acceleration(0, 0.5), 0.0);
  EXPECT_EQ(gm.velocity(0, 0.5), 0.0);
  EXPECT_EQ(gm.displacement(0, 0.5), 0.0);
  const double vend = a0 * 5.0, xend = 0.5 * a0 * 25.0;
  EXPECT_EQ(gm.acceleration(0, 8.0), 0.0);
  EXPECT_NEAR(gm.velocity(0, 8.0), vend, 1e-12);
  EXPECT_NEAR(gm.displacement(0, 8.0), xend + vend * 2.0, 1e-11);
  EXPECT_NEAR(gm.final_velocity(0), vend, 1e-12);
  EXPECT_NEAR(gm.final_displacement(0), xend, 1e-12);
}

TEST(GroundMotion, LinearRampGivesTheCubic)
{
  const double b = 0.7;
  std::vector<double> t;
  for (int i = 0; i <= 10; ++i) t.push_back(0.3 * i + 0.01 * i * i);
  std::vector<std::vector<double>> a(1);
  for (std::size_t i = 0; i < t.size(); ++i) a[0].push_back(b * t[i]);
  GroundMotion gm(t, a);
  for (double tt = 0.0; tt <= t.back(); tt += 0.01) {
    EXPECT_NEAR(gm.acceleration(0, tt), b * tt, 1e-13);
    EXPECT_NEAR(gm.velocity(0, tt), b * tt * tt / 2.0, 1e-12);
    EXPECT_NEAR(gm.displacement(0, tt), b * tt * tt * tt / 6.0, 1e-12);
  }
}

TEST(GroundMotion, FinelySampledSineMatchesClosedForm)
{
  // a = A sin(w t): v = A/w (1 - cos w t), x = A/w (t - sin(w t)/w).
  // Linear interpolation errs by at most h^2 |a''| / 8 = h^2 A w^2 / 8, so
  // over [0, T] |dv| <= T h^2 A w^2 / 8 and |dx| <= T^2/2 h^2 A w^2 / 8.
  const double A = 1.3, f = 2.0, w = 2.0 * PI * f, h = 1e-3, T = 2.0;
  const int n = static_cast<int>(std::lround(T / h));
  std::vector<double> t(n + 1);
  std::vector<std::vector<double>> a(1, std::vector<double>(n + 1));
  for (int i = 0; i <= n; ++i) {
    t[i] = i * h;
    a[0][i] = A * std::sin(w * t[i]);
  }
  GroundMotion gm(t, a);
  const double interp = h * h * A * w * w / 8.0;
  const double tol_v = T * interp, tol_x = 0.5 * T * T * interp;
  for (double tt = 0.0; tt <= T; tt += 0.00377) {
    EXPECT_NEAR(gm.acceleration(0, tt), A * std::sin(w * tt), interp + 1e-14);
    EXPECT_NEAR(gm.velocity(0, tt), A / w * (1.0 - std::cos(w * tt)), tol_v);
    EXPECT_NEAR(gm.displacement(0, tt), A / w * (tt - std::sin(w * tt) / w), tol_x);
  }
  EXPECT_NEAR(gm.peak_acceleration(0).magnitude(), A, interp);
  EXPECT_NEAR(gm.peak_velocity(0).value, 2.0 * A / w, tol_v);
  // v = A/w (1 - cos w t) is largest at every t = (k + 1/2) / f
  const double phase = std::fmod(gm.peak_velocity(0).time * f, 1.0);
  EXPECT_NEAR(phase, 0.5, h * f);
  EXPECT_NEAR(gm.peak_displacement(0).value, A / w * T, tol_x);
}

TEST(GroundMotion, PeaksInsideASegmentAreFound)
{
  // one segment a = 1 - 2 tau: v = tau - tau^2 peaks at 0.25 (tau = 0.5)
  GroundMotion gv({0.0, 1.0}, {{1.0, -1.0}});
  EXPECT_NEAR(gv.peak_velocity(0).value, 0.25, 1e-15);
  EXPECT_NEAR(gv.peak_velocity(0).time, 0.5, 1e-15);
  // a = 1 - 2.2 tau: v = 0 at tau* = 1/1.1, x(tau*) = tau*^2 / 6 exceeds x(1)
  GroundMotion gx({0.0, 1.0}, {{1.0, -1.2}});
  const double ts = 1.0 / 1.1;
  EXPECT_NEAR(gx.peak_displacement(0).value, ts * ts / 6.0, 1e-15);
  EXPECT_NEAR(gx.peak_displacement(0).time, ts, 1e-14);
  EXPECT_GT(gx.peak_displacement(0).value, gx.final_displacement(0));
}

TEST(GroundMotion, ScaleUnitsAndComponents)
{
  const AccelerationRecord r = columns("0 1 -2\n1 1 -2\n");
  GroundMotion gm(r, 3.0);
  ASSERT_EQ(gm.components(), 2);
  EXPECT_DOUBLE_EQ(gm.acceleration(0, 0.5), 3.0);
  EXPECT_DOUBLE_EQ(gm.acceleration(1, 0.5), -6.0);
  EXPECT_DOUBLE_EQ(gm.velocity(1, 1.0), -6.0);
  EXPECT_THROW(gm.acceleration(2, 0.5), std::out_of_range);
  const AccelerationRecord g = at2(AT2_HEAD + "NPTS= 2, DT= 1.0 SEC\n0.5 0.5\n");
  EXPECT_DOUBLE_EQ(GroundMotion(g, 2.0).acceleration(0, 0.5), STANDARD_GRAVITY);
}

TEST(GroundMotion, RejectsBadSamples)
{
  EXPECT_THROW(GroundMotion({0.0}, {{1.0}}), std::invalid_argument);
  EXPECT_THROW(GroundMotion({0.0, 0.0}, {{1.0, 1.0}}), std::invalid_argument);
  EXPECT_THROW(GroundMotion({0.0, 1.0}, {{1.0}}), std::invalid_argument);
  EXPECT_THROW(GroundMotion({0.0, 1.0}, {{1.0, NAN}}), std::invalid_argument);
}

TEST(GroundMotion, LinearBaselineBringsVelocityAndDisplacementToZero)
{
  // sine plus an offset and a drift, unevenly sampled: without correction
  // the velocity drifts; after it, the record ends at rest where it started
  std::vector<double> t;
  std::vector<std::vector<double>> a(1);
  for (int i = 0; i <= 3000; ++i) {
    const double ti = 0.01 * i + 0.003 * std::sin(1.7 * i);
    t.push_back(ti);
    a[0].push_back(std::sin(2.0 * PI * 1.5 * ti) + 0.05 + 0.01 * ti);
  }
  GroundMotion raw(t, a), corrected(t, a, Baseline::Linear);
  EXPECT_GT(std::fabs(raw.final_velocity(0)), 1.0);
  EXPECT_NEAR(corrected.final_velocity(0), 0.0, 1e-12);
  EXPECT_NEAR(corrected.final_displacement(0), 0.0, 1e-10);
  EXPECT_EQ(corrected.velocity(0, 100.0), corrected.final_velocity(0));
  // the oscillation itself is kept
  EXPECT_NEAR(corrected.peak_acceleration(0).magnitude(), 1.0, 0.2);
}

// ------------------------------------------------------------- El Centro

TEST(ElCentro, HeaderAndSamples)
{
  const AccelerationRecord r = read_elcentro();
  ASSERT_EQ(r.size(), 1559u);
  ASSERT_EQ(r.components(), 1);
  EXPECT_NEAR(r.time[1] - r.time[0], 0.02, 1e-15);
  EXPECT_NEAR(r.time.back(), 1558 * 0.02, 1e-12);
  EXPECT_DOUBLE_EQ(r.accel[0][0], 0.00630);
  EXPECT_DOUBLE_EQ(r.accel[0].back(), 0.00000);
}

TEST(ElCentro, PeakGroundAcceleration)
{
  const AccelerationRecord r = read_elcentro();
  ASSERT_EQ(r.size(), 1559u);
  GroundMotion gm(r, 1.0);
  const PeakValue pga = gm.peak_acceleration(0);
  EXPECT_NEAR(pga.magnitude() / STANDARD_GRAVITY, 0.319, 0.005 * 0.319);
  EXPECT_NEAR(pga.time, 2.02, 0.02 + 1e-12);
}

TEST(ElCentro, IntegrationAgreesWithIndependentTrapezoid)
{
  const AccelerationRecord r = read_elcentro();
  ASSERT_EQ(r.size(), 1559u);
  GroundMotion gm(r, 1.0);
  const double h = 0.02, g = STANDARD_GRAVITY;
  const std::vector<double> &raw = r.accel[0];
  const std::size_t n = raw.size();

  // independent: velocity by the trapezoid rule on the raw samples, then
  // displacement by a second trapezoid rule on that velocity
  std::vector<double> v(n, 0.0), x(n, 0.0);
  for (std::size_t i = 0; i + 1 < n; ++i) {
    v[i + 1] = v[i] + 0.5 * h * g * (raw[i] + raw[i + 1]);
    x[i + 1] = x[i] + 0.5 * h * (v[i] + v[i + 1]);
  }
  double pgv_nodes = 0.0, pgd_nodes = 0.0, pga = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    pgv_nodes = std::max(pgv_nodes, std::fabs(v[i]));
    pgd_nodes = std::max(pgd_nodes, std::fabs(x[i]));
    pga = std::max(pga, g * std::fabs(raw[i]));
  }

  // For piecewise-linear a the trapezoid rule is the exact integral, so the
  // sample velocities agree to round-off.
  for (std::size_t i = 0; i < n; ++i) ASSERT_NEAR(gm.sample_velocities(0)[i], v[i], 1e-12);

  // Exact step: dx = h v_i + h^2 (2 a_i + a_{i+1}) / 6; trapezoid step:
  // h v_i + h^2 (a_i + a_{i+1}) / 4.  The difference h^2 (a_{i+1} - a_i) / 12
  // telescopes, so x_exact(t_i) = x_trap(t_i) - h^2 (a_i - a_0) / 12: an
  // O(h^2) difference, here at most h^2 * 2 PGA / 12 ~ 2e-4 m, and exact once
  // the end correction is added.
  const double tol_x = h * h * 2.0 * pga / 12.0;
  const double end_correction = h * h * g * (raw[n - 1] - raw[0]) / 12.0;
  EXPECT_NEAR(gm.final_displacement(0), x[n - 1], tol_x);
  EXPECT_NEAR(gm.final_displacement(0), x[n - 1] - end_correction, 1e-12);
  EXPECT_NEAR(gm.final_velocity(0), v[n - 1], 1e-12);

  // Peaks between samples: v can exceed its sample values only where a
  // changes sign inside a step, by at most |a| h / 2 <= PGA h / 2; x only
  // where v = 0 inside a step, where |v| <= PGA h, so by at most PGA h^2 / 2
  // (plus the O(h^2) trapezoid difference above).
  const PeakValue pgv = gm.peak_velocity(0), pgd = gm.peak_displacement(0);
  EXPECT_GE(pgv.magnitude(), pgv_nodes - 1e-12);
  EXPECT_LE(pgv.magnitude(), pgv_nodes + 0.5 * pga * h);
  EXPECT_NEAR(pgd.magnitude(), pgd_nodes, 0.5 * pga * h * h + tol_x);
  // and the exact peaks bound a dense evaluation of the interpolant
  double dense_v = 0.0, dense_x = 0.0;
  for (double t = 0.0; t <= gm.end_time(); t += h / 50.0) {
    dense_v = std::max(dense_v, std::fabs(gm.velocity(0, t)));
    dense_x = std::max(dense_x, std::fabs(gm.displacement(0, t)));
  }
  EXPECT_LE(dense_v, pgv.magnitude() + 1e-14);
  EXPECT_NEAR(dense_v, pgv.magnitude(), 1e-4 * pgv.magnitude());
  EXPECT_LE(dense_x, pgd.magnitude() + 1e-14);
  EXPECT_NEAR(dense_x, pgd.magnitude(), 1e-6 * pgd.magnitude());
}

TEST(ElCentro, BaselineCorrectionAndQuotableNumbers)
{
  const AccelerationRecord r = read_elcentro();
  ASSERT_EQ(r.size(), 1559u);
  GroundMotion raw(r, 1.0), corrected(r, 1.0, Baseline::Linear);
  EXPECT_NEAR(corrected.final_velocity(0), 0.0, 1e-12);
  EXPECT_NEAR(corrected.final_displacement(0), 0.0, 1e-11);
  // the correction is small: PGA hardly changes
  EXPECT_NEAR(corrected.peak_acceleration(0).magnitude(), raw.peak_acceleration(0).magnitude(),
              0.01 * raw.peak_acceleration(0).magnitude());

  const GroundMotion *motions[2] = {&raw, &corrected};
  const char *names[2] = {"uncorrected", "linear baseline"};
  for (int m = 0; m < 2; ++m) {
    const GroundMotion &gm = *motions[m];
    const PeakValue pga = gm.peak_acceleration(0), pgv = gm.peak_velocity(0),
                    pgd = gm.peak_displacement(0);
    std::printf("[ El Centro 1940 N-S, %s ]\n"
                "  PGA = %.4f m/s^2 = %.5f g at t = %.2f s\n"
                "  PGV = %.4f m/s at t = %.3f s\n"
                "  PGD = %.4f m at t = %.3f s\n"
                "  final velocity = %.3e m/s, final displacement = %.4e m\n",
                names[m], pga.magnitude(), pga.magnitude() / STANDARD_GRAVITY, pga.time,
                pgv.magnitude(), pgv.time, pgd.magnitude(), pgd.time, gm.final_velocity(0),
                gm.final_displacement(0));
  }
}

// fix dsph/ground file without format: the extension decides
TEST(Accelerogram, FormatFromTheExtension)
{
  EXPECT_TRUE(is_at2_path("elcentro.at2"));
  EXPECT_TRUE(is_at2_path("dir/RSN6.AT2"));
  EXPECT_TRUE(is_at2_path(".At2"));
  EXPECT_FALSE(is_at2_path("at2"));
  EXPECT_FALSE(is_at2_path("record.txt"));
  EXPECT_FALSE(is_at2_path("record.at2.txt"));
  EXPECT_FALSE(is_at2_path(""));
}
