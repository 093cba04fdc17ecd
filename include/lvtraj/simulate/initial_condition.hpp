#pragma once
/// \file Where and when a flight starts: on the pad (on_pad), or resumed at a sub-phase (initial_condition).
#include <cmath>
#include <cstddef>
#include <Eigen/Core>

#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/earth/site.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::simulate {

/// Where and when a flight starts, if not on the pad at t = 0 with zero speed relative to the Earth.
/// With `first_phase = 0` the flight starts at the first sub-phase with the vehicle's lift-off mass (state.mass
/// is ignored). With `first_phase = k > 0` it resumes a flight at the start of the vehicle's k-th sub-phase
/// (counted over all elements from 0) with the state's mass, e.g. from an event of an earlier flight: the
/// hybrid method flies the atmospheric part once and the vacuum part many times from there.
/// \tparam Scalar double; a dual number where the start carries derivatives (simulate/sensitivity.hpp)
template <class Scalar>
struct basic_initial_condition {
  Scalar time = 0.0;                               ///< [s] since lift-off (the steering law's clock)
  dynamics::basic_cartesian_state<Scalar> state{};  ///< inertial position and velocity, and the mass when resuming
  std::size_t first_phase = 0;                     ///< sub-phase to start at
};
using initial_condition = basic_initial_condition<double>;

/// Inertial state of a vehicle standing on the pad at t = 0: position on the sphere, velocity omega_E x r.
[[nodiscard]] inline dynamics::cartesian_state on_pad(const earth::spherical& planet, const earth::site& s, double mass) {
  const double r = planet.radius() + s.altitude;
  const Eigen::Vector3d R(r * std::cos(s.latitude) * std::cos(s.longitude), r * std::cos(s.latitude) * std::sin(s.longitude),
                          r * std::sin(s.latitude));
  return {R, Eigen::Vector3d(-planet.rotation_rate() * R[1], planet.rotation_rate() * R[0], 0.0), mass};
}

}  // namespace lvtraj::simulate
