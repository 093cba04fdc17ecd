#pragma once
/// \file Formulation (b), the paper's second: planet-fixed, rotating Earth (Tewari 2007). State
/// [r, xi, phi, V, gamma, zeta, m]: radius, longitude, latitude, speed relative to the rotating Earth, flight-path
/// angle and heading zeta measured from east towards north (zeta = pi/2 - A). Eqs. 15-21 corrected per the notes.
///
/// Singularities: V = 0 (lift-off), gamma = +-90 deg (vertical flight; the heading is undefined), and phi = +-90 deg.
/// The simulator therefore starts this formulation in the Cartesian chart and switches to it once the horizontal
/// relative speed exceeds `options::planet_fixed_min_horizontal_speed` (50 m/s): see `regular()`. The switch is an
/// exact change of coordinates, not an approximation, so no heading needs to be "held" and the result does not
/// depend on the threshold (tested).
///
/// Natural frame: local (up, east, north). The relative velocity is V (sin g, cos g cos z, cos g sin z) and the
/// inertial velocity adds omega_E r cos(phi) towards east.
#include <algorithm>
#include <cmath>
#include <numbers>

#include "lvtraj/core/scalar.hpp"
#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::dynamics {

struct planet_fixed {
  static constexpr int size = 7;
  static constexpr const char* name = "2nd formulation (planet-fixed, rotating)";
  static constexpr bool startup_chart = true;  ///< singular at V = 0 and in vertical flight: regular(), singular()
  enum index : int { r = 0, longitude, latitude, speed, flight_path, heading, mass };

  template <class Scalar, class V>
  [[nodiscard]] static kinematics<Scalar> kinematics_of(const V& s, const Scalar& /*t*/, const earth::spherical& e) {
    using std::cos;
    using std::sin;
    using std::sqrt;
    kinematics<Scalar> k;
    const Scalar cg = cos(s[flight_path]), sg = sin(s[flight_path]);
    const Scalar cz = cos(s[heading]), sz = sin(s[heading]);
    const Scalar cp = cos(s[latitude]), sp = sin(s[latitude]);
    k.trig = {cg, sg, cz, sz, cp, sp};
    k.r = s[r];
    k.up = vec3<Scalar>(1, 0, 0);
    k.v_relative = vec3<Scalar>(s[speed] * sg, s[speed] * cg * cz, s[speed] * cg * sz);  // Eq. 10 in (up, E, N)
    k.v_inertial = k.v_relative;
    k.v_inertial[1] += e.rotation_rate() * s[r] * cp;  // + omega_E x r, towards east
    k.u = k.v_inertial[0];
    k.v = sqrt(k.v_inertial[1] * k.v_inertial[1] + k.v_inertial[2] * k.v_inertial[2]);
    k.e_theta = vec3<Scalar>(0, k.v_inertial[1] / k.v, k.v_inertial[2] / k.v);
    k.e_h = vec3<Scalar>(0, -k.e_theta[2], k.e_theta[1]);  // up x e_theta
    return k;
  }

  /// Notes' verified set in heading form (sin A -> cos zeta, cos A -> sin zeta, zeta_dot = -A_dot).
  template <class Scalar, class V, class DV>
  static void derivative(const V& s, const kinematics<Scalar>& k, const vec3<Scalar>& f, const Scalar& mdot,
                         const earth::spherical& e, DV& ds) {
    const Scalar rr = s[r], VV = s[speed];
    const auto& [cg, sg, cz, sz, cp, sp] = k.trig;  // from kinematics_of
    const Scalar g = e.mu() / (rr * rr);
    const double W = e.rotation_rate();
    // specific force in wind axes: along V, normal to V in the vertical plane, to the left of the track
    const Scalar a_v = f[0] * sg + f[1] * cg * cz + f[2] * cg * sz;
    const Scalar a_gamma = f[0] * cg - f[1] * sg * cz - f[2] * sg * sz;
    const Scalar a_left = -f[1] * sz + f[2] * cz;
    ds[r] = VV * sg;                                  // Eq. 15
    ds[longitude] = VV * cg * cz / (rr * cp);         // Eq. 16 (corrected: cos zeta)
    ds[latitude] = VV * cg * sz / rr;                 // Eq. 17 (corrected: sin zeta)
    ds[speed] = a_v - g * sg + W * W * rr * cp * (sg * cp - cg * sp * sz);  // Eq. 20
    ds[flight_path] = a_gamma / VV + (VV / rr - g / VV) * cg + 2 * W * cp * cz +
                      W * W * (rr / VV) * cp * (cg * cp + sg * sp * sz);   // Eq. 19
    ds[heading] = a_left / (VV * cg) - (VV / rr) * cg * cz * (sp / cp) + 2 * W * ((sg / cg) * cp * sz - sp) -
                  W * W * rr * sp * cp * cz / (VV * cg);                  // Eq. 21 (tan as sin / cos)
    ds[mass] = -mdot;
  }

  /// Eqs. 22-23 with the Earth's rotation angle omega_E t: inertial longitude = xi + omega_E t.
  /// Geocentric distance [m] (the ground-impact test after every step).
  template <class V>
  [[nodiscard]] static auto radius(const V& s) {
    return s[r];
  }
  /// Radial speed V sin gamma [m/s] (Eq. 15; the ground-impact test).
  template <class V>
  [[nodiscard]] static auto radial_speed(const V& s) {
    using std::sin;
    return s[speed] * sin(s[flight_path]);
  }

  /// The local frame (up, east, north) as the columns of a matrix in inertial coordinates, at the inertial
  /// longitude xi + omega_E t (Eqs. 22-23).
  template <class Scalar, class V>
  [[nodiscard]] static Eigen::Matrix<Scalar, 3, 3> local_frame(const V& s, const Scalar& t, const earth::spherical& e) {
    using std::cos;
    using std::sin;
    const Scalar lam = s[longitude] + e.rotation_rate() * t;
    const Scalar cl = cos(lam), sl = sin(lam), cp = cos(s[latitude]), sp = sin(s[latitude]);
    Eigen::Matrix<Scalar, 3, 3> F;
    F.col(0) << cp * cl, cp * sl, sp;         // up
    F.col(1) << -sl, cl, Scalar(0);           // east
    F.col(2) << -sp * cl, -sp * sl, cp;       // north
    return F;
  }

  template <class V, class T>
  [[nodiscard]] static basic_cartesian_state<scalar_of<V>> to_cartesian(const V& s, const T& t, const earth::spherical& e) {
    using S = scalar_of<V>;
    using std::cos;
    using std::sin;
    const Eigen::Matrix<S, 3, 3> F = local_frame<S>(s, S(t), e);
    const S cg = cos(s[flight_path]), sg = sin(s[flight_path]);
    const S cz = cos(s[heading]), sz = sin(s[heading]);
    const vec3<S> R = s[r] * F.col(0);
    const vec3<S> v_rel = s[speed] * (sg * F.col(0) + cg * cz * F.col(1) + cg * sz * F.col(2));
    const vec3<S> w_cross_r(-e.rotation_rate() * R[1], e.rotation_rate() * R[0], S(0.0));
    return {R, v_rel + w_cross_r, s[mass]};
  }
  template <class S, class T, class V>
  static void from_cartesian(const basic_cartesian_state<S>& c, const T& t, const earth::spherical& e, V& s) {
    using std::asin;
    using std::atan2;
    using std::cos;
    using std::remainder;
    using std::sin;
    const auto clamped = [](const S& x) { return value(x) > 1.0 ? S(1.0) : (value(x) < -1.0 ? S(-1.0) : x); };
    const vec3<S>& R = c.position;
    const S rr = R.norm();
    const S lam = atan2(R[1], R[0]);
    const S phi = asin(clamped(R[2] / rr));  // |z / r| can exceed 1 by roundoff: NaN
    const S cl = cos(lam), sl = sin(lam), cp = cos(phi), sp = sin(phi);
    const vec3<S> U(cp * cl, cp * sl, sp), E(-sl, cl, S(0.0)), N(-sp * cl, -sp * sl, cp);
    const vec3<S> v_rel = c.velocity - vec3<S>(-e.rotation_rate() * R[1], e.rotation_rate() * R[0], S(0.0));
    const S up = v_rel.dot(U), east = v_rel.dot(E), north = v_rel.dot(N);
    const S VV = v_rel.norm();
    s[r] = rr;
    s[longitude] = remainder(lam - e.rotation_rate() * t, 2 * std::numbers::pi);
    s[latitude] = phi;
    s[speed] = VV;
    s[flight_path] = value(VV) > 0.0 ? asin(clamped(up / VV)) : S(std::numbers::pi / 2);  // as phi
    s[heading] = atan2(north, east);
    s[mass] = c.mass;
  }

  /// True where the planet-fixed coordinates are regular enough to integrate: horizontal relative speed above
  /// `min_horizontal_speed` (the heading is then defined and 1/(V cos gamma) bounded).
  [[nodiscard]] static bool regular(const cartesian_state& c, const earth::spherical& e, double min_horizontal_speed) {
    const Eigen::Vector3d& R = c.position;
    const Eigen::Vector3d v_rel = c.velocity - Eigen::Vector3d(-e.rotation_rate() * R[1], e.rotation_rate() * R[0], 0.0);
    const Eigen::Vector3d up = R.normalized();
    return (v_rel - v_rel.dot(up) * up).norm() >= min_horizontal_speed;
  }
  /// True where a state met in flight is too close to the singularity to integrate on: horizontal relative speed
  /// V cos gamma below `min_horizontal_speed` (the simulator passes half the take-over threshold).
  template <class V>
  [[nodiscard]] static bool singular(const V& s, double min_horizontal_speed) {
    return !(s[speed] * std::abs(std::cos(s[flight_path])) >= min_horizontal_speed);
  }
};

static_assert(formulation<planet_fixed>);

}  // namespace lvtraj::dynamics
