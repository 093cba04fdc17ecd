#pragma once
/// \file Classical orbital elements from an inertial position and velocity (Vallado, Fundamentals of
/// Astrodynamics and Applications, 4th ed., Algorithm 9 "RV2COE").
#include <cmath>
#include <algorithm>
#include <limits>
#include <numbers>

#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::dynamics {

struct orbital_elements {
  double semi_major_axis;    ///< a [m] (negative for a hyperbola)
  double eccentricity;       ///< e
  double inclination;        ///< i [rad]
  double raan;               ///< right ascension of the ascending node [rad]
  double arg_perigee;        ///< argument of perigee [rad] (0 for a circular orbit)
  double true_anomaly;       ///< [rad] (argument of latitude for a circular orbit)
  double perigee_altitude;   ///< a (1 - e) - R_e [m]
  double apogee_altitude;    ///< a (1 + e) - R_e [m] (infinite when e >= 1)
};

[[nodiscard]] inline orbital_elements elements_of(const cartesian_state& c, const earth::spherical& e) {
  constexpr double two_pi = 2 * std::numbers::pi;
  const Eigen::Vector3d& R = c.position;
  const Eigen::Vector3d& V = c.velocity;
  const double mu = e.mu();
  const double r = R.norm(), v2 = V.squaredNorm();
  const Eigen::Vector3d h = R.cross(V);
  const double hn = h.norm();
  const Eigen::Vector3d n(-h[1], h[0], 0.0);  // node vector z x h
  const double nn = n.norm();
  const Eigen::Vector3d ev = ((v2 - mu / r) * R - R.dot(V) * V) / mu;  // eccentricity vector
  const double ecc = ev.norm();
  const double energy = v2 / 2 - mu / r;                                // vis-viva
  orbital_elements o{};
  o.semi_major_axis = -mu / (2 * energy);
  o.eccentricity = ecc;
  o.inclination = std::acos(std::clamp(h[2] / hn, -1.0, 1.0));
  o.raan = nn > 0 ? std::atan2(n[1], n[0]) : 0.0;
  if (o.raan < 0) o.raan += two_pi;
  constexpr double circular = 1e-11;  // below this e the perigee is undefined; report the argument of latitude
  const Eigen::Vector3d nhat = nn > 0 ? Eigen::Vector3d(n / nn) : Eigen::Vector3d(1, 0, 0);
  const Eigen::Vector3d hhat = h / hn;
  auto angle_in_plane = [&](const Eigen::Vector3d& from, const Eigen::Vector3d& to) {
    double a = std::atan2(hhat.dot(from.cross(to)), from.dot(to));
    return a < 0 ? a + two_pi : a;
  };
  if (ecc > circular) {
    o.arg_perigee = angle_in_plane(nhat, ev);
    o.true_anomaly = angle_in_plane(ev, R);
  } else {
    o.arg_perigee = 0.0;
    o.true_anomaly = angle_in_plane(nhat, R);
  }
  const double rp = o.semi_major_axis * (1 - ecc);
  o.perigee_altitude = (ecc < 1 ? rp : hn * hn / (mu * (1 + ecc))) - e.radius();
  o.apogee_altitude = ecc < 1 ? o.semi_major_axis * (1 + ecc) - e.radius() : std::numeric_limits<double>::infinity();
  return o;
}

/// Inertial position and velocity on an orbit (Vallado Algorithm 10 "COE2RV"): from a, e, i, RAAN, argument of
/// perigee and true anomaly (the perigee and apogee altitudes are ignored); e < 1. Mass 0.
[[nodiscard]] inline cartesian_state state_of(const orbital_elements& o, const earth::spherical& e) {
  const double p = o.semi_major_axis * (1 - o.eccentricity * o.eccentricity);  // semi-latus rectum
  const double cn = std::cos(o.true_anomaly), sn = std::sin(o.true_anomaly);
  const double r = p / (1 + o.eccentricity * cn);
  const double k = std::sqrt(e.mu() / p);
  const double cO = std::cos(o.raan), sO = std::sin(o.raan), cw = std::cos(o.arg_perigee), sw = std::sin(o.arg_perigee);
  const double ci = std::cos(o.inclination), si = std::sin(o.inclination);
  const Eigen::Vector3d P(cO * cw - sO * sw * ci, sO * cw + cO * sw * ci, sw * si);    // perifocal axes (Eq. 2-94)
  const Eigen::Vector3d Q(-cO * sw - sO * cw * ci, -sO * sw + cO * cw * ci, cw * si);
  return {r * (cn * P + sn * Q), k * (-sn * P + (o.eccentricity + cn) * Q), 0.0};
}

}  // namespace lvtraj::dynamics
