// Tests of lvtraj::optimize::gradient_projection on Hock-Schittkowski problems and on purpose-built cases, solved
// through any_problem (sized at run time) and, where that is what is tested, with fixed sizes.
#include "test_support.hpp"

#include "simplex_projection.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <vector>

namespace {

using namespace lvtraj_test;
const double sqrt2 = std::numbers::sqrt2;

// --- Hock & Schittkowski (1981), equality-constrained problems -----------------------------------------------------

struct hs6 : free_box<2, 1> {
  bool evaluate(const vec<2>& x, double& f, vec<1>& c) const {
    f = (1 - x(0)) * (1 - x(0));
    c(0) = 10 * (x(1) - x(0) * x(0));
    return true;
  }
};
struct hs7 : free_box<2, 1> {
  bool evaluate(const vec<2>& x, double& f, vec<1>& c) const {
    f = std::log(1 + x(0) * x(0)) - x(1);
    c(0) = std::pow(1 + x(0) * x(0), 2) + x(1) * x(1) - 4;
    return true;
  }
};
struct hs27 : free_box<3, 1> {
  bool evaluate(const vec<3>& x, double& f, vec<1>& c) const {
    f = 0.01 * (x(0) - 1) * (x(0) - 1) + std::pow(x(1) - x(0) * x(0), 2);
    c(0) = x(0) + x(2) * x(2) + 1;
    return true;
  }
};
struct hs28 : free_box<3, 1> {
  bool evaluate(const vec<3>& x, double& f, vec<1>& c) const {
    f = std::pow(x(0) + x(1), 2) + std::pow(x(1) + x(2), 2);
    c(0) = x(0) + 2 * x(1) + 3 * x(2) - 1;
    return true;
  }
};
struct hs39 : free_box<4, 2> {
  bool evaluate(const vec<4>& x, double& f, vec<2>& c) const {
    f = -x(0);
    c(0) = x(1) - std::pow(x(0), 3) - x(2) * x(2);
    c(1) = x(0) * x(0) - x(1) - x(3) * x(3);
    return true;
  }
};
struct hs40 : free_box<4, 3> {
  bool evaluate(const vec<4>& x, double& f, vec<3>& c) const {
    f = -x(0) * x(1) * x(2) * x(3);
    c(0) = std::pow(x(0), 3) + x(1) * x(1) - 1;
    c(1) = x(0) * x(0) * x(3) - x(2);
    c(2) = x(3) * x(3) - x(1);
    return true;
  }
};
struct hs48 : free_box<5, 2> {
  bool evaluate(const vec<5>& x, double& f, vec<2>& c) const {
    f = std::pow(x(0) - 1, 2) + std::pow(x(1) - x(2), 2) + std::pow(x(3) - x(4), 2);
    c(0) = x.sum() - 5;
    c(1) = x(2) - 2 * (x(3) + x(4)) + 3;
    return true;
  }
};
struct hs51 : free_box<5, 3> {
  bool evaluate(const vec<5>& x, double& f, vec<3>& c) const {
    f = std::pow(x(0) - x(1), 2) + std::pow(x(1) + x(2) - 2, 2) + std::pow(x(3) - 1, 2) + std::pow(x(4) - 1, 2);
    c(0) = x(0) + 3 * x(1) - 4;
    c(1) = x(2) + x(3) - 2 * x(4);
    c(2) = x(1) - x(4);
    return true;
  }
};
struct hs52 : free_box<5, 3> {
  bool evaluate(const vec<5>& x, double& f, vec<3>& c) const {
    f = std::pow(4 * x(0) - x(1), 2) + std::pow(x(1) + x(2) - 2, 2) + std::pow(x(3) - 1, 2) + std::pow(x(4) - 1, 2);
    c(0) = x(0) + 3 * x(1);
    c(1) = x(2) + x(3) - 2 * x(4);
    c(2) = x(1) - x(4);
    return true;
  }
};
struct hs61 : free_box<3, 2> {
  bool evaluate(const vec<3>& x, double& f, vec<2>& c) const {
    f = 4 * x(0) * x(0) + 2 * x(1) * x(1) + 2 * x(2) * x(2) - 33 * x(0) + 16 * x(1) - 24 * x(2);
    c(0) = 3 * x(0) - 2 * x(1) * x(1) - 7;
    c(1) = 4 * x(0) - x(2) * x(2) - 11;
    return true;
  }
};
struct hs77 : free_box<5, 2> {
  bool evaluate(const vec<5>& x, double& f, vec<2>& c) const {
    f = std::pow(x(0) - 1, 2) + std::pow(x(0) - x(1), 2) + std::pow(x(2) - 1, 2) + std::pow(x(3) - 1, 4) +
        std::pow(x(4) - 1, 6);
    c(0) = x(0) * x(0) * x(3) + std::sin(x(3) - x(4)) - 2 * sqrt2;
    c(1) = x(1) + std::pow(x(2), 4) * x(3) * x(3) - 8 - sqrt2;
    return true;
  }
};
struct hs78 : free_box<5, 3> {
  bool evaluate(const vec<5>& x, double& f, vec<3>& c) const {
    f = x.prod();
    c(0) = x.squaredNorm() - 10;
    c(1) = x(1) * x(2) - 5 * x(3) * x(4);
    c(2) = std::pow(x(0), 3) + std::pow(x(1), 3) + 1;
    return true;
  }
};
struct hs79 : free_box<5, 3> {
  bool evaluate(const vec<5>& x, double& f, vec<3>& c) const {
    f = std::pow(x(0) - 1, 2) + std::pow(x(0) - x(1), 2) + std::pow(x(1) - x(2), 2) + std::pow(x(2) - x(3), 4) +
        std::pow(x(3) - x(4), 4);
    c(0) = x(0) + x(1) * x(1) + std::pow(x(2), 3) - 2 - 3 * sqrt2;
    c(1) = x(1) - x(2) * x(2) + x(3) + 2 - 2 * sqrt2;
    c(2) = x(0) * x(4) - 2;
    return true;
  }
};

template <class Problem>
void expect_hs(const char* name, const vec<Problem::num_variables>& x0, const vec<Problem::num_variables>& xstar,
               double fstar) {
  const Problem problem;
  const auto r = run(name, problem, x0);
  EXPECT_EQ(r.status, any_solver::status::converged) << r.message();
  for (int i = 0; i < Problem::num_variables; ++i) EXPECT_NEAR(r.x(i), xstar(i), x_tolerance) << name << " x" << i;
  EXPECT_NEAR(r.f, fstar, x_tolerance * std::max(1.0, std::abs(fstar))) << name;
  EXPECT_LE(r.constraint_violation, 1e-10);
  EXPECT_LT(r.iterations, 100);
}

// Reference solutions: Hock & Schittkowski (1981); for HS61, HS77, HS78, HS79 the KKT system was re-solved to
// 15 digits (mpmath, 40-digit Newton), the published values agree to their printed 7 digits.
TEST(GradientProjectionHS, HS6) { expect_hs<hs6>("HS6", vec<2>(-1.2, 1), vec<2>(1, 1), 0); }
TEST(GradientProjectionHS, HS7) { expect_hs<hs7>("HS7", vec<2>(2, 2), vec<2>(0, std::sqrt(3.0)), -std::sqrt(3.0)); }
TEST(GradientProjectionHS, HS27) { expect_hs<hs27>("HS27", vec<3>(2, 2, 2), vec<3>(-1, 1, 0), 0.04); }
TEST(GradientProjectionHS, HS28) { expect_hs<hs28>("HS28", vec<3>(-4, 1, 1), vec<3>(0.5, -0.5, 0.5), 0); }
TEST(GradientProjectionHS, HS39) { expect_hs<hs39>("HS39", vec<4>(2, 2, 2, 2), vec<4>(1, 1, 0, 0), -1); }
TEST(GradientProjectionHS, HS40) {
  const vec<4> xstar(std::pow(2.0, -1.0 / 3), std::pow(2.0, -0.5), std::pow(2.0, -11.0 / 12), std::pow(2.0, -0.25));
  expect_hs<hs40>("HS40", vec<4>::Constant(0.8), xstar, -0.25);
}
TEST(GradientProjectionHS, HS48) {
  expect_hs<hs48>("HS48", (vec<5>() << 3, 5, -3, 2, -2).finished(), vec<5>::Ones(), 0);
}
TEST(GradientProjectionHS, HS51) {
  expect_hs<hs51>("HS51", (vec<5>() << 2.5, 0.5, 2, -1, 0.5).finished(), vec<5>::Ones(), 0);
}
TEST(GradientProjectionHS, HS52) {
  expect_hs<hs52>("HS52", vec<5>::Constant(2), (vec<5>() << -33, 11, 180, -158, 11).finished() / 349, 1859.0 / 349);
}
TEST(GradientProjectionHS, HS61) {
  expect_hs<hs61>("HS61", vec<3>::Zero(), vec<3>(5.32677013556393, -2.11899863221898, 3.21046422535055),
                  -143.64614219778);
}
TEST(GradientProjectionHS, HS77) {
  expect_hs<hs77>("HS77", vec<5>::Constant(2),
                  (vec<5>() << 1.1661721897093, 1.1821113888027, 1.38025704314546, 1.50603627362305,
                   0.610920196043091).finished(),
                  0.241505128790179);
}
TEST(GradientProjectionHS, HS78) {
  expect_hs<hs78>("HS78", (vec<5>() << -2, 1.5, 2, -1, -1).finished(),
                  (vec<5>() << -1.71714357039438, 1.59570969018355, 1.82724575292719, -0.76364307818413,
                   -0.76364307818413).finished(),
                  -2.91970040896368);
}
TEST(GradientProjectionHS, HS79) {
  expect_hs<hs79>("HS79", vec<5>::Constant(2),
                  (vec<5>() << 1.19112745631105, 1.36260316496174, 1.47281793151209, 1.63501661916799,
                   1.67908143616641).finished(),
                  0.0787768208710569);
}

// --- multipliers -------------------------------------------------------------------------------------------------

// HS39: grad f = (-1,0,0,0) = l1 (-3,1,0,0) + l2 (2,-1,0,0) at x* = (1,1,0,0)  =>  l1 = l2 = 1.
TEST(GradientProjectionMultipliers, HS39Analytic) {
  const auto r = run("HS39 mult", hs39{}, vec<4>(2, 2, 2, 2));
  ASSERT_TRUE(r.converged());
  EXPECT_NEAR(r.multipliers(0), 1.0, 1e-6);
  EXPECT_NEAR(r.multipliers(1), 1.0, 1e-6);
}

// Equality QP  min 1/2 z'Hz + q'z  s.t.  A z = b  posed in badly scaled units: x = 1000 z, c = 1e4 (A z - b).
// KKT: H z + q = A' l, A z = b. With grad_x f = J_x' lambda_x and J_x = 1e4 A / 1000, lambda_x = l / 1e4.
struct scaled_qp : free_box<3, 2> {
  double b0 = 1.0, b1 = 0.0;
  static Eigen::Matrix3d H() { return Eigen::Vector3d(2, 4, 6).asDiagonal(); }
  static Eigen::Vector3d q() { return {1, -2, 0.5}; }
  static Eigen::Matrix<double, 2, 3> A() { return (Eigen::Matrix<double, 2, 3>() << 1, 1, 1, 1, -1, 0).finished(); }
  bool evaluate(const vec<3>& x, double& f, vec<2>& c) const {
    const Eigen::Vector3d z = x / 1000.0;
    f = 0.5 * z.dot(H() * z) + q().dot(z);
    c = 1e4 * (A() * z - Eigen::Vector2d(b0, b1));
    return true;
  }
};

TEST(GradientProjectionMultipliers, ScaledQuadraticMatchesKKTAndSensitivity) {
  scaled_qp qp;
  Eigen::Matrix<double, 5, 5> K = Eigen::Matrix<double, 5, 5>::Zero();
  K.topLeftCorner<3, 3>() = scaled_qp::H();
  K.topRightCorner<3, 2>() = -scaled_qp::A().transpose();
  K.bottomLeftCorner<2, 3>() = scaled_qp::A();
  Eigen::Matrix<double, 5, 1> rhs;
  rhs << -scaled_qp::q(), qp.b0, qp.b1;
  const Eigen::Matrix<double, 5, 1> kkt = K.fullPivLu().solve(rhs);

  auto opts = test_options();
  opts.x_scale.setConstant(3, 1000.0);
  opts.c_scale.setConstant(2, 1e4);
  const auto r = run("scaled QP", qp, vec<3>(3000, -1000, 500), opts);
  ASSERT_TRUE(r.converged()) << r.message();
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.x(i) / 1000.0, kkt(i), 1e-8);
  EXPECT_NEAR(r.multipliers(0), kkt(3) / 1e4, 1e-10);
  EXPECT_NEAR(r.multipliers(1), kkt(4) / 1e4, 1e-10);

  // lambda_k = d f* / d(offset of c_k): shift c_0 by delta (c_0 - delta = 0, i.e. b0 += delta / 1e4).
  const double delta = 1.0;
  scaled_qp plus = qp, minus = qp;
  plus.b0 += delta / 1e4;
  minus.b0 -= delta / 1e4;
  const double fp = run("scaled QP+", plus, r.x, opts).f;
  const double fm = run("scaled QP-", minus, r.x, opts).f;
  EXPECT_NEAR((fp - fm) / (2 * delta), r.multipliers(0), 1e-9);
}

// --- bounds ------------------------------------------------------------------------------------------------------

// min x1^2 + x2^2 + x3^2  s.t.  x1 + x2 + x3 = 3,  x1 >= 1.5:  x* = (1.5, 0.75, 0.75), lambda = 1.5, bound active.
struct bounded_sphere {
  static constexpr int num_variables = 3;
  static constexpr int num_constraints = 1;
  static vec<3> lower_bounds() { return vec<3>(1.5, -inf, -inf); }
  static vec<3> upper_bounds() { return vec<3>::Constant(inf); }
  bool evaluate(const vec<3>& x, double& f, vec<1>& c) const {
    f = x.squaredNorm();
    c(0) = x.sum() - 3;
    return true;
  }
};

TEST(GradientProjectionBounds, ActiveLowerBoundWithConstraint) {
  const auto r = run("bounded", bounded_sphere{}, vec<3>(2, 2, 2));
  ASSERT_TRUE(r.converged()) << r.message();
  EXPECT_EQ(r.x(0), 1.5);  // held exactly on the bound
  EXPECT_NEAR(r.x(1), 0.75, x_tolerance);
  EXPECT_NEAR(r.x(2), 0.75, x_tolerance);
  EXPECT_NEAR(r.multipliers(0), 1.5, 1e-6);
  EXPECT_EQ(r.active_bounds, 1);
}

// min x'x  s.t.  x1 + x2 + x3 = 3,  x >= 0:  x* = (1, 1, 1) inside the box, lambda = 2. Started on (or outside)
// the bounds, which must be released.
struct nonnegative_sphere {
  static constexpr int num_variables = 3;
  static constexpr int num_constraints = 1;
  static vec<3> lower_bounds() { return vec<3>::Zero(); }
  static vec<3> upper_bounds() { return vec<3>::Constant(inf); }
  bool evaluate(const vec<3>& x, double& f, vec<1>& c) const {
    f = x.squaredNorm();
    c(0) = x.sum() - 3;
    return true;
  }
};

TEST(GradientProjectionBounds, BoundsAtTheStartAreReleased) {
  for (const vec<3>& x0 : {vec<3>(0, 3, 0), vec<3>(-1, 4, -2)}) {  // the second is projected onto the box first
    const auto r = run("release", nonnegative_sphere{}, x0);
    ASSERT_TRUE(r.converged()) << r.message();
    for (int i = 0; i < 3; ++i) EXPECT_NEAR(r.x(i), 1.0, x_tolerance);
    EXPECT_NEAR(r.multipliers(0), 2.0, 1e-6);
    EXPECT_EQ(r.active_bounds, 0);
  }
}

// HS4 (no constraints, both bounds active): f = (x1 + 1)^3 / 3 + x2, x1 >= 1, x2 >= 0;  x* = (1, 0), f* = 8/3.
struct hs4 {
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  static vec<2> lower_bounds() { return vec<2>(1, 0); }
  static vec<2> upper_bounds() { return vec<2>::Constant(inf); }
  bool evaluate(const vec<2>& x, double& f, vec<0>&) const {
    f = std::pow(x(0) + 1, 3) / 3 + x(1);
    return true;
  }
};

TEST(GradientProjectionBounds, HS4UnconstrainedBothBoundsActive) {
  const auto r = run("HS4", hs4{}, vec<2>(1.125, 0.125));
  ASSERT_TRUE(r.converged()) << r.message();
  EXPECT_EQ(r.x(0), 1.0);
  EXPECT_EQ(r.x(1), 0.0);
  EXPECT_NEAR(r.f, 8.0 / 3.0, 1e-12);
  EXPECT_EQ(r.active_bounds, 2);
}

// Rosenbrock with x1 <= 0.5 (no constraints): x* = (0.5, 0.25), f* = 0.25.
struct bounded_rosenbrock {
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  static vec<2> lower_bounds() { return vec<2>::Constant(-inf); }
  static vec<2> upper_bounds() { return vec<2>(0.5, inf); }
  bool evaluate(const vec<2>& x, double& f, vec<0>&) const {
    f = 100 * std::pow(x(1) - x(0) * x(0), 2) + std::pow(1 - x(0), 2);
    return true;
  }
};

TEST(GradientProjectionBounds, BoundedRosenbrock) {
  const auto r = run("Rosenbrock", bounded_rosenbrock{}, vec<2>(-1.2, 1));
  ASSERT_TRUE(r.converged()) << r.message();
  EXPECT_EQ(r.x(0), 0.5);
  EXPECT_NEAR(r.x(1), 0.25, x_tolerance);
  EXPECT_NEAR(r.f, 0.25, 1e-10);
}

// --- failures ----------------------------------------------------------------------------------------------------

// x1^2 + x2^2 = -1 has no solution; the violation is stationary at x = 0 (J'c = 2x c = 0).
struct infeasible_circle : free_box<2, 1> {
  bool evaluate(const vec<2>& x, double& f, vec<1>& c) const {
    f = std::pow(x(0) - 1, 2) + std::pow(x(1) - 2, 2);
    c(0) = x.squaredNorm() + 1;
    return true;
  }
};

TEST(GradientProjectionFailures, InfeasibleConstraint) {
  const auto r = run("infeasible", infeasible_circle{}, vec<2>(1, 1));
  EXPECT_EQ(r.status, any_solver::status::infeasible) << r.message();
  EXPECT_LT(r.iterations, 100);
  EXPECT_GE(r.constraint_violation, 1.0 - 1e-12);
}

// x in [0, 1], constraint x + 1 = 0: infeasible because of the box.
struct infeasible_box {
  static constexpr int num_variables = 1;
  static constexpr int num_constraints = 1;
  static vec<1> lower_bounds() { return vec<1>::Constant(0); }
  static vec<1> upper_bounds() { return vec<1>::Constant(1); }
  bool evaluate(const vec<1>& x, double& f, vec<1>& c) const {
    f = x(0) * x(0);
    c(0) = x(0) + 1;
    return true;
  }
};

TEST(GradientProjectionFailures, InfeasibleBecauseOfBounds) {
  const auto r = run("infeas. box", infeasible_box{}, vec<1>::Constant(0.7));
  EXPECT_EQ(r.status, any_solver::status::infeasible) << r.message();
  EXPECT_EQ(r.x(0), 0.0);
  EXPECT_LT(r.iterations, 20);
}

// evaluate() fails for x1 < 0 (e.g. a simulation that cannot start).
struct fails_left : free_box<2, 1> {
  bool evaluate(const vec<2>& x, double& f, vec<1>& c) const {
    if (x(0) < 0) return false;
    f = x.squaredNorm();
    c(0) = x(0) + x(1) - 1;
    return true;
  }
};

TEST(GradientProjectionFailures, EvaluationFailsAtStart) {
  const auto r = run("fail x0", fails_left{}, vec<2>(-1, 0));
  EXPECT_EQ(r.status, any_solver::status::evaluation_failed);
  EXPECT_EQ(r.function_evaluations, 1);
  EXPECT_EQ(r.iterations, 0);
}

// A NaN from evaluate() counts as a failure too.
struct nan_objective : free_box<1, 0> {
  bool evaluate(const vec<1>&, double& f, vec<0>&) const {
    f = std::numeric_limits<double>::quiet_NaN();
    return true;
  }
};

TEST(GradientProjectionFailures, NaNAtStartIsEvaluationFailure) {
  const auto r = run("NaN x0", nan_objective{}, vec<1>::Zero());
  EXPECT_EQ(r.status, any_solver::status::evaluation_failed);
}

// A trial point that cannot be evaluated is treated as merit = +inf: the line search backtracks past it.
// f = (x1 - 1)^2 + (x2 - 1)^2, x1 + x2 = 2, evaluate() fails for x1 > 2; the first (Jacob) step from (-5, 0)
// would land at x1 ~ 4.
struct fails_right : free_box<2, 1> {
  bool evaluate(const vec<2>& x, double& f, vec<1>& c) const {
    if (x(0) > 2) return false;
    f = std::pow(x(0) - 1, 2) + std::pow(x(1) - 1, 2);
    c(0) = x(0) + x(1) - 2;
    return true;
  }
};

TEST(GradientProjectionFailures, FailedTrialPointIsBacktracked) {
  const auto r = run("fail trial", fails_right{}, vec<2>(-5, 0));
  ASSERT_TRUE(r.converged()) << r.message();
  EXPECT_NEAR(r.x(0), 1.0, x_tolerance);
  EXPECT_NEAR(r.x(1), 1.0, x_tolerance);
}

TEST(GradientProjectionFailures, IterationLimit) {
  auto opts = test_options();
  opts.max_iterations = 3;
  const auto r = run("limit", hs6{}, vec<2>(-1.2, 1), opts);
  EXPECT_EQ(r.status, any_solver::status::iteration_limit);
  EXPECT_EQ(r.iterations, 3);
  EXPECT_TRUE(std::isfinite(r.projected_gradient_norm));  // derivatives are evaluated at the final point
}

// Deterministic "noise" of amplitude 1e-7 on a quadratic: the finite-difference gradient is wrong by ~1e-3, so
// ||Pg|| <= 1e-10 is unreachable and the line search eventually finds no decrease -> stalled (feasible).
struct noisy_bowl : free_box<2, 1> {
  bool evaluate(const vec<2>& x, double& f, vec<1>& c) const {
    f = std::pow(x(0) - 1, 2) + std::pow(x(1) - 1, 2) + 1e-7 * std::pow(std::sin(1e7 * x(0) + 3e7 * x(1)), 2);
    c(0) = x(0) - x(1);
    return true;
  }
};

TEST(GradientProjectionFailures, NoisyObjectiveStalls) {
  auto opts = test_options();
  opts.optimality_tolerance = 1e-10;
  opts.function_noise = 0.0;
  opts.max_iterations = 1000;
  const auto r = run("stalled", noisy_bowl{}, vec<2>(3, 3), opts);
  EXPECT_EQ(r.status, any_solver::status::stalled) << r.message();
  EXPECT_NEAR(r.x(0), 1.0, 1e-3);
  EXPECT_LE(r.constraint_violation, 1e-10);
}

// --- input validation --------------------------------------------------------------------------------------------

struct crossed_bounds {
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 1;
  static vec<2> lower_bounds() { return vec<2>(0, 2); }
  static vec<2> upper_bounds() { return vec<2>(1, 1); }
  bool evaluate(const vec<2>& x, double& f, vec<1>& c) const {
    f = x.squaredNorm();
    c(0) = x.sum() - 1;
    return true;
  }
};

TEST(GradientProjectionValidation, LowerAboveUpperThrows) {
  const any_problem p = crossed_bounds{};
  any_solver solver(p);
  EXPECT_THROW((void)solver.solve(vec<2>(0.5, 1)), lvtraj::invalid_input);
  try {
    (void)solver.solve(vec<2>(0.5, 1));
  } catch (const lvtraj::invalid_input& e) {
    EXPECT_EQ(e.parameter(), "lower_bounds()[1]");
    EXPECT_EQ(e.value(), 2.0);
  }
}

TEST(GradientProjectionValidation, BadStartAndOptionsThrow) {
  const any_problem p = hs28{};
  any_solver solver(p);
  EXPECT_THROW((void)solver.solve(vec<3>(0, std::nan(""), 0)), lvtraj::invalid_input);
  EXPECT_THROW((void)solver.solve(vec<3>(0, inf, 0)), lvtraj::invalid_input);

  using opts_t = any_solver::options;
  const auto rejects = [&](auto&& modify) {
    opts_t o;
    modify(o);
    EXPECT_THROW((any_solver(p, o)), lvtraj::invalid_input);
  };
  rejects([](opts_t& o) { o.optimality_tolerance = 0; });
  rejects([](opts_t& o) { o.constraint_tolerance = -1e-8; });
  rejects([](opts_t& o) {
    o.x_scale.setOnes(3);
    o.x_scale(1) = 0;
  });
  rejects([](opts_t& o) {
    o.c_scale.setOnes(1);
    o.c_scale(0) = std::nan("");
  });
  rejects([](opts_t& o) { o.max_iterations = -1; });
  rejects([](opts_t& o) { o.fd_relative_step = -1e-6; });
  rejects([](opts_t& o) { o.armijo = 0.7; });
  rejects([](opts_t& o) { o.max_line_search_steps = 0; });
  rejects([](opts_t& o) { o.threads = 0; });
}

// --- behaviour ---------------------------------------------------------------------------------------------------

TEST(GradientProjectionBehaviour, ParallelFiniteDifferencesGiveTheSameIterates) {
  // Each variable's partial is the same computation on whichever thread runs it: the iterates, the evaluation
  // count and the multipliers are bit-identical for 1, 2, 3 and 8 threads (8 > num_variables: capped at 5).
  const any_problem p = hs78{};
  auto o = test_options();
  const auto serial = any_solver(p, o).solve(vec<5>(-2, 1.5, 2, -1, -1));
  ASSERT_TRUE(serial.converged()) << serial.message();
  for (const int threads : {2, 3, 8}) {
    o.threads = threads;
    const auto r = any_solver(p, o).solve(vec<5>(-2, 1.5, 2, -1, -1));
    EXPECT_EQ(r.status, serial.status) << threads;
    EXPECT_EQ(r.iterations, serial.iterations) << threads;
    EXPECT_EQ(r.function_evaluations, serial.function_evaluations) << threads;
    EXPECT_EQ(r.f, serial.f) << threads;
    for (int i = 0; i < 5; ++i) EXPECT_EQ(r.x[i], serial.x[i]) << threads << " x" << i;
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.multipliers[k], serial.multipliers[k]) << threads << " lambda" << k;
  }
}

TEST(GradientProjectionBehaviour, CallbackSeesEveryIterate) {
  const any_problem p = hs7{};
  any_solver solver(p, test_options());
  std::vector<int> seen;
  double last_violation = -1;
  const auto r = solver.solve(vec<2>(2, 2), progress([&](int k, double, double violation) {
                                seen.push_back(k);
                                last_violation = violation;
                              }));
  ASSERT_TRUE(r.converged());
  ASSERT_EQ(static_cast<int>(seen.size()), r.iterations + 1);
  for (int k = 0; k <= r.iterations; ++k) EXPECT_EQ(seen[static_cast<std::size_t>(k)], k);
  EXPECT_EQ(last_violation, r.constraint_violation);
}

TEST(GradientProjectionBehaviour, IdentityMetricIsJacobsMethod) {
  // quasi_newton = false: plain projected gradient + restoration. On HS28 (quadratic f, linear c) it converges
  // linearly; the BFGS metric must need far fewer iterations.
  auto opts = test_options();
  opts.quasi_newton = false;
  opts.max_iterations = 5000;
  const auto jacob = run("HS28 Jacob", hs28{}, vec<3>(-4, 1, 1), opts);
  ASSERT_TRUE(jacob.converged()) << jacob.message();
  EXPECT_NEAR(jacob.x(0), 0.5, 1e-6);
  const auto bfgs = run("HS28 BFGS", hs28{}, vec<3>(-4, 1, 1));
  EXPECT_LT(bfgs.iterations, jacob.iterations);
}

TEST(GradientProjectionBehaviour, ForwardDifferences) {
  // Forward differences with h = 1e-5: gradient error ~1e-5, so only ~1e-5 accuracy is expected.
  auto opts = any_solver::options{};
  opts.differences = any_solver::difference_scheme::forward;
  opts.optimality_tolerance = 1e-5;
  const auto r = run("HS7 forward", hs7{}, vec<2>(2, 2), opts);
  ASSERT_TRUE(r.converged()) << r.message();
  EXPECT_NEAR(r.x(1), std::sqrt(3.0), 1e-4);
  EXPECT_NEAR(r.f, -std::sqrt(3.0), 1e-4);
}

// Fixed sizes: every vector and matrix of the solve is a fixed-size member of the solver, and solve() (its summary
// included) allocates nothing.
TEST(GradientProjectionBehaviour, NoHeapAllocationInSolve) {
  const hs40 p;
  gradient_projection<hs40> solver(p, test_options<hs40>());
  const int failures_before = eigen_assert_failures;
  Eigen::internal::set_is_malloc_allowed(false);
  const auto r = solver.solve(vec<4>::Constant(0.8));
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(r.converged());
  EXPECT_EQ(eigen_assert_failures, failures_before) << "Eigen allocated on the heap (or an Eigen assertion failed)";
}

// --- problems sized at run time (Eigen::Dynamic, optimize/concepts.hpp) -------------------------------------------

// The run-time sized solver (any_problem's, which solves the other tests) makes the fixed-size one's operations in the
// same order, so on HS40 every iterate, f, the multipliers and the evaluation counts are the same doubles. That holds
// where Eigen's fixed-size and run-time kernels add in the same order, as for these 4 variables and 3 constraints:
// Eigen sums a fixed-size reduction by halves (3 terms: a0 + (a1 + a2)) and a run-time one from the left
// ((a0 + a1) + a2), so on HS27, 35, 77, 78 and 79 (3 or 5 variables) the two differ by rounding (measured: at most
// 4e-12 relative, same iteration and evaluation counts).
TEST(GradientProjectionRunTimeSizes, HS40IsBitIdenticalToFixedSizes) {
  const Eigen::VectorXd x0 = vec<4>::Constant(0.8);
  EXPECT_EQ(trajectory(hs40{}, x0), trajectory(any_problem(hs40{}), x0));
}

TEST(GradientProjectionRunTimeSizes, SimplexProjectionWith200Variables) {
  constexpr int n = 200;  // past the ~120 variables of Eigen's 128 KiB limit on a fixed-size object
  const simplex_projection p(n);
  const auto r = run("simplex 200", p, Eigen::VectorXd::Constant(n, 1.0 / n));
  ASSERT_TRUE(r.converged()) << r.message();
  const double tau = p.threshold();
  // f is quadratic: central differences are exact but for rounding (eps |f| / h ~ 1e-14); the solve stops at
  // ||P g||_inf <= 1e-8, which leaves x within ~1e-8 / 2 (the curvature is 2) of x*: 1e-7 is a 20x margin.
  int at_bound = 0;
  for (int i = 0; i < n; ++i) {
    EXPECT_NEAR(r.x(i), std::max(p.a(i) - tau, 0.0), 1e-7) << "x" << i;
    if (p.a(i) <= tau) ++at_bound;
  }
  EXPECT_GT(at_bound, 50);  // the problem exercises the active set: about 60 variables sit on x_i = 0
  EXPECT_EQ(r.active_bounds, at_bound);
  // lambda = -2 tau from least squares over the ~140 free variables, each partial within ~1e-8: 1e-6.
  EXPECT_NEAR(r.multipliers(0), -2.0 * tau, 1e-6);
  EXPECT_LE(r.constraint_violation, 1e-10);  // the tests' constraint_tolerance
}

// Sizes given by hand, to test their checks: n variables (variable_count()), one equality of a fixed size; the test
// then makes any_problem's copy of them wrong.
struct sized_by_hand {
  static constexpr int num_variables = Eigen::Dynamic;
  static constexpr int num_constraints = 1;
  [[nodiscard]] int variable_count() const { return n; }
  [[nodiscard]] const Eigen::VectorXd& lower_bounds() const { return lower; }
  [[nodiscard]] const Eigen::VectorXd& upper_bounds() const { return upper; }
  bool evaluate(const Eigen::VectorXd& x, double& f, vec<1>& c) const {
    f = x.squaredNorm();
    c(0) = x.sum() - 1;
    return true;
  }
  int n = 2;
  Eigen::VectorXd lower = Eigen::VectorXd::Zero(2), upper = Eigen::VectorXd::Ones(2);
};

TEST(GradientProjectionRunTimeSizes, BadSizesAreNamedErrors) {
  using solver = any_solver;
  const auto expect_invalid = [](auto&& make_or_solve, const char* parameter) {
    try {
      make_or_solve();
      ADD_FAILURE() << "no lvtraj::invalid_input for " << parameter;
    } catch (const lvtraj::invalid_input& e) {
      EXPECT_EQ(e.parameter(), parameter);
    }
  };
  any_problem p = sized_by_hand{};
  p.n = -3;
  expect_invalid([&] { solver s(p); }, "variable_count()");
  p.n = 3;  // the bounds keep 2 entries
  expect_invalid([&] { (void)solver(p).solve(Eigen::VectorXd::Zero(3)); }, "lower_bounds().size()");
  p.n = 2;
  p.upper = Eigen::VectorXd::Ones(3);
  expect_invalid([&] { (void)solver(p).solve(Eigen::VectorXd::Zero(2)); }, "upper_bounds().size()");
  p.upper = Eigen::VectorXd::Ones(2);
  expect_invalid([&] { (void)solver(p).solve(Eigen::VectorXd::Zero(5)); }, "x0.size()");
  solver::options o;
  o.x_scale = Eigen::VectorXd::Ones(3);
  expect_invalid([&] { solver s(p, o); }, "gradient_projection::options::x_scale.size()");
  o.x_scale = Eigen::VectorXd();  // empty: all ones
  // With the sizes right it solves: min |x|^2 s.t. x1 + x2 = 1 is x = (1/2, 1/2), within x_tolerance.
  const auto r = solver(p, o).solve(Eigen::VectorXd::Zero(2));
  ASSERT_TRUE(r.converged()) << r.message();
  EXPECT_NEAR(r.x(0), 0.5, x_tolerance);
  EXPECT_NEAR(r.x(1), 0.5, x_tolerance);
}

TEST(GradientProjectionRunTimeSizes, NoHeapAllocationInSolveInto) {
  // Every vector and matrix is sized when the solver is made; solve_into with a summary from make_summary() then
  // allocates nothing through Eigen (tests/allocation counts every operator new).
  constexpr int n = 50;
  const any_problem p = simplex_projection(n);
  any_solver solver(p, test_options());
  auto out = solver.make_summary();
  const Eigen::VectorXd x0 = Eigen::VectorXd::Constant(n, 1.0 / n);
  const int failures_before = eigen_assert_failures;
  Eigen::internal::set_is_malloc_allowed(false);
  solver.solve_into(x0, out);
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_TRUE(out.converged()) << out.message();
  EXPECT_EQ(eigen_assert_failures, failures_before) << "Eigen allocated on the heap (or an Eigen assertion failed)";
}

}  // namespace
