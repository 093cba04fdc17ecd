#pragma once
/// \file Injection targets (models mission::target, see mission/concepts/target.hpp): what the state at injection must be.
///
///   circular_orbit          r = R_e + h, radial speed 0, horizontal speed sqrt(mu / r)   (paper, Eqs. 26-31)
///   elliptic_orbit<P>       perigee and apogee altitudes; injected at perigee (3 residuals) or anywhere (energy and
///                           eccentricity: 2)
///   keplerian_orbit         a, e, i, RAAN and argument of perigee (true anomaly free): 5 residuals
///   inclined<T>             any of the above with the inclination too (1 more residual)
///
/// Every residual is built from the radius, the radial and horizontal speeds, the angular-momentum vector h and
/// the eccentricity vector e (Vallado, Fundamentals of Astrodynamics, 4th ed., Eqs. 2-64 and 2-78), never from an
/// angle computed by acos or atan2, so they are smooth and free of wrap at 0/360 deg and at e = 0 or i = 0.
/// Units: metres for radii, metres per second for everything else (angular momentum divided by a radius,
/// eccentricity times a speed), so one scale (1 km, 10 m/s) reads the same for every target.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <Eigen/Geometry>

#include "lvtraj/core/error.hpp"
#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"
#include "lvtraj/mission/concepts/target.hpp"

namespace lvtraj::mission {

/// [m] the lowest perigee altitude a target may have: 100 km (the Karman line). Below it the atmosphere is not
/// negligible (a 30 km "orbit" is injected at 500 kPa of dynamic pressure) and an orbit decays within a revolution.
inline constexpr double minimum_perigee_altitude = 100e3;

/// The injection state's orbit vectors in the true-equator inertial frame (lvtraj's frame turned by Greenwich's
/// sidereal angle at lift-off, theta_g, about the polar axis). Scalar: double, or a dual number (the sensitivities).
template <class Scalar>
struct basic_orbit_vectors {
  using vec3 = dynamics::vec3<Scalar>;
  vec3 position, velocity;
  vec3 h;                        ///< angular momentum r x v [m^2/s] (Vallado Eq. 2-64)
  vec3 e;                        ///< eccentricity vector ((v^2 - mu/r) r - (r.v) v) / mu (Vallado Eq. 2-78)
  Scalar r = 0.0;                ///< [m]
  Scalar radial_speed = 0.0;     ///< [m/s] r.v / r
  Scalar horizontal_speed = 0.0; ///< [m/s] |h| / r
  Scalar energy = 0.0;           ///< [J/kg] v^2/2 - mu/r (vis-viva)

  /// theta_g: a double, or a Scalar (a launch delay's derivative).
  template <class Theta>
  [[nodiscard]] static basic_orbit_vectors of(const dynamics::basic_cartesian_state<Scalar>& c, const Theta& theta_g,
                                              const earth::spherical& planet) {
    const Eigen::Matrix<Scalar, 3, 3> to_true_equator =
        Eigen::AngleAxis<Theta>(theta_g, dynamics::vec3<Theta>::UnitZ()).toRotationMatrix().template cast<Scalar>();
    basic_orbit_vectors o;
    o.position = to_true_equator * c.position;
    o.velocity = to_true_equator * c.velocity;
    const double mu = planet.mu();
    o.r = o.position.norm();
    o.h = o.position.cross(o.velocity);
    o.radial_speed = o.position.dot(o.velocity) / o.r;
    o.horizontal_speed = o.h.norm() / o.r;
    const Scalar v2 = o.velocity.squaredNorm();
    o.e = ((v2 - mu / o.r) * o.position - o.position.dot(o.velocity) * o.velocity) / mu;
    o.energy = v2 / 2 - mu / o.r;
    return o;
  }
};
using orbit_vectors = basic_orbit_vectors<double>;

/// A circular orbit at `altitude` above the planet's radius (paper, Eqs. 26-28 in the 1st formulation's variables
/// and 29-31 in the 2nd's, which are the same three conditions on the inertial state).
struct circular_orbit {
  static constexpr int num_residuals = 3;
  static constexpr bool differentiable = true;  ///< residuals in any scalar
  double altitude = 0.0;  ///< [m]

  void validate(const earth::spherical& = earth::spherical{}) const {
    check::finite("target.altitude", altitude);
    if (!(altitude >= minimum_perigee_altitude))
      throw invalid_input("target.altitude", altitude, ">= 100 km (100e3 m): below it the atmosphere is not negligible");
  }
  [[nodiscard]] double radius(const earth::spherical& e) const { return e.radius() + altitude; }
  /// [radius error (m), radial speed (m/s), horizontal speed - circular speed at the current radius (m/s)]
  template <class Scalar, class Theta>
  [[nodiscard]] std::array<Scalar, 3> residuals(const dynamics::basic_cartesian_state<Scalar>& c, const Theta& theta_g,
                                                const earth::spherical& e) const {
    const auto o = basic_orbit_vectors<Scalar>::of(c, theta_g, e);
    return {o.r - radius(e), o.radial_speed, o.horizontal_speed - e.circular_speed(o.r)};  // Eqs. 26-28
  }
  [[nodiscard]] static std::array<double, 3> scales() noexcept { return {1000.0, 10.0, 10.0}; }  // 1 km, 10 m/s
};

/// Where an elliptic target is injected.
enum class injection_point {
  at_perigee,  ///< r = r_p, radial speed 0, speed from vis-viva: 3 residuals
  free         ///< anywhere on the orbit: energy and eccentricity: 2 residuals
};

/// An elliptic orbit by its perigee and apogee altitudes.
template <injection_point Where = injection_point::free>
struct elliptic_orbit {
  static constexpr int num_residuals = Where == injection_point::at_perigee ? 3 : 2;
  static constexpr bool differentiable = false;  ///< residuals in double only
  double perigee_altitude = 0.0;  ///< [m]
  double apogee_altitude = 0.0;   ///< [m]

  void validate(const earth::spherical& = earth::spherical{}) const {
    check::finite("target.perigee_altitude", perigee_altitude);
    check::finite("target.apogee_altitude", apogee_altitude);
    if (!(perigee_altitude >= minimum_perigee_altitude))
      throw invalid_input("target.perigee_altitude", perigee_altitude,
                          ">= 100 km (100e3 m): below it the atmosphere is not negligible");
    if (!(apogee_altitude >= perigee_altitude))
      throw invalid_input("target.apogee_altitude", apogee_altitude, ">= target.perigee_altitude");
    // |e| has a kink at e = 0: a circular orbit is circular_orbit's.
    if (Where == injection_point::free && !(apogee_altitude - perigee_altitude >= 1e3))
      throw invalid_input("target.apogee_altitude", apogee_altitude,
                          "at least 1 km above the perigee for a free injection point (use circular_orbit)");
  }
  [[nodiscard]] double perigee_radius(const earth::spherical& e) const { return e.radius() + perigee_altitude; }
  [[nodiscard]] double semi_major_axis(const earth::spherical& e) const {
    return e.radius() + (perigee_altitude + apogee_altitude) / 2;
  }
  [[nodiscard]] std::array<double, num_residuals> residuals(const dynamics::cartesian_state& c, double theta_g,
                                                            const earth::spherical& e) const {
    const auto o = orbit_vectors::of(c, theta_g, e);
    const double a = semi_major_axis(e), rp = perigee_radius(e);
    if constexpr (Where == injection_point::at_perigee) {
      // vis-viva v^2 = mu (2/r - 1/a) (Vallado Eq. 1-31) at the current radius, all of it horizontal at perigee
      return {o.r - rp, o.radial_speed, o.horizontal_speed - std::sqrt(e.mu() * (2 / o.r - 1 / a))};
    } else {
      const double ecc = 1 - rp / a;
      const double v_p = std::sqrt(e.mu() * a * (1 - ecc * ecc)) / rp;  // perigee speed |h| / r_p (Vallado Eq. 2-69)
      // Energy -mu / 2a (Eq. 2-80) and the eccentricity |e|, both converted to m/s by v_p. Not |h| (nor e.e): at
      // fixed energy |h| is at its maximum on the circular orbit, e^2 = 1 + 2 E h^2 / mu^2 (from Eqs. 2-69, 2-80), so
      // from a near-circular start (the circular optimum, say) the Jacobian is nearly rank one, the multipliers
      // and the merit's penalty blow up and the solve stalled (measured on VLS-1 to 300 x 800 km, ||P g|| 0.17).
      // |e| keeps a unit slope there; it is smooth wherever e > 0, so at the target's e_t > 0.
      return {(o.energy + e.mu() / (2 * a)) / v_p, (o.e.norm() - ecc) * v_p};
    }
  }
  [[nodiscard]] static std::array<double, num_residuals> scales() noexcept {
    if constexpr (Where == injection_point::at_perigee) return {1000.0, 10.0, 10.0};
    else return {10.0, 10.0};
  }
};

/// A full orbit: semi-major axis, eccentricity, inclination, RAAN (in the true-equator inertial frame: see
/// orbit_vectors) and argument of perigee; the true anomaly at injection is free. Five residuals: the angular
/// momentum vector (3) and the eccentricity vector's components along the target's perifocal P and Q axes (2).
struct keplerian_orbit {
  static constexpr int num_residuals = 5;
  static constexpr bool differentiable = true;  ///< residuals in any scalar
  double semi_major_axis = 0.0;  ///< [m]
  double eccentricity = 0.0;     ///< [-] in [0, 1)
  double inclination = 0.0;      ///< [rad] in [0, pi]
  double raan = 0.0;             ///< [rad]
  double arg_perigee = 0.0;      ///< [rad]

  /// From perigee and apogee altitudes [m] above the planet's radius.
  [[nodiscard]] static keplerian_orbit from_altitudes(double perigee_altitude, double apogee_altitude, double inclination,
                                                      double raan, double arg_perigee,
                                                      const earth::spherical& e = earth::spherical{}) {
    const double rp = e.radius() + perigee_altitude, ra = e.radius() + apogee_altitude;
    return {(rp + ra) / 2, (ra - rp) / (ra + rp), inclination, raan, arg_perigee};
  }
  void validate(const earth::spherical& e = earth::spherical{}) const {
    check::positive("target.semi_major_axis", semi_major_axis);
    check::finite("target.eccentricity", eccentricity);
    if (!(eccentricity >= 0.0 && eccentricity < 1.0))
      throw invalid_input("target.eccentricity", eccentricity, "in [0, 1) (a closed orbit)");
    check::in_range("target.inclination", inclination, 0.0, std::numbers::pi);
    check::finite("target.raan", raan);
    check::finite("target.arg_perigee", arg_perigee);
    const double hp = semi_major_axis * (1 - eccentricity) - e.radius();
    if (!(hp >= minimum_perigee_altitude))
      throw invalid_input("target.perigee_altitude", hp, ">= 100 km (100e3 m): below it the atmosphere is not negligible");
  }
  /// The perifocal frame's P (to perigee), Q and W (orbit normal) axes (Vallado Eq. 2-94's rotation columns).
  [[nodiscard]] std::array<Eigen::Vector3d, 3> perifocal() const {
    const double cO = std::cos(raan), sO = std::sin(raan), cw = std::cos(arg_perigee), sw = std::sin(arg_perigee);
    const double ci = std::cos(inclination), si = std::sin(inclination);
    return {Eigen::Vector3d(cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si),
            Eigen::Vector3d(-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si),
            Eigen::Vector3d(sO * si, -cO * si, ci)};
  }
  template <class Scalar, class Theta>
  [[nodiscard]] std::array<Scalar, 5> residuals(const dynamics::basic_cartesian_state<Scalar>& c, const Theta& theta_g,
                                                const earth::spherical& e) const {
    const auto o = basic_orbit_vectors<Scalar>::of(c, theta_g, e);
    const auto [P, Q, W] = perifocal();
    const double rp = semi_major_axis * (1 - eccentricity);
    const double h_t = std::sqrt(e.mu() * semi_major_axis * (1 - eccentricity * eccentricity));  // Vallado Eq. 2-69
    const double v_p = h_t / rp;
    const dynamics::vec3<Scalar> dh = (o.h - (h_t * W).template cast<Scalar>()) / rp;  // [m/s]
    return {dh[0], dh[1], dh[2], (o.e.dot(P.template cast<Scalar>()) - eccentricity) * v_p,
            o.e.dot(Q.template cast<Scalar>()) * v_p};
  }
  [[nodiscard]] static std::array<double, 5> scales() noexcept { return {10.0, 10.0, 10.0, 10.0, 10.0}; }
};

/// A target T with the orbit's inclination prescribed as well: one more residual, h_z / |h| - cos(i) (the
/// angular-momentum direction's polar component). Near i = 0 or 180 deg it is flat (its derivative ~ sin i):
/// there, a keplerian_orbit (whose h-vector residuals stay regular) poses an equatorial target better.
template <target T>
struct inclined {
  static constexpr int num_residuals = T::num_residuals + 1;
  static constexpr bool differentiable = false;  ///< residuals in double only
  T orbit;
  double inclination = 0.0;  ///< [rad] in [0, pi]

  void validate(const earth::spherical& e = earth::spherical{}) const {
    orbit.validate(e);
    check::in_range("target.inclination", inclination, 0.0, std::numbers::pi);
  }
  [[nodiscard]] std::array<double, num_residuals> residuals(const dynamics::cartesian_state& c, double theta_g,
                                                            const earth::spherical& e) const {
    std::array<double, num_residuals> r{};
    const auto inner = orbit.residuals(c, theta_g, e);
    std::copy(inner.begin(), inner.end(), r.begin());
    const Eigen::Vector3d h = c.position.cross(c.velocity);  // h_z is unchanged by the turn about the pole
    r.back() = h[2] / h.norm() - std::cos(inclination);
    return r;
  }
  /// The inner target's scales, then 1e-3 for the direction cosine (0.06 deg at i = 90 deg).
  [[nodiscard]] std::array<double, num_residuals> scales() const {
    std::array<double, num_residuals> s{};
    const auto inner = orbit.scales();
    std::copy(inner.begin(), inner.end(), s.begin());
    s.back() = 1e-3;
    return s;
  }
};

static_assert(target<circular_orbit>);
static_assert(target<elliptic_orbit<injection_point::free>>);
static_assert(target<elliptic_orbit<injection_point::at_perigee>>);
static_assert(target<keplerian_orbit>);
static_assert(target<inclined<circular_orbit>>);

}  // namespace lvtraj::mission
