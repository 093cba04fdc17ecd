#pragma once
/// \file The direct method (paper, "First approach"): maximise the payload injected into a circular orbit (or, as a
/// Target parameter, any 3-residual target such as elliptic_orbit<injection_point::at_perigee>) over
/// the payload mass, the coast duration (when the vehicle has a coast) and the pitch program's beta1..beta3
/// (Eq. 25, with the payload as a decision variable: notes, "Direct method"), subject to the injection
/// constraints (Eqs. 26-31), with the gradient-projection optimiser. A composition of mission parts
/// (mission/problem.hpp): controls [payload, (coast,) polynomial pitch], a circular target, maximum payload.
#include <array>
#include <cstddef>
#include <limits>
#include <numbers>
#include <type_traits>

#include "lvtraj/mission/problem.hpp"
#include "lvtraj/mission/solve.hpp"

namespace lvtraj::mission {

inline constexpr std::size_t no_coast = std::numeric_limits<std::size_t>::max();

/// Bounds of the direct method's decision variables (SI: kg, s, rad).
struct direct_bounds {
  double payload_min = 0.0, payload_max = 1e5;
  double coast_min = 0.0, coast_max = 2000.0;
  double beta1_min = 0.0, beta1_max = std::numbers::pi;                           // initial pitch-rate parameter
  double beta2_min = 0.0, beta2_max = std::numbers::pi / 2;                       // pitch at first burnout
  double beta3_min = -std::numbers::pi / 2, beta3_max = std::numbers::pi / 2;     // 2nd segment's rate parameter
};

/// The direct method's controls: x = [payload, (coast,) beta1, beta2, beta3].
template <std::size_t CoastIndex>
using direct_controls = std::conditional_t<CoastIndex == no_coast, controls<payload_variable, polynomial_pitch_program>,
                                           controls<payload_variable, coast_variable<CoastIndex>, polynomial_pitch_program>>;

template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex = no_coast,
          class Path = no_path_constraints, class Target = circular_orbit>
using direct_problem_base = trajectory_problem<Formulation, Vehicle, Atmosphere, direct_controls<CoastIndex>, Target,
                                               maximum_payload, from_pad, Path>;

/// The direct method's problem, constructed from the paper's inputs.
/// \tparam Path optional limits on path peaks (mission::path_constraints<N>: inequalities, e.g. a peak dynamic
/// pressure)
/// \tparam Target the injection target: the paper's circular_orbit, or another with the same three residuals
/// (radius, radial speed, horizontal speed: elliptic_orbit<injection_point::at_perigee>)
template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex = no_coast,
          class Path = no_path_constraints, class Target = circular_orbit>
class max_payload_problem : public direct_problem_base<Formulation, Vehicle, Atmosphere, CoastIndex, Path, Target> {
  using base = direct_problem_base<Formulation, Vehicle, Atmosphere, CoastIndex, Path, Target>;
  static_assert(Target::num_residuals == 3, "the direct method's sensitivities read three residuals (radius, radial and horizontal speed)");
  static_assert(CoastIndex == no_coast || CoastIndex < Vehicle::num_elements, "CoastIndex is not an element index");

 public:
  static constexpr bool has_coast = CoastIndex != no_coast;
  using typename base::variables;

  max_payload_problem(Vehicle vehicle, dynamics::environment<Atmosphere> env, Target target, double vertical_rise,
                      simulate::options flight = {}, direct_bounds b = {}, pitch_knot knot = pitch_knot::first_burnout,
                      Path path = {})
      : base(std::move(vehicle), std::move(env), make_controls(vertical_rise, b, knot), target, maximum_payload{}, flight,
             from_pad{}, std::move(path)) {}

  [[nodiscard]] double vertical_rise() const noexcept {
    return this->controls().template part<polynomial_pitch_program>().vertical_rise;
  }
  using base::fly;
  /// The flight at x (from the pad, so its plan always exists).
  [[nodiscard]] auto fly(const variables& x, const simulate::options& o) const { return base::fly(*this->plan_at(x), o); }
  [[nodiscard]] auto fly(const variables& x) const { return fly(x, this->flight_options()); }

 private:
  static direct_controls<CoastIndex> make_controls(double vertical_rise, const direct_bounds& b, pitch_knot knot) {
    check::non_negative("max_payload.vertical_rise", vertical_rise);
    const payload_variable payload{b.payload_min, b.payload_max};
    const polynomial_pitch_program pitch{vertical_rise, knot, {b.beta1_min, b.beta2_min, b.beta3_min},
                                         {b.beta1_max, b.beta2_max, b.beta3_max}};
    if constexpr (has_coast) return direct_controls<CoastIndex>(payload, coast_variable<CoastIndex>{b.coast_min, b.coast_max}, pitch);
    else return direct_controls<CoastIndex>(payload, pitch);
  }
};

/// What the direct method returns: the solution, read out by variable.
template <class Problem>
struct payload_result : solution<Problem> {
  double payload = 0.0;                 ///< [kg]
  double coast = 0.0;                   ///< [s] (0 without a coast)
  double vertical_rise = 0.0;           ///< [s] t_v (fixed input, reported)
  std::array<double, 3> beta{};         ///< [rad] beta1, beta2, beta3
  /// Payload sensitivities: d payload / d target radius [kg/m], d payload / d radial speed [kg/(m/s)],
  /// d payload / d injection speed [kg/(m/s)] (minus the multipliers: the objective is -payload).
  std::array<double, 3> sensitivity{};
};

/// Runs the direct method from x0 with the given optimiser settings.
template <class Problem>
[[nodiscard]] payload_result<Problem> maximise_payload(
    const Problem& problem, const typename Problem::variables& x0,
    const typename optimize::gradient_projection<Problem>::options& opts) {
  using C = typename Problem::controls_type;
  payload_result<Problem> r{solve(problem, x0, opts)};
  r.payload = r.x[C::template offset_of<payload_variable>()];
  if constexpr (Problem::has_coast) r.coast = r.x[1];
  r.vertical_rise = problem.vertical_rise();
  const int b = C::template offset_of<polynomial_pitch_program>();
  r.beta = {r.x[b], r.x[b + 1], r.x[b + 2]};
  for (int k = 0; k < 3; ++k) r.sensitivity[k] = -r.summary.multipliers[k];
  return r;
}

/// Runs the direct method from x0 with the default settings for the problem's flight tolerance.
template <class Problem>
[[nodiscard]] payload_result<Problem> maximise_payload(const Problem& problem, const typename Problem::variables& x0) {
  return maximise_payload(problem, x0, default_options(problem));
}

}  // namespace lvtraj::mission
