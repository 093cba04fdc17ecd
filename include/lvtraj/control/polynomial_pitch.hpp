#pragma once
/// \file The paper's pitch program (Eq. 24), in the continuous form of the notes.
///
///   beta(t) = 90 deg                                   t <= t_v          (vertical rise; Eq. 24 prints pi/180)
///   beta(t) = b0 - b1 tau + b2 tau^2,  tau = t - t_v   t_v < t <= t_b1
///   beta(t) = b3 - b4 tau + b5 tau^2,  tau = t - t_b1  t_b1 < t <= t_bf, and beta(t_bf) held afterwards
/// with b0 = pi/2, b1 = beta1 / (t_b1 - t_v), b2 = -(b0 - beta2 - b1 (t_b1 - t_v)) / (t_b1 - t_v)^2, b3 = beta2,
/// b4 = beta3 / (t_bf - t_b1), b5 = -(b3 - b4 (t_bf - t_b1)) / (t_bf - t_b1)^2 (the notes' sign, so that
/// beta(t_bf) = 0). So beta1 sets the initial pitch rate (-beta1 / (t_b1 - t_v)), beta2 is the pitch at t_b1 and
/// beta3 sets the second segment's initial rate; beta is continuous (C0) everywhere. Choices, after Table 1:
/// t_b1 is the first-stage burnout, t_bf the final burnout, and the polynomial runs on through a coast, where it
/// has no effect.
///
/// The parameters have their own scalar type P (double; a dual number for the flight's sensitivities,
/// simulate/sensitivity.hpp, where beta1..3 and t_bf, which a coast's length moves, carry derivatives).
#include <algorithm>
#include <array>
#include <numbers>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"
#include "lvtraj/core/units.hpp"

namespace lvtraj::control {

template <class P>
struct basic_polynomial_pitch {
  static constexpr int extra_states = 0;
  static constexpr law_traits traits{.breakpoints = true};  ///< t_v, t_b1, t_bf
  P t_v = 0.0;    ///< [s] end of the vertical rise
  P t_b1 = 0.0;   ///< [s] first knot (first-stage burnout)
  P t_bf = 0.0;   ///< [s] final burnout, where beta reaches 0
  P beta1 = 0.0;  ///< [rad] initial pitch-rate parameter
  P beta2 = 0.0;  ///< [rad] pitch at t_b1
  P beta3 = 0.0;  ///< [rad] second segment's initial-rate parameter

  /// The paper's Table 3 parameters are in degrees.
  [[nodiscard]] static basic_polynomial_pitch from_degrees(double t_v, double t_b1, double t_bf, double beta1_deg,
                                                     double beta2_deg, double beta3_deg) {
    return {t_v, t_b1, t_bf, units::deg_to_rad(beta1_deg), units::deg_to_rad(beta2_deg), units::deg_to_rad(beta3_deg)};
  }

  void validate() const {
    check::non_negative("polynomial_pitch.t_v", t_v);
    check::finite("polynomial_pitch.t_b1", t_b1);
    check::finite("polynomial_pitch.t_bf", t_bf);
    if (!(t_b1 > t_v)) throw invalid_input("polynomial_pitch.t_b1", t_b1, "> t_v");
    if (!(t_bf > t_b1)) throw invalid_input("polynomial_pitch.t_bf", t_bf, "> t_b1");
    check::finite("polynomial_pitch.beta1", beta1);
    check::finite("polynomial_pitch.beta2", beta2);
    check::finite("polynomial_pitch.beta3", beta3);
  }

  /// beta(t); Scalar is the state's scalar (double, or a dual number whose directions include P's).
  template <class Scalar>
  [[nodiscard]] Scalar pitch_at(const Scalar& t) const {
    constexpr double b0 = std::numbers::pi / 2;
    if (value(t) <= value(t_v)) return Scalar(b0);
    if (value(t) <= value(t_b1)) {
      const P T1 = t_b1 - t_v;
      const P b1 = beta1 / T1, b2 = -(b0 - beta2 - b1 * T1) / (T1 * T1);  // Eq. 24, first segment
      const Scalar tau = t - t_v;
      return b0 - b1 * tau + b2 * tau * tau;
    }
    const P T2 = t_bf - t_b1;
    const P b3 = beta2, b4 = beta3 / T2, b5 = -(b3 - b4 * T2) / (T2 * T2);  // Eq. 24, second segment (notes)
    const Scalar tau = value(t) < value(t_bf) ? Scalar(t - t_b1) : Scalar(T2);
    return b3 - b4 * tau + b5 * tau * tau;
  }

  /// d beta / dt at t [rad/s] (the derivative of pitch_at; 0 in the vertical rise and after t_bf), for double.
  [[nodiscard]] double pitch_rate_at(double t) const {
    constexpr double b0 = std::numbers::pi / 2;
    if (t <= value(t_v) || t >= value(t_bf)) return 0.0;
    if (t <= value(t_b1)) {
      const double T1 = value(t_b1) - value(t_v);
      const double b1 = value(beta1) / T1, b2 = -(b0 - value(beta2) - b1 * T1) / (T1 * T1);
      return -b1 + 2 * b2 * (t - value(t_v));  // d/dt of Eq. 24's first segment
    }
    const double T2 = value(t_bf) - value(t_b1);
    const double b3 = value(beta2), b4 = value(beta3) / T2, b5 = -(b3 - b4 * T2) / (T2 * T2);
    return -b4 + 2 * b5 * (t - value(t_b1));  // d/dt of Eq. 24's second segment (notes)
  }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar*) const {
    return {pitch_at(c.t), Scalar(0)};
  }
  /// Where the pitch program has a kink: the simulator ends steps there (a step across one costs rejections).
  [[nodiscard]] std::array<P, 3> breakpoints() const noexcept { return {t_v, t_b1, t_bf}; }
};

using polynomial_pitch = basic_polynomial_pitch<double>;
static_assert(steering_law<polynomial_pitch>);

}  // namespace lvtraj::control
