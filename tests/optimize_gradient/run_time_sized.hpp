#pragma once
// A fixed-size problem F written as a problem sized at run time (Eigen::Dynamic, optimize/concepts.hpp), for the
// tests that compare the two kinds of solve (gradient_projection here, particle_swarm in tests/optimize_pso).
#include <lvtraj/optimize/concepts.hpp>

#include <Eigen/Core>

namespace lvtraj_test {

/// F's sizes come from variable_count(), constraint_count() and, with InequalitiesAtRunTime, inequality_count()
/// (0 included; otherwise F has none and evaluate takes three arguments, as particle_swarm needs); x, c and g are
/// Eigen::VectorXd and the bounds are returned by const reference. evaluate copies x into F's fixed-size vector and
/// runs F's own formulas, so f, c and g are F's to the last bit: a difference between the two solves is the solver's.
template <class F, bool InequalitiesAtRunTime = true>
struct run_time_sized {
  static constexpr int n = F::num_variables, m = F::num_constraints, k = lvtraj::optimize::num_inequalities_v<F>;
  static_assert(InequalitiesAtRunTime || k == 0, "F's inequalities need InequalitiesAtRunTime");
  static constexpr int num_variables = Eigen::Dynamic;
  static constexpr int num_constraints = Eigen::Dynamic;
  static constexpr int num_inequalities = InequalitiesAtRunTime ? Eigen::Dynamic : 0;

  [[nodiscard]] int variable_count() const { return n; }
  [[nodiscard]] int constraint_count() const { return m; }
  [[nodiscard]] int inequality_count() const { return k; }
  [[nodiscard]] const Eigen::VectorXd& lower_bounds() const { return lower; }
  [[nodiscard]] const Eigen::VectorXd& upper_bounds() const { return upper; }
  bool evaluate(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& c, Eigen::VectorXd& g) const
    requires InequalitiesAtRunTime
  {
    lvtraj::optimize::vector<k> gf;
    const bool ok = evaluate_fixed(x, f, c, gf);
    g = gf;
    return ok;
  }
  bool evaluate(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& c) const
    requires(!InequalitiesAtRunTime)
  {
    lvtraj::optimize::vector<0> none;
    return evaluate_fixed(x, f, c, none);
  }

  F fixed{};
  Eigen::VectorXd lower = fixed.lower_bounds(), upper = fixed.upper_bounds();

 private:
  bool evaluate_fixed(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& c, lvtraj::optimize::vector<k>& g) const {
    const lvtraj::optimize::vector<n> xf = x;
    lvtraj::optimize::vector<m> cf;
    const bool ok = lvtraj::optimize::evaluate_problem(fixed, xf, f, cf, g);
    c = cf;
    return ok;
  }
};

}  // namespace lvtraj_test
