/* -*- c++ -*- DAMAGE-SPH: fix dsph/spectrum
   Samples global scalars (computes, fixes, equal-style variables) every N
   steps of a run, together with the simulated time, and at the end of the
   run writes their one-sided power spectral densities (FFTW periodogram,
   dsph_spectrum.h) to a file and lists the strongest peaks in the log. */

#ifdef FIX_CLASS
// clang-format off
FixStyle(dsph/spectrum,FixDSPHSpectrum);
// clang-format on
#else

#ifndef LMP_FIX_DSPH_SPECTRUM_H
#define LMP_FIX_DSPH_SPECTRUM_H

#include "fix.h"

#include <string>
#include <vector>

namespace LAMMPS_NS {
class Compute;

class FixDSPHSpectrum : public Fix {
 public:
  FixDSPHSpectrum(class LAMMPS *, int, char **);
  int setmask() override;
  void init() override;
  void setup(int) override;
  void end_of_step() override;
  void post_run() override;
  double compute_vector(int) override;
  double memory_usage() override;
  void write_restart(FILE *) override;
  void restart(char *) override;

  // fewer samples than this give no spectrum (a warning instead)
  enum { MIN_SAMPLES = 16 };

 private:
  struct Value {
    int which;           // ArgInfo::COMPUTE, FIX or VARIABLE
    int argindex;        // 0: scalar, I > 0: element I of a vector
    std::string id;      // compute/fix ID or variable name
    std::string label;   // the argument as given (after wildcard expansion)
    int index;           // position in the variable list
    Compute *compute = nullptr;    // the compute or fix (found in init())
    Fix *fix = nullptr;
  };
  std::vector<Value> values;
  std::string filename;
  int window, detrend, npeaks, append;

  std::vector<double> times;                  // simulated time of each sample
  std::vector<std::vector<double>> samples;   // samples[value][sample]
  bigint first_step, last_step;               // timesteps of the first and last sample
  std::vector<double> results;                // the global vector (peaks, samples, df)
  // after read_restart: added to LAMMPS' time where it did not restore the
  // time of the file (29Sep2021 starts at 0), found at the restored step
  double time_offset;
  bigint anchor_step;

  struct Analysis;

  void check_file_name(const char *name);
  void parse_keyword(int narg, char **arg, int iarg);
  void add_values(int nvalues, char **arg);
  void resolve_values(bool at_init);
  double current_time() const;
  double lammps_time() const;
  void sample();
  void clear_record();
  void analyse();
  Analysis spectra_of_record();
  std::string frequency_unit() const;
  void write_spectra(const Analysis &an);
  void report_peaks(const Analysis &an);
};

}    // namespace LAMMPS_NS

#endif
#endif
