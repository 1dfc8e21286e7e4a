/* -*- c++ -*- DAMAGE-SPH: strict parsing of the numbers in input files and
   command arguments.  LAMMPS-free, so the file readers, the styles and the
   unit tests share one set of rules and one wording of the errors.

   A number is accepted when it is written in decimal ([+-]digits[.digits]
   [e[+-]digits], or .digits) and is a finite double:
     * nan, inf, infinity, hexadecimal floats and trailing characters are
       rejected ("not a number" / "not a finite number");
     * overflow (|x| > 1.8e308, e.g. 1e999) is rejected;
     * underflow (a non-zero number below the smallest normal double,
       2.2e-308, e.g. 1e-400) is rejected too: no quantity of the package is
       that small in SI units, so it is a typo, not a zero;
     * -0 is read as 0.
   It also has the words of keyword values: the list of allowed values as
   the messages write it, and the axis names x, y, z. */

#ifndef DSPH_PARSE_H
#define DSPH_PARSE_H

#include <cctype>
#include <cerrno>
#include <cfloat>
#include <cmath>
#include <cstdlib>
#include <initializer_list>
#include <stdexcept>
#include <string>

namespace DSPH {

// A malformed input file.  `line` is the 1-based line number of the offending
// line (0 if the problem is not tied to a line) so a caller can report
// "file:line: message" the way compilers do.
struct InputError : std::runtime_error {
  int line;
  std::string detail;    // the message without the "line N: " prefix
  InputError(int line_number, const std::string &message) :
      std::runtime_error("line " + std::to_string(line_number) + ": " + message),
      line(line_number), detail(message)
  {
  }
};

enum class NumberProblem { None, Empty, NotANumber, NotFinite, Overflow, Underflow, NotAnInteger };

namespace parse_detail {

  inline std::string lower(std::string s)
  {
    for (char &c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    return s;
  }

  // true when `s` is decimal floating-point syntax; `nonzero` tells whether
  // a mantissa digit is not 0 (to tell underflow from a written zero)
  inline bool decimal_syntax(const std::string &s, bool &nonzero)
  {
    std::size_t i = 0;
    const std::size_t n = s.size();
    nonzero = false;
    if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
    std::size_t digits = 0;
    for (; i < n && std::isdigit(static_cast<unsigned char>(s[i])); ++i, ++digits)
      if (s[i] != '0') nonzero = true;
    if (i < n && s[i] == '.') {
      ++i;
      for (; i < n && std::isdigit(static_cast<unsigned char>(s[i])); ++i, ++digits)
        if (s[i] != '0') nonzero = true;
    }
    if (digits == 0) return false;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
      ++i;
      if (i < n && (s[i] == '+' || s[i] == '-')) ++i;
      std::size_t edigits = 0;
      for (; i < n && std::isdigit(static_cast<unsigned char>(s[i])); ++i) ++edigits;
      if (edigits == 0) return false;
    }
    return i == n;
  }

  inline bool looks_non_finite(const std::string &s)
  {
    std::string t = lower(s);
    if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.erase(0, 1);
    return t.compare(0, 3, "nan") == 0 || t.compare(0, 3, "inf") == 0;
  }

}    // namespace parse_detail

// Parses the whole of `text` as a finite double (rules above); `value` is
// set only when NumberProblem::None is returned.
inline NumberProblem parse_double(const std::string &text, double &value)
{
  if (text.empty()) return NumberProblem::Empty;
  bool nonzero = false;
  if (!parse_detail::decimal_syntax(text, nonzero))
    return parse_detail::looks_non_finite(text) ? NumberProblem::NotFinite
                                                : NumberProblem::NotANumber;
  const double v = std::strtod(text.c_str(), nullptr);
  if (!std::isfinite(v)) return NumberProblem::Overflow;
  if (nonzero && std::fabs(v) < DBL_MIN) return NumberProblem::Underflow;
  value = v + 0.0;    // -0 -> +0
  return NumberProblem::None;
}

// Parses the whole of `text` as a decimal integer in [lo, hi].
inline NumberProblem parse_integer(const std::string &text, long long lo, long long hi,
                                   long long &value)
{
  if (text.empty()) return NumberProblem::Empty;
  std::size_t i = (text[0] == '+' || text[0] == '-') ? 1 : 0;
  if (i == text.size()) return NumberProblem::NotANumber;
  for (std::size_t k = i; k < text.size(); ++k)
    if (!std::isdigit(static_cast<unsigned char>(text[k]))) {
      double d;
      return parse_double(text, d) == NumberProblem::NotANumber ? NumberProblem::NotANumber
                                                                : NumberProblem::NotAnInteger;
    }
  errno = 0;
  const long long v = std::strtoll(text.c_str(), nullptr, 10);
  if (errno == ERANGE || v < lo || v > hi) return NumberProblem::Overflow;
  value = v;
  return NumberProblem::None;
}

// What is wrong with `text`, as the end of an error message.
inline std::string describe(NumberProblem p, const std::string &text)
{
  const std::string q = "'" + text + "'";
  switch (p) {
    case NumberProblem::None:
      return "";
    case NumberProblem::Empty:
      return "the value is empty";
    case NumberProblem::NotANumber:
      return q + " is not a number";
    case NumberProblem::NotFinite:
      return q + " is not a finite number (nan and inf are not allowed)";
    case NumberProblem::Overflow:
      return q + " is out of range (overflow: the magnitude exceeds the largest double, 1.8e308)";
    case NumberProblem::Underflow:
      return q + " is out of range (underflow: non-zero but below 2.2e-308; write 0 for zero)";
    case NumberProblem::NotAnInteger:
      return q + " is not an integer";
  }
  return q + " is not a number";
}

// Integer variant of the message: overflow means outside the allowed range.
inline std::string describe_integer(NumberProblem p, const std::string &text, long long lo,
                                    long long hi)
{
  if (p == NumberProblem::Overflow)
    return "'" + text + "' is out of range (allowed: " + std::to_string(lo) + " to " +
        std::to_string(hi) + ")";
  return describe(p, text);
}

// ---- words: keyword values and the lists of allowed ones in messages ----

// "a", "a or b", "a, b or c": the allowed values as error messages list them
inline std::string alternatives(std::initializer_list<const char *> words)
{
  std::string s;
  std::size_t k = 0;
  for (const char *w : words) {
    if (k > 0) s += (k + 1 == words.size()) ? " or " : ", ";
    s += w;
    ++k;
  }
  return s;
}

// position of `text` in `words`, -1 if it is none of them
inline int word_index(const std::string &text, std::initializer_list<const char *> words)
{
  int k = 0;
  for (const char *w : words) {
    if (text == w) return k;
    ++k;
  }
  return -1;
}

// 0, 1, 2 for the axis names x, y, z; -1 for anything else
inline int axis_index(const std::string &text)
{
  return word_index(text, {"x", "y", "z"});
}

}    // namespace DSPH

#endif
