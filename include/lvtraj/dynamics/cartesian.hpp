#pragma once
/// \file Formulation (c): inertial Cartesian position, velocity and mass. The reference against which the
/// paper's two formulations are checked; regular everywhere except at r = 0.
#include <cmath>

#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::dynamics {

struct cartesian {
  static constexpr int size = 7;
  static constexpr const char* name = "inertial Cartesian";
  static constexpr bool startup_chart = false;  ///< regular wherever a flight goes (everywhere but r = 0)
  enum index : int { x = 0, y, z, vx, vy, vz, mass };

  template <class Scalar, class V>
  [[nodiscard]] static kinematics<Scalar> kinematics_of(const V& s, const Scalar& /*t*/, const earth::spherical& e) {
    using std::sqrt;
    kinematics<Scalar> k;
    const vec3<Scalar> R(s[x], s[y], s[z]);
    k.v_inertial = vec3<Scalar>(s[vx], s[vy], s[vz]);
    // The horizontal part of v from r^2 (v - (r . v) r / r^2), not from up = r / |r|: its square root and division
    // then run beside r's instead of after them (the chain sqrt -> divide -> sqrt -> divide was a third of a
    // right-hand side's time: perf, docs/performance.md).
    const Scalar r2 = R.squaredNorm();
    const Scalar rv = k.v_inertial.dot(R);
    k.r = sqrt(r2);
    k.up = R / k.r;
    const Scalar w = e.rotation_rate();
    k.v_relative = k.v_inertial - vec3<Scalar>(-w * R[1], w * R[0], Scalar(0));  // v - omega_E z x r
    k.u = rv / k.r;
    const vec3<Scalar> horizontal = k.v_inertial - Scalar(rv / r2) * R;
    k.v = horizontal.norm();
    k.e_theta = horizontal / k.v;
    k.e_h = k.up.cross(k.e_theta);
    return k;
  }

  /// r_dot = v, v_dot = -mu r / r^3 + f (Newton, point-mass gravity), m_dot = -mdot.
  template <class Scalar, class V, class DV>
  static void derivative(const V& s, const kinematics<Scalar>& k, const vec3<Scalar>& f, const Scalar& mdot,
                         const earth::spherical& e, DV& ds) {
    const Scalar g_over_r = e.mu() / (k.r * k.r * k.r);
    ds[x] = s[vx];
    ds[y] = s[vy];
    ds[z] = s[vz];
    ds[vx] = -g_over_r * s[x] + f[0];
    ds[vy] = -g_over_r * s[y] + f[1];
    ds[vz] = -g_over_r * s[z] + f[2];
    ds[mass] = -mdot;
  }

  /// Geocentric distance [m] (the ground-impact test after every step).
  template <class V>
  [[nodiscard]] static auto radius(const V& s) {
    using std::sqrt;
    return sqrt(s[x] * s[x] + s[y] * s[y] + s[z] * s[z]);
  }
  /// Radial speed r . v / |r| [m/s] (the ground-impact test: an impact is a descent through the surface).
  template <class V>
  [[nodiscard]] static auto radial_speed(const V& s) {
    return (s[x] * s[vx] + s[y] * s[vy] + s[z] * s[vz]) / radius(s);
  }

  /// The local frame of kinematics_of is the inertial frame itself.
  template <class Scalar, class V>
  [[nodiscard]] static Eigen::Matrix<Scalar, 3, 3> local_frame(const V&, const Scalar&, const earth::spherical&) {
    return Eigen::Matrix<Scalar, 3, 3>::Identity();
  }

  template <class V, class T>
  [[nodiscard]] static basic_cartesian_state<scalar_of<V>> to_cartesian(const V& s, const T& /*t*/, const earth::spherical&) {
    return {{s[x], s[y], s[z]}, {s[vx], s[vy], s[vz]}, s[mass]};
  }
  template <class S, class T, class V>
  static void from_cartesian(const basic_cartesian_state<S>& c, const T& /*t*/, const earth::spherical&, V& s) {
    s[x] = c.position[0];
    s[y] = c.position[1];
    s[z] = c.position[2];
    s[vx] = c.velocity[0];
    s[vy] = c.velocity[1];
    s[vz] = c.velocity[2];
    s[mass] = c.mass;
  }
};

static_assert(formulation<cartesian>);

}  // namespace lvtraj::dynamics
