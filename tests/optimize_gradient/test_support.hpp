#pragma once
// What the gradient_projection tests share: their solver, gradient_projection on any_problem (compiled once, in
// any_solver.cpp), its options and helpers, and a count of Eigen's heap allocations and failed assertions.
//
// Eigen heap allocations inside solve() are detected with EIGEN_RUNTIME_NO_MALLOC. Eigen reports them through
// eigen_assert, which NDEBUG (Release) compiles out, so eigen_assert is redirected to a counter; this header must
// therefore come before the first Eigen header (and be included by every unit of the executable, so that Eigen's
// inline functions are the same in all of them).
inline int eigen_assert_failures = 0;
#define EIGEN_RUNTIME_NO_MALLOC
#define eigen_assert(x)                  \
  do {                                   \
    if (!(x)) ++eigen_assert_failures;   \
  } while (false)

#include <lvtraj/optimize/gradient_projection.hpp>

#include "any_problem.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <limits>
#include <vector>

namespace lvtraj_test {

using lvtraj::optimize::gradient_projection;
/// The solver of the tests: every problem goes through any_problem, except where fixed sizes are what is tested.
using any_solver = gradient_projection<any_problem>;
template <int N>
using vec = lvtraj::optimize::vector<N>;

inline constexpr double inf = std::numeric_limits<double>::infinity();

// Accuracy demanded in x (or f where x is not unique). The gradient comes from central differences with
// h = 1e-4 * max(|x|, 1): truncation error h^2 |f'''| / 6 ~ 1e-9..1e-7 for these problems, rounding 1e-16 / h ~ 1e-12,
// so the computed stationary point is displaced by ~1e-8..1e-7 / (curvature); the solver stops at ||Pg|| <= 1e-8
// (tests) which adds ~1e-8. 1e-6 keeps a 10x margin over both while being 1000x tighter than forward differences
// (error ~ sqrt(eps) ~ 1e-8 / h + h |f''| ~ 1e-5) could reach, i.e. it checks that the FD scheme, the projection
// and the multipliers are right, not just that the iteration went somewhere near.
inline constexpr double x_tolerance = 1e-6;

// Unbounded variables; K inequalities (num_inequalities = 0 declared explicitly counts as none).
template <int N, int M, int K = 0>
struct free_box {
  static constexpr int num_variables = N;
  static constexpr int num_constraints = M;
  static constexpr int num_inequalities = K;
  static vec<N> lower_bounds() { return vec<N>::Constant(-inf); }
  static vec<N> upper_bounds() { return vec<N>::Constant(inf); }
};

template <class Problem = any_problem>
typename gradient_projection<Problem>::options test_options() {
  typename gradient_projection<Problem>::options o;
  o.optimality_tolerance = 1e-8;
  o.constraint_tolerance = 1e-10;
  return o;
}

/// Solves from x0, checks that no Eigen assertion failed and prints the summary.
inline any_solver::summary run(const char* name, const any_problem& problem, const Eigen::VectorXd& x0,
                               const any_solver::options& opts = test_options()) {
  any_solver solver(problem, opts);
  const int failures_before = eigen_assert_failures;
  auto result = solver.solve(x0);
  EXPECT_EQ(eigen_assert_failures, failures_before) << name << ": an Eigen assertion failed";
  std::printf("[%-12s] %s\n", name, result.message().c_str());
  return result;
}

/// Every iterate (callback's k, f, violation), the final x, f, c, g, multipliers and the counts, in order.
template <class Problem>
std::vector<double> trajectory(const Problem& problem, const Eigen::VectorXd& x0) {
  gradient_projection<Problem> solver(problem, test_options<Problem>());
  std::vector<double> t;
  const auto r = solver.solve(
      x0, progress([&](int k, double f, double violation) { t.insert(t.end(), {1.0 * k, f, violation}); }));
  const auto append = [&](const auto& v) {
    for (int i = 0; i < v.size(); ++i) t.push_back(v(i));
  };
  append(r.x);
  append(r.c);
  append(r.g);
  append(r.multipliers);
  append(r.inequality_multipliers);
  t.insert(t.end(), {r.f, r.constraint_violation, r.projected_gradient_norm, 1.0 * r.iterations,
                     1.0 * r.function_evaluations, 1.0 * r.active_bounds, 1.0 * r.active_inequalities,
                     1.0 * static_cast<int>(r.status)});
  return t;
}

}  // namespace lvtraj_test

// any_solver with the callbacks the tests pass: defined once, in any_solver.cpp (`template`), and only declared in
// every other unit (`extern template`), which then compiles none of the solver for any_problem.
#define LVTRAJ_TEST_ANY_SOLVER(kind)                                                                                 \
  kind class lvtraj::optimize::detail::gradient_projection_core<Eigen::Dynamic, Eigen::Dynamic, Eigen::Dynamic>;    \
  kind class lvtraj::optimize::gradient_projection<lvtraj_test::any_problem>;                                       \
  kind lvtraj_test::any_solver::summary lvtraj_test::any_solver::solve<lvtraj::optimize::no_progress>(              \
      const lvtraj_test::any_solver::variables&, lvtraj::optimize::no_progress&&);                                  \
  kind lvtraj_test::any_solver::summary lvtraj_test::any_solver::solve<lvtraj_test::progress>(                      \
      const lvtraj_test::any_solver::variables&, lvtraj_test::progress&&);                                          \
  kind lvtraj_test::any_solver::summary& lvtraj_test::any_solver::solve_into<lvtraj::optimize::no_progress>(        \
      const lvtraj_test::any_solver::variables&, lvtraj_test::any_solver::summary&, lvtraj::optimize::no_progress&&)
LVTRAJ_TEST_ANY_SOLVER(extern template);
