#pragma once
// A payload part ([kg], as mission::payload_variable) whose apply() is misspelt `aply` unless LVTRAJ_SPELT_RIGHT is
// defined: static_test.cpp asserts that the concepts reject it, misspelt_part.cpp that a problem made of it does
// not compile.
#include <array>
#include <string_view>

#include "lvtraj/mission/concepts.hpp"

namespace misspelt {

struct aply_payload {
  static constexpr lvtraj::mission::control_kind kind = lvtraj::mission::control_kind::vehicle;
  static constexpr int size = 1;
  template <class V> std::array<double, 1> lower(const V&) const { return {0.0}; }
  template <class V> std::array<double, 1> upper(const V&) const { return {1e4}; }
  template <class V> std::array<double, 1> scale(const V&) const { return {100.0}; }
  static std::string_view name(int) { return "payload_kg"; }
#ifdef LVTRAJ_SPELT_RIGHT
  template <class V> void apply(const double* x, V& v) const { v.payload_mass = x[0]; }
#else
  template <class V> void aply(const double* x, V& v) const { v.payload_mass = x[0]; }
#endif
};

}  // namespace misspelt
