// Tests of lvtraj::optimize::particle_swarm, solved through any_problem (sized at run time: one solver for every test
// problem) and, to compare the two, with fixed sizes.
//
// PSO is a stochastic global method: a run is deterministic for a given seed, but the accuracy it reaches varies
// from seed to seed. Every tolerance below is justified by a sweep over seeds 0..99 with the same settings (the
// worst case over those 100 runs is quoted), and the asserted tolerance leaves a margin above that worst case. The
// sweeps were run with fixed sizes; those runs' arithmetic is the same with run-time sizes (no norm of more than 2
// variables), so through any_problem they give the same doubles.
#include <lvtraj/optimize/pso.hpp>

#include "../optimize_gradient/any_problem.hpp"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace {

using lvtraj::optimize::particle_swarm;
using lvtraj::optimize::vector;
using lvtraj_test::any_problem;
using lvtraj_test::progress;
/// The solver of the tests; a fixed-size test problem converts to any_problem where it is solved.
using solver = particle_swarm<any_problem>;
constexpr double nan = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

// ---- test problems ----

template <int N>
struct rosenbrock {  // min 0 at (1, ..., 1); for N >= 4 a local minimum f ~ 3.98 near x_1 = -1
  static constexpr int num_variables = N;
  static constexpr int num_constraints = 0;
  vector<N> lower_bounds() const { return vector<N>::Constant(-5.0); }
  vector<N> upper_bounds() const { return vector<N>::Constant(10.0); }
  bool evaluate(const vector<N>& x, double& f, vector<0>& /*c*/) const {
    f = 0.0;
    for (int i = 0; i + 1 < N; ++i) {
      const double a = x[i + 1] - x[i] * x[i], b = 1.0 - x[i];
      f += 100.0 * a * a + b * b;
    }
    return true;
  }
};

template <int N>
struct rastrigin {  // min 0 at 0; 11^N local minima on [-5.12, 5.12]^N
  static constexpr int num_variables = N;
  static constexpr int num_constraints = 0;
  vector<N> lower_bounds() const { return vector<N>::Constant(-5.12); }
  vector<N> upper_bounds() const { return vector<N>::Constant(5.12); }
  bool evaluate(const vector<N>& x, double& f, vector<0>& /*c*/) const {
    f = 10.0 * N;
    for (int i = 0; i < N; ++i) f += x[i] * x[i] - 10.0 * std::cos(2.0 * std::numbers::pi * x[i]);
    return true;
  }
};

struct circle_line {  // min x^2 + y^2 s.t. x + y = 1: (0.5, 0.5), f = 0.5, lambda = 1
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 1;
  vector<2> lower_bounds() const { return vector<2>::Constant(-3.0); }
  vector<2> upper_bounds() const { return vector<2>::Constant(4.0); }
  bool evaluate(const vector<2>& x, double& f, vector<1>& c) const {
    f = x.squaredNorm();
    c[0] = x[0] + x[1] - 1.0;
    return true;
  }
};

struct impossible_constraint {  // c = x^2 + 1 never vanishes
  static constexpr int num_variables = 1;
  static constexpr int num_constraints = 1;
  vector<1> lower_bounds() const { return vector<1>::Constant(-1.0); }
  vector<1> upper_bounds() const { return vector<1>::Constant(1.0); }
  bool evaluate(const vector<1>& x, double& f, vector<1>& c) const {
    f = x[0];
    c[0] = x[0] * x[0] + 1.0;
    return true;
  }
};

struct box {  // configurable bounds, trivial objective
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  vector<2> lo = vector<2>::Constant(-1.0), hi = vector<2>::Constant(1.0);
  vector<2> lower_bounds() const { return lo; }
  vector<2> upper_bounds() const { return hi; }
  bool evaluate(const vector<2>& x, double& f, vector<0>& /*c*/) const {
    f = (x - vector<2>(0.25, -0.5)).squaredNorm();
    return true;
  }
};

struct nan_everywhere {
  static constexpr int num_variables = 3;
  static constexpr int num_constraints = 1;
  vector<3> lower_bounds() const { return vector<3>::Constant(-1.0); }
  vector<3> upper_bounds() const { return vector<3>::Constant(1.0); }
  bool evaluate(const vector<3>& x, double& f, vector<1>& c) const {
    f = nan;
    c[0] = x[0];
    return true;
  }
};

struct false_everywhere {
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  vector<2> lower_bounds() const { return vector<2>::Constant(-1.0); }
  vector<2> upper_bounds() const { return vector<2>::Constant(1.0); }
  bool evaluate(const vector<2>& /*x*/, double& f, vector<0>& /*c*/) const {
    f = 0.0;
    return false;
  }
};

struct nan_on_left_half {  // NaN (or a NaN constraint) for x < 0; min 0 at (0.5, 0.5) in the valid half
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  vector<2> lower_bounds() const { return vector<2>::Constant(-1.0); }
  vector<2> upper_bounds() const { return vector<2>::Constant(1.0); }
  bool evaluate(const vector<2>& x, double& f, vector<0>& /*c*/) const {
    f = x[0] < 0.0 ? nan : (x - vector<2>(0.5, 0.5)).squaredNorm();
    return true;
  }
};

struct throws_sometimes {
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  vector<2> lower_bounds() const { return vector<2>::Constant(-1.0); }
  vector<2> upper_bounds() const { return vector<2>::Constant(1.0); }
  bool evaluate(const vector<2>& x, double& f, vector<0>& /*c*/) const {
    if (x[0] > 0.9) throw std::runtime_error("simulation blew up");
    f = x.squaredNorm();
    return true;
  }
};

template <class S>
double inf_norm(const S& v) {
  return v.template lpNorm<Eigen::Infinity>();
}

// ---- convergence ----

TEST(ParticleSwarm, Rosenbrock2dSpso2011Defaults) {
  // Seeds 0..99 with the defaults: worst |x - 1|_inf = 1.3e-5, worst f = 4.4e-11, all converged in <= 577
  // iterations (the narrow valley limits x-accuracy to ~sqrt(f / curvature)). Asserted: 1e-4 and 1e-9.
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    solver::options o;
    o.seed = seed;
    const auto s = solver(o).solve(rosenbrock<2>{});
    EXPECT_EQ(s.status, solver::status::converged) << seed;
    EXPECT_TRUE(s.feasible);
    EXPECT_EQ(s.violation, 0.0);
    EXPECT_LT(inf_norm(s.x - vector<2>::Ones()), 1e-4) << seed;
    EXPECT_LT(s.f, 1e-9) << seed;
    EXPECT_EQ(s.evaluations, 40LL * (s.iterations + 1));
    EXPECT_EQ(s.failed_evaluations, 0);
  }
}

TEST(ParticleSwarm, Rosenbrock10dConstriction) {
  // 10-D Rosenbrock is hard for any PSO (long curved valley, a local minimum f ~ 3.98): with Clerc-Kennedy
  // constriction, ring topology, 50 particles and 4000 iterations (2e5 evaluations) seeds 0..99 give median
  // f = 0.12 and worst f = 0.62, never the local minimum (gbest topology falls into it in about 1 run in 4).
  // Asserted: f < 1 and x_1 > 0 (global basin); this is a reliability test, not a precision one.
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    auto o = solver::options::constriction();
    o.max_iterations = 4000;
    o.seed = seed;
    const auto s = solver(o).solve(rosenbrock<10>{});
    EXPECT_EQ(s.status, solver::status::iteration_limit) << seed;
    EXPECT_LT(s.f, 1.0) << seed;
    EXPECT_GT(s.x[0], 0.0) << seed;
  }
}

TEST(ParticleSwarm, Rastrigin2dSpso2011Defaults) {
  // Seeds 0..99 with the defaults all find the global minimum: worst |x|_inf = 1.7e-9. Asserted: 1e-6.
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    solver::options o;
    o.seed = seed;
    const auto s = solver(o).solve(rastrigin<2>{});
    EXPECT_EQ(s.status, solver::status::converged) << seed;
    EXPECT_LT(inf_norm(s.x), 1e-6) << seed;
    EXPECT_LT(s.f, 1e-10) << seed;
  }
}

TEST(ParticleSwarm, Rastrigin5dConstrictionLargeSwarm) {
  // 5-D Rastrigin has 11^5 local minima in the box; with 40-50 particles every variant ends in a local one (f ~ 1)
  // in a sizeable fraction of runs (SPSO-2011 defaults: most). Constriction + gbest + 200 particles: seeds 0..99
  // all reach the global minimum, worst
  // |x|_inf = 4.9e-9 (f = 0), <= 528 iterations. Asserted: 1e-6.
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    auto o = solver::options::constriction();
    o.swarm_size = 200;
    o.topology = solver::neighbourhood::global;
    o.seed = seed;
    const auto s = solver(o).solve(rastrigin<5>{});
    EXPECT_EQ(s.status, solver::status::converged) << seed;
    EXPECT_LT(inf_norm(s.x), 1e-6) << seed;
    EXPECT_LT(s.f, 1e-10) << seed;
  }
}

TEST(ParticleSwarm, EqualityConstrainedFeasibilityRules) {
  // The feasible set of an equality constraint is thin (|x + y - 1| <= 1e-6), so PSO refines along it slowly;
  // f is flat there (f - 0.5 = 2 d^2 at distance d from the optimum along the line). Seeds 0..99 with the
  // defaults: all feasible and converged, worst |f - 0.5| = 1.3e-4, worst |x - 0.5|_inf = 8.1e-3.
  // Asserted: 5e-4 and 2e-2 (a local NLP solver started from here does the rest).
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    solver::options o;
    o.seed = seed;
    const auto s = solver(o).solve(circle_line{});
    EXPECT_EQ(s.status, solver::status::converged) << seed;
    EXPECT_TRUE(s.feasible) << seed;
    EXPECT_LE(s.violation, o.constraint_tolerance);
    EXPECT_DOUBLE_EQ(std::abs(s.c[0]), s.violation);
    EXPECT_NEAR(s.f, 0.5, 5e-4) << seed;
    EXPECT_LT(inf_norm(s.x - vector<2>::Constant(0.5)), 2e-2) << seed;
  }
}

TEST(ParticleSwarm, EqualityConstrainedExactPenalty) {
  // phi = f + 10 |x + y - 1| (exact: 10 > |lambda| = 1). Seeds 0..99: all feasible, worst |f - 0.5| = 9.3e-5,
  // worst |x - 0.5|_inf = 6.8e-3. Asserted as above.
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    solver::options o;
    o.constraints = solver::constraint_handling::exact_penalty;
    o.seed = seed;
    const auto s = solver(o).solve(circle_line{});
    EXPECT_TRUE(s.feasible) << seed;
    EXPECT_NEAR(s.f, 0.5, 5e-4) << seed;
    EXPECT_LT(inf_norm(s.x - vector<2>::Constant(0.5)), 2e-2) << seed;
  }
}

TEST(ParticleSwarm, ImpossibleConstraintIsInfeasible) {
  solver::options o;
  o.max_iterations = 200;
  o.stagnation_iterations = 0;  // only the iteration limit ends the run
  const auto s = solver(o).solve(impossible_constraint{});
  EXPECT_EQ(s.status, solver::status::infeasible);
  EXPECT_FALSE(s.feasible);
  EXPECT_EQ(s.iterations, 200);
  // Deb's rules minimise the violation when nothing is feasible: viol = x^2 + 1 -> 1 at x = 0.
  EXPECT_NEAR(s.violation, 1.0, 1e-9);
  EXPECT_NEAR(s.x[0], 0.0, 1e-4);
}

// Reliability defect 8: stagnation used to be counted only after the epsilon schedule (T_c = 0.2 max_iterations),
// so max_iterations = 1e9 ran 2e8 iterations before the first count. Now every run whose swarm settles ends
// by stagnation, with a status that says whether it found a feasible point.
TEST(ParticleSwarm, HugeIterationBudgetEndsByStagnationWhenNothingIsFeasible) {
  solver::options o;
  o.max_iterations = 1'000'000'000;
  const auto s = solver(o).solve(impossible_constraint{});
  EXPECT_EQ(s.status, solver::status::stagnated_infeasible);
  EXPECT_FALSE(s.feasible);
  // The schedule is capped at T_c = epsilon_max_iterations = 1000, then 100 stagnant iterations (measured: 1100);
  // 5000 leaves room for a later improvement and is 4e4 times fewer than the 2e8 before the old first count.
  EXPECT_LT(s.iterations, 5000);
  EXPECT_NEAR(s.violation, 1.0, 1e-9);  // viol = x^2 + 1 -> 1 at x = 0, as above
}

TEST(ParticleSwarm, HugeIterationBudgetEndsByStagnationWithAFeasiblePoint) {
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    solver::options o;
    o.seed = seed;
    o.max_iterations = 1'000'000'000;
    const auto s = solver(o).solve(circle_line{});
    EXPECT_LT(s.iterations, 5000) << seed;  // measured 1154-1234 (T_c = 1000 + stagnation); the old count began at 2e8
    EXPECT_EQ(s.status, s.feasible ? solver::status::converged : solver::status::stagnated_infeasible) << seed;
    EXPECT_NEAR(s.f, 0.5, 5e-4) << seed;  // as in EqualityConstrainedFeasibilityRules: the schedule still works
  }
}

TEST(ParticleSwarm, DegenerateBoundFixesVariable) {
  box p;
  p.lo = vector<2>(0.75, -1.0);
  p.hi = vector<2>(0.75, 1.0);  // x fixed at 0.75
  const auto s = solver().solve(p);
  EXPECT_EQ(s.x[0], 0.75);
  EXPECT_NEAR(s.x[1], -0.5, 1e-6);
}

// ---- determinism ----

void expect_thread_count_invariant(solver::options o, const any_problem& p) {
  o.threads = 1;
  const auto ref = solver(o).solve(p);
  for (const int t : {2, 3, 4}) {
    o.threads = t;
    const auto s = solver(o).solve(p);
    EXPECT_EQ(s.status, ref.status) << t;
    EXPECT_EQ(s.iterations, ref.iterations) << t;
    EXPECT_EQ(s.evaluations, ref.evaluations) << t;
    EXPECT_EQ(s.f, ref.f) << t;  // bit-identical, not approximately equal
    EXPECT_EQ(s.violation, ref.violation) << t;
    for (int d = 0; d < p.variable_count(); ++d) EXPECT_EQ(s.x[d], ref.x[d]) << t << " " << d;
  }
}

TEST(ParticleSwarm, SameSeedSameResultForAnyThreadCount) {
  {
    solver::options o;
    o.max_iterations = 300;
    o.seed = 11;
    expect_thread_count_invariant(o, rosenbrock<10>{});
  }
  {
    auto o = solver::options::constriction();
    o.swarm_size = 37;  // not divisible by 2, 3, 4
    o.max_iterations = 300;
    o.seed = 12;
    expect_thread_count_invariant(o, rastrigin<5>{});
  }
  {
    solver::options o;
    o.seed = 13;
    expect_thread_count_invariant(o, circle_line{});
  }
  {
    solver::options o;
    o.swarm_size = 3;  // fewer particles than threads: threads are capped at the swarm size
    o.seed = 14;
    expect_thread_count_invariant(o, nan_on_left_half{});
  }
}

TEST(ParticleSwarm, DifferentSeedsDiffer) {
  solver::options a, b;
  a.max_iterations = b.max_iterations = 20;
  a.seed = 1;
  b.seed = 2;
  EXPECT_NE(solver(a).solve(rosenbrock<2>{}).x[0], solver(b).solve(rosenbrock<2>{}).x[0]);
}

// ---- bad input ----

void expect_invalid(const solver::options& o, const any_problem& p, const std::string& parameter) {
  try {
    solver(o).solve(p);
    ADD_FAILURE() << "no exception for " << parameter;
  } catch (const lvtraj::invalid_input& e) {
    EXPECT_EQ(e.parameter(), parameter) << e.what();
  }
}

TEST(ParticleSwarm, RejectsBadInput) {
  const solver::options good;
  box p;
  p.lo[1] = 2.0;  // > hi[1] = 1
  expect_invalid(good, p, "lower_bounds()[1]");  // above upper_bounds()[1]
  p = box{};
  p.hi[0] = inf;
  expect_invalid(good, p, "upper_bounds()[0]");
  p = box{};
  p.lo[1] = nan;
  expect_invalid(good, p, "lower_bounds()[1]");

  auto o = good;
  o.swarm_size = 0;
  expect_invalid(o, box{}, "particle_swarm::options::swarm_size");
  o = good;
  o.threads = 0;
  expect_invalid(o, box{}, "particle_swarm::options::threads");
  o = good;
  o.max_iterations = 0;
  expect_invalid(o, box{}, "particle_swarm::options::max_iterations");
  o = good;
  o.velocity_clamp = nan;
  expect_invalid(o, box{}, "particle_swarm::options::velocity_clamp");
  o = good;
  o.function_tolerance = -1.0;
  expect_invalid(o, box{}, "particle_swarm::options::function_tolerance");
  o = good;
  o.epsilon_max_iterations = -1;
  expect_invalid(o, box{}, "particle_swarm::options::epsilon_max_iterations");

  solver::options oc;
  oc.c_scale.setOnes(1);
  oc.c_scale[0] = 0.0;
  expect_invalid(oc, circle_line{}, "particle_swarm::options::c_scale[0]");
}

TEST(ParticleSwarm, NanEverywhereStopsQuicklyWithEvaluationFailed) {
  for (const int threads : {1, 2}) {
    solver::options o;
    o.threads = threads;
    int calls = 0;
    const auto s = solver(o).solve(nan_everywhere{}, progress([&](int, double f, double v) {
                                     ++calls;
                                     EXPECT_EQ(f, inf);
                                     EXPECT_EQ(v, inf);
                                   }));
    EXPECT_EQ(s.status, solver::status::evaluation_failed);
    EXPECT_EQ(s.iterations, o.max_failed_iterations);
    EXPECT_EQ(calls, s.iterations);
    EXPECT_EQ(s.evaluations, 40LL * (o.max_failed_iterations + 1));
    EXPECT_EQ(s.failed_evaluations, s.evaluations);
    EXPECT_FALSE(s.feasible);
    EXPECT_EQ(s.f, inf);
  }
  solver::options o;
  o.max_failed_iterations = 0;
  const auto s = solver(o).solve(false_everywhere{});
  EXPECT_EQ(s.status, solver::status::evaluation_failed);
  EXPECT_EQ(s.iterations, 0);
  EXPECT_EQ(s.evaluations, 40);
}

TEST(ParticleSwarm, NanOnHalfTheDomainStillConverges) {
  // Behaves like the smooth bowl it is on the valid half: seeds 0..99 all converge, worst |x - 0.5|_inf = 2.4e-10.
  // Asserted: 1e-6.
  for (const std::uint64_t seed : {1ULL, 2ULL, 3ULL}) {
    solver::options o;
    o.seed = seed;
    o.threads = 2;
    const auto s = solver(o).solve(nan_on_left_half{});
    EXPECT_EQ(s.status, solver::status::converged) << seed;
    EXPECT_GT(s.failed_evaluations, 0) << seed;  // the NaN half was visited ...
    EXPECT_TRUE(std::isfinite(s.f));             // ... but never poisoned the best
    EXPECT_LT(inf_norm(s.x - vector<2>::Constant(0.5)), 1e-6) << seed;
  }
}

TEST(ParticleSwarm, ExceptionsPropagateWithoutHanging) {
  for (const int threads : {1, 2, 3}) {
    solver::options o;
    o.threads = threads;
    EXPECT_THROW(solver(o).solve(throws_sometimes{}), std::runtime_error) << threads;
  }
  solver::options o;
  o.threads = 2;
  EXPECT_THROW(solver(o).solve(rosenbrock<2>{}, progress([](int it, double, double) {
                 if (it == 5) throw std::logic_error("stop");
               })),
               std::logic_error);
}

// ---- progress callback ----

TEST(ParticleSwarm, CallbackOncePerIterationWithNonIncreasingBest) {
  solver::options o;
  o.threads = 2;
  std::vector<double> best;
  int last = 0;
  const auto s = solver(o).solve(rastrigin<2>{}, progress([&](int it, double f, double v) {
                                   EXPECT_EQ(it, last + 1);
                                   last = it;
                                   EXPECT_EQ(v, 0.0);
                                   best.push_back(f);
                                 }));
  ASSERT_EQ(static_cast<int>(best.size()), s.iterations);
  for (std::size_t k = 1; k < best.size(); ++k) EXPECT_LE(best[k], best[k - 1]) << k;
  EXPECT_EQ(best.back(), s.f);
}

TEST(ParticleSwarm, ConstrainedCallbackNeverGetsWorseUnderDebRules) {
  solver::options o;
  const double tol = o.constraint_tolerance;
  double f0 = inf, v0 = inf;
  int calls = 0;
  const auto s = solver(o).solve(circle_line{}, progress([&](int, double f, double v) {
                                   ++calls;
                                   const bool feas0 = v0 <= tol, feas = v <= tol;
                                   EXPECT_TRUE(feas || !feas0);  // once feasible, stays feasible
                                   if (feas && feas0) {
                                     EXPECT_LE(f, f0);
                                   }
                                   if (!feas && !feas0) {
                                     EXPECT_LE(v, v0);
                                   }
                                   f0 = f;
                                   v0 = v;
                                 }));
  EXPECT_EQ(calls, s.iterations);
}

// ---- problems sized at run time (Eigen::Dynamic, optimize/concepts.hpp) ----

// The swarm's arithmetic does not depend on how the sizes are known: on these 2-variable problems the run-time
// sized solve (any_problem's, which solves the other tests) gives the same doubles (best x, c, f, violation, counts,
// personal bests), for both update rules and two threads. (Where Eigen sums a norm in another order for fixed and
// run-time sizes the last bits may differ: see tests/optimize_gradient.)
template <class F>
void expect_same_with_run_time_sizes(const F& fixed, bool constriction) {
  using fixed_options = typename particle_swarm<F>::options;
  auto of = constriction ? fixed_options::constriction() : fixed_options{};
  auto od = constriction ? solver::options::constriction() : solver::options{};
  of.threads = od.threads = 2;
  const auto a = particle_swarm<F>(of).solve(fixed);
  const auto b = solver(od).solve(any_problem(fixed));
  EXPECT_EQ(a.status, b.status);
  EXPECT_EQ(a.f, b.f);
  EXPECT_EQ(a.violation, b.violation);
  EXPECT_EQ(a.iterations, b.iterations);
  EXPECT_EQ(a.evaluations, b.evaluations);
  EXPECT_EQ(Eigen::VectorXd(a.x), b.x);
  EXPECT_EQ(Eigen::VectorXd(a.c), b.c);
  ASSERT_EQ(a.personal_bests.size(), b.personal_bests.size());
  for (std::size_t i = 0; i < a.personal_bests.size(); ++i)
    EXPECT_EQ(Eigen::VectorXd(a.personal_bests[i]), b.personal_bests[i]) << i;
}

TEST(ParticleSwarmRunTimeSizes, BitIdenticalToFixedSizes) {
  expect_same_with_run_time_sizes(rosenbrock<2>{}, false);
  expect_same_with_run_time_sizes(circle_line{}, true);
}

TEST(ParticleSwarmRunTimeSizes, BadSizesAreNamedErrors) {
  const auto expect_invalid = [](const any_problem& p, const solver::options& o, const char* parameter) {
    try {
      (void)solver(o).solve(p);
      ADD_FAILURE() << "no lvtraj::invalid_input for " << parameter;
    } catch (const lvtraj::invalid_input& e) {
      EXPECT_EQ(e.parameter(), parameter);
    }
  };
  any_problem p = circle_line{};
  p.lower = Eigen::VectorXd::Zero(3);
  expect_invalid(p, {}, "lower_bounds().size()");
  p.lower = Eigen::VectorXd::Constant(2, -3.0);
  solver::options o;
  o.c_scale = Eigen::VectorXd::Ones(2);
  expect_invalid(p, o, "particle_swarm::options::c_scale.size()");
}

}  // namespace
