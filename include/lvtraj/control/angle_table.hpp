#pragma once
/// \file Piecewise-linear pitch AND yaw tables with free values at the nodes: pitch beta(t) and
/// yaw delta(t) interpolated linearly between N nodes (time since lift-off), held at the end values. The generalisation
/// of control::pitch_table<N> (one yaw) to a yaw per node, so that the steering turns the launch azimuth and the
/// orbit plane (dynamics/forces.hpp: delta is out of the instantaneous orbit plane).
///
/// Free initial direction: before the first node the direction is the first node's, so the vehicle may lift off
/// tilted. Optionally a short vertical rise: with `vertical_rise = t_v > 0` the thrust is vertical (beta = 90 deg,
/// delta = 0) up to t_v and turns linearly from there to the first node, as the implicit node (t_v, 90 deg, 0).
///
/// Parameter layout (a decision vector for the mission layer): `parameter_count = 2 N`,
///   x = [pitch_node[0]_deg, ..., pitch_node[N-1]_deg, yaw_node[0]_deg, ..., yaw_node[N-1]_deg];
/// the node times and the vertical rise are fixed settings, given to `from_parameters`.
#include <array>
#include <cstddef>
#include <numbers>
#include <span>
#include <string>

#include <type_traits>

#include "lvtraj/control/interpolate.hpp"
#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"
#include "lvtraj/core/units.hpp"

namespace lvtraj::control {

/// P: the node values' scalar (double; a dual number for the flight's sensitivities, simulate/sensitivity.hpp).
template <std::size_t N, class P = double>
struct angle_table {
  static_assert(N >= 1);
  static constexpr int extra_states = 0;
  static constexpr law_traits traits{.breakpoints = true};  ///< the vertical rise's end and the nodes
  static constexpr std::size_t parameter_count = 2 * N;
  std::array<double, N> time{};   ///< [s] since lift-off, strictly increasing
  std::array<P, N> pitch{};       ///< [rad] above the local horizontal, in [-90, 90] deg
  std::array<P, N> yaw{};         ///< [rad] out of the orbit plane, in [-90, 90] deg
  double vertical_rise = 0.0;     ///< [s] t_v: vertical up to t_v, then linear to the first node; 0: none

  /// The name of decision variable i of the layout above, e.g. "pitch_node[3]_deg".
  [[nodiscard]] static std::string parameter_name(std::size_t i) {
    check::in_range("angle_table.parameter index", static_cast<double>(i), 0.0, static_cast<double>(parameter_count - 1));
    return (i < N ? "pitch_node[" + std::to_string(i) : "yaw_node[" + std::to_string(i - N)) + "]_deg";
  }
  /// The law with node times `time`, vertical rise `vertical_rise` [s] and node values x (layout above, degrees).
  /// \param x the decision vector, parameter_count values
  /// A dual-number twin (P not double) is not validated: its real parts are its double original's, validated.
  [[nodiscard]] static angle_table from_parameters(const std::array<double, N>& time, std::span<const P> x,
                                                   double vertical_rise = 0.0) {
    if (x.size() != parameter_count) throw invalid_input("angle_table.parameters size", static_cast<double>(x.size()), "2 N");
    angle_table t{time, {}, {}, vertical_rise};
    for (std::size_t k = 0; k < N; ++k) {
      t.pitch[k] = x[k] * units::deg;
      t.yaw[k] = x[N + k] * units::deg;
    }
    if constexpr (std::is_same_v<P, double>) t.validate();
    return t;
  }
  /// This law's decision vector (layout above, degrees).
  [[nodiscard]] std::array<double, parameter_count> parameters() const {
    std::array<double, parameter_count> x{};
    for (std::size_t k = 0; k < N; ++k) {
      x[k] = units::rad_to_deg(pitch[k]);
      x[N + k] = units::rad_to_deg(yaw[k]);
    }
    return x;
  }

  void validate() const {
    detail::validate_angle_nodes(label("angle_table"), time, pitch, yaw, vertical_rise);
  }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar*) const {
    return {detail::after_vertical_rise(time, pitch, std::numbers::pi / 2, vertical_rise, c.t),
            detail::after_vertical_rise(time, yaw, 0.0, vertical_rise, c.t)};
  }
  /// The nodes and the end of the vertical rise, where the angles have kinks: the simulator ends steps there
  /// (without a vertical rise that entry is -infinity, which no flight reaches).
  [[nodiscard]] std::array<double, N + 1> breakpoints() const noexcept {
    return detail::rise_and_knots(vertical_rise, time);
  }
};

static_assert(steering_law<angle_table<2>> && parameterised<angle_table<2>>);

}  // namespace lvtraj::control
