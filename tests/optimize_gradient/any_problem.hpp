#pragma once
// One problem type sized at run time (Eigen::Dynamic, optimize/concepts.hpp) for every test problem, so that a suite
// instantiates each optimiser once for it instead of once per problem (gradient_projection here, particle_swarm in
// tests/optimize_pso).
#include <lvtraj/optimize/concepts.hpp>

#include <Eigen/Core>

#include <concepts>
#include <functional>
#include <memory>
#include <stdexcept>

namespace lvtraj_test {

/// A copy of a problem F (any sizes) behind a plain function pointer: its sizes, its bounds (returned by const
/// reference) and its formulas. x, c and g are Eigen::VectorXd; F's evaluate gets them as its own vectors: copied
/// into and out of F's fixed-size ones (the values the optimiser preset included), passed as they are where F's are
/// Eigen::VectorXd. So f, c and g are F's to the last bit, and evaluating allocates nothing. The members are public
/// so that a test can make the sizes or bounds wrong.
struct any_problem {
  static constexpr int num_variables = Eigen::Dynamic;
  static constexpr int num_constraints = Eigen::Dynamic;
  static constexpr int num_inequalities = Eigen::Dynamic;

  template <lvtraj::optimize::constrained_problem F>
    requires(!std::same_as<F, any_problem>)
  any_problem(const F& formulas)  // NOLINT: implicit by design, a test problem converts where it is solved
      : n(lvtraj::optimize::variable_count(formulas)),
        m(lvtraj::optimize::constraint_count(formulas)),
        k(lvtraj::optimize::inequality_count(formulas)),
        lower(formulas.lower_bounds()),
        upper(formulas.upper_bounds()),
        formulas_(std::make_shared<const F>(formulas)),
        evaluate_(&evaluate_as<F>) {}

  [[nodiscard]] int variable_count() const { return n; }
  [[nodiscard]] int constraint_count() const { return m; }
  [[nodiscard]] int inequality_count() const { return k; }
  [[nodiscard]] const Eigen::VectorXd& lower_bounds() const { return lower; }
  [[nodiscard]] const Eigen::VectorXd& upper_bounds() const { return upper; }
  bool evaluate(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& c, Eigen::VectorXd& g) const {
    return evaluate_(formulas_.get(), x, f, c, g);
  }
  /// Without g, for particle_swarm (which has no inequalities): only for a problem that has none.
  bool evaluate(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& c) const {
    if (k != 0) throw std::logic_error("any_problem: evaluate without g for a problem with inequalities");
    Eigen::VectorXd none;  // empty: no allocation
    return evaluate(x, f, c, none);
  }

  int n, m, k;
  Eigen::VectorXd lower, upper;

 private:
  /// v itself where F's vector of this size is Eigen::VectorXd, else `fixed` holding a copy of v.
  template <int Size>
  static lvtraj::optimize::vector<Size>& as_sized(Eigen::VectorXd& v, lvtraj::optimize::vector<Size>& fixed) {
    if constexpr (Size == Eigen::Dynamic) {
      return v;
    } else {
      fixed = v;
      return fixed;
    }
  }
  template <class F>
  static bool evaluate_as(const void* formulas, const Eigen::VectorXd& x, double& f, Eigen::VectorXd& c,
                          Eigen::VectorXd& g) {
    using lvtraj::optimize::vector;
    constexpr int M = F::num_constraints, K = lvtraj::optimize::num_inequalities_v<F>;
    const vector<F::num_variables>& xf = x;  // x itself, or a fixed-size copy
    vector<M> cf;
    vector<K> gf;
    const bool ok = lvtraj::optimize::evaluate_problem(*static_cast<const F*>(formulas), xf, f, as_sized<M>(c, cf),
                                                       as_sized<K>(g, gf));
    if constexpr (M != Eigen::Dynamic) c = cf;
    if constexpr (K != Eigen::Dynamic) g = gf;
    return ok;
  }

  std::shared_ptr<const void> formulas_;  // the copy of F, shared by copies of this problem (evaluate is const)
  bool (*evaluate_)(const void*, const Eigen::VectorXd&, double&, Eigen::VectorXd&, Eigen::VectorXd&);
};

/// The progress callback of a test that watches the iterations: one type, so that an optimiser's solve() is compiled
/// once for it.
using progress = std::function<void(int, double, double)>;

}  // namespace lvtraj_test
