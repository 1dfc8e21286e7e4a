// DAMAGE-SPH: fix dsph/spectrum -- power spectral density of global
// quantities over a run.
//
// The record (simulated time, values) is sampled every N steps from the
// first run after the fix was defined (append yes, the default: successive
// runs and the chunks of 'run N every M' continue one record) or from the
// setup of the current run (append no).  At the end of each run rank 0
// resamples it onto a uniform time grid if the sampling intervals varied
// (variable time step), computes the periodogram of every value
// (DSPH::power_spectral_density), writes it, and lists the peaks
// (DSPH::find_peaks); the peaks are broadcast so that every rank returns
// the same global vector.

#include "fix_dsph_spectrum.h"

#include "dsph_args.h"
#include "dsph_compat.h"
#include "dsph_spectrum.h"

#include "arg_info.h"
#include "comm.h"
#include "compute.h"
#include "error.h"
#include "input.h"
#include "memory.h"
#include "modify.h"
#include "update.h"
#include "utils.h"
#include "variable.h"

#include <climits>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <exception>

using namespace LAMMPS_NS;
using namespace FixConst;

namespace {
enum { WIN_HANN, WIN_HAMMING, WIN_RECT };
enum { TREND_NONE, TREND_MEAN, TREND_LINEAR };
const char *const window_names[] = {"hann", "hamming", "rect"};
const char *const detrend_names[] = {"none", "mean", "linear"};

// relative spread of the sampling intervals below which the record counts
// as uniformly sampled (rounding of t = atime + (step - atimestep) dt)
const double UNIFORM_TOL = 1.0e-6;

// peaks weaker than this fraction of the strongest one are not listed
const double PEAK_FLOOR = 1.0e-10;

const char *const CMD = "Fix dsph/spectrum";
const char *const USAGE = "fix ID group dsph/spectrum N file value1 [value2 ...] "
                          "[window hann|hamming|rect] [detrend none|mean|linear] [npeaks K] "
                          "[append yes|no]";

bool is_value_arg(const char *a)
{
  return strncmp(a, "c_", 2) == 0 || strncmp(a, "f_", 2) == 0 || strncmp(a, "v_", 2) == 0;
}
}    // namespace

/* ---------------------------------------------------------------------- */

FixDSPHSpectrum::FixDSPHSpectrum(LAMMPS *lmp, int narg, char **arg) :
    Fix(lmp, narg, arg), window(WIN_HANN), detrend(TREND_MEAN), npeaks(5), append(1),
    first_step(-1), last_step(-1), time_offset(0.0), anchor_step(-1)
{
  if (narg < 6) error->all(FLERR, "Illegal fix dsph/spectrum command: expected {}", USAGE);

  nevery = DSPHArgs::integer(error, FLERR, CMD, "N", arg[3]);
  if (nevery <= 0)
    error->all(FLERR, "Fix dsph/spectrum: sampling interval N must be > 0 steps, got {}", arg[3]);
  filename = arg[4];
  check_file_name(arg[4]);

  int nvalues = 0;
  int iarg = 5;
  while (iarg < narg && is_value_arg(arg[iarg])) {
    ++nvalues;
    ++iarg;
  }
  if (nvalues == 0)
    error->all(FLERR, "Fix dsph/spectrum: no values to sample (c_ID, c_ID[I], f_ID, f_ID[I], "
               "v_name, v_name[I]); got '{}'", arg[5]);
  for (; iarg < narg; iarg += 2) parse_keyword(narg, arg, iarg);
  add_values(nvalues, &arg[5]);
  resolve_values(false);

  samples.resize(values.size());
  vector_flag = 1;
  size_vector = 2 * npeaks * static_cast<int>(values.size()) + 2;
  extvector = 0;
  global_freq = 1;    // the vector changes only at the end of a run
  results.assign(size_vector, 0.0);
  restart_global = 1;    // the record, so that append yes continues over a restart
}

// a forgotten file name shows as a value in its place (a file may still
// be called c_something if no compute of that name exists)
void FixDSPHSpectrum::check_file_name(const char *name)
{
  ArgInfo argi(name, ArgInfo::COMPUTE | ArgInfo::FIX | ArgInfo::VARIABLE);
  const std::string id_or_name = (argi.get_type() > 0) ? argi.get_name() : "";
  if ((argi.get_type() == ArgInfo::COMPUTE && DSPHCompat::find_compute_by_id(modify, id_or_name)) ||
      (argi.get_type() == ArgInfo::FIX && DSPHCompat::find_fix_by_id(modify, id_or_name)) ||
      (argi.get_type() == ArgInfo::VARIABLE && input->variable->find(id_or_name.c_str()) >= 0))
    error->all(FLERR, "Fix dsph/spectrum: argument 5 must be the output file name, got value "
               "'{}' (usage: {})", name, USAGE);
}

// keyword arg[iarg] and its value
void FixDSPHSpectrum::parse_keyword(int narg, char **arg, int iarg)
{
  const std::string kw = arg[iarg];
  if (is_value_arg(arg[iarg]))
    error->all(FLERR, "Fix dsph/spectrum: value '{}' after the keywords; list all values "
               "before window/detrend/npeaks/append", kw);
  DSPHArgs::need(error, FLERR, CMD, narg, arg, iarg, 1, "a value");
  const std::string val = arg[iarg + 1];
  if (kw == "window") {
    // rectangular is the long name of rect
    window = DSPHArgs::choice(error, FLERR, CMD, kw, val == "rectangular" ? "rect" : val.c_str(),
                              {"hann", "hamming", "rect"});
  } else if (kw == "detrend") {
    detrend = DSPHArgs::choice(error, FLERR, CMD, kw, val.c_str(), {"none", "mean", "linear"});
  } else if (kw == "npeaks") {
    npeaks = DSPHArgs::integer(error, FLERR, CMD, "npeaks", arg[iarg + 1]);
    if (npeaks < 1 || npeaks > 1000)
      error->all(FLERR, "Fix dsph/spectrum: npeaks must be between 1 and 1000, got {}", npeaks);
  } else if (kw == "append") {
    append = DSPHArgs::yes_no(error, FLERR, CMD, kw, val.c_str()) ? 1 : 0;
  } else
    error->all(FLERR, "Fix dsph/spectrum: unknown keyword '{}' (allowed: window, detrend, "
               "npeaks, append)", kw);
}

// the values as given; c_ID[*] and f_ID[*] expand to all elements of a
// global vector
void FixDSPHSpectrum::add_values(int nvalues, char **arg)
{
  char **earg = nullptr;
  const int nexpanded = utils::expand_args(FLERR, nvalues, arg, 0, earg, lmp);
  for (int i = 0; i < nexpanded; ++i) {
    ArgInfo argi(earg[i], ArgInfo::COMPUTE | ArgInfo::FIX | ArgInfo::VARIABLE);
    if (argi.get_type() == ArgInfo::NONE || argi.get_type() == ArgInfo::UNKNOWN ||
        argi.get_dim() > 1)
      error->all(FLERR, "Fix dsph/spectrum: invalid value '{}' (allowed: c_ID, c_ID[I], f_ID, "
                 "f_ID[I], v_name, v_name[I] for global scalars and vector elements)", earg[i]);
    Value v;
    v.which = argi.get_type();
    v.argindex = argi.get_index1();
    v.id = argi.get_name();
    v.label = earg[i];
    v.index = -1;
    values.push_back(v);
  }
  if (earg != arg) {
    for (int i = 0; i < nexpanded; ++i) delete[] earg[i];
    memory->sfree(earg);
  }
}

/* ----------------------------------------------------------------------
   check every value and remember where it lives (IDs may have been
   redefined between runs, so this is repeated in init())
------------------------------------------------------------------------- */

void FixDSPHSpectrum::resolve_values(bool at_init)
{
  (void) at_init;
  for (Value &v : values) {
    if (v.which == ArgInfo::COMPUTE) {
      Compute *c = DSPHCompat::find_compute_by_id(modify, v.id);
      if (!c)
        error->all(FLERR, "Fix dsph/spectrum: compute ID '{}' of value {} does not exist", v.id,
                   v.label);
      if (v.argindex == 0 && !c->scalar_flag)
        error->all(FLERR, "Fix dsph/spectrum: compute {} of value {} does not calculate a global "
                   "scalar", v.id, v.label);
      if (v.argindex > 0 && !c->vector_flag)
        error->all(FLERR, "Fix dsph/spectrum: compute {} of value {} does not calculate a global "
                   "vector", v.id, v.label);
      if (v.argindex > 0 && !c->size_vector_variable && v.argindex > c->size_vector)
        error->all(FLERR, "Fix dsph/spectrum: value {} is out of range: compute {} has {} vector "
                   "elements", v.label, v.id, c->size_vector);
      v.compute = c;
    } else if (v.which == ArgInfo::FIX) {
      if (v.id == id)
        error->all(FLERR, "Fix dsph/spectrum: value {} refers to the fix itself", v.label);
      Fix *f = DSPHCompat::find_fix_by_id(modify, v.id);
      if (!f)
        error->all(FLERR, "Fix dsph/spectrum: fix ID '{}' of value {} does not exist", v.id,
                   v.label);
      if (v.argindex == 0 && !f->scalar_flag)
        error->all(FLERR, "Fix dsph/spectrum: fix {} of value {} does not calculate a global "
                   "scalar", v.id, v.label);
      if (v.argindex > 0 && !f->vector_flag)
        error->all(FLERR, "Fix dsph/spectrum: fix {} of value {} does not calculate a global "
                   "vector", v.id, v.label);
      if (v.argindex > 0 && f->size_vector_variable)
        error->all(FLERR, "Fix dsph/spectrum: fix {} of value {} has a vector of variable length",
                   v.id, v.label);
      if (v.argindex > 0 && v.argindex > f->size_vector)
        error->all(FLERR, "Fix dsph/spectrum: value {} is out of range: fix {} has {} vector "
                   "elements", v.label, v.id, f->size_vector);
      if (nevery % f->global_freq)
        error->all(FLERR, "Fix dsph/spectrum: fix {} of value {} is computed every {} steps, "
                   "which does not divide the sampling interval {}", v.id, v.label,
                   f->global_freq, nevery);
      v.fix = f;
    } else {
      const int ivar = input->variable->find(v.id.c_str());
      if (ivar < 0)
        error->all(FLERR, "Fix dsph/spectrum: variable '{}' of value {} does not exist", v.id,
                   v.label);
      if (v.argindex == 0 && !input->variable->equalstyle(ivar))
        error->all(FLERR, "Fix dsph/spectrum: variable {} of value {} is not an equal-style "
                   "variable", v.id, v.label);
      if (v.argindex > 0 && !input->variable->vectorstyle(ivar))
        error->all(FLERR, "Fix dsph/spectrum: variable {} of value {} is not a vector-style "
                   "variable", v.id, v.label);
      v.index = ivar;
    }
  }
}

int FixDSPHSpectrum::setmask()
{
  return END_OF_STEP;
}

void FixDSPHSpectrum::init()
{
  resolve_values(true);
  // computes the values use must be current on the next sampling step
  modify->addstep_compute_all((update->ntimestep / nevery) * nevery + nevery);
}

/* ---------------------------------------------------------------------- */

double FixDSPHSpectrum::lammps_time() const
{
  return update->atime + (update->ntimestep - update->atimestep) * update->dt;
}

double FixDSPHSpectrum::current_time() const
{
  return lammps_time() + time_offset;
}

void FixDSPHSpectrum::clear_record()
{
  times.clear();
  for (auto &s : samples) s.clear();
  first_step = last_step = -1;
}

void FixDSPHSpectrum::setup(int)
{
  if (update->whichflag != 1) return;    // minimizations advance no time
  if (anchor_step >= 0) {
    if (update->ntimestep == anchor_step && !times.empty())
      time_offset = times.back() - lammps_time();
    anchor_step = -1;
  }
  if (!append) clear_record();
  if (update->ntimestep % nevery == 0) sample();
}

void FixDSPHSpectrum::end_of_step()
{
  sample();
}

void FixDSPHSpectrum::sample()
{
  const double t = current_time();
  if (!times.empty()) {
    if (t == times.back()) {
      // the setup of a continued record repeats the last sample
      modify->addstep_compute_all((update->ntimestep / nevery) * nevery + nevery);
      return;
    }
    if (t < times.back()) {
      if (comm->me == 0)
        error->warning(FLERR, "Fix dsph/spectrum {}: simulated time went back from {} to {} "
                       "(reset_timestep?); the record of {} samples is discarded and restarted",
                       id, times.back(), t, times.size());
      clear_record();
    }
  }

  modify->clearstep_compute();
  for (std::size_t j = 0; j < values.size(); ++j) {
    const Value &v = values[j];
    double value = 0.0;
    if (v.which == ArgInfo::COMPUTE) {
      Compute *c = v.compute;
      if (v.argindex == 0) {
        if (!(c->invoked_flag & Compute::INVOKED_SCALAR)) {
          c->compute_scalar();
          c->invoked_flag |= Compute::INVOKED_SCALAR;
        }
        value = c->scalar;
      } else {
        if (!(c->invoked_flag & Compute::INVOKED_VECTOR)) {
          c->compute_vector();
          c->invoked_flag |= Compute::INVOKED_VECTOR;
        }
        value = (v.argindex <= c->size_vector) ? c->vector[v.argindex - 1] : 0.0;
      }
    } else if (v.which == ArgInfo::FIX) {
      Fix *f = v.fix;
      value = (v.argindex == 0) ? f->compute_scalar() : f->compute_vector(v.argindex - 1);
    } else {
      if (v.argindex == 0)
        value = input->variable->compute_equal(v.index);
      else {
        double *vec = nullptr;
        const int n = input->variable->compute_vector(v.index, &vec);
        value = (v.argindex <= n) ? vec[v.argindex - 1] : 0.0;
      }
    }
    samples[j].push_back(value);
  }
  modify->addstep_compute((update->ntimestep / nevery) * nevery + nevery);

  times.push_back(t);
  if (first_step < 0) first_step = update->ntimestep;
  last_step = update->ntimestep;
}

/* ---------------------------------------------------------------------- */

void FixDSPHSpectrum::post_run()
{
  // minimizations advance no time; a 'run 0' adds nothing to analyse
  if (update->whichflag != 1 || update->nsteps == 0) return;
  analyse();
}

// the spectra of the record and their peaks (rank 0)
struct FixDSPHSpectrum::Analysis {
  double dt_mean = 0.0;    // mean sampling interval, the step of the spectra's time grid
  double spread = 0.0;     // largest deviation of an interval from dt_mean
  bool uniform = true;
  std::vector<DSPH::PowerSpectrum> spectra;
  std::vector<std::vector<DSPH::SpectralPeak>> peaks;
  std::vector<bool> ok;    // the value has a spectrum
  std::size_t nfreq = 0;
  double df = 0.0;
};

void FixDSPHSpectrum::analyse()
{
  const std::size_t n = times.size();
  if (n < static_cast<std::size_t>(MIN_SAMPLES)) {
    if (comm->me == 0)
      error->warning(FLERR, "Fix dsph/spectrum {}: only {} samples collected (at least {} "
                     "needed): no spectrum written to {}; run longer or sample more often "
                     "(N = {})", id, n, static_cast<int>(MIN_SAMPLES), filename, nevery);
    results.assign(size_vector, 0.0);
    return;
  }
  if (comm->me == 0) {
    const Analysis an = spectra_of_record();
    write_spectra(an);
    report_peaks(an);
  }
  MPI_Bcast(results.data(), size_vector, MPI_DOUBLE, 0, world);
}

FixDSPHSpectrum::Analysis FixDSPHSpectrum::spectra_of_record()
{
  const std::size_t n = times.size();
  const std::size_t nv = values.size();
  Analysis an;
  const double span = times.back() - times.front();
  an.dt_mean = span / static_cast<double>(n - 1);
  for (std::size_t i = 1; i < n; ++i)
    an.spread = std::max(an.spread, std::fabs((times[i] - times[i - 1]) - an.dt_mean));
  an.uniform = an.spread <= UNIFORM_TOL * an.dt_mean;

  const DSPH::Window win = window == WIN_HANN ? DSPH::Window::Hann
      : window == WIN_HAMMING                 ? DSPH::Window::Hamming
                                              : DSPH::Window::Rectangular;
  const DSPH::Detrend trend = detrend == TREND_NONE ? DSPH::Detrend::None
      : detrend == TREND_MEAN                       ? DSPH::Detrend::Mean
                                                    : DSPH::Detrend::Linear;
  // a windowed peak is two bins wide on each side: do not list it twice
  const std::size_t separation = (window == WIN_RECT) ? 1 : 2;

  an.spectra.resize(nv);
  an.peaks.resize(nv);
  an.ok.assign(nv, false);
  for (std::size_t j = 0; j < nv; ++j) {
    try {
      const std::vector<double> y =
          an.uniform ? samples[j] : DSPH::resample_uniform(times, samples[j], an.dt_mean);
      an.spectra[j] = DSPH::power_spectral_density(y, an.dt_mean, win, trend);
      std::vector<DSPH::SpectralPeak> &peaks = an.peaks[j];
      peaks = DSPH::find_peaks(an.spectra[j].freq, an.spectra[j].psd, npeaks, separation);
      // round-off ripple of an exact sine is no peak
      while (!peaks.empty() && !(peaks.back().power > PEAK_FLOOR * peaks[0].power))
        peaks.pop_back();
      an.ok[j] = true;
      an.nfreq = an.spectra[j].freq.size();
      an.df = an.spectra[j].df;
    } catch (std::exception &e) {
      error->warning(FLERR, "Fix dsph/spectrum {}: no spectrum of {}: {}; its column is "
                     "written as nan", id, values[j].label, e.what());
    }
  }
  if (an.nfreq == 0) {
    // every value failed: the frequency grid still follows from the record
    const std::size_t ngrid =
        an.uniform ? n : static_cast<std::size_t>(std::floor(span / an.dt_mean + 1e-9)) + 1;
    an.nfreq = ngrid / 2 + 1;
    an.df = 1.0 / (static_cast<double>(ngrid) * an.dt_mean);
  }
  return an;
}

// the unit of frequency: Hz in units si, 1/time otherwise
std::string FixDSPHSpectrum::frequency_unit() const
{
  return strcmp(update->unit_style, "si") == 0 ? "Hz" : "1/time";
}

void FixDSPHSpectrum::write_spectra(const Analysis &an)
{
  const std::size_t n = times.size();
  const std::size_t nv = values.size();
  const bool si = strcmp(update->unit_style, "si") == 0;
  const std::string funit = frequency_unit();

  FILE *fp = fopen(filename.c_str(), "w");
  if (!fp)
    error->one(FLERR, "Fix dsph/spectrum {}: cannot open output file {}: {}", id, filename,
               utils::getsyserror());
  fmt::print(fp, "# DAMAGE-SPH fix dsph/spectrum {}: one-sided power spectral density "
             "(periodogram)\n", id);
  fmt::print(fp, "# {} samples every {} steps, steps {} to {}, time {:.10g} to {:.10g}\n", n,
             nevery, first_step, last_step, times.front(), times.back());
  if (an.uniform)
    fmt::print(fp, "# sampling interval {:.10g} (uniform)\n", an.dt_mean);
  else
    fmt::print(fp, "# sampling intervals varied by up to {:.3g}: resampled linearly onto a "
               "uniform grid with the mean interval {:.10g}\n", an.spread, an.dt_mean);
  fmt::print(fp, "# window {}, detrend {}, frequency step {:.10g} {}\n", window_names[window],
             detrend_names[detrend], an.df, funit);
  fmt::print(fp, "# units {}: columns frequency [{}], then the PSD of each value [value^2/{}]\n",
             update->unit_style, funit, si ? "Hz" : "(1/time)");
  fmt::print(fp, "# freq");
  for (std::size_t j = 0; j < nv; ++j) fmt::print(fp, " {}", values[j].label);
  fmt::print(fp, "\n");
  for (std::size_t k = 0; k < an.nfreq; ++k) {
    fmt::print(fp, "{:.10g}", static_cast<double>(k) * an.df);
    for (std::size_t j = 0; j < nv; ++j) {
      if (an.ok[j] && k < an.spectra[j].psd.size())
        fmt::print(fp, " {:.10g}", an.spectra[j].psd[k]);
      else
        fmt::print(fp, " nan");
    }
    fmt::print(fp, "\n");
  }
  const bool write_failed = ferror(fp) != 0;
  fclose(fp);
  if (write_failed)
    error->one(FLERR, "Fix dsph/spectrum {}: error writing output file {}", id, filename);
}

// the peaks into the log and the global vector
void FixDSPHSpectrum::report_peaks(const Analysis &an)
{
  const std::size_t n = times.size();
  const std::string funit = frequency_unit();
  std::string msg = fmt::format(
      "Fix dsph/spectrum {}: {} samples, time {:.6g} to {:.6g}{}, df = {:.6g} {}, window {}, "
      "detrend {}: written to {}\n",
      id, n, times.front(), times.back(),
      an.uniform ? ""
                 : fmt::format(" (varying intervals, resampled to a step of {:.6g})", an.dt_mean),
      an.df, funit, window_names[window], detrend_names[detrend], filename);
  results.assign(size_vector, 0.0);
  for (std::size_t j = 0; j < values.size(); ++j) {
    if (!an.ok[j]) {
      msg += fmt::format("  {}: no spectrum\n", values[j].label);
      continue;
    }
    const std::vector<DSPH::SpectralPeak> &peaks = an.peaks[j];
    if (peaks.empty()) msg += fmt::format("  {}: no peaks\n", values[j].label);
    for (std::size_t p = 0; p < peaks.size(); ++p) {
      msg += fmt::format("  {} peak {}: frequency {:.6g} {}  PSD {:.6g}\n", values[j].label,
                         p + 1, peaks[p].frequency, funit, peaks[p].power);
      results[2 * (j * npeaks + p)] = peaks[p].frequency;
      results[2 * (j * npeaks + p) + 1] = peaks[p].power;
    }
  }
  results[size_vector - 2] = static_cast<double>(n);
  results[size_vector - 1] = an.df;
  utils::logmesg(lmp, msg);
}

/* ---------------------------------------------------------------------- */

double FixDSPHSpectrum::compute_vector(int i)
{
  if (i < 0 || i >= size_vector) return 0.0;
  return results[i];
}

double FixDSPHSpectrum::memory_usage()
{
  return static_cast<double>(times.capacity()) * sizeof(double) * (1 + values.size());
}

/* ----------------------------------------------------------------------
   the record and the vector in restart files:
   {tag, nvalues, npeaks, nsamples, first_step, last_step, vector, times,
   samples of value 1, value 2, ...}
------------------------------------------------------------------------- */

namespace {
const double RESTART_TAG = 20260103.0;
const int RESTART_HEAD = 6;
}    // namespace

void FixDSPHSpectrum::write_restart(FILE *fp)
{
  if (comm->me != 0) return;
  const std::size_t n = times.size();
  std::vector<double> list = {RESTART_TAG,
                              static_cast<double>(values.size()),
                              static_cast<double>(npeaks),
                              static_cast<double>(n),
                              static_cast<double>(first_step),
                              static_cast<double>(last_step)};
  list.insert(list.end(), results.begin(), results.end());
  list.insert(list.end(), times.begin(), times.end());
  for (const auto &s : samples) list.insert(list.end(), s.begin(), s.end());
  const double bytes = static_cast<double>(list.size()) * sizeof(double);
  if (bytes > static_cast<double>(INT_MAX))
    error->one(FLERR, "Fix dsph/spectrum {}: the record ({} samples) is too large for a "
               "restart file; sample less often", id, n);
  int size = static_cast<int>(bytes);
  fwrite(&size, sizeof(int), 1, fp);
  fwrite(list.data(), sizeof(double), list.size(), fp);
}

void FixDSPHSpectrum::restart(char *buf)
{
  const auto *list = reinterpret_cast<const double *>(buf);
  if (list[0] != RESTART_TAG)
    error->all(FLERR, "Fix dsph/spectrum {}: restart file was written by an incompatible "
               "version", id);
  const std::size_t nv = values.size();
  if (static_cast<std::size_t>(list[1]) != nv || static_cast<int>(list[2]) != npeaks) {
    if (comm->me == 0)
      error->warning(FLERR, "Fix dsph/spectrum {}: the restart file holds a record of {} "
                     "values with npeaks {}, the command gives {} and {}; the record starts "
                     "anew", id, static_cast<int>(list[1]), static_cast<int>(list[2]), nv,
                     npeaks);
    return;
  }
  const auto n = static_cast<std::size_t>(list[3]);
  first_step = static_cast<bigint>(list[4]);
  last_step = static_cast<bigint>(list[5]);
  const double *p = list + RESTART_HEAD;
  results.assign(p, p + size_vector);
  p += size_vector;
  times.assign(p, p + n);
  p += n;
  for (std::size_t j = 0; j < nv; ++j, p += n) samples[j].assign(p, p + n);
  anchor_step = n ? last_step : -1;
}
