#pragma once
/// \file Gradient projection with restoration (Jacob 1972), accelerated by a damped-BFGS metric, for small bounded
/// constrained non-linear programs (see concepts.hpp):
///
///     minimise f(x)  subject to  c(x) = 0,  g(x) <= 0,  lower <= x <= upper.
///
/// Each iteration, in scaled variables z = x / x_scale, constraints c / c_scale, inequalities g / g_scale and
/// objective f / f_scale:
///   1. the problem's own gradient and Jacobians J of c and G of g where it provides them (provides_derivatives),
///      else finite differences (central by default, one-sided near a bound);
///   2. the step d solves the equality QP  min grad_f'd + d'Bd/2  s.t.  J d = -c,  G_W d = -g_W  (N&W eq. 18.9)
///      with the variables that sit on a bound and whose step would leave the box held at zero (active set,
///      N&W §16.7 / §18.6). W is the working set of inequalities (N&W §16.5, Algorithm 16.3; §18.2 IQP): it starts
///      with those within constraint_tolerance of their bound; one outside W whose linearisation g + G d <= 0 the
///      step violates is added (the most violated first, one at a time), a working one whose multiplier has the
///      wrong sign (nu < 0) is dropped and not taken back in that iteration, and the QP is solved again. With
///      inequalities the held bounds join this primal-dual loop: a held bound whose multiplier has the wrong sign,
///      or that keeps a working inequality from being met, is released for the iteration (without inequalities the
///      bounds follow the rule above alone, unchanged);
///      with B = L L' (Cholesky) and u = L' d it is the metric-B version of Jacob's step
///          u = -(I - Jt^+ Jt) L^-1 g  -  Jt^+ c,     Jt = J L^-T,
///      i.e. a null-space (projected-gradient) step plus the minimum-norm restoration step; Jt^+ is the
///      pseudo-inverse (one-sided Jacobi SVD), so a rank-deficient J degrades gracefully into least-squares
///      (Gauss-Newton) restoration;
///   3. backtracking on the exact L1 merit  phi = f + mu (||c||_1 + sum max(0, g_i))  (N&W eq. 15.24,
///      Algorithm 18.3), the full step followed by one second-order correction (N&W §15.5, eq. 15.36), trial points
///      projected onto the box;
///   4. damped BFGS update of B on the Lagrangian  L = f - lambda'c + nu'g  (N&W Procedure 18.2);
///   5. if the violation stops decreasing (or the line search fails while infeasible): Jacob's restoration step
///      alone, d = -A^+ v on the equalities and the violated (working) inequalities, with backtracking on the L1
///      violation; when that cannot reduce it either (or A'v ~ 0 with v != 0: a stationary point of the squared
///      violation) the problem is reported infeasible.
/// With inequalities, converged means the KKT conditions hold to the tolerances (N&W Theorem 12.1, eq. 12.34):
/// ||P grad_f|| on the held bounds and the working inequalities that are active (g_i >= -constraint_tolerance),
/// nu_i >= 0 for those and the right sign for the bound multipliers, nu_i = 0 for the others (complementarity), and
/// the violation (equalities and max(0, g_i)) below constraint_tolerance.
/// With `options::quasi_newton = false` B stays the identity and step 2 is exactly Jacob's projected gradient plus
/// restoration,  d = -P g - J'(J J')^-1 c,  P = I - J'(J J')^-1 J.
///
/// Variant: full-space damped BFGS in an SQP KKT solve, not a reduced-Hessian (Z'BZ) update. Reason: the active set
/// and J change from one iteration to the next, and a reduced Hessian lives on a null-space basis Z that would have
/// to be kept continuous and re-initialised whenever a bound is hit or released; the full-space matrix survives
/// those changes (held variables are simply decoupled from it), costs O(N^3) per iteration with N of order 10..50
/// (negligible next to an ODE-based evaluation), and is kept positive definite by Powell's damping.
///
/// Multipliers follow grad f = J' lambda - G' nu (least-squares estimate on the free variables and the active
/// inequalities), so lambda_k is the sensitivity d f* / d b_k of the optimum to a shift of constraint k to
/// c_k(x) = b_k, and nu_i >= 0 is -d f* / d b_i for g_i(x) <= b_i; the summary reports both in the problem's units.
///
/// No heap allocation in solve(): every vector and matrix is a fixed-size Eigen object owned by the solver.
/// (Eigen limits a fixed-size object to 128 KiB, i.e. num_variables <= ~120.) A problem sized at run time
/// (Eigen::Dynamic, concepts.hpp) has no such cap: its workspace is allocated when the solver is made, and
/// solve_into() with a summary from make_summary() allocates nothing (solve() allocates only the summary it returns).
/// The linear algebra lives in a base class templated on (num_variables, num_constraints, num_inequalities) only, so
/// problems of equal size share its code. Without inequalities every operation is the one of the equality-only
/// solver (same iterates); sized at run time, every operation is the fixed-size one in the same order (same iterates
/// where Eigen's fixed-size and run-time kernels sum alike, tests/optimize_gradient).
///
/// Layout (declaration here, definitions apart, as Pinocchio's .hpp/.hxx and LBFGSpp's Param / BFGSMat /
/// LineSearch headers):
///   - optimize/gradient_projection_options.hpp : options, difference_scheme and their validation;
///   - optimize/gradient_projection_summary.hpp : the result of solve();
///   - detail/gradient_projection_core.hpp      : the size-only base class: state, norms, merit (step 3's phi);
///   - detail/qp_kernel.hpp                     : step 2, the working-set QP / projection, and the multipliers;
///   - detail/linear_algebra.hpp                : its Cholesky, triangular solves and pseudo-inverse;
///   - detail/bfgs_update.hpp                   : step 4, the damped BFGS update;
///   - detail/line_search.hpp                   : step 3, backtracking with the second-order correction;
///   - detail/gradient_projection_impl.hpp      : solve() (steps 1 and 5, the iteration) and the finite
///                                                differences;
///   - detail/thread_pool.hpp                   : the threads of the finite differences.
///
/// References:
///   H. G. Jacob, "An engineering optimization method with application to STOL-aircraft approach and landing
///   trajectories", NASA TN D-6978, 1972.
///   J. Nocedal and S. J. Wright, "Numerical Optimization", 2nd ed., Springer, 2006 (N&W).
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>
#include <lvtraj/optimize/gradient_projection_options.hpp>
#include <lvtraj/optimize/gradient_projection_summary.hpp>
#include <lvtraj/optimize/detail/bfgs_update.hpp>
#include <lvtraj/optimize/detail/gradient_projection_core.hpp>
#include <lvtraj/optimize/detail/line_search.hpp>
#include <lvtraj/optimize/detail/qp_kernel.hpp>
#include <lvtraj/optimize/detail/thread_pool.hpp>

#include <algorithm>
#include <cstddef>
#include <vector>

namespace lvtraj::optimize {

/// Gradient-projection / restoration solver with a damped-BFGS metric (see the file comment).
///
///     my_problem problem;                                     // models constrained_problem; must outlive solver
///     gradient_projection<my_problem>::options opts;          // x_scale, c_scale, tolerances, ...
///     gradient_projection solver(problem, opts);
///     auto result = solver.solve(x0);                         // or solve(x0, [](int k, double f, double viol) {})
///     if (result.converged()) use(result.x, result.multipliers, result.inequality_multipliers);
///     else log(result.message());                             // to_string(result.status) for the status alone
///
/// A solver object owns its workspace: one object must not run two solve() calls concurrently.
template <constrained_problem P>
class gradient_projection
    : public detail::gradient_projection_core<P::num_variables, P::num_constraints, num_inequalities_v<P>> {
  static constexpr int N = P::num_variables;
  static constexpr int M = P::num_constraints;
  static constexpr int K = num_inequalities_v<P>;
  static constexpr int R = stacked_rows(M, K);
  using core = detail::gradient_projection_core<N, M, K>;
  using typename core::rows;

 public:
  static constexpr int num_variables = N;
  static constexpr int num_constraints = M;
  static constexpr int num_inequalities = K;
  using typename core::constraints;
  using typename core::difference_scheme;
  using typename core::inequalities;
  using typename core::jacobian;
  using typename core::options;
  using typename core::status;
  using typename core::summary;
  using typename core::variables;

  /// \throws lvtraj::invalid_input for meaningless options (non-positive tolerance or scale, ...).
  explicit gradient_projection(const P& problem) : gradient_projection(problem, options{}) {}
  /// The sizes of a run-time sized problem are read here, and every vector and matrix of the solve is allocated.
  gradient_projection(const P& problem, const options& opts)
      : core(opts, optimize::variable_count(problem), optimize::constraint_count(problem),
             optimize::inequality_count(problem)),
        problem_(problem),
        pool_(std::min(opts.threads, this->n_)),
        ws_(static_cast<std::size_t>(pool_.size())) {
    const int n = this->n_;
    for (workspace& w : ws_) {
      w.x.resize(n);
      w.ce.resize(this->m_);
      w.gi.resize(this->k_);
      w.c1.resize(this->r_);
      w.c2.resize(this->r_);
      w.ji.resize(this->r_);
    }
    fd_g_.resize(n);
    fd_j_.resize(this->r_, n);
    fd_evaluations_.resize(n);
    fd_ok_.resize(n);
    exact_g_.setZero(n);
    exact_j_.setZero(this->r_, n);
  }
  gradient_projection(const P&&) = delete;  // the solver keeps a reference: no temporaries
  gradient_projection(const P&&, const options&) = delete;

  /// Minimise from x0 (projected onto the box). `callback(iteration, f, violation)` is called once per iterate,
  /// iteration 0 being x0, with f unscaled and violation = max(||c / c_scale||_inf, max(0, g / g_scale)).
  /// \throws lvtraj::invalid_input if x0 is not finite, or a bound is NaN or lower > upper.
  template <class Callback = no_progress>
  summary solve(const variables& x0, Callback&& callback = Callback{});

  /// solve(), writing into `out` (returned): with `out` from make_summary(), a solve free of heap allocation also
  /// for a problem sized at run time (solve() itself allocates the summary it returns).
  template <class Callback = no_progress>
  summary& solve_into(const variables& x0, summary& out, Callback&& callback = Callback{});

 private:
  using core::c_;
  using core::f_;
  using core::hi_;
  using core::lo_;
  using core::opts_;
  using core::x_;

  /// When no step can be made: infeasible if the violation is far from the tolerance, stalled (nearly feasible,
  /// e.g. at the noise floor of an ODE-based evaluation) if it is within near_feasible_factor of it.
  [[nodiscard]] status give_up_status(double violation) const noexcept {
    return violation > opts_.near_feasible_factor * opts_.constraint_tolerance ? status::infeasible : status::stalled;
  }

  summary& finish(summary& out, status why, int k, double violation) const {
    this->fill(out, why, k, violation);
    return out;
  }

  /// Scratch of one thread of the finite differences (thread 0's also serves the line search's evaluations).
  struct workspace {
    variables x;      // the probed point
    constraints ce;   // the problem's c and g, before stacking
    inequalities gi;
    rows c1, c2, ji;  // [c; g] at the probes, and the differenced column
  };

  /// evaluate_point, counted.
  bool evaluate(const variables& x, double& f, rows& c) {
    ++this->nfev_;
    return evaluate_point(x, f, c, ws_.front());
  }

  /// The problem's evaluate() into the stacked rows [c; g], with NaN treated as failure. Safe on any thread.
  bool evaluate_point(const variables& x, double& f, rows& c, workspace& ws) const;
  /// f, [c; g] at x_ with component i replaced by v; counts the evaluation in `evaluations`.
  bool probe(int i, double v, double& f, rows& c, int& evaluations, workspace& ws) const;
  /// d f / d x_i and d [c; g] / d x_i (unscaled) with step h, from points inside the box; adds the evaluations
  /// it made to `evaluations`. Reads the solver's state only, so partials of different i run concurrently.
  bool partial(int i, double h, double& gi, rows& ji, int& evaluations, workspace& ws) const;
  /// Scaled gradient and [J; G] at x_ (N&W §8.1), from the problem's derivatives() where it provides them, else by
  /// finite differences; false if some variable could not be differenced at all.
  bool differentiate();

  const P& problem_;
  detail::static_thread_pool pool_;  // runs the finite differences (size 1: inline, no thread)
  std::vector<workspace> ws_;  // one per thread of the pool
  variables fd_g_;                   // each variable's partial of f, of [c; g], its evaluations and success
  typename core::row_jacobian fd_j_;
  Eigen::Array<int, N, 1> fd_evaluations_;
  Eigen::Array<bool, N, 1> fd_ok_;
  variables exact_g_;  // the problem's own derivatives (provides_derivatives)
  typename core::row_jacobian exact_j_;
};

}  // namespace lvtraj::optimize

#include <lvtraj/optimize/detail/gradient_projection_impl.hpp>
