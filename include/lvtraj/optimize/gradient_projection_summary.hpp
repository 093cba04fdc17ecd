#pragma once
/// \file What gradient_projection::solve() returns: the status, the last accepted point with its f, c, g, the
/// least-squares multipliers (lambda of the equalities, nu >= 0 of the inequalities, N&W eq. 12.34), the counts and
/// the KKT measures. Reached as gradient_projection<P>::summary.
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>

#include <limits>
#include <sstream>
#include <string>

namespace lvtraj::optimize {

/// Outcome of gradient_projection::solve() for N variables, M equality constraints and K inequalities. x, f, c, g
/// and multipliers are in the problem's units (for run-time sizes, sized by the solver).
template <int N, int M, int K>
struct gradient_projection_summary {
  using variables = vector<N>;
  using constraints = vector<M>;
  using inequalities = vector<K>;

  optimize::status status = optimize::status::evaluation_failed;
  variables x = detail::constant_or_empty<variables>(0.0);                ///< last accepted point
  double f = std::numeric_limits<double>::quiet_NaN();
  constraints c = detail::constant_or_empty<constraints>(0.0);
  inequalities g = detail::constant_or_empty<inequalities>(0.0);          ///< inequality values at x (feasible: <= 0)
  /// lambda of grad f = J' lambda - G' nu (least squares) at x
  constraints multipliers = detail::constant_or_empty<constraints>(0.0);
  /// nu >= 0, zero for the inactive inequalities
  inequalities inequality_multipliers = detail::constant_or_empty<inequalities>(0.0);
  int iterations = 0;                             ///< steps taken
  int function_evaluations = 0;                   ///< calls to evaluate(), finite differences included
  int derivative_evaluations = 0;                 ///< calls to the problem's derivatives() (provides_derivatives)
  /// max(||c / c_scale||_inf, max_i max(0, g_i / g_scale_i))
  double constraint_violation = std::numeric_limits<double>::quiet_NaN();
  /// ||P g||_inf (scaled projected gradient), or the largest wrong-signed (negative) scaled nu if larger
  double projected_gradient_norm = std::numeric_limits<double>::quiet_NaN();
  int active_bounds = 0;                          ///< variables held at a bound at x
  int active_inequalities = 0;                    ///< working-set inequalities with g_i >= -constraint_tolerance

  [[nodiscard]] bool converged() const noexcept { return status == optimize::status::converged; }

  /// One-line human-readable report.
  [[nodiscard]] std::string message() const {
    std::ostringstream os;
    os.precision(6);
    os << "gradient_projection: " << to_string(status) << " after " << iterations << " iterations, "
       << function_evaluations << " evaluations; f = " << f << ", ||c|| = " << constraint_violation
       << ", ||Pg|| = " << projected_gradient_norm << ", active bounds = " << active_bounds;
    if (g.size() > 0) os << ", active inequalities = " << active_inequalities;
    return os.str();
  }
};

}  // namespace lvtraj::optimize
