// Shared by the unit tests of the file readers: f() must throw
// DSPH::InputError on `line` with `needle` in its message.

#ifndef DSPH_TEST_EXPECT_INPUT_ERROR_H
#define DSPH_TEST_EXPECT_INPUT_ERROR_H

#include "dsph_parse.h"

#include <gtest/gtest.h>

#include <string>

template <class F> void expect_input_error(F f, int line, const std::string &needle)
{
  try {
    f();
    ADD_FAILURE() << "no InputError thrown (expected line " << line << ", '" << needle << "')";
  } catch (const DSPH::InputError &e) {
    EXPECT_EQ(e.line, line) << e.what();
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos)
        << "message '" << e.what() << "' does not contain '" << needle << "'";
  }
}

#endif
