#pragma once
/// \file What a flight returns: a status, the state at every event, the final state, and optionally dense samples
/// and the peaks of the path quantities.
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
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

/// The path quantities a flight can report the peak of.
enum class path_quantity {
  dynamic_pressure,    ///< [Pa] q = 0.5 rho V_rel^2
  axial_acceleration,  ///< [m/s^2] specific force along the thrust axis (what an accelerometer on it reads)
  q_alpha,             ///< [Pa rad] q times the angle of attack between thrust axis and relative velocity
  heat_flux,           ///< [W/m^2] free-molecular heat flux q V_rel
};
inline constexpr std::size_t path_quantity_count = 4;

[[nodiscard]] constexpr const char* to_string(path_quantity q) noexcept {
  switch (q) {
    case path_quantity::dynamic_pressure: return "dynamic pressure";
    case path_quantity::axial_acceleration: return "axial acceleration";
    case path_quantity::q_alpha: return "q alpha";
    case path_quantity::heat_flux: return "heat flux";
  }
  return "?";
}

/// The path quantities at one instant, from the force model.
struct path_point {
  double altitude;            ///< [m]
  double relative_speed;      ///< [m/s] V_rel, w.r.t. the rotating atmosphere
  double dynamic_pressure;    ///< [Pa] q = 0.5 rho V_rel^2
  double mach;                ///< [-]
  double axial_acceleration;  ///< [m/s^2] specific force (thrust, drag, lift) projected on the thrust axis
  double angle_of_attack;     ///< [rad] alpha between thrust axis and relative velocity (0 when V_rel = 0)

  [[nodiscard]] double heat_flux() const noexcept { return dynamic_pressure * relative_speed; }  // q V_rel
  [[nodiscard]] double operator[](path_quantity q) const noexcept {
    switch (q) {
      case path_quantity::dynamic_pressure: return dynamic_pressure;
      case path_quantity::axial_acceleration: return axial_acceleration;
      case path_quantity::q_alpha: return dynamic_pressure * angle_of_attack;
      case path_quantity::heat_flux: return heat_flux();
    }
    return 0.0;
  }
};

/// The largest value of one path quantity over a flight, with when and where it occurred.
struct peak {
  double value = -std::numeric_limits<double>::infinity();  ///< in the quantity's SI unit (-inf: nothing measured)
  double t = 0.0;         ///< [s] since lift-off
  double altitude = 0.0;  ///< [m]
};

/// The peaks of every path quantity over a flight (flight_result::peaks, with options.track_path_peaks).
/// A path constraint "quantity <= limit" is the inequality `peaks[quantity].value - limit <= 0`.
struct path_peaks {
  peak dynamic_pressure{};    ///< [Pa]
  peak axial_acceleration{};  ///< [m/s^2]
  peak q_alpha{};             ///< [Pa rad]
  peak heat_flux{};           ///< [W/m^2]

  [[nodiscard]] const peak& operator[](path_quantity q) const noexcept { return at(*this, q); }
  [[nodiscard]] peak& operator[](path_quantity q) noexcept { return at(*this, q); }
  /// Raises each peak that `p`, measured at `t`, exceeds.
  void update(double t, const path_point& p) noexcept {
    for (std::size_t i = 0; i < path_quantity_count; ++i) {
      const auto q = static_cast<path_quantity>(i);
      if (p[q] > (*this)[q].value) (*this)[q] = {p[q], t, p.altitude};
    }
  }

 private:
  template <class Self>
  [[nodiscard]] static auto at(Self& self, path_quantity q) noexcept -> decltype((self.dynamic_pressure)) {
    switch (q) {
      case path_quantity::dynamic_pressure: return self.dynamic_pressure;
      case path_quantity::axial_acceleration: return self.axial_acceleration;
      case path_quantity::q_alpha: return self.q_alpha;
      case path_quantity::heat_flux: return self.heat_flux;
    }
    return self.dynamic_pressure;
  }
};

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
  /// The peaks of the path quantities over the flight (simulate/path.hpp): present only with
  /// options.track_path_peaks, complete when the flight is ok(). A resumed flight's peaks cover its own part only.
  std::optional<path_peaks> peaks;
  std::size_t steps = 0;        ///< accepted steps
  std::size_t rejected_steps = 0;
  std::size_t rhs_evaluations = 0;

  [[nodiscard]] std::span<const event_record<N>> events() const noexcept { return {event_storage.data(), event_count}; }
  [[nodiscard]] bool ok() const noexcept { return status == status::ok; }
};

}  // namespace lvtraj::simulate
