#pragma once
/// \file The costate-free optimal steering law of Schlingloff (1987) for thrust arcs in vacuum (paper, hybrid
/// method, Eqs. 41-43, corrected per the notes):
///
///     beta_dot = v / r + z cos^2(beta) / r^2            (Eq. 42, without the tan singularity)
///     z_dot    = tan(beta) (4 v z + 3 mu) / r          (Eq. 43, its undefined y is mu)
///
/// with z = (r^2 beta_dot - r v) / cos^2(beta) (Eq. 41), r the radius and v the horizontal inertial speed. It
/// replaces the three costates of Eqs. 35-40 (tan(beta) = lambda_u / lambda_v) by the two states (beta, z), which
/// the law integrates itself (extra_states = 2): they are appended to the formulation's state and ride through
/// the same stepper, on burn and coast arcs alike (the thrust terms cancel exactly).
///
/// Parameters: beta_0 and z_0 at the start of the indirect phase. The scaled form (notes) is
///     z_0 = r_0 v_0 zhat_0 / cos^2(beta_0),  zhat_0 = r_0 beta_dot_0 / v_0 - 1,
/// so zhat_0 = -1 holds beta on the local horizontal and zhat_0 = -2 fixes the thrust direction in inertial space.
#include <array>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"
#include "lvtraj/core/units.hpp"

namespace lvtraj::control {

/// \tparam P the scalar of the parameters (double; a dual number for the replayed flight's derivatives,
/// mission/sensitivity.hpp: the law's states then start with the derivatives of beta_0 and z_0)
template <class P>
struct basic_costate_free {
  static constexpr int extra_states = 2;  // [beta, z]
  static constexpr law_traits traits{.start = extra_start::fixed};  ///< beta0, z0
  P beta0 = 0.0;  ///< [rad] pitch at the start of the indirect phase
  P z0 = 0.0;     ///< [m^2/s] Eq. 41's z at the start

  /// From the scaled parameter zhat_0 and the state (r_0, v_0) at the start of the indirect phase.
  [[nodiscard]] static basic_costate_free from_scaled(const P& beta0, const P& zhat0, const P& r0, const P& v0) {
    using std::cos;
    check::in_range("costate_free.beta0", value(beta0), -1.5, 1.5);  // |beta| < 86 deg: cos^2(beta) > 0
    check::finite("costate_free.zhat0", value(zhat0));
    check::positive("costate_free.r0", value(r0));
    check::positive("costate_free.v0", value(v0));
    const P c = cos(beta0);
    return {beta0, P(r0 * v0 * zhat0 / (c * c))};  // notes: z_0 = r_0 v_0 zhat_0 / cos^2 beta_0
  }
  /// The scaled parameter of this law at (r_0, v_0).
  [[nodiscard]] P zhat0(const P& r0, const P& v0) const {
    using std::cos;
    const P c = cos(beta0);
    return z0 * c * c / (r0 * v0);
  }

  void validate() const {
    check::in_range("costate_free.beta0", value(beta0), -1.5, 1.5);
    check::finite("costate_free.z0", value(z0));
  }
  [[nodiscard]] std::array<P, 2> initial_extra() const noexcept { return {beta0, z0}; }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>&, const Scalar* extra) const {
    return {extra[0], Scalar(0)};
  }
  template <class Scalar>
  void derivative(const steering_context<Scalar>& c, const Scalar* extra, Scalar* dextra) const {
    using std::cos;
    using std::tan;
    const Scalar beta = extra[0], z = extra[1];
    const Scalar cb = cos(beta);
    dextra[0] = c.v / c.r + z * cb * cb / (c.r * c.r);      // Eq. 42 (notes)
    dextra[1] = tan(beta) * (4 * c.v * z + 3 * c.mu) / c.r;  // Eq. 43 (notes)
  }
};
using costate_free = basic_costate_free<double>;

static_assert(steering_law<costate_free>);

/// The costate-free law with the scale-free parameters (beta_0, zhat_0), turned into z_0 where the law starts
/// (initial_extra_at: at the start of the flight, or of its segment under control::by_phase) from the radius and
/// horizontal inertial speed there. So it can fly the vacuum phases of a flight from lift-off, chained after an
/// atmospheric law, where costate_free needs (r_0, v_0) in advance.
///
/// Parameter layout: `parameter_count = 2`, x = [beta0_deg, zhat0].
struct costate_free_scaled {
  static constexpr int extra_states = 2;  // [beta, z]
  static constexpr law_traits traits{.start = extra_start::from_state};  ///< from the radius and speed there
  static constexpr std::size_t parameter_count = 2;
  double beta0 = 0.0;  ///< [rad] pitch at the start, |beta_0| < 1.5
  double zhat0 = 0.0;  ///< r_0 beta_dot_0 / v_0 - 1: -1 holds the local horizontal, -2 an inertially fixed direction

  [[nodiscard]] static std::string parameter_name(std::size_t i) {
    check::in_range("costate_free_scaled.parameter index", static_cast<double>(i), 0.0, parameter_count - 1.0);
    return i == 0 ? "beta0_deg" : "zhat0";
  }
  [[nodiscard]] static costate_free_scaled from_parameters(std::span<const double> x) {
    if (x.size() != parameter_count) throw invalid_input("costate_free_scaled.parameters size", static_cast<double>(x.size()), "2");
    const costate_free_scaled l{units::deg_to_rad(x[0]), x[1]};
    l.validate();
    return l;
  }
  [[nodiscard]] std::array<double, parameter_count> parameters() const { return {units::rad_to_deg(beta0), zhat0}; }

  void validate() const {
    check::in_range("costate_free_scaled.beta0", beta0, -1.5, 1.5);
    check::finite("costate_free_scaled.zhat0", zhat0);
  }
  /// The law at the state of c (r_0 = c.r, v_0 = c.v).
  [[nodiscard]] costate_free at(const steering_context<double>& c) const { return costate_free::from_scaled(beta0, zhat0, c.r, c.v); }
  [[nodiscard]] std::array<double, 2> initial_extra_at(const steering_context<double>& c) const { return at(c).initial_extra(); }

  template <class Scalar>
  [[nodiscard]] dynamics::thrust_angles<Scalar> angles(const steering_context<Scalar>& c, const Scalar* extra) const {
    return costate_free{}.angles(c, extra);
  }
  template <class Scalar>
  void derivative(const steering_context<Scalar>& c, const Scalar* extra, Scalar* dextra) const {
    costate_free{}.derivative(c, extra, dextra);  // Eqs. 42-43: the states carry everything
  }
};

static_assert(steering_law<costate_free_scaled> && parameterised<costate_free_scaled>);

}  // namespace lvtraj::control
