#pragma once
/// \file What a flight returns: a status, the state at every event, the final state, and optionally dense samples.
#include <array>
#include <cstddef>
#include <span>
#include <vector>
#include <Eigen/Core>

#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/vehicle/elements.hpp"

namespace lvtraj::simulate {

enum class status {
  ok,                   ///< flown to the end of the last element
  ground_impact,        ///< altitude fell below 0: the vehicle hit the ground (final state = first state below 0)
  step_limit,           ///< options.max_steps exceeded
  integration_failure,  ///< the state became non-finite or the step size collapsed
  sample_limit,         ///< options.max_samples dense samples recorded (final state = where the limit was hit)
};

[[nodiscard]] constexpr const char* to_string(status s) noexcept {
  switch (s) {
    case status::ok: return "ok";
    case status::ground_impact: return "ground impact";
    case status::step_limit: return "step limit";
    case status::integration_failure: return "integration failure";
    case status::sample_limit: return "sample limit";
  }
  return "?";
}

/// The state at an event. The formulation state is the one the event was reached in, expressed in the
/// formulation's coordinates; `inertial` is the same state in inertial Cartesian coordinates.
template <int N>
struct event_record {
  double t = 0.0;
  vehicle::event_kind kind = vehicle::event_kind::liftoff;
  int element = -1;           ///< index in the vehicle's element list (-1: lift-off, fairing or terminal)
  int member = 0;             ///< stage within the element
  double mass_before = 0.0;   ///< [kg] just before the event's jettison
  double mass_after = 0.0;    ///< [kg] just after it
  Eigen::Matrix<double, N, 1> state = Eigen::Matrix<double, N, 1>::Zero();
  dynamics::cartesian_state inertial{};
};

/// One dense sample (options.sample_interval > 0): everything the paper's figures show.
struct sample {
  double t;                  ///< [s]
  double altitude;           ///< [m]
  double relative_speed;     ///< [m/s] w.r.t. the rotating Earth
  double inertial_speed;     ///< [m/s]
  double flight_path_angle;  ///< [rad] of the relative velocity
  double inertial_flight_path_angle;  ///< [rad] of the inertial velocity
  double dynamic_pressure;   ///< [Pa]
  double mach;               ///< [-]
  double mass;               ///< [kg]
  double axial_acceleration; ///< [m/s^2] specific force along the thrust axis (what an accelerometer reads)
  double semi_major_axis;    ///< [m]
  double eccentricity;       ///< [-]
  double inclination;        ///< [rad]
  double perigee_altitude;   ///< [m]
  double apogee_altitude;    ///< [m]
  bool burning;              ///< an engine burns in the phase this sample belongs to
  int phase;                 ///< running sub-phase index
};

template <int N, std::size_t MaxEvents>
struct flight_result {
  simulate::status status = status::ok;
  std::array<event_record<N>, MaxEvents> event_storage{};
  std::size_t event_count = 0;
  double final_time = 0.0;
  Eigen::Matrix<double, N, 1> final_state = Eigen::Matrix<double, N, 1>::Zero();
  dynamics::cartesian_state final_inertial{};
  std::vector<sample> samples;  ///< empty unless options.sample_interval > 0; at most options.max_samples
  std::size_t steps = 0;        ///< accepted steps
  std::size_t rejected_steps = 0;
  std::size_t rhs_evaluations = 0;

  [[nodiscard]] std::span<const event_record<N>> events() const noexcept { return {event_storage.data(), event_count}; }
  [[nodiscard]] bool ok() const noexcept { return status == status::ok; }
};

}  // namespace lvtraj::simulate
