#pragma once
/// \file The primer-vector law for vacuum arcs in 3-D (Lawden, Optimal Trajectories for Space
/// Navigation, 1963): the optimal thrust points along the primer vector p = lambda_v (the velocity costate), which
/// in point-mass gravity obeys, on burn and coast arcs alike,
///
///     p'' = G(r) p,     G(r) = mu / r^3 (3 r_hat r_hat^T - I)          (gravity gradient)
///
/// The law integrates p and p' itself (extra_states = 6, inertial components) and steers along p / |p|. It is the
/// costate-free law (control::costate_free, Schlingloff 1987) generalised out of the plane: with p and p' in the
/// orbit plane, p stays there, the yaw is zero and tan(beta) = lambda_u / lambda_v as in Eq. 40; the costate-free law
/// is the in-plane case with the range-angle costate zero, (v x p - r x p')·h_hat = 0 (tested).
///
/// p is defined up to a positive factor, so the parameters are scale-free: the initial direction (pitch0, yaw0 in
/// the local frame at the law's start, as dynamics::thrust_direction reads them) and the initial rate p'(0) / |p(0)|
/// in units of the circular orbital rate n0 = sqrt(mu / r0^3) there, in the local basis (up, e_theta, e_h). They
/// are turned into p(0) = unit direction and p'(0) where the law starts (initial_extra_at): at the start of the
/// flight, or of its segment under control::by_phase.
///
/// Parameter layout: `parameter_count = 5`, x = [pitch0_deg, yaw0_deg, rate_up, rate_theta, rate_h] (the rates
/// dimensionless, in units of n0).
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

struct primer_vector {
  static constexpr int extra_states = 6;  // [p (3), p' (3)], inertial
  static constexpr law_traits traits{.start = extra_start::from_state, .inertial = inertial_vectors::always};
  static constexpr std::size_t parameter_count = 5;
  double pitch0 = 0.0;              ///< [rad] direction of p at the start, above the local horizontal
  double yaw0 = 0.0;                ///< [rad] direction of p at the start, out of the orbit plane
  std::array<double, 3> rate0{};    ///< p'(0) / (|p(0)| n0) in (up, e_theta, e_h), dimensionless

  [[nodiscard]] static std::string parameter_name(std::size_t i) {
    static constexpr std::array<const char*, parameter_count> names{"pitch0_deg", "yaw0_deg", "rate_up", "rate_theta", "rate_h"};
    check::in_range("primer_vector.parameter index", static_cast<double>(i), 0.0, parameter_count - 1.0);
    return names[i];
  }
  [[nodiscard]] static primer_vector from_parameters(std::span<const double> x) {
    if (x.size() != parameter_count) throw invalid_input("primer_vector.parameters size", static_cast<double>(x.size()), "5");
    const primer_vector p{units::deg_to_rad(x[0]), units::deg_to_rad(x[1]), {x[2], x[3], x[4]}};
    p.validate();
    return p;
  }
  [[nodiscard]] std::array<double, parameter_count> parameters() const {
    return {units::rad_to_deg(pitch0), units::rad_to_deg(yaw0), rate0[0], rate0[1], rate0[2]};
  }

  void validate() const {
    constexpr double right = std::numbers::pi / 2;
    check::in_range("primer_vector.pitch0", pitch0, -right, right);
    check::in_range("primer_vector.yaw0", yaw0, -right, right);
    check::finite("primer_vector.rate_up", rate0[0]);
    check::finite("primer_vector.rate_theta", rate0[1]);
    check::finite("primer_vector.rate_h", rate0[2]);
  }

  /// p(0) (unit) and p'(0) in inertial coordinates from the parameters and the local frame of c.
  [[nodiscard]] std::array<double, 6> initial_extra_at(const steering_context<double>& c) const {
    dynamics::kinematics<double> frame;
    frame.up = c.up;
    frame.e_theta = c.e_theta;
    frame.e_h = c.e_h;
    const Eigen::Vector3d p = dynamics::thrust_direction(frame, dynamics::thrust_angles<double>{pitch0, yaw0});
    const double n0 = std::sqrt(c.mu / (c.r * c.r * c.r));  // circular orbital rate at the start
    const Eigen::Vector3d p_dot = n0 * (rate0[0] * c.up + rate0[1] * c.e_theta + rate0[2] * c.e_h);
    return {p[0], p[1], p[2], p_dot[0], p_dot[1], p_dot[2]};
  }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar* extra) const {
    const dynamics::vec3<Scalar> p(extra[0], extra[1], extra[2]);
    return angles_along(c, dynamics::vec3<Scalar>(p / p.norm()));  // thrust along the primer (Lawden)
  }
  template <class Scalar>
  void derivative(const steering_context<Scalar>& c, const Scalar* extra, Scalar* dextra) const {
    const dynamics::vec3<Scalar> p(extra[0], extra[1], extra[2]);
    const Scalar n2 = c.mu / (c.r * c.r * c.r);
    const dynamics::vec3<Scalar> p_ddot = n2 * (3 * c.up.dot(p) * c.up - p);  // p'' = mu / r^3 (3 r_hat r_hat^T - I) p
    for (int j = 0; j < 3; ++j) {
      dextra[j] = extra[3 + j];
      dextra[3 + j] = p_ddot[j];
    }
  }
};

static_assert(steering_law<primer_vector> && parameterised<primer_vector>);

}  // namespace lvtraj::control
