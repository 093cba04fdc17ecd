#pragma once
/// \file Piecewise-linear interpolation on a fixed-size table of knots, held at the end values: the one kernel of
/// the table steering laws (control::pitch_table, control::angle_table).
#include <array>
#include <cstddef>

#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"

namespace lvtraj::control::detail {

/// y(t) interpolated linearly between the knots (time[k], y[k]) (time strictly increasing), y[0] before the first
/// knot and y[N-1] after the last. A branch on value(t) only, so a dual-number t keeps its derivative.
template <class Scalar, std::size_t N>
[[nodiscard]] Scalar interpolate_linear(const std::array<double, N>& time, const std::array<double, N>& y, const Scalar& t) {
  if (value(t) <= time.front()) return Scalar(y.front());
  if (value(t) >= time.back()) return Scalar(y.back());
  std::size_t k = 0;
  while (value(t) >= time[k + 1]) ++k;
  const Scalar s = (t - time[k]) / (time[k + 1] - time[k]);  // linear interpolation
  return y[k] + s * (y[k + 1] - y[k]);
}

/// Checks a table's knot times: finite and strictly increasing ("<me>.time[k]" names a bad one).
template <std::size_t N>
void validate_knots(const label& me, const std::array<double, N>& time) {
  for (std::size_t k = 0; k < N; ++k) {
    const int i = static_cast<int>(k);
    check::finite(me.at("time", i), time[k]);
    if (k > 0 && !(time[k] > time[k - 1])) throw invalid_input(me.at("time", i).str(), time[k], "strictly increasing");
  }
}

}  // namespace lvtraj::control::detail
