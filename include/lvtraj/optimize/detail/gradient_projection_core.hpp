#pragma once
/// \file The problem-independent part of gradient_projection (declared here, defined across the kernel headers):
/// the iterate and its workspace, the scaled norms and the L1 merit (N&W eq. 15.24), the storage of the partials,
/// and the declarations of the three kernels, each in its own header:
///   - detail/qp_kernel.hpp   : the working-set equality QP / projection step and the multipliers (N&W eq. 18.9,
///                              §16.5 Algorithm 16.3, §16.7, §18.2, Theorem 12.1), the L1 penalty update;
///   - detail/bfgs_update.hpp : the damped BFGS update of the metric (N&W Procedure 18.2);
///   - detail/line_search.hpp : backtracking on the merit with a second-order correction (N&W Algorithm 18.3,
///                              eq. 3.57, §15.5 eq. 15.36).
/// Templated on the dimensions only (N variables, M equalities, K inequalities), so problems of equal size share its
/// code. Internally the M equalities and K inequalities are stacked into R = M + K rows (values [c; g], Jacobian
/// [J; G], multipliers [lambda; -nu]); a row of an inequality outside the working set is zero in the QP, so the
/// pseudo-inverse gives it no step and a zero multiplier.
#include <lvtraj/core/error.hpp>
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>
#include <lvtraj/optimize/gradient_projection_options.hpp>
#include <lvtraj/optimize/gradient_projection_summary.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

namespace lvtraj::optimize::detail {

template <int N, int M, int K>
class gradient_projection_core {
  static constexpr int R = M + K;

 public:
  using variables = vector<N>;
  using constraints = vector<M>;
  using inequalities = vector<K>;
  using jacobian = Eigen::Matrix<double, M, N>;
  using difference_scheme = optimize::difference_scheme;
  /// Why solve() stopped (optimize/common.hpp): converged, iteration_limit, infeasible, stalled or
  /// evaluation_failed.
  using status = optimize::status;
  using options = gradient_projection_options<N, M, K>;
  using summary = gradient_projection_summary<N, M, K>;

  [[nodiscard]] const options& settings() const noexcept { return opts_; }

 protected:
  using rows = vector<R>;  // stacked [c; g]
  using row_jacobian = Eigen::Matrix<double, R, N>;
  using matrix_nn = Eigen::Matrix<double, N, N>;
  using matrix_nr = Eigen::Matrix<double, N, R>;
  using matrix_rr = Eigen::Matrix<double, R, R>;

  explicit gradient_projection_core(const options& opts) : opts_(opts) {
    validate_options(opts_);
    if constexpr (M > 0) scale_.template head<M>() = opts_.c_scale;
    if constexpr (K > 0) scale_.template tail<K>() = opts_.g_scale;
  }

  /// Bounds lo_, hi_ and x0 must be set/valid: lo <= hi, no NaN, finite x0. x_ = x0 projected onto the box.
  void start(const variables& x0) {
    check_bounds(lo_, hi_, false);
    for (int i = 0; i < N; ++i)
      if (!std::isfinite(x0(i))) throw invalid_input(indexed_name("x0", i), x0(i), "finite");
    x_ = x0.cwiseMax(lo_).cwiseMin(hi_);
    nfev_ = 0;
    ndev_ = 0;
    mu_ = 0.0;
    B_.setIdentity();
    b_fresh_ = true;
    pg_norm_ = std::numeric_limits<double>::quiet_NaN();
    lambda_ls_.setConstant(std::numeric_limits<double>::quiet_NaN());
    active_count_ = 0;
    active_inequality_count_ = 0;
  }

  // --- norms and merit --------------------------------------------------------------------------------------------

  /// Scaled inf-norm violation: max(||c||_inf, max_i max(0, g_i)).
  double violation_inf(const rows& c) const {
    double v = 0.0;
    if constexpr (M > 0)
      v = c.template head<M>().cwiseQuotient(scale_.template head<M>()).template lpNorm<Eigen::Infinity>();
    if constexpr (K > 0) v = std::max(v, c.template tail<K>().cwiseQuotient(scale_.template tail<K>()).maxCoeff());
    return v;
  }
  /// L1 violation of scaled rows v: ||v_E||_1 + sum_i max(0, v_I,i) (the penalty term of N&W eq. 15.24).
  template <class V>
  static double l1_violation(const Eigen::MatrixBase<V>& v) {
    if constexpr (R == 0) return 0.0;
    else if constexpr (K == 0) return v.template lpNorm<1>();
    else if constexpr (M == 0) return v.cwiseMax(0.0).sum();
    else return v.template head<M>().template lpNorm<1>() + v.template tail<K>().cwiseMax(0.0).sum();
  }
  double violation_1(const rows& c) const { return l1_violation(c.cwiseQuotient(scale_)); }
  /// Exact L1 penalty merit, scaled: phi = wf f / f_scale + mu (||c||_1 + sum max(0, g_i)) (N&W eq. 15.24).
  double merit(double f, const rows& c, double wf, double mu) const {
    return wf * f / opts_.f_scale + mu * violation_1(c);
  }

  // --- derivatives ------------------------------------------------------------------------------------------------

  /// Finite-difference step for variable i: h_i = rel * max(|x_i|, x_scale_i), at most a quarter of the box.
  double fd_step(int i) const {
    const bool central = opts_.differences == difference_scheme::central;
    const double rel = opts_.fd_relative_step > 0.0 ? opts_.fd_relative_step : (central ? 1e-4 : 1e-5);
    double h = rel * std::max(std::abs(x_(i)), opts_.x_scale(i));
    if (hi_(i) - lo_(i) < 4.0 * h) h = 0.25 * (hi_(i) - lo_(i));
    return h;
  }
  /// Stores d f / d x_i and d [c; g] / d x_i (unscaled) as column i of the scaled gradient and [J; G].
  void set_partial(int i, double gi, const rows& ji) {
    g_(i) = gi * opts_.x_scale(i) / opts_.f_scale;  // d(f/fs)/dz_i = df/dx_i * xs_i / fs
    if constexpr (R > 0) J_.col(i) = ji.cwiseQuotient(scale_) * opts_.x_scale(i);
  }

  // --- the QP / projection step (detail/qp_kernel.hpp) ------------------------------------------------------------

  bool at_lower(int i) const { return x_(i) <= lo_(i); }
  bool at_upper(int i) const { return x_(i) >= hi_(i); }
  /// Scaled value of inequality j.
  double scaled_inequality(int j) const { return c_(M + j) / scale_(M + j); }

  void compute_step(bool restoration);
  double wrong_bound_sign(int i, const variables& z) const;
  bool update_working_set(bool restoration);
  void compute_optimality();
  void update_penalty();

  // --- the quasi-Newton metric (detail/bfgs_update.hpp) -----------------------------------------------------------

  void remember_step_origin();
  void bfgs_update();

  // --- the line search (detail/line_search.hpp) -------------------------------------------------------------------

  void trial_point(const variables& step, variables& xout, variables& s) const;
  double prepare_trial(double alpha, double wf, double mu);
  void prepare_second_order_correction();
  void accept(const variables& x, double f, const rows& c, const variables& s);
  template <class Evaluate>
  bool line_search(double wf, double mu, Evaluate&& evaluate);

  // --- the result -------------------------------------------------------------------------------------------------

  void fill(summary& out, status why, int iterations, double violation) const {
    out.status = why;
    out.x = x_;
    out.f = f_;
    if constexpr (M > 0) out.c = c_.template head<M>();
    if constexpr (K > 0) out.g = c_.template tail<K>();
    // lambda_x = f_scale * lambda_z / c_scale, from grad_z f / f_scale = J_z' lambda_z.
    if constexpr (M > 0)
      out.multipliers = (opts_.f_scale * lambda_ls_.template head<M>()).cwiseQuotient(opts_.c_scale);
    if constexpr (K > 0)  // nu = -lambda of the inequality rows
      out.inequality_multipliers = (-opts_.f_scale * lambda_ls_.template tail<K>()).cwiseQuotient(opts_.g_scale);
    out.iterations = iterations;
    out.function_evaluations = nfev_;
    out.derivative_evaluations = ndev_;
    out.constraint_violation = violation;
    out.projected_gradient_norm = pg_norm_;
    out.active_bounds = active_count_;
    out.active_inequalities = active_inequality_count_;
  }

  // --- state (all fixed-size, allocated with the solver) ----------------------------------------------------------
  options opts_;
  rows scale_;  // [c_scale; g_scale]
  variables lo_, hi_, x_, xtrial_, xsoc_;
  double f_ = 0.0, ftrial_ = 0.0, fsoc_ = 0.0;
  rows c_, ctrial_, csoc_, cs_, tmp_m_;  // c_ etc.: [c; g] unscaled
  variables g_, g_prev_, gF_, ghat_, pg_, d_, u_, u_soc_, step_, s_, strial_, ssoc_, y_, r_, Bs_, tmp_n_;
  row_jacobian J_, J_prev_, JF_;
  matrix_nr JtT_, Jp_, Jpe_, svd_w_;
  matrix_rr svd_v_;
  matrix_nn B_, BF_;  // BF_: metric with held variables decoupled, then its Cholesky factor L
  rows lambda_qp_, lambda_prev_, lambda_ls_;
  std::array<bool, N> held_{}, released_{};  // held at a bound; released from one in this iteration
  std::array<bool, K> working_{}, dropped_{};  // working set of inequalities; dropped in this iteration
  double mu_ = 0.0, pg_norm_ = 0.0, infeasibility_gradient_ = 0.0;
  bool b_fresh_ = true;
  int nfev_ = 0, ndev_ = 0, active_count_ = 0, active_inequality_count_ = 0;
};

}  // namespace lvtraj::optimize::detail
