#pragma once
/// \file The linear tangent law: the optimal thrust direction in vacuum over a flat Earth in
/// uniform gravity with the final position and velocity partly free (Bryson & Ho, Applied Optimal Control, 1975,
/// sec. 2.7):
///
///     tan(beta) = tan(beta_0) - c tau,     delta = delta_0 + delta_dot tau,     tau = t - t_0
///
/// with t_0 the start of the law's phase (steering_context::phase_start: the current sub-phase, or the law's segment
/// under control::by_phase). A constant yaw is delta_dot = 0. Smooth within the phase: no breakpoints.
///
/// Parameter layout: `parameter_count = 4`, x = [pitch0_deg, tan_pitch_rate_per_s, yaw0_deg, yaw_rate_deg_per_s].
#include <array>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <span>
#include <string>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/units.hpp"

namespace lvtraj::control {

struct linear_tangent {
  static constexpr int extra_states = 0;
  static constexpr law_traits traits{};  ///< smooth, in-plane: nothing beyond the common members
  static constexpr std::size_t parameter_count = 4;
  double pitch0 = 0.0;    ///< beta_0 [rad] at the phase start, in (-90, 90) deg
  double tan_rate = 0.0;  ///< c [1/s]: the rate at which tan(beta) decreases
  double yaw0 = 0.0;      ///< delta_0 [rad] at the phase start, in [-90, 90] deg
  double yaw_rate = 0.0;  ///< delta_dot [rad/s]

  /// The name of decision variable i of the layout above.
  [[nodiscard]] static std::string parameter_name(std::size_t i) {
    static constexpr std::array<const char*, parameter_count> names{"pitch0_deg", "tan_pitch_rate_per_s", "yaw0_deg",
                                                                    "yaw_rate_deg_per_s"};
    check::in_range("linear_tangent.parameter index", static_cast<double>(i), 0.0, parameter_count - 1.0);
    return names[i];
  }
  /// The law from its decision vector (layout above).
  [[nodiscard]] static linear_tangent from_parameters(std::span<const double> x) {
    if (x.size() != parameter_count) throw invalid_input("linear_tangent.parameters size", static_cast<double>(x.size()), "4");
    const linear_tangent l{units::deg_to_rad(x[0]), x[1], units::deg_to_rad(x[2]), units::deg_to_rad(x[3])};
    l.validate();
    return l;
  }
  [[nodiscard]] std::array<double, parameter_count> parameters() const {
    return {units::rad_to_deg(pitch0), tan_rate, units::rad_to_deg(yaw0), units::rad_to_deg(yaw_rate)};
  }

  void validate() const {
    constexpr double right = std::numbers::pi / 2;
    if (!(std::abs(pitch0) < right)) throw invalid_input("linear_tangent.pitch0", pitch0, "in (-pi/2, pi/2)");
    check::finite("linear_tangent.tan_rate", tan_rate);
    check::in_range("linear_tangent.yaw0", yaw0, -right, right);
    check::finite("linear_tangent.yaw_rate", yaw_rate);
  }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar*) const {
    using std::atan;
    const Scalar tau = c.time_in_phase();
    return {atan(std::tan(pitch0) - tan_rate * tau), yaw0 + yaw_rate * tau};  // Bryson & Ho 1975, sec. 2.7
  }
};

static_assert(steering_law<linear_tangent> && parameterised<linear_tangent>);

}  // namespace lvtraj::control
