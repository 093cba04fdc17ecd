#pragma once
/// \file Options of a flight simulation and the selectable odeint steppers.
#include <cstddef>
#include <limits>
// The three steppers offered and the controlled stepper only: the <boost/numeric/odeint.hpp> umbrella costs
// ~3 s and ~300 MB of parsing per translation unit (BENCHMARKS.md, compile time).
// clang-format off: the Eigen adapter must come after odeint's algebra dispatcher
#include <boost/numeric/odeint/algebra/vector_space_algebra.hpp>
#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>
#include <boost/numeric/odeint/stepper/controlled_step_result.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_cash_karp54.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_dopri5.hpp>
#include <boost/numeric/odeint/stepper/runge_kutta_fehlberg78.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>
// clang-format on

#include "lvtraj/core/error.hpp"

namespace lvtraj::simulate {

namespace odeint = boost::numeric::odeint;

/// A controlled stepper with the given tolerances. odeint's constructor copies a default-constructed error
/// stepper whose scratch Eigen vectors are uninitialised (harmless: they are written before being read), which
/// GCC reports through -Wuninitialized; the stepper is given zeroed scratch to keep builds warning-free.
template <class ErrorStepper>
[[nodiscard]] odeint::controlled_runge_kutta<ErrorStepper> controlled(double atol, double rtol) {
  using checker = odeint::default_error_checker<double, odeint::vector_space_algebra, odeint::default_operations>;
  using adjuster = odeint::default_step_adjuster<double, double>;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  return odeint::controlled_runge_kutta<ErrorStepper>(checker(atol, rtol), adjuster(), ErrorStepper());
#pragma GCC diagnostic pop
}

/// Stepper policies: `make<State>(atol, rtol)` returns an odeint controlled (error-checking) stepper for a
/// fixed-size Eigen state. Dormand-Prince 5(4) is the default (FSAL: 6 right-hand sides per accepted step).
struct dormand_prince5 {
  template <class State>
  [[nodiscard]] static auto make(double atol, double rtol) {
    return controlled<odeint::runge_kutta_dopri5<State, double, State, double, odeint::vector_space_algebra>>(atol, rtol);
  }
};
struct cash_karp54 {
  template <class State>
  [[nodiscard]] static auto make(double atol, double rtol) {
    return controlled<odeint::runge_kutta_cash_karp54<State, double, State, double, odeint::vector_space_algebra>>(atol, rtol);
  }
};
struct fehlberg78 {
  template <class State>
  [[nodiscard]] static auto make(double atol, double rtol) {
    return controlled<odeint::runge_kutta_fehlberg78<State, double, State, double, odeint::vector_space_algebra>>(atol, rtol);
  }
};

struct options {
  double relative_tolerance = 1e-10;  ///< odeint error control, relative part
  double absolute_tolerance = 1e-10;  ///< odeint error control, absolute part (states are O(1) or larger in SI)
  double initial_step = 0.05;         ///< [s] first trial step
  double max_step = 0.0;              ///< [s] upper bound on a step (0: none)
  std::size_t max_steps = 1'000'000;  ///< accepted + rejected steps before the flight stops with status step_limit
  double sample_interval = 0.0;       ///< [s] > 0: record a dense trajectory sample at this interval
  /// Find the peaks of the path quantities (dynamic pressure, axial acceleration, q alpha, heat flux) between the
  /// steps too (simulate/path.hpp) into flight_result::peaks. Off: the flight pays nothing for them.
  bool track_path_peaks = false;
  /// [m/s] the planet-fixed formulation takes over from the Cartesian start-up chart once the horizontal speed
  /// relative to the Earth exceeds this (see dynamics/planet_fixed.hpp).
  double planet_fixed_min_horizontal_speed = 5.0;
  /// Fly the vehicle's sub-phases with index < phase_limit only (counted over all elements from 0), then stop
  /// with status ok: e.g. up to the start of a coast.
  std::size_t phase_limit = static_cast<std::size_t>(-1);

  void validate() const {
    check::positive("options.relative_tolerance", relative_tolerance);
    check::positive("options.absolute_tolerance", absolute_tolerance);
    check::positive("options.initial_step", initial_step);
    check::non_negative("options.max_step", max_step);
    if (max_steps == 0) throw invalid_input("options.max_steps", 0.0, "> 0");
    check::non_negative("options.sample_interval", sample_interval);
    check::positive("options.planet_fixed_min_horizontal_speed", planet_fixed_min_horizontal_speed);
  }
};

}  // namespace lvtraj::simulate
