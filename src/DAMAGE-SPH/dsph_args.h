/* -*- c++ -*- DAMAGE-SPH: numbers in the arguments of the package's commands,
   parsed by the rules of dsph_parse.h.  utils::numeric of LAMMPS 29Sep2021
   turns 1e999 into inf and 1e-400 into 0, and atof() ignores trailing
   characters ("1-2" is 1), so the styles do not use it. */

#ifndef LMP_DSPH_ARGS_H
#define LMP_DSPH_ARGS_H

#include "dsph_parse.h"
#include "error.h"

#include <climits>
#include <string>

namespace LAMMPS_NS {
namespace DSPHArgs {

  // `command` starts the message as in the style's other errors
  // ("Pair style dsph/solid"), `what` names the argument ("hfac")
  inline double number(Error *error, const char *file, int line, const char *command,
                       const std::string &what, const char *text)
  {
    const std::string s = text ? text : "";
    double v = 0.0;
    const DSPH::NumberProblem p = DSPH::parse_double(s, v);
    if (p != DSPH::NumberProblem::None)
      error->all(file, line, "{}: argument {}: {}", command, what, DSPH::describe(p, s));
    return v;
  }

  inline long long integer(Error *error, const char *file, int line, const char *command,
                           const std::string &what, const char *text, long long lo = INT_MIN,
                           long long hi = INT_MAX)
  {
    const std::string s = text ? text : "";
    long long v = 0;
    const DSPH::NumberProblem p = DSPH::parse_integer(s, lo, hi, v);
    if (p != DSPH::NumberProblem::None)
      error->all(file, line, "{}: argument {}: {}", command, what,
                 DSPH::describe_integer(p, s, lo, hi));
    return v;
  }

  // true when `text` is written as a number, even an unusable one (1e999,
  // nan): for styles that count how many numbers follow a keyword
  inline bool looks_numeric(const char *text)
  {
    double v;
    const DSPH::NumberProblem p = DSPH::parse_double(text ? text : "", v);
    return p != DSPH::NumberProblem::NotANumber && p != DSPH::NumberProblem::Empty;
  }

}    // namespace DSPHArgs
}    // namespace LAMMPS_NS

#endif
