// gradient_projection on a problem sized at run time (Eigen::Dynamic) allocates its workspace when the
// solver is made; solve_into() with a summary from make_summary() then makes no heap allocation at all, with the
// finite differences run inline or on the solver's thread pool.
#include <gtest/gtest.h>

#include <lvtraj/optimize/gradient_projection.hpp>

#include "../optimize_gradient/simplex_projection.hpp"
#include "counter.hpp"

namespace {

using lvtraj::optimize::gradient_projection;
using lvtraj_test::simplex_projection;

TEST(Allocation, GradientProjectionWithRunTimeSizesAllocatesOnlyWhenMade) {
  constexpr int n = 200;  // past the ~120 variables that fixed sizes allow
  const simplex_projection p(n);
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(n, 1.0 / n);
  for (const int threads : {1, 2}) {
    gradient_projection<simplex_projection>::options o;
    o.threads = threads;
    gradient_projection<simplex_projection> solver(p, o);
    auto out = solver.make_summary();
    const long long allocated = lvtraj_test::allocations_in([&] { solver.solve_into(x0, out); });
    EXPECT_TRUE(out.converged()) << out.message();
    EXPECT_GT(out.function_evaluations, 2 * n);  // at least one central-difference gradient was counted
    EXPECT_EQ(allocated, 0) << "solve_into allocated " << allocated << " times with " << threads << " threads";
  }
}

}  // namespace
