#pragma once
/// \file Solving a mission problem with the gradient-projection optimiser: settings that follow the flights'
/// integration noise, and the solution with the injected orbit.
#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <thread>

#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/optimize/gradient_projection.hpp"

namespace lvtraj::mission {

/// Gradient-projection settings for a mission problem, given the flights' relative tolerance (the direct method,
/// the hybrid method's polishes and every composed problem).
///
/// Variables are scaled by their typical size, constraints by what a small error means (1 km, 10 m/s).
/// The flight's adaptive step sequence makes the residuals noisy: measured on VLS-1, ~5 cm in r at rtol 1e-10
/// and ~30 cm at 1e-8, i.e. growing like rtol^0.4 (the global error moves with the parameters, beyond rtol).
/// Central differences with h = 1e-3 of each variable's scale put that noise at ~1e-4 of the derivatives and the
/// truncation error at ~1e-6; the step and the tolerances follow the noise (h ~ noise^(1/3),
/// ||P g|| ~ noise^(2/3), ||c|| ~ noise). The optimality tolerance's effect on the payload is second order
/// (< 1e-3 kg on VLS-1).
template <class Problem>
[[nodiscard]] typename optimize::gradient_projection<Problem>::options noise_based_options(
    const typename Problem::variables& x_scale, const typename Problem::constraints& c_scale, double f_scale,
    double flight_rtol) {
  typename optimize::gradient_projection<Problem>::options o;
  o.x_scale = x_scale;
  o.c_scale = c_scale;
  o.f_scale = f_scale;
  const double noise = std::pow(std::max(1.0, flight_rtol / 1e-10), 0.4);  // relative to the rtol 1e-10 level
  o.differences = optimize::gradient_projection<Problem>::difference_scheme::central;
  o.fd_relative_step = std::min(1e-2, 1e-3 * std::cbrt(noise));
  o.optimality_tolerance = std::min(1e-2, 1e-4 * std::pow(noise, 2.0 / 3.0));
  // 1e-5 scaled is 1 cm and 1e-4 m/s at rtol 1e-10 (the noise floor): far inside 10 m and 0.01 m/s.
  o.constraint_tolerance = 1e-5 * noise;
  // Finite differences on every core: a flight is pure, so the partials run side by side (same result).
  o.threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  return o;
}

/// noise_based_options with the problem's own scales (its controls', target's and objective's).
template <class Problem>
[[nodiscard]] typename optimize::gradient_projection<Problem>::options default_options(const Problem& p) {
  auto o = noise_based_options<Problem>(p.variable_scales(), p.residual_scales(), p.objective_scale(),
                                        p.flight_options().relative_tolerance);
  if constexpr (Problem::num_inequalities > 0) o.g_scale = p.inequality_scales();
  return o;
}

/// The work of several solves: evaluations (flights, finite differences included) and derivative calls.
struct solver_work {
  int evaluations = 0;
  int derivative_calls = 0;  ///< the problem's derivatives() (provides_derivatives), declined ones included
  template <class Summary>
  void add(const Summary& s) {
    evaluations += s.function_evaluations;
    derivative_calls += s.derivative_evaluations;
  }
};

/// The gradient-projection solve, restarted from where it stopped (fresh quasi-Newton metric) while it stops
/// short (iteration limit, stalled) and restarts remain: on VLS-Alfa the metric built along the curved valley of the
/// hybrid mode (i) crawls (200 iterations, ||P g|| 4e-3) while a restart converges in 20-45 iterations; a solve
/// that converges the first time is untouched.
/// \param work  where the work of every solve, restarts included, is added (if given)
template <class Problem>
[[nodiscard]] auto polish(const Problem& p, const typename optimize::gradient_projection<Problem>::options& o,
                          const typename Problem::variables& x0, int max_restarts = 2, solver_work* work = nullptr) {
  using solver = optimize::gradient_projection<Problem>;
  using status = typename solver::status;
  auto s = solver(p, o).solve(x0);
  if (work != nullptr) work->add(s);
  for (int k = 0; k < max_restarts && (s.status == status::iteration_limit || s.status == status::stalled); ++k) {
    s = solver(p, o).solve(s.x);
    if (work != nullptr) work->add(s);
  }
  return s;
}

/// What solving a mission problem returns.
template <class Problem>
struct solution {
  using solver = optimize::gradient_projection<Problem>;
  typename solver::summary summary;  ///< status, iterations, evaluations, violation, multipliers (problem units)
  typename Problem::variables x;     ///< the decision variables at the end
  double f = 0.0;                    ///< the objective there
  std::array<double, Problem::num_constraints> residuals{};  ///< target residuals there
  dynamics::orbital_elements injected{};  ///< the injected orbit (RAAN in the true-equator frame)
  std::string failure;  ///< why the start point could not be evaluated (status evaluation_failed), else ""
  [[nodiscard]] bool converged() const noexcept { return summary.converged(); }
  /// Converged, or stalled: (nearly) feasible with the line search unable to decrease the merit through the
  /// flights' integration noise (measured: ||P g|| 1.1e-4 to 4e-4 against the 1e-4 tolerance on some VLS-1 yaw
  /// and Ariane 5 problems, at the converged payload to 0.01 kg). The status still says which.
  [[nodiscard]] bool at_optimum() const noexcept {
    return converged() || summary.status == solver::status::stalled;
  }
};

/// Solves `problem` from x0 with the given settings (default_options(problem) if none).
template <class Problem>
[[nodiscard]] solution<Problem> solve(const Problem& problem, const typename Problem::variables& x0,
                                      const typename optimize::gradient_projection<Problem>::options& opts) {
  solution<Problem> s;
  s.summary = optimize::gradient_projection<Problem>(problem, opts).solve(x0);
  s.x = s.summary.x;
  s.f = s.summary.f;
  for (int k = 0; k < Problem::num_constraints; ++k) s.residuals[static_cast<std::size_t>(k)] = s.summary.c[k];
  if (s.summary.status == solution<Problem>::solver::status::evaluation_failed) s.failure = problem.diagnose(x0);
  if (const auto p = problem.plan_at(s.x)) {
    const auto flight = problem.fly(*p);
    if (flight.ok()) s.injected = problem.injected_orbit(*p, flight);
  }
  return s;
}
template <class Problem>
[[nodiscard]] solution<Problem> solve(const Problem& problem, const typename Problem::variables& x0) {
  return solve(problem, x0, default_options(problem));
}

}  // namespace lvtraj::mission
