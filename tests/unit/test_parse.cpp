// Unit tests of dsph_parse.h (strict numbers, keyword words) and of the two LAMMPS-free
// file readers that use it: accelerograms (dsph_accelerogram.h) and
// materials files (dsph_material.h).  Every reader gets the same cases:
// overflow, nan, inf, -0, underflow and an empty or missing field.

#include "dsph_accelerogram.h"
#include "dsph_material.h"
#include "dsph_parse.h"
#include "expect_input_error.h"

#include <gtest/gtest.h>

#include <climits>
#include <cmath>
#include <sstream>
#include <string>

using namespace DSPH;

namespace {

NumberProblem status(const std::string &text)
{
  double v = 12345.0;
  return parse_double(text, v);
}

double value(const std::string &text)
{
  double v = 12345.0;
  EXPECT_EQ(parse_double(text, v), NumberProblem::None) << "'" << text << "'";
  return v;
}

AccelerationRecord at2(const std::string &samples)
{
  std::istringstream in("title\nline 2\nline 3\nNPTS=  4, DT= .0200 SEC\n" + samples);
  return read_peer_at2(in);
}

AccelerationRecord at2_header(const std::string &header4)
{
  std::istringstream in("title\nline 2\nline 3\n" + header4 + "\n0.1 0.2\n");
  return read_peer_at2(in);
}

AccelerationRecord columns(const std::string &text)
{
  std::istringstream in(text);
  return read_acceleration_columns(in);
}

std::vector<Material> materials(const std::string &text)
{
  std::istringstream in("# DATE: 2026-12-14 UNITS: si\n" + text);
  return read_materials(in);
}

}    // namespace

// ------------------------------------------------------------ parse_double

TEST(ParseDouble, AcceptsDecimalNumbers)
{
  EXPECT_EQ(value("1"), 1.0);
  EXPECT_EQ(value("-2.5"), -2.5);
  EXPECT_EQ(value("+.5"), 0.5);
  EXPECT_EQ(value("5."), 5.0);
  EXPECT_EQ(value("16.7e9"), 16.7e9);
  EXPECT_EQ(value("1E-3"), 1e-3);
  EXPECT_EQ(value("1.7976931348623157e308"), 1.7976931348623157e308);
  EXPECT_EQ(value("2.2250738585072014e-308"), 2.2250738585072014e-308);    // smallest normal
  EXPECT_EQ(value("0e-999"), 0.0);    // a zero written with any exponent is zero
}

TEST(ParseDouble, MinusZeroIsZero)
{
  const double v = value("-0");
  EXPECT_EQ(v, 0.0);
  EXPECT_FALSE(std::signbit(v));
  EXPECT_FALSE(std::signbit(value("-0.0e5")));
}

TEST(ParseDouble, RejectsOverflowNanInfUnderflowEmpty)
{
  EXPECT_EQ(status("1e999"), NumberProblem::Overflow);
  EXPECT_EQ(status("-1e309"), NumberProblem::Overflow);
  EXPECT_EQ(status("1.8e308"), NumberProblem::Overflow);
  EXPECT_EQ(status("nan"), NumberProblem::NotFinite);
  EXPECT_EQ(status("NaN"), NumberProblem::NotFinite);
  EXPECT_EQ(status("inf"), NumberProblem::NotFinite);
  EXPECT_EQ(status("-Infinity"), NumberProblem::NotFinite);
  EXPECT_EQ(status("1e-400"), NumberProblem::Underflow);
  EXPECT_EQ(status("-4e-320"), NumberProblem::Underflow);    // subnormal
  EXPECT_EQ(status(""), NumberProblem::Empty);
}

TEST(ParseDouble, RejectsWhatAtofWouldTruncate)
{
  for (const char *bad : {"abc", "1-2", "1e", "1e+", ".", "-", "e5", "1.0x", " 1", "1 ", "0x10",
                          "1,5", "1.0d3", "--1"})
    EXPECT_EQ(status(bad), NumberProblem::NotANumber) << "'" << bad << "'";
}

TEST(ParseDouble, ValueUntouchedOnError)
{
  double v = 7.0;
  EXPECT_NE(parse_double("1e999", v), NumberProblem::None);
  EXPECT_EQ(v, 7.0);
}

TEST(ParseDouble, Messages)
{
  EXPECT_EQ(describe(NumberProblem::Overflow, "1e999"),
            "'1e999' is out of range (overflow: the magnitude exceeds the largest double, 1.8e308)");
  EXPECT_EQ(describe(NumberProblem::Underflow, "1e-400"),
            "'1e-400' is out of range (underflow: non-zero but below 2.2e-308; write 0 for zero)");
  EXPECT_EQ(describe(NumberProblem::NotFinite, "nan"),
            "'nan' is not a finite number (nan and inf are not allowed)");
  EXPECT_EQ(describe(NumberProblem::NotANumber, "abc"), "'abc' is not a number");
  EXPECT_EQ(describe(NumberProblem::Empty, ""), "the value is empty");
}

// ----------------------------------------------------------- parse_integer

TEST(ParseInteger, RangeAndSyntax)
{
  long long v = 0;
  EXPECT_EQ(parse_integer("42", 1, 100, v), NumberProblem::None);
  EXPECT_EQ(v, 42);
  EXPECT_EQ(parse_integer("-0", INT_MIN, INT_MAX, v), NumberProblem::None);
  EXPECT_EQ(v, 0);
  EXPECT_EQ(parse_integer("99999999999", INT_MIN, INT_MAX, v), NumberProblem::Overflow);
  EXPECT_EQ(parse_integer("99999999999999999999999", LLONG_MIN, LLONG_MAX, v),
            NumberProblem::Overflow);
  EXPECT_EQ(parse_integer("1.5", INT_MIN, INT_MAX, v), NumberProblem::NotAnInteger);
  EXPECT_EQ(parse_integer("1e3", INT_MIN, INT_MAX, v), NumberProblem::NotAnInteger);
  EXPECT_EQ(parse_integer("nan", INT_MIN, INT_MAX, v), NumberProblem::NotAnInteger);
  EXPECT_EQ(parse_integer("12a", INT_MIN, INT_MAX, v), NumberProblem::NotANumber);
  EXPECT_EQ(parse_integer("+", INT_MIN, INT_MAX, v), NumberProblem::NotANumber);
  EXPECT_EQ(parse_integer("", INT_MIN, INT_MAX, v), NumberProblem::Empty);
  EXPECT_EQ(describe_integer(NumberProblem::Overflow, "7", 1, 5),
            "'7' is out of range (allowed: 1 to 5)");
}

// ------------------------------------------------------- PEER .AT2 reader

TEST(ParseAt2, SampleValues)
{
  expect_input_error([] { at2("0.1 1e999\n0.3 0.4\n"); }, 5,
                     "value 2 of the record: '1e999' is out of range (overflow");
  expect_input_error([] { at2("0.1 0.2\nnan 0.4\n"); }, 6,
                     "value 3 of the record: 'nan' is not a finite number");
  expect_input_error([] { at2("0.1 0.2\n0.3 -inf\n"); }, 6,
                     "value 4 of the record: '-inf' is not a finite number");
  expect_input_error([] { at2("0.1 1e-400\n0.3 0.4\n"); }, 5,
                     "value 2 of the record: '1e-400' is out of range (underflow");
  expect_input_error([] { at2("0.1 1.0D999\n0.3 0.4\n"); }, 5, "'1.0D999' is out of range");
  // an empty field cannot be told from a separator: one value short
  expect_input_error([] { at2("0.1 0.2\n0.3\n"); }, 4, "found 3 values");
  const AccelerationRecord r = at2("0.1 -0\n0.3 1.0D-3\n");
  EXPECT_EQ(r.accel[0][1], 0.0);
  EXPECT_FALSE(std::signbit(r.accel[0][1]));
  EXPECT_EQ(r.accel[0][3], 1.0e-3);
}

TEST(ParseAt2, HeaderValues)
{
  expect_input_error([] { at2_header("NPTS=  1e999, DT= .02 SEC"); }, 4,
                     "NPTS: '1e999' is out of range (overflow");
  expect_input_error([] { at2_header("NPTS=  nan, DT= .02 SEC"); }, 4,
                     "NPTS: 'nan' is not a finite number");
  expect_input_error([] { at2_header("NPTS=  2, DT= 1e999 SEC"); }, 4,
                     "DT: '1e999' is out of range (overflow");
  expect_input_error([] { at2_header("NPTS=  2, DT= inf SEC"); }, 4,
                     "DT: 'inf' is not a finite number");
  expect_input_error([] { at2_header("NPTS=  2, DT= 1e-400 SEC"); }, 4,
                     "DT: '1e-400' is out of range (underflow");
  expect_input_error([] { at2_header("NPTS=  2, DT= -0 SEC"); }, 4, "DT must be > 0, found '-0'");
  // empty fields
  expect_input_error([] { at2_header("NPTS=  2, DT="); }, 4, "cannot find the values");
  expect_input_error([] { at2_header("NPTS=  2, DT= SEC"); }, 4, "DT: 'SEC' is not a number");
}

// ---------------------------------------------------------- columns reader

TEST(ParseColumns, Values)
{
  expect_input_error([] { columns("0.0 1.0\n0.1 1e999\n"); }, 2,
                     "column 2 (a_x): '1e999' is out of range (overflow");
  expect_input_error([] { columns("0.0 1.0 2.0\n0.1 2.0 NAN\n"); }, 2,
                     "column 3 (a_y): 'NAN' is not a finite number");
  expect_input_error([] { columns("0.0 1.0\ninf 2.0\n"); }, 2,
                     "column 1 (t): 'inf' is not a finite number");
  expect_input_error([] { columns("0.0 1.0 0 0\n0.1 2.0 0 1e-400\n"); }, 2,
                     "column 4 (a_z): '1e-400' is out of range (underflow");
  // an empty field: the line has one column less
  expect_input_error([] { columns("0.0 1.0 2.0\n0.1  3.0\n"); }, 2,
                     "inconsistent number of columns: found 2, expected 3");
  const AccelerationRecord r = columns("-0 -0\n0.1 2.0\n");
  EXPECT_EQ(r.time[0], 0.0);
  EXPECT_FALSE(std::signbit(r.accel[0][0]));
}

// -------------------------------------------------------- materials reader

TEST(ParseMaterials, ReadsTheFileFormat)
{
  const std::vector<Material> m =
      materials("# comment\n\nrock 2400 16.7e9 8.1e9 5.27e18 9.5   # trailing comment\r\n"
                "glass 2500 3.5e10 3e10 1e20 6 1500\nsteel 7800 160e9 80e9\n");
  ASSERT_EQ(m.size(), 3u);
  EXPECT_EQ(m[0].name, "rock");
  EXPECT_EQ(m[0].K, 16.7e9);
  EXPECT_EQ(m[0].damage.m, 9.5);
  EXPECT_NEAR(m[0].damage.cg, 0.4 * m[0].longitudinal_speed(), 1e-9);
  EXPECT_EQ(m[1].damage.cg, 1500.0);
  EXPECT_FALSE(m[2].damageable());
}

TEST(ParseMaterials, NumbersNameLineAndColumn)
{
  expect_input_error([] { materials("a 1000 1e999 1e9\n"); }, 2,
                     "material a, column 3 (K): '1e999' is out of range (overflow");
  expect_input_error([] { materials("\na 1000 1e9 nan\n"); }, 3,
                     "material a, column 4 (G): 'nan' is not a finite number");
  expect_input_error([] { materials("a inf 1e9 1e9\n"); }, 2,
                     "material a, column 2 (rho0): 'inf' is not a finite number");
  expect_input_error([] { materials("a 1000 1e9 1e9 1e-400 9\n"); }, 2,
                     "material a, column 5 (k): '1e-400' is out of range (underflow");
  expect_input_error([] { materials("a 1000 1e9 1e9 1e18 9 abc\n"); }, 2,
                     "material a, column 7 (C_g): 'abc' is not a number");
  expect_input_error([] { materials("a 1000 1e9 1e9 1e18 9 1 2x\n"); }, 2,
                     "material a, column 8 (mu): '2x' is not a number");
  expect_input_error([] { materials("a 1000 1e9 1e9 1e18 9 1 0.6 2x\n"); }, 2,
                     "material a, column 9 (extra value): '2x' is not a number");
  expect_input_error([] { materials("a 1000 1e9 1e9 1e18 9 1 -0.1\n"); }, 2,
                     "material a: friction coefficient mu must be >= 0");
  // -0 is a number, and then out of range for a modulus
  expect_input_error([] { materials("a 1000 1e9 -0\n"); }, 2,
                     "material a: shear modulus G must be > 0");
  // an empty field: one value short
  expect_input_error([] { materials("a 1000 1e9\n"); }, 2, "material a has 2 values; expected 3");
}

TEST(ParseMaterials, FileLevelErrors)
{
  expect_input_error([] { materials("a 1000 1e9 1e9\nb 1 1 1\na 1 1 1\n"); }, 4,
                     "material a is defined twice (first on line 2)");
  expect_input_error([] { materials("# nothing\n\n"); }, 0, "defines no material");
}

// the words of keyword values (dsph_args.h builds its messages from them)
TEST(ParseWords, Alternatives)
{
  EXPECT_EQ(alternatives({"yes"}), "yes");
  EXPECT_EQ(alternatives({"yes", "no"}), "yes or no");
  EXPECT_EQ(alternatives({"acceleration", "velocity", "displacement"}),
            "acceleration, velocity or displacement");
  EXPECT_EQ(alternatives({"a", "b", "c", "d"}), "a, b, c or d");
}

TEST(ParseWords, WordIndex)
{
  EXPECT_EQ(word_index("hann", {"hann", "hamming", "rect"}), 0);
  EXPECT_EQ(word_index("rect", {"hann", "hamming", "rect"}), 2);
  EXPECT_EQ(word_index("Rect", {"hann", "hamming", "rect"}), -1);    // case matters
  EXPECT_EQ(word_index("", {"hann"}), -1);
  EXPECT_EQ(word_index("rec", {"rect"}), -1);                         // no prefixes
}

TEST(ParseWords, AxisIndex)
{
  EXPECT_EQ(axis_index("x"), 0);
  EXPECT_EQ(axis_index("y"), 1);
  EXPECT_EQ(axis_index("z"), 2);
  EXPECT_EQ(axis_index("X"), -1);
  EXPECT_EQ(axis_index("-x"), -1);
  EXPECT_EQ(axis_index("xy"), -1);
}
