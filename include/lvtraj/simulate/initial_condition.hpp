#pragma once
/// \file Where and when a flight starts when not on the pad: the start a flight resumes from (simulate::fly's
/// last argument, a mission's start policy's result, a steering part's law's argument).
#include <cstddef>

#include "lvtraj/dynamics/kinematics.hpp"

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

}  // namespace lvtraj::simulate
