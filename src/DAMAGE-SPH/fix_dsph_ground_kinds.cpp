// DAMAGE-SPH: the kinds of motion of fix dsph/ground (fix_dsph_ground_kinds.h).

#include "fix_dsph_ground_kinds.h"

#include "comm.h"
#include "dsph_args.h"
#include "error.h"
#include "utils.h"

#include <cmath>
#include <cstring>
#include <exception>
#include <fstream>
#include <limits>

using namespace LAMMPS_NS;
using namespace DSPHGround;

namespace {
const char *const CMD = "Fix dsph/ground";
const char *const dir_names[3] = {"x", "y", "z"};

// the styles, in the order of their index; each with its keywords
const char *const style_names[] = {"sine", "file"};
const std::vector<std::vector<const char *>> style_keywords = {
    {"amplitude", "start"}, {"format", "scale", "baseline", "map"}};
constexpr int NSTYLES = 2;
}    // namespace

/* ---------------------------------------------------------------------- */

int DSPHGround::style_index(const char *name)
{
  for (int s = 0; s < NSTYLES; ++s)
    if (strcmp(name, style_names[s]) == 0) return s;
  return -1;
}

const char *DSPHGround::style_name(int style)
{
  return (style >= 0 && style < NSTYLES) ? style_names[style] : "unknown";
}

int DSPHGround::keyword_style(const char *kw)
{
  for (int s = 0; s < NSTYLES; ++s)
    for (const char *k : style_keywords[s])
      if (strcmp(kw, k) == 0) return s;
  return -1;
}

std::string DSPHGround::keyword_list(int style)
{
  std::string list;
  for (const char *k : style_keywords[style]) list += (list.empty() ? "" : ", ") + std::string(k);
  return list;
}

Motion *DSPHGround::create(LAMMPS *lmp, int style)
{
  if (style == 0) return new Sine(lmp);
  return new Record(lmp);
}

double Motion::end_time() const
{
  return std::numeric_limits<double>::infinity();
}

std::string Motion::end_message(const double *) const
{
  return "";
}

/* ----------------------------------------------------------------------
   sine x A f phi [y A f phi] [z A f phi] [amplitude ...] [start ...]
------------------------------------------------------------------------- */

int Sine::parse_args(int narg, char **arg, int iarg)
{
  int ncomp = 0;
  while (iarg < narg && DSPH::axis_index(arg[iarg]) >= 0) {
    const int c = DSPH::axis_index(arg[iarg]);
    if (sine.active(c))
      error->all(FLERR, "Fix dsph/ground: sine component {} given twice", arg[iarg]);
    int nval = 0;
    while (nval < 3 && iarg + 1 + nval < narg && DSPHArgs::looks_numeric(arg[iarg + 1 + nval]))
      ++nval;
    if (nval != 3)
      error->all(FLERR,
                 "Fix dsph/ground: sine component {} needs 3 numbers (amplitude, frequency [Hz], "
                 "phase [rad]), got {}", arg[iarg], nval);
    const std::string name = std::string("sine ") + arg[iarg];
    const double A = DSPHArgs::number(error, FLERR, CMD, name + " amplitude", arg[iarg + 1]);
    const double f = DSPHArgs::number(error, FLERR, CMD, name + " frequency", arg[iarg + 2]);
    const double phi = DSPHArgs::number(error, FLERR, CMD, name + " phase", arg[iarg + 3]);
    if (!(f > 0.0))
      error->all(FLERR, "Fix dsph/ground: sine {}: frequency must be > 0 Hz, got {}", arg[iarg],
                 arg[iarg + 2]);
    sine.set(c, A, f, phi);
    ++ncomp;
    iarg += 4;
  }
  if (ncomp == 0)
    error->all(FLERR,
               "Fix dsph/ground: style sine needs at least one component 'x|y|z A f phi', got "
               "'{}'", iarg < narg ? arg[iarg] : "nothing");
  return iarg;
}

int Sine::parse_keyword(int narg, char **arg, int iarg)
{
  using Amp = DSPH::SineGroundMotion::Amplitude;
  if (strcmp(arg[iarg], "amplitude") == 0) {
    const Amp kinds[] = {Amp::Acceleration, Amp::Velocity, Amp::Displacement};
    sine.amplitude = kinds[DSPHArgs::keyword_choice(error, FLERR, CMD, narg, arg, iarg,
                                                    {"acceleration", "velocity", "displacement"})];
  } else {
    sine.steady = DSPHArgs::keyword_choice(error, FLERR, CMD, narg, arg, iarg, {"rest", "steady"});
  }
  return iarg + 2;
}

void Sine::prepare(int dimension)
{
  if (sine.active(2) && dimension == 2 && sine.given_amplitude(2) != 0.0)
    error->all(FLERR, "Fix dsph/ground: sine z with a non-zero amplitude in a 2d simulation");
  sine.prepare();
}

void Sine::evaluate(double t, double *a, double *v, double *u) const
{
  sine.evaluate(t, a, v, u);
}

std::string Sine::describe() const
{
  using Amp = DSPH::SineGroundMotion::Amplitude;
  std::string msg = fmt::format("sine, amplitude given as {}, start {}\n",
                                sine.amplitude == Amp::Acceleration ? "acceleration"
                                    : sine.amplitude == Amp::Velocity ? "velocity"
                                                                      : "displacement",
                                sine.steady ? "steady" : "rest");
  for (int c = 0; c < 3; ++c) {
    if (!sine.active(c)) continue;
    const double w = sine.angular_frequency(c), A = sine.acceleration_amplitude(c);
    const double phase = sine.acceleration_phase(c);
    msg += fmt::format(
        "  {}: a = {:.6g} m/s^2 * sin(2 pi {:.6g} Hz t + {:.6g}); steady velocity amplitude "
        "{:.6g} m/s, displacement amplitude {:.6g} m",
        dir_names[c], A, sine.frequency(c), phase, A / w, A / (w * w));
    if (!sine.steady)
      msg += fmt::format("; from rest: mean drift velocity {:.6g} m/s", A / w * std::cos(phase));
    msg += "\n";
  }
  return msg;
}

/* ----------------------------------------------------------------------
   file path [format at2|columns] [scale s] [baseline none|linear] [map x|y|z ...]
------------------------------------------------------------------------- */

int Record::parse_args(int narg, char **arg, int iarg)
{
  if (iarg >= narg)
    error->all(FLERR, "Fix dsph/ground: style file needs the path of an accelerogram file");
  path = arg[iarg];
  return iarg + 1;
}

int Record::parse_keyword(int narg, char **arg, int iarg)
{
  const std::string kw = arg[iarg];
  if (kw == "map") return parse_map(narg, arg, iarg);
  if (kw == "format") {
    format = DSPHArgs::keyword_choice(error, FLERR, CMD, narg, arg, iarg, {"at2", "columns"});
  } else if (kw == "scale") {
    scale = DSPHArgs::keyword_number(error, FLERR, CMD, narg, arg, iarg, "a factor");
    if (scale == 0.0)
      error->all(FLERR, "Fix dsph/ground: scale must be a finite non-zero number, got {}",
                 arg[iarg + 1]);
  } else {
    baseline_linear = DSPHArgs::keyword_choice(error, FLERR, CMD, narg, arg, iarg,
                                               {"none", "linear"});
  }
  return iarg + 2;
}

int Record::parse_map(int narg, char **arg, int iarg)
{
  if (have_map) error->all(FLERR, "Fix dsph/ground: keyword map given twice");
  have_map = true;
  ++iarg;
  while (iarg < narg && DSPH::axis_index(arg[iarg]) >= 0) {
    const int d = DSPH::axis_index(arg[iarg]);
    for (int prev : map_dirs)
      if (prev == d) error->all(FLERR, "Fix dsph/ground: map names direction {} twice", arg[iarg]);
    map_dirs.push_back(d);
    ++iarg;
  }
  if (map_dirs.empty())
    error->all(FLERR,
               "Fix dsph/ground: keyword map needs 1 to 3 directions (x, y, z), one per "
               "record component, got '{}'", iarg < narg ? arg[iarg] : "nothing");
  return iarg;
}

void Record::prepare(int dimension)
{
  if (format < 0) format = DSPH::is_at2_path(path) ? 0 : 1;
  read();
  map_components(dimension);
}

// record component k drives direction map_dirs[k] (without map: x, y, z in turn)
void Record::map_components(int dimension)
{
  const int ncomp = motion.components();
  if (!have_map)
    for (int k = 0; k < ncomp; ++k) map_dirs.push_back(k);
  if ((int) map_dirs.size() > ncomp)
    error->all(FLERR,
               "Fix dsph/ground: map names {} direction(s) but {} has {} acceleration "
               "component(s)", map_dirs.size(), path, ncomp);
  if (have_map && (int) map_dirs.size() < ncomp && comm->me == 0)
    error->warning(FLERR,
                   "Fix dsph/ground: {} has {} components, map uses the first {}; the others "
                   "are ignored", path, ncomp, map_dirs.size());
  for (size_t k = 0; k < map_dirs.size(); ++k) {
    if (map_dirs[k] == 2 && dimension == 2)
      error->all(FLERR, "Fix dsph/ground: map drives direction z in a 2d simulation");
    comp_of_dir[map_dirs[k]] = (int) k;
  }
}

/* ----------------------------------------------------------------------
   rank 0 reads and checks the record, everyone gets the samples or the
   same error
------------------------------------------------------------------------- */

void Record::read()
{
  const char *fmtname = format == 0 ? "at2" : "columns";
  std::string err;
  DSPH::AccelerationRecord rec;
  if (comm->me == 0) {
    std::ifstream in(path.c_str());
    if (!in) {
      err = fmt::format("cannot open accelerogram file {}: {}", path, utils::getsyserror());
    } else {
      try {
        rec = (format == 0) ? DSPH::read_peer_at2(in) : DSPH::read_acceleration_columns(in);
      } catch (DSPH::InputError &e) {
        err = fmt::format("accelerogram file {} (format {}), line {}: {}", path, fmtname, e.line,
                          e.detail);
      } catch (std::exception &e) {
        err = fmt::format("accelerogram file {} (format {}): {}", path, fmtname, e.what());
      }
      if (err.empty() && rec.size() < 2)
        err = fmt::format("accelerogram file {} (format {}): at least 2 samples are needed, "
                          "found {}", path, fmtname, rec.size());
    }
  }
  int n = err.size();
  MPI_Bcast(&n, 1, MPI_INT, 0, world);
  if (n) {
    err.resize(n);
    MPI_Bcast(&err[0], n, MPI_CHAR, 0, world);
    error->all(FLERR, "Fix dsph/ground: {}", err);
  }

  long nsamp = rec.size();
  int ncomp = rec.components();
  double units = rec.units_to_si;
  MPI_Bcast(&nsamp, 1, MPI_LONG, 0, world);
  MPI_Bcast(&ncomp, 1, MPI_INT, 0, world);
  MPI_Bcast(&units, 1, MPI_DOUBLE, 0, world);
  rec.time.resize(nsamp);
  rec.accel.resize(ncomp);
  MPI_Bcast(rec.time.data(), (int) nsamp, MPI_DOUBLE, 0, world);
  for (int c = 0; c < ncomp; ++c) {
    rec.accel[c].resize(nsamp);
    MPI_Bcast(rec.accel[c].data(), (int) nsamp, MPI_DOUBLE, 0, world);
  }
  rec.units_to_si = units;

  try {
    motion = DSPH::GroundMotion(rec, scale,
                                baseline_linear ? DSPH::Baseline::Linear : DSPH::Baseline::None);
  } catch (std::exception &e) {
    error->all(FLERR, "Fix dsph/ground: accelerogram file {}: {}", path, e.what());
  }
}

void Record::evaluate(double t, double *a, double *v, double *u) const
{
  for (int c = 0; c < 3; ++c) {
    const int k = comp_of_dir[c];
    if (k >= 0) motion.evaluate(k, t, a[c], v[c], u[c]);
  }
}

std::string Record::describe() const
{
  std::string msg = fmt::format("record {} ({}), {} samples, t = {:.6g} .. {:.6g} s, scale {}, "
                                "baseline {}\n",
                                path, format == 0 ? "PEER .AT2, g" : "columns, m/s^2",
                                motion.size(), motion.start_time(), motion.end_time(), scale,
                                baseline_linear ? "linear" : "none");
  for (int c = 0; c < 3; ++c) {
    const int k = comp_of_dir[c];
    if (k < 0) continue;
    const DSPH::PeakValue pa = motion.peak_acceleration(k), pv = motion.peak_velocity(k),
                          pd = motion.peak_displacement(k);
    msg += fmt::format(
        "  {} <- component {}: PGA {:.6g} m/s^2 at {:.4g} s, PGV {:.6g} m/s at {:.4g} s, "
        "PGD {:.6g} m at {:.4g} s, end v {:.6g} m/s, u {:.6g} m\n",
        dir_names[c], k + 1, pa.value, pa.time, pv.value, pv.time, pd.value, pd.time,
        motion.final_velocity(k), motion.final_displacement(k));
  }
  return msg;
}

double Record::end_time() const
{
  return motion.end_time();
}

std::string Record::end_message(const double *v) const
{
  return fmt::format("the record {} ends at t = {:.6g} s; from here on the ground coasts with "
                     "v = ({:.6g} {:.6g} {:.6g}) m/s", path, motion.end_time(), v[0], v[1], v[2]);
}
