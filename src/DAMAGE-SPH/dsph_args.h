/* -*- c++ -*- DAMAGE-SPH: the arguments of the package's commands, one set
   of helpers for every style so that the same mistake gets the same
   message: numbers parsed by the rules of dsph_parse.h (utils::numeric of
   LAMMPS 29Sep2021 turns 1e999 into inf and 1e-400 into 0, and atof()
   ignores trailing characters ("1-2" is 1), so the styles do not use it),
   keywords that need values, and values that must be one of a few words.

   Messages start with `command` as in the style's other errors ("Fix
   dsph/ground"); a keyword's value is named by the keyword. */

#ifndef LMP_DSPH_ARGS_H
#define LMP_DSPH_ARGS_H

#include "dsph_parse.h"
#include "error.h"

#include <climits>
#include <initializer_list>
#include <string>

namespace LAMMPS_NS {
namespace DSPHArgs {

  // `what` names the argument ("hfac")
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

  // stops unless keyword arg[iarg] is followed by at least n values; `what`
  // says which ("a value", "yes or no", ...)
  inline void need(Error *error, const char *file, int line, const char *command, int narg,
                   char **arg, int iarg, int n, const std::string &what)
  {
    if (iarg + n >= narg)
      error->all(file, line, "{}: keyword {} needs {}", command, arg[iarg], what);
  }

  // position of `text` in `allowed`; stops with "<command>: <what> must be
  // a, b or c, got '<text>'" when it is none of them
  inline int choice(Error *error, const char *file, int line, const char *command,
                    const std::string &what, const char *text,
                    std::initializer_list<const char *> allowed)
  {
    const int k = DSPH::word_index(text, allowed);
    if (k < 0)
      error->all(file, line, "{}: {} must be {}, got '{}'", command, what,
                 DSPH::alternatives(allowed), text);
    return k;
  }

  inline bool yes_no(Error *error, const char *file, int line, const char *command,
                     const std::string &what, const char *text)
  {
    return choice(error, file, line, command, what, text, {"yes", "no"}) == 0;
  }

  // the value of keyword arg[iarg]: one of `allowed` (its position), yes or
  // no, or a number; the keyword names the value in the messages
  inline int keyword_choice(Error *error, const char *file, int line, const char *command,
                            int narg, char **arg, int iarg,
                            std::initializer_list<const char *> allowed)
  {
    need(error, file, line, command, narg, arg, iarg, 1, DSPH::alternatives(allowed));
    return choice(error, file, line, command, arg[iarg], arg[iarg + 1], allowed);
  }

  inline bool keyword_yes_no(Error *error, const char *file, int line, const char *command,
                             int narg, char **arg, int iarg)
  {
    return keyword_choice(error, file, line, command, narg, arg, iarg, {"yes", "no"}) == 0;
  }

  inline double keyword_number(Error *error, const char *file, int line, const char *command,
                               int narg, char **arg, int iarg, const std::string &what)
  {
    need(error, file, line, command, narg, arg, iarg, 1, what);
    return number(error, file, line, command, arg[iarg], arg[iarg + 1]);
  }

}    // namespace DSPHArgs
}    // namespace LAMMPS_NS

#endif
