#pragma once
/// \file Options of a flight simulation and the selectable odeint steppers.
#include <cstddef>
#include <limits>
// The three steppers offered and the controlled stepper only: the <boost/numeric/odeint.hpp> umbrella costs
// ~3 s and ~300 MB of parsing per translation unit (docs/performance.md, "Compile time of one mission").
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
#include "lvtraj/simulate/step_control.hpp"

namespace lvtraj::simulate {

namespace odeint = boost::numeric::odeint;

class step_log;  // simulate/step_log.hpp

/// odeint's controlled stepper around `ErrorStepper`, with odeint's error norm and lvtraj's step adjuster.
template <class ErrorStepper>
using controlled_stepper = odeint::controlled_runge_kutta<
    ErrorStepper, odeint::default_error_checker<double, odeint::vector_space_algebra, odeint::default_operations>,
    step_adjuster<ErrorStepper>>;

/// A controlled stepper with the given tolerances and step-size controller. odeint's constructor copies a
/// default-constructed error stepper whose scratch Eigen vectors are uninitialised (harmless: they are written
/// before being read), which GCC reports through -Wuninitialized; the stepper is given zeroed scratch to keep
/// builds warning-free.
template <class ErrorStepper>
[[nodiscard]] controlled_stepper<ErrorStepper> controlled(double atol, double rtol, step_control control) {
  using checker = odeint::default_error_checker<double, odeint::vector_space_algebra, odeint::default_operations>;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  return controlled_stepper<ErrorStepper>(checker(atol, rtol), step_adjuster<ErrorStepper>(control), ErrorStepper());
#pragma GCC diagnostic pop
}

/// Stepper policies: `make<State>(atol, rtol, control)` returns an odeint controlled (error-checking) stepper for a
/// fixed-size Eigen state, with odeint's own step-size control unless `control` says otherwise (a flight passes
/// options::controller). Dormand-Prince 5(4) is the default (FSAL: 6 right-hand sides per step tried).
struct dormand_prince5 {
  template <class State>
  [[nodiscard]] static auto make(double atol, double rtol, step_control control = step_control::odeint) {
    using error_stepper = odeint::runge_kutta_dopri5<State, double, State, double, odeint::vector_space_algebra>;
    return controlled<error_stepper>(atol, rtol, control);
  }
};
struct cash_karp54 {
  template <class State>
  [[nodiscard]] static auto make(double atol, double rtol, step_control control = step_control::odeint) {
    using error_stepper = odeint::runge_kutta_cash_karp54<State, double, State, double, odeint::vector_space_algebra>;
    return controlled<error_stepper>(atol, rtol, control);
  }
};
struct fehlberg78 {
  template <class State>
  [[nodiscard]] static auto make(double atol, double rtol, step_control control = step_control::odeint) {
    using error_stepper = odeint::runge_kutta_fehlberg78<State, double, State, double, odeint::vector_space_algebra>;
    return controlled<error_stepper>(atol, rtol, control);
  }
};

/// Meaningful range of the error-control tolerances, measured on VLS-1 (paper's Table 3 parameters, injection
/// state against a flight at rtol = atol = 1e-12; tests/simulate/reliability_test.cpp re-measures both ends):
///  - floor 1e-14 (~50 eps) for both: below 1e-13 the injection state stops improving (1.4e-4 m, the roundoff
///    floor of ~10^3 steps), while the step count keeps growing (652 steps at 1e-13, 1028 at 1e-14, 2478 at
///    1e-16; 10^6 at 1e-20). A bound under ~50 eps is under the roundoff of dopri5's error estimate (a sum of
///    7 stages), so the controller would reject steps on noise.
///  - relative ceiling 1e-7: the injection error is 1.2 m and 2.2 mm/s at 1e-7, 20 m and 0.04 m/s at 1e-6, 53 m
///    and 0.1 m/s at 1e-5 (beyond the direct method's acceptance bounds of 10 m and 0.01 m/s: an orbit optimised
///    at rtol 1e-5 re-flown at 1e-12 has its perigee 0.7 km low; at 1e-3, 10 km low).
///  - absolute ceiling 1e-4 (with rtol 1e-10: 0.43 m and 0.9 mm/s at 1e-4, 6.4 m and 0.013 m/s at 1e-3); at both
///    ceilings together 3.2 m and 6.5 mm/s, inside the acceptance bounds.
inline constexpr double min_tolerance = 1e-14;
inline constexpr double max_relative_tolerance = 1e-7;
inline constexpr double max_absolute_tolerance = 1e-4;

struct options {
  double relative_tolerance = 1e-10;  ///< odeint error control, relative part, in [min_tolerance, max_relative_tolerance]
  double absolute_tolerance = 1e-10;  ///< odeint error control, absolute part (SI states), in [min_tolerance, max_absolute_tolerance]
  double initial_step = 0.05;         ///< [s] first trial step
  double max_step = 0.0;              ///< [s] upper bound on a step (0: none)
  /// Step-size controller (simulate/step_control.hpp): the PI controller, or odeint's own.
  step_control controller = step_control::pi;
  /// Land a step on every altitude where the atmosphere has a kink (`kinks()`, US76's layer bases) instead of
  /// straddling it (simulate/fly.hpp); off: the steps go across them.
  bool land_on_atmosphere_kinks = true;
  std::size_t max_steps = 1'000'000;  ///< accepted + rejected steps before the flight stops with status step_limit
  double sample_interval = 0.0;       ///< [s] > 0: record a dense trajectory sample at this interval
  /// Find the peaks of the path quantities (dynamic pressure, axial acceleration, q alpha, heat flux) between the
  /// steps too (simulate/path.hpp) into flight_result::peaks. Off: the flight pays nothing for them.
  bool track_path_peaks = false;
  /// Most dense samples a flight records (phase ends included) before it stops with status sample_limit: bounds
  /// the sample vector, whatever the durations, to ~13 MB (a sample is 128 bytes). 10^5 samples are a 600 s
  /// ascent sampled every 6 ms.
  std::size_t max_samples = 100'000;
  /// [m/s] the planet-fixed formulation takes over from the Cartesian start-up chart once the horizontal speed
  /// relative to the Earth exceeds this, the 1st formulation once the inertial horizontal speed does (and its
  /// orbit plane is inclined; see dynamics/planet_fixed.hpp and dynamics/inertial_orbit_plane.hpp). The switch is
  /// exact at any threshold; the planet-fixed chart needs small steps just after it (its heading equation divides
  /// by V cos gamma), the Cartesian one does not: 50 m/s (against 5 m/s) saves VLS-1 7-8 % of its
  /// right-hand sides in the planet-fixed formulation at rtol 1e-9 to 1e-12 (docs/performance.md, "Step control").
  double planet_fixed_min_horizontal_speed = 50.0;
  /// Fly the vehicle's sub-phases with index < phase_limit only (counted over all elements from 0), then stop
  /// with status ok: e.g. up to the start of a coast.
  std::size_t phase_limit = static_cast<std::size_t>(-1);
  /// When set, every accepted step is appended to it (simulate/step_log.hpp; the sensitivities replay them).
  step_log* accepted_steps = nullptr;

  void validate() const {
    check::in_range("options.relative_tolerance", relative_tolerance, min_tolerance, max_relative_tolerance);
    check::in_range("options.absolute_tolerance", absolute_tolerance, min_tolerance, max_absolute_tolerance);
    check::positive("options.initial_step", initial_step);
    check::non_negative("options.max_step", max_step);
    if (max_steps == 0) throw invalid_input("options.max_steps", 0.0, "> 0");
    check::non_negative("options.sample_interval", sample_interval);
    if (max_samples == 0) throw invalid_input("options.max_samples", 0.0, "> 0");
    check::positive("options.planet_fixed_min_horizontal_speed", planet_fixed_min_horizontal_speed);
  }
};

}  // namespace lvtraj::simulate
