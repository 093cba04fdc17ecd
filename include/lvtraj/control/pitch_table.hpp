#pragma once
/// \file Piecewise-linear pitch table: beta(t) interpolated linearly between N knots, held at the end values, and a
/// constant yaw (control::angle_table has a yaw per knot).
#include <array>
#include <cstddef>
#include <string>

#include "lvtraj/control/interpolate.hpp"
#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/error.hpp"

namespace lvtraj::control {

template <std::size_t N>
struct pitch_table {
  static_assert(N >= 1);
  static constexpr int extra_states = 0;
  static constexpr law_traits traits{.breakpoints = true};  ///< the nodes
  std::array<double, N> time{};   ///< [s], strictly increasing
  std::array<double, N> pitch{};  ///< [rad]
  double yaw = 0.0;               ///< [rad], constant

  void validate() const {
    const label me("pitch_table");
    detail::validate_knots(me, time);
    for (std::size_t k = 0; k < N; ++k) check::finite(me.at("pitch", static_cast<int>(k)), pitch[k]);
    check::finite("pitch_table.yaw", yaw);
  }

  template <class Scalar>
  [[nodiscard]] Scalar pitch_at(const Scalar& t) const {
    return detail::interpolate_linear(time, pitch, t);
  }
  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar*) const {
    return {pitch_at(c.t), Scalar(yaw)};
  }
  /// The knots, where the interpolated pitch has kinks: the simulator ends steps there.
  [[nodiscard]] const std::array<double, N>& breakpoints() const noexcept { return time; }
};

static_assert(steering_law<pitch_table<2>>);

}  // namespace lvtraj::control
