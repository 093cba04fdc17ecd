#pragma once
/// \file Formulation (a), the paper's first: inertial spherical coordinates with a moving orbit plane
/// (Schlingloff 2005). State [r, u, v, Omega, i, omega, m]: u radial and v horizontal inertial speed, Omega the
/// right ascension of the ascending node, i the inclination, omega the argument of latitude (notes: not of
/// periapsis). Singular at v = 0 and at i = 0 or pi (an equatorial orbit plane has no node): a launch from the
/// equator (i = 0 at lift-off) is flown in the Cartesian start-up chart until `regular()` holds (simulate/fly.hpp).
///
/// Its natural frame is (up, e_theta, e_h): radial, in-plane horizontal along v, orbit normal. In it the Earth's
/// rotation axis is z = (sin i sin omega, sin i cos omega, cos i), so the air-relative velocity is
/// v_I - omega_E z x r = (u, v - omega_E r cos i, omega_E r sin i cos omega).
#include <cmath>

#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::dynamics {

struct inertial_orbit_plane {
  static constexpr int size = 7;
  static constexpr const char* name = "1st formulation (inertial, orbit plane)";
  static constexpr bool startup_chart = true;  ///< singular at v = 0 and in an equatorial plane: regular(), singular()
  enum index : int { r = 0, u, v, raan, inclination, arg_latitude, mass };

  /// Smallest sin i integrated in these coordinates. Eqs. 6 and 8 divide by sin i: an out-of-plane force turns
  /// the node at f_z sin(omega) / (v sin i), and Omega and omega separately are ill-conditioned (their roundoff
  /// grows like eps / sin i; only Omega + omega is defined at i = 0). Below 1e-3 (i < 0.057 deg, a plane
  /// within 6.4 km of the equator at one Earth radius) the flight stays in the exact Cartesian chart; above
  /// it the amplification is at most 1e3. The result does not depend on the value (tested at sites either side).
  static constexpr double min_sin_inclination = 1e-3;

  template <class Scalar, class V>
  [[nodiscard]] static kinematics<Scalar> kinematics_of(const V& s, const Scalar& /*t*/, const earth::spherical& e) {
    using std::cos;
    using std::sin;
    kinematics<Scalar> k;
    k.r = s[r];
    k.u = s[u];
    k.v = s[v];
    k.up = vec3<Scalar>(1, 0, 0);
    k.e_theta = vec3<Scalar>(0, 1, 0);
    k.e_h = vec3<Scalar>(0, 0, 1);
    k.v_inertial = vec3<Scalar>(s[u], s[v], 0);
    const Scalar ci = cos(s[inclination]), si = sin(s[inclination]);
    const Scalar cw = cos(s[arg_latitude]), sw = sin(s[arg_latitude]);
    k.trig = {ci, si, cw, sw, Scalar(0), Scalar(0)};
    const Scalar wr = e.rotation_rate() * s[r];
    k.v_relative = vec3<Scalar>(s[u], s[v] - wr * ci, wr * si * cw);
    return k;
  }

  /// Eqs. 3-9 of the paper, corrected per the notes (Eq. 5: -u v / r; Eq. 9: divided by m through f).
  template <class Scalar, class V, class DV>
  static void derivative(const V& s, const kinematics<Scalar>& k, const vec3<Scalar>& f, const Scalar& mdot,
                         const earth::spherical& e, DV& ds) {
    const Scalar rr = s[r], uu = s[u], vv = s[v];
    const Scalar omega_x = f[2] / vv;                      // Eq. 9 (corrected): (F sin(delta) + D_z + L_z) / (m v)
    const Scalar ci = k.trig[0], si = k.trig[1], cw = k.trig[2], sw = k.trig[3];  // from kinematics_of
    ds[r] = uu;                                            // Eq. 3
    ds[u] = vv * vv / rr - e.mu() / (rr * rr) + f[0];      // Eq. 4
    ds[v] = -uu * vv / rr + f[1];                          // Eq. 5 (corrected)
    ds[raan] = omega_x * sw / si;                          // Eq. 6
    ds[inclination] = omega_x * cw;                        // Eq. 7
    ds[arg_latitude] = vv / rr - omega_x * sw * ci / si;   // Eq. 8 (cot i = cos i / sin i)
    ds[mass] = -mdot;
  }

  /// Geocentric distance [m] (the ground-impact test after every step).
  template <class V>
  [[nodiscard]] static auto radius(const V& s) {
    return s[r];
  }
  /// Radial speed u [m/s] (Eq. 3; the ground-impact test).
  template <class V>
  [[nodiscard]] static auto radial_speed(const V& s) {
    return s[u];
  }

  /// True where these coordinates are regular enough to integrate: inertial horizontal speed v = |r x v| / r at
  /// least `min_horizontal_speed` and sin i at least `min_sin_inclination` (the orbit plane has a node).
  [[nodiscard]] static bool regular(const cartesian_state& c, const earth::spherical&, double min_horizontal_speed) {
    const Eigen::Vector3d h = c.position.cross(c.velocity);
    const double hn = h.norm();
    return hn >= min_horizontal_speed * c.position.norm() && std::hypot(h[0], h[1]) >= min_sin_inclination * hn;
  }
  /// True where a state met in flight is too close to the singularity to integrate on: v below
  /// `min_horizontal_speed` (the simulator passes half the take-over threshold) or sin i below half
  /// min_sin_inclination.
  template <class V>
  [[nodiscard]] static bool singular(const V& s, double min_horizontal_speed) {
    return !(s[v] >= min_horizontal_speed && std::abs(std::sin(s[inclination])) >= 0.5 * min_sin_inclination);
  }

  /// The local frame (up, e_theta, e_h) as the columns of a matrix in inertial coordinates (Eqs. 22-23): from the
  /// node (RAAN), the inclination and the argument of latitude.
  template <class Scalar, class V>
  [[nodiscard]] static Eigen::Matrix<Scalar, 3, 3> local_frame(const V& s, const Scalar& /*t*/, const earth::spherical&) {
    using std::cos;
    using std::sin;
    const Scalar cO = cos(s[raan]), sO = sin(s[raan]);
    const Scalar ci = cos(s[inclination]), si = sin(s[inclination]);
    const Scalar cw = cos(s[arg_latitude]), sw = sin(s[arg_latitude]);
    Eigen::Matrix<Scalar, 3, 3> F;
    F.col(0) << cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si;     // radial unit vector
    F.col(1) << -cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si;   // in-plane horizontal
    F.col(2) << sO * si, -cO * si, ci;                                       // orbit normal
    return F;
  }

  template <class V, class T>
  [[nodiscard]] static basic_cartesian_state<scalar_of<V>> to_cartesian(const V& s, const T& t, const earth::spherical& e) {
    using S = scalar_of<V>;
    const Eigen::Matrix<S, 3, 3> F = local_frame<S>(s, S(t), e);
    return {s[r] * F.col(0), s[u] * F.col(0) + s[v] * F.col(1), s[mass]};
  }
  template <class S, class T, class V>
  static void from_cartesian(const basic_cartesian_state<S>& c, const T& /*t*/, const earth::spherical&, V& s) {
    using std::atan2;
    using std::cos;
    using std::hypot;
    using std::sin;
    const vec3<S>& R = c.position;
    const vec3<S>& W = c.velocity;
    const vec3<S> h = R.cross(W);
    const S rr = R.norm(), hn = h.norm();
    s[r] = rr;
    s[u] = R.dot(W) / rr;
    s[v] = hn / rr;
    s[inclination] = atan2(hypot(h[0], h[1]), h[2]);  // acos(h_z / |h|) loses i below ~1e-8 rad
    s[raan] = atan2(h[0], -h[1]);
    const vec3<S> node(cos(s[raan]), sin(s[raan]), S(0.0));
    const vec3<S> up = R / rr;
    // argument of latitude: angle from the node to r in the orbit plane, sin part along (h/|h|) x node
    s[arg_latitude] = atan2(up.dot(vec3<S>(h / hn).cross(node)), up.dot(node));
    s[mass] = c.mass;
  }
};

static_assert(formulation<inertial_orbit_plane>);

}  // namespace lvtraj::dynamics
