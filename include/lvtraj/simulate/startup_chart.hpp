#pragma once
/// \file The start-up chart: which coordinates a flight's state is in, its formulation's or the Cartesian ones.
///
/// Formulations with a singular start (the planet-fixed one at V = 0 and gamma = 90 deg, the 1st one in an
/// equatorial orbit plane) are started in the Cartesian chart and switched exactly once their `regular()`
/// predicate holds; a flight that never becomes regular (due east from the equator) stays in the Cartesian chart,
/// which is exact. A flight that meets a singularity later (a vertical fall, an orbit plane turned equatorial)
/// goes back to the Cartesian chart there (`singular()`). The flight (simulate/fly.hpp) reports event and final
/// states in the formulation's coordinates all the same (`in_formulation`).
#include <Eigen/Core>

#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::simulate::detail {

/// The chart of a flight's state (with the steering law's own states after the formulation's, in either chart).
/// `min_speed` is options.planet_fixed_min_horizontal_speed. A formulation without singular regions is always in
/// its own chart.
template <class Formulation>
class startup_chart {
 public:
  /// At the flight's start at t: the chart to start in, and the start `c0` written to `x` in it.
  template <class State>
  void start(const dynamics::cartesian_state& c0, double t, const earth::spherical& e, double min_speed, State& x) {
    cartesian_ = false;
    if constexpr (Formulation::startup_chart) cartesian_ = !Formulation::regular(c0, e, min_speed);
    if (cartesian_) dynamics::cartesian::from_cartesian(c0, t, e, x);
    else Formulation::from_cartesian(c0, t, e, x);
  }

  /// The state is in the Cartesian chart (not the formulation's).
  [[nodiscard]] bool cartesian() const noexcept { return cartesian_; }

  /// The inertial state of a state `x` of the current chart at t.
  template <class State>
  [[nodiscard]] dynamics::cartesian_state to_cartesian(const State& x, double t, const earth::spherical& e) const {
    return cartesian_ ? dynamics::cartesian::to_cartesian(x, t, e) : Formulation::to_cartesian(x, t, e);
  }
  /// A state `x` of the current chart at t in the formulation's coordinates.
  template <class State>
  [[nodiscard]] State in_formulation(const State& x, double t, const earth::spherical& e) const {
    if (!cartesian_) return x;
    State y = x;
    Formulation::from_cartesian(dynamics::cartesian::to_cartesian(x, t, e), t, e, y);
    return y;
  }
  template <class State>
  [[nodiscard]] double radius(const State& x) const {
    return cartesian_ ? dynamics::cartesian::radius(x) : Formulation::radius(x);
  }
  template <class State>
  [[nodiscard]] double radial_speed(const State& x) const {
    return cartesian_ ? dynamics::cartesian::radial_speed(x) : Formulation::radial_speed(x);
  }

  /// After an accepted step ending at (x, t): switches `x` to the formulation's chart once it is regular (calling
  /// `before_leaving_cartesian()` first, while x is still Cartesian), or back to the Cartesian chart at a
  /// singularity. True if the chart changed (dx/dt is then to be re-evaluated in the new one).
  template <class State, class BeforeLeavingCartesian>
  bool step_accepted(State& x, double t, const earth::spherical& e, double min_speed,
                     BeforeLeavingCartesian&& before_leaving_cartesian) {
    if constexpr (Formulation::startup_chart) {
      if (cartesian_) {
        const auto c = dynamics::cartesian::to_cartesian(x, t, e);
        if (Formulation::regular(c, e, min_speed)) {
          before_leaving_cartesian();
          Formulation::from_cartesian(c, t, e, x);
          cartesian_ = false;
          return true;
        }
      } else if (Formulation::singular(x, 0.5 * min_speed)) {
        // A singularity met in flight (vertical flight, an equatorial plane): back to the Cartesian chart, as
        // exactly; the factor 2 between the two thresholds keeps the charts from alternating step by step.
        dynamics::cartesian::from_cartesian(Formulation::to_cartesian(x, t, e), t, e, x);
        cartesian_ = true;
        return true;
      }
    }
    return false;
  }

 private:
  bool cartesian_ = false;
};

}  // namespace lvtraj::simulate::detail
