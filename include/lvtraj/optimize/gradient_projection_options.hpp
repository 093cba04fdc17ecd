#pragma once
/// \file gradient_projection's settings: the finite-difference scheme (N&W §8.1), the options struct with its
/// tolerances, scales, line-search (N&W §3.1, Algorithm 18.3) and restoration parameters, and their validation.
/// Reached as gradient_projection<P>::options and gradient_projection<P>::difference_scheme; include
/// optimize/gradient_projection.hpp to use the solver.
#include <lvtraj/core/error.hpp>
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>

namespace lvtraj::optimize {

/// Finite-difference formula for g and J (N&W §8.1).
enum class difference_scheme {
  forward,  ///< N evaluations per iteration, error O(h) + noise/h
  central   ///< 2N evaluations per iteration, error O(h^2) + noise/h
};

/// Solver settings of gradient_projection for N variables, M equality constraints and K inequalities. All norms are
/// in scaled units: x / x_scale, c / c_scale, g / g_scale, f / f_scale.
template <int N, int M, int K>
struct gradient_projection_options {
  using variables = vector<N>;
  using constraints = vector<M>;
  using inequalities = vector<K>;

  int max_iterations = 200;               ///< steps before status::iteration_limit (0: only evaluate x0)
  double optimality_tolerance = 1e-6;     ///< on ||P g||_inf, the projected scaled gradient
  double constraint_tolerance = 1e-8;     ///< on ||c / c_scale||_inf and max(0, g / g_scale)
  double infeasibility_tolerance = 1e-6;  ///< infeasible when ||J'c||_inf <= this * ||c||_inf (c not small)
  difference_scheme differences = difference_scheme::central;
  /// h_i = fd_relative_step * max(|x_i|, x_scale_i); 0 selects 1e-4 (central) or 1e-5 (forward), near the
  /// optimum steps (3 noise)^(1/3) and sqrt(noise) for a relative noise ~1e-10 (adaptive ODE at rtol 1e-10).
  double fd_relative_step = 0.0;
  /// Typical magnitude of each variable, constraint and inequality (> 0). Fixed sizes: ones by default; run-time
  /// sizes: empty by default, meaning ones, else as many entries as the problem has (invalid_input otherwise).
  variables x_scale = detail::constant_or_empty<variables>(1.0);
  constraints c_scale = detail::constant_or_empty<constraints>(1.0);
  inequalities g_scale = detail::constant_or_empty<inequalities>(1.0);
  double f_scale = 1.0;                       ///< typical magnitude of the objective (> 0)
  double max_step = 10.0;                     ///< step limit: ||d||_2 in scaled variables is capped to this
  bool quasi_newton = true;                   ///< false: B = I throughout (Jacob's plain projected gradient)
  bool second_order_correction = true;        ///< retry a rejected full step with a restoration correction
  double armijo = 1e-4;                       ///< sufficient-decrease fraction of the predicted reduction
  int max_line_search_steps = 30;             ///< backtracking steps before the line search gives up (>= 1)
  /// Relative noise of f (and absolute noise of c / c_scale): the merit may rise by 2 noise (|f| + mu M) and
  /// still count as a decrease, so that evaluation noise does not stall the line search.
  double function_noise = 1e-10;
  double rank_tolerance = 1e-10;  ///< singular values of J below this * the largest count as zero
  double step_tolerance = 1e-12;  ///< a trial step with ||s||_inf below this (scaled) is no progress
  /// Iterations in which the violation (above constraint_tolerance) does not halve before a restoration phase
  /// (steps on ||c|| alone) starts; a restoration phase that cannot halve it in as many steps reports infeasible.
  int restoration_trigger = 10;
  /// A solve that cannot move with ||c|| <= near_feasible_factor * constraint_tolerance ends `stalled`, not
  /// `infeasible`: that close to the tolerance the constraints are met to within their noise, not impossible.
  double near_feasible_factor = 100.0;
  /// Threads that run the finite differences (each variable's partial on one of them; the caller is one), in
  /// [1, 1024], capped at num_variables. The problem's evaluate must then be safe to call concurrently (the
  /// concept's law). Never changes the result: each partial is the same computation on whichever thread.
  int threads = 1;
};

namespace detail {

/// Every option in its range, else invalid_input naming "gradient_projection::options::<field>".
template <int N, int M, int K>
void validate_options(const gradient_projection_options<N, M, K>& o) {
#define LVTRAJ_GP_OPTION(field) "gradient_projection::options::" #field, o.field
  check::non_negative(LVTRAJ_GP_OPTION(max_iterations));
  check::positive(LVTRAJ_GP_OPTION(optimality_tolerance));
  check::positive(LVTRAJ_GP_OPTION(constraint_tolerance));
  check::positive(LVTRAJ_GP_OPTION(infeasibility_tolerance));
  check::in_range(LVTRAJ_GP_OPTION(fd_relative_step), 0.0, 0.1);
  check::positive(LVTRAJ_GP_OPTION(f_scale));
  check::positive(LVTRAJ_GP_OPTION(max_step));
  check::in_range(LVTRAJ_GP_OPTION(armijo), 1e-12, 0.499);
  check::in_range(LVTRAJ_GP_OPTION(max_line_search_steps), 1, 1000);
  check::in_range(LVTRAJ_GP_OPTION(restoration_trigger), 1, 1000000);
  check::in_range(LVTRAJ_GP_OPTION(near_feasible_factor), 1.0, 1e12);
  check::non_negative(LVTRAJ_GP_OPTION(function_noise));
  check::in_range(LVTRAJ_GP_OPTION(rank_tolerance), 0.0, 0.5);
  check::non_negative(LVTRAJ_GP_OPTION(step_tolerance));
  check::in_range(LVTRAJ_GP_OPTION(threads), 1, 1024);
#undef LVTRAJ_GP_OPTION
  check_scales("gradient_projection::options::x_scale", o.x_scale);
  check_scales("gradient_projection::options::c_scale", o.c_scale);
  check_scales("gradient_projection::options::g_scale", o.g_scale);
}

}  // namespace detail
}  // namespace lvtraj::optimize
