#pragma once
// Shared by the simulate tests: an input must be rejected with an lvtraj::invalid_input that names it.
#include <gtest/gtest.h>

#include <string>

#include "lvtraj/core/error.hpp"

/// Expects `f()` to throw lvtraj::invalid_input whose message names `parameter`.
template <class F>
void expect_rejected(F&& f, const std::string& parameter) {
  try {
    f();
    ADD_FAILURE() << "no exception for " << parameter;
  } catch (const lvtraj::invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find(parameter), std::string::npos) << e.what();
  }
}
