#pragma once
/// \file The feasibility problem of a constrained problem: the same variables, bounds, constraints and inequalities
/// with a zero objective. Solved by gradient_projection it is Jacob's restoration alone (minimum-norm Gauss-Newton
/// steps on c(x) = 0 and on the violated or active g(x) <= 0): Newton shooting on the constraints, used to put a
/// stochastic (PSO) point onto the constraints before the objective is optimised. Where P gives its own
/// derivatives (provides_derivatives), so does this problem: P's Jacobian, and a zero gradient. Sizes given at run
/// time pass through (variable_count() etc., concepts.hpp).
#include "lvtraj/optimize/concepts.hpp"

namespace lvtraj::optimize {

template <constrained_problem P>
class feasibility_problem {
 public:
  static constexpr int num_variables = P::num_variables;
  static constexpr int num_constraints = P::num_constraints;
  static constexpr int num_inequalities = num_inequalities_v<P>;
  using variables = vector<num_variables>;
  using constraints = vector<num_constraints>;
  using inequalities = vector<num_inequalities>;
  explicit feasibility_problem(const P& p) : p_(p) {}
  feasibility_problem(const P&&) = delete;  // keeps a reference: no temporaries

  [[nodiscard]] decltype(auto) lower_bounds() const { return p_.lower_bounds(); }
  [[nodiscard]] decltype(auto) upper_bounds() const { return p_.upper_bounds(); }
  [[nodiscard]] int variable_count() const requires(num_variables == Eigen::Dynamic) {
    return optimize::variable_count(p_);
  }
  [[nodiscard]] int constraint_count() const requires(num_constraints == Eigen::Dynamic) {
    return optimize::constraint_count(p_);
  }
  [[nodiscard]] int inequality_count() const requires(num_inequalities == Eigen::Dynamic) {
    return optimize::inequality_count(p_);
  }
  bool evaluate(const variables& x, double& f, constraints& c) const
    requires(num_inequalities == 0)
  {
    inequalities none;
    return evaluate(x, f, c, none);
  }
  bool evaluate(const variables& x, double& f, constraints& c, inequalities& g) const {
    double ignored = 0.0;
    if (!evaluate_problem(p_, x, ignored, c, g)) return false;
    f = 0.0;
    return true;
  }
  /// P's Jacobian of [c; g] at x (the constraints are P's) and the zero objective's gradient.
  bool derivatives(const variables& x, variables& gradient, stacked_jacobian<P>& jacobian) const
    requires provides_derivatives<P>
  {
    if (!p_.derivatives(x, gradient, jacobian)) return false;
    gradient.setZero();  // f = 0
    return true;
  }

 private:
  const P& p_;
};

}  // namespace lvtraj::optimize
