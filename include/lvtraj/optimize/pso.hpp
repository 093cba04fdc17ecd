#pragma once
/// \file Particle swarm optimisation (PSO) for a bounded, equality-constrained problem (see concepts.hpp).
///
/// A derivative-free, stochastic, global method: it needs only `evaluate`, tolerates failed evaluations, and is
/// used to find a good starting point for a local NLP solver, or on its own for small, noisy or multi-modal problems.
///
/// Usage:
/// \code
///   using solver = lvtraj::optimize::particle_swarm<my_problem>;
///   solver::options opt;                 // SPSO-2011 defaults; or solver::options::constriction()
///   opt.threads = 4;  opt.seed = 7;
///   const solver::summary s = solver(opt).solve(problem, [](int it, double f, double viol) { ... });
///   if (s.feasible) use(s.x);
/// \endcode
///
/// ## Algorithms (`options::rule`)
///   - `spso2011` (default): Standard PSO 2011. Reference: M. Clerc, "Standard Particle Swarm Optimisation",
///     technical report HAL-00764996, 2012 ("SPSO-2011 descriptor"). Rotation-invariant: the new position is drawn
///     uniformly in a hypersphere around the centre of gravity G of x, x+c1 U(p-x), x+c2 U(l-x).
///     Defaults from that descriptor: swarm size 40, w = 1/(2 ln 2) ~ 0.7213, c1 = c2 = 1/2 + ln 2 ~ 1.1931,
///     adaptive random topology with K = 3 informants. One deliberate deviation: updates are synchronous (the
///     descriptor moves particles asynchronously in random order), which is what makes the result independent of
///     the thread count.
///   - `constriction`: the Clerc–Kennedy constriction PSO. Reference: M. Clerc, J. Kennedy, "The particle swarm –
///     explosion, stability, and convergence in a multidimensional complex space", IEEE TEC 6(1), 2002:
///     chi = 0.7298, phi = 4.1, i.e. w = chi = 0.7298 and c1 = c2 = chi * 2.05 = 1.49618. `options::constriction()`
///     also selects the ring topology and 50 particles recommended with it by D. Bratton, J. Kennedy, "Defining a
///     standard for particle swarm optimization", IEEE SIS 2007.
///
/// ## Velocity clamping
/// `options::velocity_clamp` = alpha limits |v_d| <= alpha (u_d - l_d) (V_max = X_max with alpha = 1, the setting
/// R. Eberhart, Y. Shi, "Comparing inertia weights and constriction factors in PSO", CEC 2000, recommend together
/// with constriction). SPSO-2011 itself has no clamping; alpha = 1 is only a safety net (a longer step would be cut
/// by the confinement anyway, but would keep its huge velocity); +infinity disables it.
///
/// ## Bound handling
/// SPSO-2011 confinement (Clerc 2012), for both rules: a coordinate leaving [l_d, u_d] is set to
/// the violated bound and its velocity is reversed and halved, v_d <- -0.5 v_d. Hence `evaluate` is only ever called
/// inside the box. All bounds must be finite (PSO samples the box uniformly at start).
///
/// ## Equality constraints c(x) = 0
/// The violation of a point is the max-norm of the normalised residuals, viol(x) = max_i |c_i(x)| / c_scale_i.
/// A point is *feasible* when viol(x) <= constraint_tolerance.
///   - `feasibility_rules` (default): Deb's rules (K. Deb, "An efficient constraint handling method for genetic
///     algorithms", CMAME 186, 2000) with the epsilon-level relaxation of T. Takahama, S. Sakai, "Constrained
///     optimization by the epsilon constrained differential evolution with gradient-based mutation and feasible
///     elites", CEC 2006: a point a is better than b if both have viol <= eps (or equal viol) and f_a < f_b,
///     otherwise if viol_a < viol_b (Takahama & Sakai 2006, epsilon-level comparison). eps starts at the violation
///     of the 20%-best initial point and decreases as eps_k = eps_0 (1 - k/T_c)^cp (Takahama & Sakai 2006) to
///     constraint_tolerance at iteration T_c = min(epsilon_fraction * max_iterations, epsilon_max_iterations),
///     cp = epsilon_exponent (defaults 0.2, 1000 and 5). Stagnation is counted from T_c on, and a stagnant run
///     ends feasible (converged) or not (stagnated_infeasible), so every run ends. Equality constraints make the feasible set thin; starting with a wide eps lets the
///     swarm approach it from the side of low f (without it, on x^2 + y^2 s.t. x + y = 1 the swarm keeps the first
///     feasible point it meets, often a box corner). epsilon_fraction = 0 gives plain Deb rules with tolerance.
///     The default tolerance 1e-6 (on normalised residuals) suits PSO's use as a global first stage.
///   - `exact_penalty`: particles are ranked by phi(x) = f(x) + penalty_weight * viol(x), the (non-smooth) exact
///     penalty whose minimiser is the constrained one once penalty_weight > sum_i |lambda_i| c_scale_i
///     (Nocedal & Wright, Numerical Optimization, 2nd ed., sect. 17.2, with the max-norm whose dual is the 1-norm).
///     Too large a weight makes the valley along c = 0 steep and slows the swarm (on x^2 + y^2, x + y = 1, weight
///     10 is 5x more accurate than 100 for the same budget); default 10.
/// Independently of the method, the reported best is the best point ever evaluated under Deb's rules with
/// eps = constraint_tolerance (feasibility_rules) or under phi (exact_penalty); for an unconstrained problem it is
/// the lowest f seen.
///
/// ## Failed evaluations
/// `evaluate` returning false, or writing a non-finite f or c (f and c are preset to NaN, so a forgotten output
/// also counts), is a failed evaluation: that point gets f = viol = +inf (worst rank) and can never become a
/// personal, neighbourhood or global best, so it cannot poison the swarm; the particle keeps moving towards its
/// (and its neighbours') successful bests. If every evaluation of the initial swarm and of the next
/// `max_failed_iterations` iterations failed, the solve stops with status::evaluation_failed.
/// An exception thrown by `evaluate` or by the callback propagates out of `solve` (after all threads stopped);
/// with several threads one of them is rethrown (a thread stops at its first exception; the others finish the swarm).
///
/// ## Determinism
/// Bit-identical result for a given seed for any `options::threads`: each particle owns a xoshiro256** stream
/// seeded by splitmix64 from (seed, particle index), used only to initialise and move that particle; the topology
/// has its own stream, used on the calling thread; updates are synchronous (the whole swarm moves and is evaluated,
/// then personal / neighbourhood / global bests are updated serially in particle index order, ties going to the
/// lower index); no reduction depends on the thread count. (Bit-identity across compilers or libm versions is not
/// promised: std::log, std::pow are used.)
///
/// ## Threads
/// Moving and evaluating the swarm is split over `options::threads` threads, particle by particle from a shared
/// counter (dynamic scheduling, which balances evaluations of different cost), on detail::static_thread_pool
/// (std::jthread + std::barrier, created once per `solve`; threads = 1 runs inline, spawning nothing). See detail/thread_pool.hpp for why not OpenMP/TBB. `P::evaluate` must be safe to call
/// concurrently on one const object (the concept's law). The serial part of an iteration is O(swarm_size * n).
///
/// ## Memory
/// Every particle's x, v, personal best (fixed-size Eigen vectors) and the topology live in std::vectors sized once
/// at the start of `solve`; an iteration allocates nothing (summary::personal_bests is filled once, at the end).
/// A problem sized at run time (Eigen::Dynamic, concepts.hpp; c_scale empty means ones) gets its particles' vectors
/// sized there too, so its iterations allocate nothing either.
///
/// ## Layout
///   - optimize/pso_options.hpp : options, the rule / topology / constraint-handling enumerations, their validation;
///   - optimize/pso_summary.hpp : the result of solve;
///   - optimize/pso.hpp         : this declaration, the ranking of points (Deb's rules, the penalty);
///   - detail/pso_impl.hpp      : solve, the swarm's iteration;
///   - detail/xoshiro.hpp       : the random generator;  detail/thread_pool.hpp : the threads.
#include <lvtraj/core/error.hpp>
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>
#include <lvtraj/optimize/pso_options.hpp>
#include <lvtraj/optimize/pso_summary.hpp>
#include <lvtraj/optimize/detail/thread_pool.hpp>
#include <lvtraj/optimize/detail/xoshiro.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

namespace lvtraj::optimize {

/// Particle swarm optimiser for a `constrained_problem` P. Stateless apart from its options: `solve` is const and
/// may be called concurrently on one solver object.
template <constrained_problem P>
class particle_swarm {
 public:
  static constexpr int num_variables = P::num_variables;
  static constexpr int num_constraints = P::num_constraints;
  using vector_x = vector<num_variables>;
  using vector_c = vector<num_constraints>;

  using update_rule = swarm_update_rule;
  using neighbourhood = swarm_neighbourhood;
  using constraint_handling = swarm_constraint_handling;

  /// Why `solve` stopped (optimize/common.hpp): converged (stagnation with a feasible best), iteration_limit
  /// (with a feasible best), infeasible (no feasible point in max_iterations; with exact_penalty: the best point
  /// under phi is not within constraint_tolerance), stagnated_infeasible (settled without a feasible point, e.g.
  /// constraints that cannot be met in the box) or evaluation_failed (see max_failed_iterations).
  using status = optimize::status;
  using options = particle_swarm_options<num_constraints>;
  using summary = particle_swarm_summary<num_variables, num_constraints>;

  particle_swarm() = default;
  /// \throws lvtraj::invalid_input naming the first invalid option.
  explicit particle_swarm(const options& opts) : opts_(opts) { detail::validate_options(opts_); }

  [[nodiscard]] const options& settings() const noexcept { return opts_; }

  /// Minimise `problem`. `progress(iteration, best_f, best_violation)` is called on the calling thread after each
  /// iteration (1-based), with the reported best so far.
  /// \throws lvtraj::invalid_input if a bound is non-finite or lower > upper (naming e.g. "upper_bounds[2]").
  template <class Progress = no_progress>
    requires std::invocable<Progress&, int, double, double>
  summary solve(const P& problem, Progress&& progress = Progress{}) const;

 private:
  /// Ranking key of an evaluated point. Failed: f = viol = phi = +inf.
  struct rank {
    double f = std::numeric_limits<double>::infinity();
    double viol = std::numeric_limits<double>::infinity();
    double phi = std::numeric_limits<double>::infinity();
  };

  struct particle {
    vector_x x, v, p;     // position, velocity, personal best position
    vector_x g, dir, xp;  // SPSO-2011's centre G, direction and new position: scratch of a move
    vector_c c;           // constraints at x
    rank now, best;    // rank of x and of p
    detail::xoshiro256ss rng;
  };

  /// Deb's rules at level eps (Deb 2000; epsilon-level comparison of Takahama & Sakai 2006), or the penalty phi.
  bool better(const rank& a, const rank& b, double eps) const noexcept {
    if (opts_.constraints == constraint_handling::exact_penalty) return a.phi < b.phi;
    const bool fa = a.viol <= eps, fb = b.viol <= eps;
    if ((fa && fb) || a.viol == b.viol) return a.f < b.f;
    if (fa != fb) return fa;
    return a.viol < b.viol;
  }

  /// "Significant" improvement (by more than function_tolerance, relative) at level eps, for the stagnation test.
  bool improved(const rank& now, const rank& before, double eps) const noexcept {
    const auto significant = [&](double a, double b) {
      return std::isinf(b) ? a < b : b - a > opts_.function_tolerance * (1.0 + std::abs(b));
    };
    if (opts_.constraints == constraint_handling::exact_penalty) return significant(now.phi, before.phi);
    const bool fn = now.viol <= eps, fb = before.viol <= eps;
    if (fn && fb) return significant(now.f, before.f);
    if (fn != fb) return fn;
    return significant(now.viol, before.viol);
  }

  /// Evaluate x into (r, c); a false return or a non-finite output is a failure. Returns success.
  bool evaluate(const P& problem, const vector_x& x, rank& r, vector_c& c, const vector_c& c_scale) const {
    double f = std::numeric_limits<double>::quiet_NaN();
    c.setConstant(std::numeric_limits<double>::quiet_NaN());
    const bool ok = problem.evaluate(x, f, c) && std::isfinite(f) && c.allFinite();
    if (!ok) {
      r = rank{};
      return false;
    }
    double viol = 0.0;
    for (int i = 0; i < static_cast<int>(c.size()); ++i) viol = std::max(viol, std::abs(c[i]) / c_scale[i]);
    r.f = f;
    r.viol = viol;
    r.phi = f + opts_.penalty_weight * viol;
    if (!std::isfinite(r.phi)) r.phi = std::numeric_limits<double>::max();  // huge but successful
    return true;
  }

  options opts_{};
};

}  // namespace lvtraj::optimize

#include <lvtraj/optimize/detail/pso_impl.hpp>
