#pragma once
/// \file Pitch (and optionally yaw) tables about one fixed inertial plane: the plane through the planet's centre and
/// the pad at lift-off with heading `azimuth` there (from north towards east).
///
/// The pitch beta(t) is measured above the plane's local horizontal (the local vertical projected into the plane,
/// and the plane's forward direction normal x up); with `Yaw`, a yaw table delta(t) turns the thrust out of that
/// fixed plane, towards its normal. The difference from control::angle_table, whose yaw is out of the
/// *instantaneous* orbit plane: here the reference does not follow the trajectory, so a yaw program that turns the
/// plane early is not undone by the plane it has turned (measured on VLS-1 at 30-98 deg, tests/mission/
/// inclination_test.cpp: 0.2-6.6 kg more payload than angle_table with the same nodes). Without Yaw it is the
/// in-plane family whose launch azimuth is its one out-of-plane parameter (the rotating-Earth azimuth formula's).
///
/// Both tables use angle_table's vertical rise (vertical up to t_v, then linear to the first node; t_v = 0: the
/// first node's values before it, a free initial direction).
///
/// Parameter layout: `parameter_count = N + (Yaw ? N : 0) + 1`,
///   x = [pitch_node[0]_deg, ..., pitch_node[N-1]_deg, (yaw_node[0]_deg, ..., yaw_node[N-1]_deg,) azimuth_deg];
/// the node times, the vertical rise and the pad are settings, given to `from_parameters`.
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <string>
#include <Eigen/Core>

#include "lvtraj/control/interpolate.hpp"
#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/units.hpp"
#include "lvtraj/earth/site.hpp"

namespace lvtraj::control {

template <std::size_t N, bool Yaw = true>
struct inertial_plane_table {
  static_assert(N >= 1);
  static constexpr int extra_states = 0;
  static constexpr law_traits traits{.inertial = inertial_vectors::always, .breakpoints = true};
  static constexpr std::size_t yaw_count = Yaw ? N : 0;
  static constexpr std::size_t parameter_count = N + yaw_count + 1;
  std::array<double, N> time{};   ///< [s] since lift-off, strictly increasing
  std::array<double, N> pitch{};  ///< [rad] above the plane's local horizontal, in [-90, 90] deg
  std::array<double, N> yaw{};    ///< [rad] out of the plane, in [-90, 90] deg (all zero without Yaw)
  double azimuth = 0.0;           ///< [rad] the plane's heading at the pad, from north towards east
  double vertical_rise = 0.0;     ///< [s] t_v, as angle_table's
  Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  ///< the plane's unit normal (inertial frame, from azimuth)

  /// The name of decision variable i of the layout above, e.g. "yaw_node[2]_deg".
  [[nodiscard]] static std::string parameter_name(std::size_t i) {
    check::in_range("inertial_plane_table.parameter index", static_cast<double>(i), 0.0,
                    static_cast<double>(parameter_count - 1));
    if (i < N) return "pitch_node[" + std::to_string(i) + "]_deg";
    if (i < N + yaw_count) return "yaw_node[" + std::to_string(i - N) + "]_deg";
    return "azimuth_deg";
  }
  /// The law with node times `time`, vertical rise `vertical_rise` [s], launched from `pad`, and x (layout above).
  /// \param x the decision vector, parameter_count values [deg]
  [[nodiscard]] static inertial_plane_table from_parameters(const std::array<double, N>& time, std::span<const double> x,
                                                            double vertical_rise, const earth::site& pad) {
    if (x.size() != parameter_count)
      throw invalid_input("inertial_plane_table.parameters size", static_cast<double>(x.size()),
                          std::to_string(parameter_count) + " (N pitch nodes, the yaw nodes, the azimuth)");
    inertial_plane_table t;
    t.time = time;
    t.vertical_rise = vertical_rise;
    for (std::size_t k = 0; k < N; ++k) t.pitch[k] = units::deg_to_rad(x[k]);
    for (std::size_t k = 0; k < yaw_count; ++k) t.yaw[k] = units::deg_to_rad(x[N + k]);
    t.azimuth = units::deg_to_rad(x[parameter_count - 1]);
    // The pad's local basis at lift-off in lvtraj's inertial frame (X through longitude 0 at t = 0, Z north).
    const double cl = std::cos(pad.latitude), sl = std::sin(pad.latitude), co = std::cos(pad.longitude),
                 so = std::sin(pad.longitude);
    const Eigen::Vector3d up(cl * co, cl * so, sl), east(-so, co, 0.0), north(-sl * co, -sl * so, cl);
    t.normal = up.cross(std::cos(t.azimuth) * north + std::sin(t.azimuth) * east);  // up x heading: unit
    t.validate();
    return t;
  }
  /// This law's decision vector (layout above, degrees).
  [[nodiscard]] std::array<double, parameter_count> parameters() const {
    std::array<double, parameter_count> x{};
    for (std::size_t k = 0; k < N; ++k) x[k] = units::rad_to_deg(pitch[k]);
    for (std::size_t k = 0; k < yaw_count; ++k) x[N + k] = units::rad_to_deg(yaw[k]);
    x[parameter_count - 1] = units::rad_to_deg(azimuth);
    return x;
  }

  void validate() const {
    detail::validate_angle_nodes(label("inertial_plane_table"), time, pitch, yaw, vertical_rise);
    check::finite("inertial_plane_table.azimuth", azimuth);
  }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar*) const {
    const dynamics::vec3<Scalar> n = normal.template cast<Scalar>();
    dynamics::vec3<Scalar> up = c.up - c.up.dot(n) * n;  // the local vertical's projection into the plane
    up.normalize();
    const dynamics::vec3<Scalar> forward = n.cross(up);
    const Scalar beta = detail::after_vertical_rise(time, pitch, std::numbers::pi / 2, vertical_rise, c.t);
    const Scalar delta = detail::after_vertical_rise(time, yaw, 0.0, vertical_rise, c.t);
    using std::cos;
    using std::sin;
    const dynamics::vec3<Scalar> d = cos(delta) * (sin(beta) * up + cos(beta) * forward) + sin(delta) * n;
    return angles_along(c, d);
  }
  /// The nodes and the end of the vertical rise (angle_table's breakpoints).
  [[nodiscard]] std::array<double, N + 1> breakpoints() const noexcept {
    return detail::rise_and_knots(vertical_rise, time);
  }
};

static_assert(steering_law<inertial_plane_table<2>> && parameterised<inertial_plane_table<2>>);
static_assert(steering_law<inertial_plane_table<2, false>> && parameterised<inertial_plane_table<2, false>>);

}  // namespace lvtraj::control
