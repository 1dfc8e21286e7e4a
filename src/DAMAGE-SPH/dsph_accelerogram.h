// Ground-motion records: reading accelerograms and integrating them.
//
// LAMMPS-free and header-only, so the ground-motion fix and the unit tests
// share one implementation.  Two file formats are read:
//
//   * PEER .AT2 (NGA and the older PEER strong-motion database): 4 header
//     lines, the 4th giving the number of points and the time step, then the
//     acceleration samples in g, any number per line.
//   * plain columns "t a_x [a_y [a_z]]", '#' comments, blank lines ignored.
//
// GroundMotion turns samples into a(t), v(t), x(t): the acceleration is
// interpolated linearly between samples and integrated exactly (velocity is
// piecewise quadratic, displacement piecewise cubic), so velocity and
// displacement are consistent with the acceleration the body actually feels
// and the work done by the ground can be balanced exactly.

#ifndef DSPH_ACCELEROGRAM_H
#define DSPH_ACCELEROGRAM_H

#include "dsph_parse.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <istream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace DSPH {

// Standard gravity (CGPM 1901), the "g" in which PEER records are given.
const double STANDARD_GRAVITY = 9.80665;

// Samples as read from a file, before any unit conversion.
struct AccelerationRecord {
  std::vector<double> time;                // s, strictly increasing
  std::vector<std::vector<double>> accel;  // accel[component][sample], file units
  double units_to_si = 1.0;                // factor to m/s^2 (g for .AT2)
  std::string title;                       // first header line / first comment

  int components() const { return static_cast<int>(accel.size()); }
  std::size_t size() const { return time.size(); }
};

namespace accelerogram_detail {

  // Parses a whole token as a finite double (dsph_parse.h).  Fortran 'D'
  // exponents (1.0D-03), found in old records, are accepted.
  inline NumberProblem parse_number(const std::string &token, double &value)
  {
    std::string s(token);
    for (std::size_t i = 0; i < s.size(); ++i)
      if (s[i] == 'D' || s[i] == 'd') s[i] = 'e';
    return parse_double(s, value);
  }

  inline std::vector<std::string> split_whitespace(const std::string &line)
  {
    std::vector<std::string> tokens;
    std::istringstream in(line);
    std::string tok;
    while (in >> tok) tokens.push_back(tok);
    return tokens;
  }

  // getline that also drops a trailing '\r', so files written on Windows read
  // the same as Unix ones.
  inline bool read_line(std::istream &in, std::string &line)
  {
    if (!std::getline(in, line)) return false;
    if (!line.empty() && line[line.size() - 1] == '\r') line.erase(line.size() - 1);
    return true;
  }

  inline std::string to_upper(std::string s)
  {
    for (std::size_t i = 0; i < s.size(); ++i)
      s[i] = static_cast<char>(std::toupper(static_cast<unsigned char>(s[i])));
    return s;
  }

  inline std::string trim(const std::string &s)
  {
    const std::size_t b = s.find_first_not_of(" \t");
    if (b == std::string::npos) return std::string();
    const std::size_t e = s.find_last_not_of(" \t");
    return s.substr(b, e - b + 1);
  }

  // The text written right after "KEY" and an optional '=' / ':'
  // ("NPTS=  1559," -> "1559"), searched for in the upper-cased line but
  // returned as written in the original.  Empty if there is none.
  inline std::string value_after_key(const std::string &upper, const std::string &original,
                                     const std::string &key)
  {
    const std::size_t k = upper.find(key);
    if (k == std::string::npos) return std::string();
    std::size_t p = k + key.size();
    while (p < upper.size() && (upper[p] == ' ' || upper[p] == '\t')) ++p;
    if (p >= upper.size() || (upper[p] != '=' && upper[p] != ':')) return std::string();
    ++p;
    while (p < upper.size() && (upper[p] == ' ' || upper[p] == '\t')) ++p;
    std::size_t e = p;
    while (e < upper.size() && upper[e] != ' ' && upper[e] != '\t' && upper[e] != ',' &&
           upper[e] != ';')
      ++e;
    return original.substr(p, e - p);
  }

  // NPTS and DT from the 4th line of a PEER file.  Two variants exist:
  //   NGA / PEER 2005+:        "NPTS=  1559, DT= .02000 SEC"
  //   older PEER database:     "  1559   0.0200   NPTS, DT"
  inline void parse_at2_header(const std::string &line, int line_number, long &npts, double &dt)
  {
    const std::string upper = accelerogram_detail::to_upper(line);
    std::string npts_text, dt_text;
    if (upper.find("NPTS") == std::string::npos || upper.find("DT") == std::string::npos)
      throw InputError(line_number,
                       "missing or invalid PEER .AT2 header: line 4 must give the number of "
                       "points and the time step ('NPTS= n, DT= dt SEC' or 'n dt NPTS, DT'), "
                       "found '" + trim(line) + "'");
    npts_text = value_after_key(upper, line, "NPTS");
    if (!npts_text.empty()) {
      dt_text = value_after_key(upper, line, "DT");
    } else {
      // numbers first, keywords after
      const std::vector<std::string> tokens = split_whitespace(line.substr(0, upper.find("NPTS")));
      std::vector<std::string> numbers;
      for (std::size_t i = 0; i < tokens.size(); ++i) {
        std::string t = tokens[i];
        while (!t.empty() && (t[t.size() - 1] == ',' || t[t.size() - 1] == ';'))
          t.erase(t.size() - 1);
        if (!t.empty()) numbers.push_back(t);
      }
      if (numbers.size() >= 2) {
        npts_text = numbers[0];
        dt_text = numbers[1];
      }
    }
    if (npts_text.empty() || dt_text.empty())
      throw InputError(line_number,
                       "invalid PEER .AT2 header: cannot find the values of NPTS and DT in '" +
                           trim(line) + "'");

    double n = 0.0;
    NumberProblem p = parse_number(npts_text, n);
    if (p != NumberProblem::None)
      throw InputError(line_number, "invalid PEER .AT2 header: NPTS: " + describe(p, npts_text));
    if (n != std::floor(n) || n < 1.0 || n > 1.0e12)
      throw InputError(line_number, "invalid PEER .AT2 header: NPTS must be a positive integer, "
                                    "found '" + npts_text + "'");
    npts = static_cast<long>(n);
    p = parse_number(dt_text, dt);
    if (p != NumberProblem::None)
      throw InputError(line_number, "invalid PEER .AT2 header: DT: " + describe(p, dt_text));
    if (!(dt > 0.0))
      throw InputError(line_number,
                       "invalid PEER .AT2 header: DT must be > 0, found '" + dt_text + "'");
  }

}    // namespace accelerogram_detail

// the format a path's extension implies: .at2 (any case) is PEER, anything
// else columns
inline bool is_at2_path(const std::string &path)
{
  if (path.size() < 4) return false;
  return accelerogram_detail::to_upper(path.substr(path.size() - 4)) == ".AT2";
}

// Reads a PEER .AT2 record.  Samples are at t_i = i*DT, i = 0..NPTS-1 (the
// PEER convention: the first sample is at t = 0), in g: units_to_si is set to
// STANDARD_GRAVITY.  The number of values must equal NPTS exactly, since a
// mismatch means a truncated or mis-identified file.
inline AccelerationRecord read_peer_at2(std::istream &in)
{
  using namespace accelerogram_detail;
  AccelerationRecord rec;
  std::string line;
  int line_number = 0;
  for (int h = 0; h < 4; ++h) {
    if (!read_line(in, line))
      throw InputError(line_number + 1,
                       "missing PEER .AT2 header: the file ends after " +
                           std::to_string(line_number) + " line(s), 4 header lines are required");
    ++line_number;
    if (h == 0) rec.title = trim(line);
  }
  long npts = 0;
  double dt = 0.0;
  parse_at2_header(line, line_number, npts, dt);

  std::vector<double> values;
  values.reserve(static_cast<std::size_t>(std::min(npts, 10000000L)));
  int first_extra_line = 0;    // line holding value number NPTS+1, for the message
  int last_data_line = line_number;
  while (read_line(in, line)) {
    ++line_number;
    const std::vector<std::string> tokens = split_whitespace(line);
    if (tokens.empty()) continue;
    last_data_line = line_number;
    for (std::size_t i = 0; i < tokens.size(); ++i) {
      double v;
      const NumberProblem p = parse_number(tokens[i], v);
      if (p != NumberProblem::None)
        throw InputError(line_number, "value " + std::to_string(values.size() + 1) +
                                          " of the record: " + describe(p, tokens[i]));
      values.push_back(v);
      if (static_cast<long>(values.size()) == npts + 1) first_extra_line = line_number;
    }
  }
  if (static_cast<long>(values.size()) != npts) {
    std::string msg = "NPTS mismatch: the header declares NPTS= " + std::to_string(npts) +
        " (expected " + std::to_string(npts) + " values), found " +
        std::to_string(values.size()) + " values in lines 5-" + std::to_string(last_data_line);
    if (first_extra_line > 0)
      msg += "; the first extra value is on line " + std::to_string(first_extra_line);
    throw InputError(4, msg);
  }

  rec.time.resize(values.size());
  for (std::size_t i = 0; i < values.size(); ++i) rec.time[i] = static_cast<double>(i) * dt;
  rec.accel.assign(1, values);
  rec.units_to_si = STANDARD_GRAVITY;
  return rec;
}

// Reads plain columns "t a_x [a_y [a_z]]".  '#' starts a comment (whole line
// or the rest of a line); blank lines are skipped.  Every data line must have
// the column count of the first, and time must increase strictly (a repeated
// or backward time makes interpolation ambiguous).  No unit is implied:
// units_to_si = 1, i.e. m/s^2 unless the caller's scale factor says otherwise.
inline AccelerationRecord read_acceleration_columns(std::istream &in)
{
  using namespace accelerogram_detail;
  AccelerationRecord rec;
  std::string line;
  int line_number = 0;
  std::size_t ncols = 0;
  int previous_line = 0;
  std::string previous_time;    // as written, for the error message
  bool have_title = false;
  while (read_line(in, line)) {
    ++line_number;
    const std::size_t hash = line.find('#');
    if (hash != std::string::npos) {
      if (!have_title && rec.time.empty() && trim(line.substr(0, hash)).empty()) {
        rec.title = trim(line.substr(hash + 1));
        have_title = !rec.title.empty();
      }
      line.erase(hash);
    }
    const std::vector<std::string> tokens = split_whitespace(line);
    if (tokens.empty()) continue;

    if (ncols == 0) {
      if (tokens.size() < 2 || tokens.size() > 4)
        throw InputError(line_number, "expected 2 to 4 columns 't a_x [a_y [a_z]]', found " +
                                          std::to_string(tokens.size()) + " in '" +
                                          trim(line) + "'");
      ncols = tokens.size();
      rec.accel.assign(ncols - 1, std::vector<double>());
    } else if (tokens.size() != ncols) {
      throw InputError(line_number, "inconsistent number of columns: found " +
                                        std::to_string(tokens.size()) + ", expected " +
                                        std::to_string(ncols) + " as on line " +
                                        std::to_string(previous_line == 0 ? line_number
                                                                          : previous_line) +
                                        ", in '" + trim(line) + "'");
    }

    static const char *const column_names[4] = {"t", "a_x", "a_y", "a_z"};
    std::vector<double> v(ncols);
    for (std::size_t c = 0; c < ncols; ++c) {
      const NumberProblem p = parse_number(tokens[c], v[c]);
      if (p != NumberProblem::None)
        throw InputError(line_number, "column " + std::to_string(c + 1) + " (" +
                                          column_names[c] + "): " + describe(p, tokens[c]));
    }
    if (!rec.time.empty() && !(v[0] > rec.time.back())) {
      throw InputError(line_number, "time must increase strictly: t = " + tokens[0] +
                                        " follows t = " + previous_time + " (line " +
                                        std::to_string(previous_line) + ")");
    }
    rec.time.push_back(v[0]);
    for (std::size_t c = 1; c < ncols; ++c) rec.accel[c - 1].push_back(v[c]);
    previous_line = line_number;
    previous_time = tokens[0];
  }
  if (rec.time.empty()) throw InputError(line_number, "no data lines 't a_x [a_y [a_z]]' found");
  rec.units_to_si = 1.0;
  return rec;
}

// Baseline correction of the acceleration.
//   None:   samples used as given.
//   Linear: subtract the straight line c0 + c1*t that best fits the
//           (piecewise-linear) acceleration in the continuous least-squares
//           sense over the record.  This is the classical linear baseline
//           correction; doing the fit on the interpolated signal with exact
//           integrals (rather than on the samples) makes the residual
//           orthogonal to 1 and t over [t_first, t_last], and since
//             v(t_last) = int a dt,   x(t_last) = int (t_last - t) a dt,
//           the corrected record ends with zero velocity AND zero
//           displacement (to round-off): the ground comes back to rest where
//           it started, so the base does not drift away over a long run.
enum class Baseline { None, Linear };

// Extreme of a signed quantity: the value of largest magnitude (sign kept)
// and when it occurs.
struct PeakValue {
  double value = 0.0;
  double time = 0.0;
  double magnitude() const { return std::fabs(value); }
};

// Ground motion from samples of acceleration, one to three components.
//
// Between samples a(t) is linear, v and x are its exact integrals with
// v(t_first) = 0 and x(t_first) = 0.  Outside the record:
//   t < t_first:  a = v = x = 0 (the ground is at rest before the record);
//   t > t_last:   a = 0, v = v(t_last), x = x(t_last) + v(t_last) (t - t_last)
//                 (the ground coasts: no acceleration is invented; with
//                 Baseline::Linear v(t_last) = 0 and the ground stays put).
// If a(t_first) != 0 the acceleration jumps at t_first; v and x stay
// continuous everywhere.
class GroundMotion {
 public:
  GroundMotion() {}

  // time: strictly increasing, at least 2 samples; accel_si[c][i] in m/s^2.
  GroundMotion(const std::vector<double> &time, const std::vector<std::vector<double>> &accel_si,
               Baseline baseline = Baseline::None) :
      time_(time), accel_(accel_si)
  {
    check_samples();
    if (baseline == Baseline::Linear)
      for (std::size_t c = 0; c < accel_.size(); ++c) remove_linear_baseline(accel_[c]);
    integrate();
  }

  // From a record read from a file: values are multiplied by
  // record.units_to_si * scale (scale is the user's amplification factor).
  GroundMotion(const AccelerationRecord &record, double scale,
               Baseline baseline = Baseline::None) :
      time_(record.time), accel_(record.accel)
  {
    if (!std::isfinite(scale)) throw std::invalid_argument("GroundMotion: scale factor must be finite");
    const double f = record.units_to_si * scale;
    for (std::size_t c = 0; c < accel_.size(); ++c)
      for (std::size_t i = 0; i < accel_[c].size(); ++i) accel_[c][i] *= f;
    check_samples();
    if (baseline == Baseline::Linear)
      for (std::size_t c = 0; c < accel_.size(); ++c) remove_linear_baseline(accel_[c]);
    integrate();
  }

  int components() const { return static_cast<int>(accel_.size()); }
  std::size_t size() const { return time_.size(); }
  double start_time() const { return time_.empty() ? 0.0 : time_.front(); }
  double end_time() const { return time_.empty() ? 0.0 : time_.back(); }
  const std::vector<double> &sample_times() const { return time_; }
  // Samples after unit conversion, scaling and baseline correction.
  const std::vector<double> &sample_accelerations(int c) const { return accel_.at(c); }
  const std::vector<double> &sample_velocities(int c) const { return vel_.at(c); }
  const std::vector<double> &sample_displacements(int c) const { return disp_.at(c); }

  double acceleration(int c, double t) const
  {
    double a, v, x;
    evaluate(c, t, a, v, x);
    return a;
  }
  double velocity(int c, double t) const
  {
    double a, v, x;
    evaluate(c, t, a, v, x);
    return v;
  }
  double displacement(int c, double t) const
  {
    double a, v, x;
    evaluate(c, t, a, v, x);
    return x;
  }

  // All three at once (one search for the segment), what a fix needs per step.
  void evaluate(int c, double t, double &a, double &v, double &x) const
  {
    check_component(c);
    const std::size_t n = time_.size();
    if (n == 0 || t < time_[0]) {
      a = v = x = 0.0;
      return;
    }
    if (t >= time_[n - 1]) {
      a = (t == time_[n - 1]) ? accel_[c][n - 1] : 0.0;
      v = vel_[c][n - 1];
      x = disp_[c][n - 1] + v * (t - time_[n - 1]);
      return;
    }
    const std::size_t i = segment(t);
    segment_state(c, i, t - time_[i], a, v, x);
  }

  // Peak ground acceleration: a is piecewise linear, so the extreme is a sample.
  PeakValue peak_acceleration(int c) const
  {
    check_component(c);
    PeakValue p;
    for (std::size_t i = 0; i < time_.size(); ++i) consider(p, accel_[c][i], time_[i]);
    return p;
  }

  // Peak ground velocity over the record, exact: v is extreme at a sample or
  // where a changes sign inside a segment.
  PeakValue peak_velocity(int c) const
  {
    check_component(c);
    PeakValue p;
    for (std::size_t i = 0; i < time_.size(); ++i) consider(p, vel_[c][i], time_[i]);
    for (std::size_t i = 0; i + 1 < time_.size(); ++i) {
      const double a0 = accel_[c][i], a1 = accel_[c][i + 1];
      if ((a0 < 0.0 && a1 > 0.0) || (a0 > 0.0 && a1 < 0.0)) {
        const double h = time_[i + 1] - time_[i];
        const double tau = h * a0 / (a0 - a1);
        double a, v, x;
        segment_state(c, i, tau, a, v, x);
        consider(p, v, time_[i] + tau);
      }
    }
    return p;
  }

  // Peak ground displacement over the record [t_first, t_last], exact: x is
  // extreme at a sample or where v = 0 inside a segment (roots of a
  // quadratic).  After the record x may keep growing if v(t_last) != 0;
  // that drift is not counted here (see final_displacement()).
  PeakValue peak_displacement(int c) const
  {
    check_component(c);
    PeakValue p;
    for (std::size_t i = 0; i < time_.size(); ++i) consider(p, disp_[c][i], time_[i]);
    for (std::size_t i = 0; i + 1 < time_.size(); ++i) {
      const double h = time_[i + 1] - time_[i];
      const double a0 = accel_[c][i];
      const double s = (accel_[c][i + 1] - a0) / h;
      const double v0 = vel_[c][i];
      // v(tau) = v0 + a0 tau + s tau^2 / 2 = 0
      double roots[2];
      int nroots = 0;
      const double A = 0.5 * s, B = a0, C = v0;
      if (std::fabs(A) * h <= 1e-300 + 1e-14 * std::fabs(B)) {
        if (B != 0.0) roots[nroots++] = -C / B;
      } else {
        const double disc = B * B - 4.0 * A * C;
        if (disc >= 0.0) {
          // numerically stable form of the quadratic formula
          const double q = -0.5 * (B + (B >= 0.0 ? 1.0 : -1.0) * std::sqrt(disc));
          roots[nroots++] = q / A;
          if (q != 0.0) roots[nroots++] = C / q;
        }
      }
      for (int r = 0; r < nroots; ++r) {
        const double tau = roots[r];
        if (tau > 0.0 && tau < h) {
          double a, v, x;
          segment_state(c, i, tau, a, v, x);
          consider(p, x, time_[i] + tau);
        }
      }
    }
    return p;
  }

  double final_velocity(int c) const
  {
    check_component(c);
    return vel_[c].empty() ? 0.0 : vel_[c].back();
  }
  double final_displacement(int c) const
  {
    check_component(c);
    return disp_[c].empty() ? 0.0 : disp_[c].back();
  }

 private:
  std::vector<double> time_;
  std::vector<std::vector<double>> accel_, vel_, disp_;

  void check_samples() const
  {
    if (accel_.empty() || accel_.size() > 3)
      throw std::invalid_argument("GroundMotion: 1 to 3 acceleration components required, got " +
                                  std::to_string(accel_.size()));
    if (time_.size() < 2)
      throw std::invalid_argument("GroundMotion: at least 2 samples required, got " +
                                  std::to_string(time_.size()));
    for (std::size_t c = 0; c < accel_.size(); ++c)
      if (accel_[c].size() != time_.size())
        throw std::invalid_argument("GroundMotion: component " + std::to_string(c) + " has " +
                                    std::to_string(accel_[c].size()) + " samples, time has " +
                                    std::to_string(time_.size()));
    for (std::size_t i = 0; i < time_.size(); ++i) {
      if (!std::isfinite(time_[i]))
        throw std::invalid_argument("GroundMotion: non-finite time at sample " + std::to_string(i));
      if (i > 0 && !(time_[i] > time_[i - 1]))
        throw std::invalid_argument("GroundMotion: time must increase strictly (sample " +
                                    std::to_string(i) + ")");
      for (std::size_t c = 0; c < accel_.size(); ++c)
        if (!std::isfinite(accel_[c][i]))
          throw std::invalid_argument("GroundMotion: non-finite acceleration at sample " +
                                      std::to_string(i));
    }
  }

  void check_component(int c) const
  {
    if (c < 0 || c >= static_cast<int>(accel_.size()))
      throw std::out_of_range("GroundMotion: component " + std::to_string(c) + " out of range [0," +
                              std::to_string(accel_.size()) + ")");
  }

  static void consider(PeakValue &p, double value, double time)
  {
    if (std::fabs(value) > std::fabs(p.value)) {
      p.value = value;
      p.time = time;
    }
  }

  // Index i of the segment [t_i, t_{i+1}) holding t, t_first <= t < t_last.
  std::size_t segment(double t) const
  {
    const std::vector<double>::const_iterator it = std::upper_bound(time_.begin(), time_.end(), t);
    return static_cast<std::size_t>(it - time_.begin()) - 1;
  }

  // a, v, x at tau = t - t_i inside segment i (exact integrals of linear a).
  void segment_state(int c, std::size_t i, double tau, double &a, double &v, double &x) const
  {
    const double h = time_[i + 1] - time_[i];
    const double a0 = accel_[c][i];
    const double s = (accel_[c][i + 1] - a0) / h;
    const double v0 = vel_[c][i];
    a = a0 + s * tau;
    v = v0 + tau * (a0 + 0.5 * s * tau);
    x = disp_[c][i] + tau * (v0 + tau * (0.5 * a0 + s * tau / 6.0));
  }

  // Nodal v and x from exact integration of the linear pieces:
  //   v_{i+1} = v_i + h (a_i + a_{i+1}) / 2            (the trapezoid rule, exact)
  //   x_{i+1} = x_i + h v_i + h^2 (2 a_i + a_{i+1}) / 6
  void integrate()
  {
    const std::size_t n = time_.size();
    vel_.assign(accel_.size(), std::vector<double>(n, 0.0));
    disp_.assign(accel_.size(), std::vector<double>(n, 0.0));
    for (std::size_t c = 0; c < accel_.size(); ++c) {
      const std::vector<double> &a = accel_[c];
      std::vector<double> &v = vel_[c];
      std::vector<double> &x = disp_[c];
      for (std::size_t i = 0; i + 1 < n; ++i) {
        const double h = time_[i + 1] - time_[i];
        v[i + 1] = v[i] + 0.5 * h * (a[i] + a[i + 1]);
        x[i + 1] = x[i] + h * v[i] + h * h * (2.0 * a[i] + a[i + 1]) / 6.0;
      }
    }
  }

  // Continuous least-squares line over [t_first, t_last] (see Baseline).
  // With u = t - t_mid the basis {1, u} is orthogonal on the interval:
  //   c0 = (int a dt) / L,   c1 = 12 (int a u dt) / L^3.
  void remove_linear_baseline(std::vector<double> &a) const
  {
    const std::size_t n = time_.size();
    const double t0 = time_.front(), L = time_.back() - time_.front();
    const double tmid = t0 + 0.5 * L;
    double m0 = 0.0, m1 = 0.0;
    for (std::size_t i = 0; i + 1 < n; ++i) {
      const double h = time_[i + 1] - time_[i];
      const double u0 = time_[i] - tmid, u1 = time_[i + 1] - tmid;
      m0 += 0.5 * h * (a[i] + a[i + 1]);
      // exact integral of the product of two linear functions over the segment
      m1 += h / 6.0 * (a[i] * (2.0 * u0 + u1) + a[i + 1] * (u0 + 2.0 * u1));
    }
    const double c0 = m0 / L;
    const double c1 = 12.0 * m1 / (L * L * L);
    for (std::size_t i = 0; i < n; ++i) a[i] -= c0 + c1 * (time_[i] - tmid);
  }
};

}    // namespace DSPH

#endif
