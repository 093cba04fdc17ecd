// Tests of lvtraj::optimize::gradient_projection with inequality constraints g(x) <= 0: Hock-Schittkowski problems
// from their standard starting points, multipliers, an inactive inequality, an infeasible problem, the feasibility
// problem and the no-allocation guarantee, solved through any_problem (sized at run time) and, where that is what is
// tested, with fixed sizes.
//
// Problems and optima: W. Hock and K. Schittkowski, "Test Examples for Nonlinear Programming Codes", Lecture Notes
// in Economics and Mathematical Systems 187, Springer, 1981 (HS), rewritten from their g(x) >= 0 to our g(x) <= 0.
// Where HS prints 7-8 digits, the KKT system on the published active set was re-solved to 17 digits (mpmath,
// 40-digit Newton) and agrees with the printed digits; those values are used with x_tolerance (test_support.hpp).
#include "test_support.hpp"

#include <lvtraj/optimize/feasibility.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using namespace lvtraj_test;
using lvtraj::optimize::feasibility_problem;

using status = any_solver::status;

// Multipliers come from least squares on finite-difference derivatives at the computed optimum: their error is the
// gradient error (~1e-8, see x_tolerance) over the smallest singular value of the active constraints' Jacobian
// (order 1 here), plus the displacement of x (1e-6) times the curvature; 1e-5 keeps a 10x margin.
constexpr double multiplier_tolerance = 1e-5;

/// Converged to x*, f*; a feasible point (violation below the tests' constraint_tolerance); bounded iterations.
template <class Problem>
auto expect_hs(const char* name, const vec<Problem::num_variables>& x0, const vec<Problem::num_variables>& xstar,
               double fstar, const Problem& problem = Problem{}) {
  const auto r = run(name, problem, x0);
  EXPECT_EQ(r.status, status::converged) << r.message();
  for (int i = 0; i < Problem::num_variables; ++i) EXPECT_NEAR(r.x(i), xstar(i), x_tolerance) << name << " x" << i;
  EXPECT_NEAR(r.f, fstar, x_tolerance * std::max(1.0, std::abs(fstar))) << name;
  EXPECT_LE(r.constraint_violation, 1e-10);  // the tests' constraint_tolerance
  EXPECT_LT(r.iterations, 100);
  for (int j = 0; j < Problem::num_inequalities; ++j) {
    EXPECT_GE(r.inequality_multipliers(j), 0.0) << name << " nu" << j;  // dual feasibility (N&W eq. 12.34d)
    // Complementarity nu_i g_i = 0 (N&W eq. 12.34e): inactive ones have nu = 0, active ones |g| <= tolerance.
    EXPECT_TRUE(r.inequality_multipliers(j) == 0.0 || std::abs(r.g(j)) <= 1e-10) << name << " g" << j;
  }
  return r;
}

// --- Hock & Schittkowski (1981), problems with inequalities ---------------------------------------------------------

// HS21: min x1^2 / 100 + x2^2 - 100, 10 x1 - x2 >= 10, 2 <= x1 <= 50, -50 <= x2 <= 50; x* = (2, 0), f* = -99.96.
// The inequality is inactive at the optimum (g = -10): the bound x1 = 2 alone is active.
struct hs21 {
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  static constexpr int num_inequalities = 1;
  static vec<2> lower_bounds() { return vec<2>(2, -50); }
  static vec<2> upper_bounds() { return vec<2>(50, 50); }
  bool evaluate(const vec<2>& x, double& f, vec<0>&, vec<1>& g) const {
    f = 0.01 * x(0) * x(0) + x(1) * x(1) - 100;
    g(0) = 10 - 10 * x(0) + x(1);
    return true;
  }
};

// HS35: min 9 - 8x1 - 6x2 - 4x3 + 2x1^2 + 2x2^2 + x3^2 + 2x1x2 + 2x1x3, x1 + x2 + 2x3 <= 3, x >= 0;
// x* = (4/3, 7/9, 4/9), f* = 1/9; grad f(x*) = -(2, 2, 4) / 9 = -nu (1, 1, 2), so nu = 2/9.
struct hs35 {
  static constexpr int num_variables = 3;
  static constexpr int num_constraints = 0;
  static constexpr int num_inequalities = 1;
  static vec<3> lower_bounds() { return vec<3>::Zero(); }
  static vec<3> upper_bounds() { return vec<3>::Constant(inf); }
  bool evaluate(const vec<3>& x, double& f, vec<0>&, vec<1>& g) const {
    f = 9 - 8 * x(0) - 6 * x(1) - 4 * x(2) + 2 * x(0) * x(0) + 2 * x(1) * x(1) + x(2) * x(2) + 2 * x(0) * x(1) +
        2 * x(0) * x(2);
    g(0) = x(0) + x(1) + 2 * x(2) - 3;
    return true;
  }
};

// HS43 (Rosen-Suzuki): x* = (0, 1, 2, -1), f* = -44, nu = (1, 0, 2): the second inequality is inactive (g2 = -1).
struct hs43 : free_box<4, 0, 3> {
  bool evaluate(const vec<4>& x, double& f, vec<0>&, vec<3>& g) const {
    f = x(0) * x(0) + x(1) * x(1) + 2 * x(2) * x(2) + x(3) * x(3) - 5 * x(0) - 5 * x(1) - 21 * x(2) + 7 * x(3);
    g(0) = x.squaredNorm() + x(0) - x(1) + x(2) - x(3) - 8;
    g(1) = x(0) * x(0) + 2 * x(1) * x(1) + x(2) * x(2) + 2 * x(3) * x(3) - x(0) - x(3) - 10;
    g(2) = 2 * x(0) * x(0) + x(1) * x(1) + x(2) * x(2) + 2 * x(0) - x(1) - x(3) - 5;
    return true;
  }
};

// HS71: min x1 x4 (x1 + x2 + x3) + x3, x1 x2 x3 x4 >= 25, x1^2 + x2^2 + x3^2 + x4^2 = 40, 1 <= x <= 5;
// f* = 17.0140173 (HS); the bound x1 = 1, the product and the sphere are active.
struct hs71 {
  static constexpr int num_variables = 4;
  static constexpr int num_constraints = 1;
  static constexpr int num_inequalities = 1;
  static vec<4> lower_bounds() { return vec<4>::Constant(1); }
  static vec<4> upper_bounds() { return vec<4>::Constant(5); }
  bool evaluate(const vec<4>& x, double& f, vec<1>& c, vec<1>& g) const {
    f = x(0) * x(3) * (x(0) + x(1) + x(2)) + x(2);
    c(0) = x.squaredNorm() - 40;
    g(0) = 25 - x.prod();
    return true;
  }
};

// HS76: quadratic, three linear inequalities, x >= 0; x* = (3/11, 23/11, 0, 6/11), f* = -103/22. Only the first
// inequality and the bound x3 = 0 are active; grad f(x*) = (-5, -10, 14, -5) / 11 gives nu = (5/11, 0, 0).
struct hs76 {
  static constexpr int num_variables = 4;
  static constexpr int num_constraints = 0;
  static constexpr int num_inequalities = 3;
  static vec<4> lower_bounds() { return vec<4>::Zero(); }
  static vec<4> upper_bounds() { return vec<4>::Constant(inf); }
  bool evaluate(const vec<4>& x, double& f, vec<0>&, vec<3>& g) const {
    f = x(0) * x(0) + 0.5 * x(1) * x(1) + x(2) * x(2) + 0.5 * x(3) * x(3) - x(0) * x(2) + x(2) * x(3) - x(0) -
        3 * x(1) + x(2) - x(3);
    g(0) = x(0) + 2 * x(1) + x(2) + x(3) - 5;
    g(1) = 3 * x(0) + x(1) + 2 * x(2) - x(3) - 4;
    g(2) = 1.5 - x(1) - 4 * x(2);
    return true;
  }
};

// HS100: degree-6 polynomial objective, four polynomial inequalities; f* = 680.6300573 (HS), the first and the
// fourth inequality active.
struct hs100 : free_box<7, 0, 4> {
  bool evaluate(const vec<7>& x, double& f, vec<0>&, vec<4>& g) const {
    f = std::pow(x(0) - 10, 2) + 5 * std::pow(x(1) - 12, 2) + std::pow(x(2), 4) + 3 * std::pow(x(3) - 11, 2) +
        10 * std::pow(x(4), 6) + 7 * x(5) * x(5) + std::pow(x(6), 4) - 4 * x(5) * x(6) - 10 * x(5) - 8 * x(6);
    g(0) = 2 * x(0) * x(0) + 3 * std::pow(x(1), 4) + x(2) + 4 * x(3) * x(3) + 5 * x(4) - 127;
    g(1) = 7 * x(0) + 3 * x(1) + 10 * x(2) * x(2) + x(3) - x(4) - 282;
    g(2) = 23 * x(0) + x(1) * x(1) + 6 * x(5) * x(5) - 8 * x(6) - 196;
    g(3) = 4 * x(0) * x(0) + x(1) * x(1) - 3 * x(0) * x(1) + 2 * x(2) * x(2) + 5 * x(5) - 11 * x(6);
    return true;
  }
};

// HS118: separable quadratic cost over 5 periods of 3 variables, 24 ramp-rate inequalities (two-sided, 0 <= x_{t+1}
// - x_t + 7 <= 13 or 14) and 5 demand inequalities, box bounds; x* is integer, f* = 664.82045 exactly.
struct hs118 {
  static constexpr int num_variables = 15;
  static constexpr int num_constraints = 0;
  static constexpr int num_inequalities = 29;
  static vec<15> lower_bounds() {
    vec<15> lo = vec<15>::Zero();
    lo.head<3>() << 8, 43, 3;
    return lo;
  }
  static vec<15> upper_bounds() {
    vec<15> hi;
    hi << 21, 57, 16, 90, 120, 60, 90, 120, 60, 90, 120, 60, 90, 120, 60;
    return hi;
  }
  bool evaluate(const vec<15>& x, double& f, vec<0>&, vec<29>& g) const {
    f = 0.0;
    for (int k = 0; k < 5; ++k) {
      const double a = x(3 * k), b = x(3 * k + 1), c = x(3 * k + 2);
      f += 2.3 * a + 0.0001 * a * a + 1.7 * b + 0.0001 * b * b + 2.2 * c + 0.00015 * c * c;
    }
    const double upper[3] = {13, 14, 13};
    for (int j = 1; j <= 4; ++j) {
      for (int i = 0; i < 3; ++i) {
        const int row = 2 * (3 * (j - 1) + i);
        const double ramp = x(3 * j + i) - x(3 * (j - 1) + i) + 7;
        g(row) = -ramp;                 // ramp >= 0
        g(row + 1) = ramp - upper[i];   // ramp <= 13 or 14
      }
    }
    const double demand[5] = {60, 50, 70, 85, 100};
    for (int k = 0; k < 5; ++k) g(24 + k) = demand[k] - x.segment<3>(3 * k).sum();
    return true;
  }
};

TEST(GradientProjectionInequalities, HS21InactiveInequality) {
  const auto r = expect_hs<hs21>("HS21", vec<2>(-1, -1), vec<2>(2, 0), -99.96);
  EXPECT_EQ(r.x(0), 2.0);  // held exactly on its bound
  EXPECT_EQ(r.active_bounds, 1);
  EXPECT_EQ(r.active_inequalities, 0);
  EXPECT_EQ(r.inequality_multipliers(0), 0.0);
  EXPECT_NEAR(r.g(0), -10.0, x_tolerance * 10);  // g = 10 - 10 x1 + x2
}

TEST(GradientProjectionInequalities, HS35) {
  const auto r = expect_hs<hs35>("HS35", vec<3>::Constant(0.5), vec<3>(4.0 / 3, 7.0 / 9, 4.0 / 9), 1.0 / 9);
  EXPECT_EQ(r.active_inequalities, 1);
  EXPECT_NEAR(r.inequality_multipliers(0), 2.0 / 9, multiplier_tolerance);
}

TEST(GradientProjectionInequalities, HS43RosenSuzuki) {
  const auto r = expect_hs<hs43>("HS43", vec<4>::Zero(), vec<4>(0, 1, 2, -1), -44);
  EXPECT_EQ(r.active_inequalities, 2);
  EXPECT_NEAR(r.inequality_multipliers(0), 1.0, multiplier_tolerance);
  EXPECT_EQ(r.inequality_multipliers(1), 0.0);  // inactive (g2 = -1)
  EXPECT_NEAR(r.inequality_multipliers(2), 2.0, multiplier_tolerance);
}

TEST(GradientProjectionInequalities, HS71) {
  const auto r = expect_hs<hs71>("HS71", vec<4>(1, 5, 5, 1),
                                 vec<4>(1, 4.7429996372644171, 3.8211499841848739, 1.3794082931726724),
                                 17.014017289156302);
  EXPECT_EQ(r.x(0), 1.0);
  EXPECT_EQ(r.active_bounds, 1);
  EXPECT_EQ(r.active_inequalities, 1);
  // grad f = lambda grad c - nu grad g on the free variables (re-solved KKT system, see the file comment).
  EXPECT_NEAR(r.inequality_multipliers(0), 0.55229366012072683, multiplier_tolerance);
  EXPECT_NEAR(r.multipliers(0), -0.16146856677050584, multiplier_tolerance);
}

TEST(GradientProjectionInequalities, HS76) {
  const auto r = expect_hs<hs76>("HS76", vec<4>::Constant(0.5), vec<4>(3.0 / 11, 23.0 / 11, 0, 6.0 / 11),
                                 -103.0 / 22);
  EXPECT_EQ(r.active_bounds, 1);
  EXPECT_EQ(r.active_inequalities, 1);
  EXPECT_NEAR(r.inequality_multipliers(0), 5.0 / 11, multiplier_tolerance);
  EXPECT_EQ(r.inequality_multipliers(1), 0.0);
  EXPECT_EQ(r.inequality_multipliers(2), 0.0);
}

TEST(GradientProjectionInequalities, HS100) {
  const auto r = expect_hs<hs100>(
      "HS100", (vec<7>() << 1, 2, 0, 4, 0, 1, 1).finished(),
      (vec<7>() << 2.33049937287957, 1.951372372896889, -0.47754139238887163, 4.3657262336558102,
       -0.62448697052681741, 1.0381310186079583, 1.5942267116118685).finished(),
      680.63005737440215);
  EXPECT_EQ(r.active_inequalities, 2);
  EXPECT_NEAR(r.inequality_multipliers(0), 1.1397199591673761, multiplier_tolerance);
  EXPECT_EQ(r.inequality_multipliers(1), 0.0);
  EXPECT_EQ(r.inequality_multipliers(2), 0.0);
  EXPECT_NEAR(r.inequality_multipliers(3), 0.36861451718721141, multiplier_tolerance);
}

TEST(GradientProjectionInequalities, HS118) {
  vec<15> x0, xstar;
  x0 << 20, 55, 15, 20, 60, 20, 20, 60, 20, 20, 60, 20, 20, 60, 20;
  xstar << 8, 49, 3, 1, 56, 0, 1, 63, 6, 3, 70, 12, 5, 77, 18;
  expect_hs<hs118>("HS118", x0, xstar, 664.82045);
}

// Convex problems (convex f and g, linear c): every KKT point is the global optimum, so the solver must reach f*
// from any start. Starts spread over a box by a Weyl sequence (x0_i = lo_i + (hi_i - lo_i) frac(k sqrt(p_i)), p_i the
// i-th prime), infeasible ones included; this exercises adding, dropping and releasing in the active set.
template <class Problem>
void expect_global_from_many_starts(const char* name, const vec<Problem::num_variables>& lo,
                                    const vec<Problem::num_variables>& hi, double fstar) {
  constexpr int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47};
  static_assert(Problem::num_variables <= 15);
  for (int k = 1; k <= 10; ++k) {
    vec<Problem::num_variables> x0;
    for (int i = 0; i < Problem::num_variables; ++i) {
      const double w = k * std::sqrt(static_cast<double>(primes[i]));
      x0(i) = lo(i) + (hi(i) - lo(i)) * (w - std::floor(w));
    }
    const auto r = run(name, Problem{}, x0);
    EXPECT_EQ(r.status, status::converged) << name << " start " << k << ": " << r.message();
    EXPECT_NEAR(r.f, fstar, x_tolerance * std::max(1.0, std::abs(fstar))) << name << " start " << k;
  }
}

TEST(GradientProjectionInequalities, ConvexProblemsFromManyStarts) {
  expect_global_from_many_starts<hs21>("HS21 multi", vec<2>(-10, -50), vec<2>(50, 50), -99.96);
  expect_global_from_many_starts<hs35>("HS35 multi", vec<3>::Constant(-1), vec<3>::Constant(5), 1.0 / 9);
  expect_global_from_many_starts<hs43>("HS43 multi", vec<4>::Constant(-3), vec<4>::Constant(3), -44);
  expect_global_from_many_starts<hs76>("HS76 multi", vec<4>::Zero(), vec<4>::Constant(3), -103.0 / 22);
  expect_global_from_many_starts<hs118>("HS118 multi", hs118::lower_bounds(), hs118::upper_bounds(), 664.82045);
}

// --- failures ----------------------------------------------------------------------------------------------------

// x1^2 + x2^2 <= 1 and x1 >= 2 cannot both hold: the L1 violation max(0, x1^2 + x2^2 - 1) + max(0, 2 - x1) is at
// least 1 everywhere (its minimum, at (1, 0)), so the violation stays near 1.
struct disjoint_inequalities : free_box<2, 0, 2> {
  bool evaluate(const vec<2>& x, double& f, vec<0>&, vec<2>& g) const {
    f = x(0) + x(1);
    g(0) = x.squaredNorm() - 1;
    g(1) = 2 - x(0);
    return true;
  }
};

TEST(GradientProjectionInequalities, UnsatisfiableInequalitiesAreInfeasible) {
  const auto r = run("ineq infeas", disjoint_inequalities{}, vec<2>(0, 0));
  EXPECT_EQ(r.status, status::infeasible) << r.message();
  EXPECT_LT(r.iterations, 100);
  EXPECT_GT(r.constraint_violation, 0.5);  // max(g1, g2) >= 1/2 wherever g1 + g2 >= 1
}

// --- feasibility problem -----------------------------------------------------------------------------------------

// The feasibility problem of HS71 carries the inequality: from the standard start (product 25, sphere 52 - 40 = 12
// violated) and from a start that violates the product (1 * 2 * 2 * 2 = 8 < 25), restoration ends on c = 0, g <= 0.
TEST(GradientProjectionInequalities, FeasibilityProblemCarriesInequalities) {
  const hs71 p;
  const feasibility_problem<hs71> fp(p);
  static_assert(feasibility_problem<hs71>::num_inequalities == 1);
  for (const vec<4>& x0 : {vec<4>(1, 5, 5, 1), vec<4>(1, 2, 2, 2)}) {
    const auto r = run("HS71 feas", fp, x0);
    ASSERT_TRUE(r.converged()) << r.message();
    EXPECT_NEAR(r.x.squaredNorm(), 40.0, 1e-9);  // constraint_tolerance 1e-10, with a 10x margin for rounding
    EXPECT_LE(r.g(0), 1e-10);
    EXPECT_GE(r.x.prod(), 25.0 - 1e-10);
  }
}

// --- allocation --------------------------------------------------------------------------------------------------

// Fixed sizes, as in GradientProjectionBehaviour.NoHeapAllocationInSolve: solve() allocates nothing.
TEST(GradientProjectionInequalities, NoHeapAllocationInSolve) {
  const hs100 p;
  gradient_projection<hs100> solver(p, test_options<hs100>());
  const int failures_before = eigen_assert_failures;
  Eigen::internal::set_is_malloc_allowed(false);
  const auto r = solver.solve((vec<7>() << 1, 2, 0, 4, 0, 1, 1).finished());
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(eigen_assert_failures, failures_before) << "Eigen allocated on the heap (or an Eigen assertion failed)";
}

// The run-time sized solver (any_problem's) on HS71 (a held bound, an equality, an inequality in the working set),
// its feasibility problem (sizes passed through) and HS43 (three inequalities, no equality): the same doubles as the
// fixed-size one (see the HS40 case in gradient_projection_test.cpp for when that holds).
TEST(GradientProjectionInequalities, RunTimeSizesAreBitIdenticalToFixedSizes) {
  const Eigen::VectorXd x71 = vec<4>(1, 5, 5, 1);
  const hs71 fixed;
  const any_problem sized_at_run_time = fixed;
  EXPECT_EQ(trajectory(fixed, x71), trajectory(sized_at_run_time, x71));
  EXPECT_EQ(trajectory(feasibility_problem<hs71>(fixed), x71),
            trajectory(feasibility_problem<any_problem>(sized_at_run_time), x71));
  const Eigen::VectorXd x43 = vec<4>::Zero();
  EXPECT_EQ(trajectory(hs43{}, x43), trajectory(any_problem(hs43{}), x43));
}

}  // namespace
