#pragma once
/// \file The problem-independent part of gradient_projection (declared here, defined across the kernel headers):
/// the iterate and its workspace, the scaled norms and the L1 merit (N&W eq. 15.24), the storage of the partials,
/// and the declarations of the three kernels, each in its own header:
///   - detail/qp_kernel.hpp   : the working-set equality QP / projection step and the multipliers (N&W eq. 18.9,
///                              §16.5 Algorithm 16.3, §16.7, §18.2, Theorem 12.1), the L1 penalty update;
///   - detail/bfgs_update.hpp : the damped BFGS update of the metric (N&W Procedure 18.2);
///   - detail/line_search.hpp : backtracking on the merit with a second-order correction (N&W Algorithm 18.3,
///                              eq. 3.57, §15.5 eq. 15.36).
/// Templated on the dimensions only (N variables, M equalities, K inequalities, each a constant or Eigen::Dynamic:
/// then the size comes at run time, concepts.hpp), so problems of equal size share its code. Every vector and matrix
/// is sized in the constructor (a no-op for fixed sizes); nothing is allocated afterwards. Internally the M
/// equalities and K inequalities are stacked into R = M + K rows (values [c; g], Jacobian [J; G], multipliers
/// [lambda; -nu]); a row of an inequality outside the working set is zero in the QP, so the pseudo-inverse gives it
/// no step and a zero multiplier.
#include <lvtraj/core/error.hpp>
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>
#include <lvtraj/optimize/gradient_projection_options.hpp>
#include <lvtraj/optimize/gradient_projection_summary.hpp>

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvtraj::optimize::detail {

/// v.head<Size>() for a fixed Size, v.head(n) for Eigen::Dynamic (the fixed-size block keeps Eigen's fixed-size
/// kernels for fixed-size problems).
template <int Size, class V>
auto head_of(V& v, int n) {
  if constexpr (Size == Eigen::Dynamic) return v.head(n);
  else return v.template head<Size>();
}
/// v.tail<Size>() for a fixed Size, v.tail(n) for Eigen::Dynamic.
template <int Size, class V>
auto tail_of(V& v, int n) {
  if constexpr (Size == Eigen::Dynamic) return v.tail(n);
  else return v.template tail<Size>();
}

template <int N, int M, int K>
class gradient_projection_core {
  static constexpr int R = stacked_rows(M, K);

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

  /// A summary whose vectors have the problem's sizes (for fixed sizes the default one), for solve_into().
  [[nodiscard]] summary make_summary() const {
    summary s;
    s.x.setZero(n_);
    s.c.setZero(m_);
    s.g.setZero(k_);
    s.multipliers.setZero(m_);
    s.inequality_multipliers.setZero(k_);
    return s;
  }

 protected:
  using rows = vector<R>;  // stacked [c; g]
  using row_jacobian = Eigen::Matrix<double, R, N>;
  using matrix_nn = Eigen::Matrix<double, N, N>;
  using matrix_nr = Eigen::Matrix<double, N, R>;
  using matrix_rr = Eigen::Matrix<double, R, R>;

  /// n variables, m equalities, k inequalities (N, M, K where fixed). \throws lvtraj::invalid_input for a bad size
  /// (naming "variable_count()", "constraint_count()", "inequality_count()" or the scale), or a bad option.
  gradient_projection_core(const options& opts, int n, int m, int k) : opts_(opts), n_(n), m_(m), k_(k), r_(m + k) {
    if (!(n >= 1)) throw invalid_input("variable_count()", n, ">= 1");
    if (!(m >= 0)) throw invalid_input("constraint_count()", m, ">= 0");
    if (!(k >= 0)) throw invalid_input("inequality_count()", k, ">= 0");
    size_scale(opts_.x_scale, n, "gradient_projection::options::x_scale.size()");
    size_scale(opts_.c_scale, m, "gradient_projection::options::c_scale.size()");
    size_scale(opts_.g_scale, k, "gradient_projection::options::g_scale.size()");
    validate_options(opts_);
    for (auto* v : {&lo_, &hi_, &x_, &xtrial_, &xsoc_, &g_, &g_prev_, &gF_, &ghat_, &pg_, &d_, &u_, &u_soc_, &step_,
                    &s_, &strial_, &ssoc_, &y_, &damped_y_, &Bs_, &tmp_n_})
      v->resize(n);
    for (auto* v : {&scale_, &c_, &ctrial_, &csoc_, &cs_, &tmp_m_, &lambda_qp_, &lambda_prev_, &lambda_ls_})
      v->resize(r_);
    for (auto* a : {&J_, &J_prev_, &JF_}) a->resize(r_, n);
    for (auto* a : {&JtT_, &Jp_, &Jpe_, &svd_w_}) a->resize(n, r_);
    svd_v_.resize(r_, r_);
    B_.resize(n, n);
    BF_.resize(n, n);
    held_.setConstant(n, false);
    released_.setConstant(n, false);
    working_.setConstant(k, false);
    dropped_.setConstant(k, false);
    // `if constexpr (M != 0)` and the like below compile nothing for a size fixed at 0 (compile time).
    if constexpr (M != 0) {
      if (m_ > 0) head_of<M>(scale_, m_) = opts_.c_scale;
    }
    if constexpr (K != 0) {
      if (k_ > 0) tail_of<K>(scale_, k_) = opts_.g_scale;
    }
  }

  /// A scale vector of a run-time size: empty means all ones; otherwise it must have `size` entries.
  template <class V>
  static void size_scale(V& v, int size, const char* name) {
    if constexpr (V::SizeAtCompileTime == Eigen::Dynamic) {
      if (v.size() == 0) v.setOnes(size);
      else if (v.size() != size)
        throw invalid_input(name, static_cast<double>(v.size()), "the problem's count (or 0: ones)");
    }
  }

  /// The box lo_, hi_ from the problem's bounds, checking their sizes (run-time sizes).
  template <class Lower, class Upper>
  void set_bounds(const Lower& lo, const Upper& hi) {
    if constexpr (N == Eigen::Dynamic) {
      if (lo.size() != n_)
        throw invalid_input("lower_bounds().size()", static_cast<double>(lo.size()), "variable_count()");
      if (hi.size() != n_)
        throw invalid_input("upper_bounds().size()", static_cast<double>(hi.size()), "variable_count()");
    }
    lo_ = lo;
    hi_ = hi;
  }

  /// Bounds lo_, hi_ and x0 must be set/valid: lo <= hi, no NaN, finite x0. x_ = x0 projected onto the box.
  void start(const variables& x0) {
    check_bounds(lo_, hi_, false);
    if (x0.size() != n_) throw invalid_input("x0.size()", static_cast<double>(x0.size()), "variable_count()");
    for (int i = 0; i < n_; ++i)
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
    if constexpr (M != 0) {
      if (m_ > 0) v = head_of<M>(c, m_).cwiseQuotient(head_of<M>(scale_, m_)).template lpNorm<Eigen::Infinity>();
    }
    if constexpr (K != 0) {
      if (k_ > 0) v = std::max(v, tail_of<K>(c, k_).cwiseQuotient(tail_of<K>(scale_, k_)).maxCoeff());
    }
    return v;
  }
  /// L1 violation of scaled rows v: ||v_E||_1 + sum_i max(0, v_I,i) (the penalty term of N&W eq. 15.24).
  template <class V>
  double l1_violation(const Eigen::MatrixBase<V>& v) const {
    if constexpr (R == 0) return 0.0;
    else if constexpr (K == 0) return v.template lpNorm<1>();
    else if constexpr (M == 0) return v.cwiseMax(0.0).sum();
    else {  // M and K positive or Eigen::Dynamic
      if (r_ == 0) return 0.0;
      if (k_ == 0) return v.template lpNorm<1>();
      if (m_ == 0) return v.cwiseMax(0.0).sum();
      return head_of<M>(v, m_).template lpNorm<1>() + tail_of<K>(v, k_).cwiseMax(0.0).sum();
    }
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
  template <class Column>
  void set_partial(int i, double gi, const Eigen::MatrixBase<Column>& ji) {
    g_(i) = gi * opts_.x_scale(i) / opts_.f_scale;  // d(f/fs)/dz_i = df/dx_i * xs_i / fs
    if constexpr (R != 0) J_.col(i) = ji.cwiseQuotient(scale_) * opts_.x_scale(i);
  }

  // --- the QP / projection step (detail/qp_kernel.hpp) ------------------------------------------------------------

  bool at_lower(int i) const { return x_(i) <= lo_(i); }
  bool at_upper(int i) const { return x_(i) >= hi_(i); }
  /// Scaled value of inequality j.
  double scaled_inequality(int j) const { return c_(m_ + j) / scale_(m_ + j); }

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
    if constexpr (M != 0) {
      out.c = head_of<M>(c_, m_);
      // lambda_x = f_scale * lambda_z / c_scale, from grad_z f / f_scale = J_z' lambda_z.
      out.multipliers = (opts_.f_scale * head_of<M>(lambda_ls_, m_)).cwiseQuotient(opts_.c_scale);
    }
    if constexpr (K != 0) {
      out.g = tail_of<K>(c_, k_);
      // nu = -lambda of the inequality rows
      out.inequality_multipliers = (-opts_.f_scale * tail_of<K>(lambda_ls_, k_)).cwiseQuotient(opts_.g_scale);
    }
    out.iterations = iterations;
    out.function_evaluations = nfev_;
    out.derivative_evaluations = ndev_;
    out.constraint_violation = violation;
    out.projected_gradient_norm = pg_norm_;
    out.active_bounds = active_count_;
    out.active_inequalities = active_inequality_count_;
  }

  // --- state (fixed-size, or sized in the constructor) -------------------------------------------------------------
  options opts_;
  int n_, m_, k_, r_;  // N, M, K, M + K, or their run-time values
  rows scale_;  // [c_scale; g_scale]
  variables lo_, hi_, x_, xtrial_, xsoc_;
  double f_ = 0.0, ftrial_ = 0.0, fsoc_ = 0.0;
  rows c_, ctrial_, csoc_, cs_, tmp_m_;  // c_ etc.: [c; g] unscaled
  variables g_, g_prev_, gF_, ghat_, pg_, d_, u_, u_soc_, step_, s_, strial_, ssoc_, y_, damped_y_, Bs_, tmp_n_;
  row_jacobian J_, J_prev_, JF_;
  matrix_nr JtT_, Jp_, Jpe_, svd_w_;
  matrix_rr svd_v_;
  matrix_nn B_, BF_;  // BF_: metric with held variables decoupled, then its Cholesky factor L
  rows lambda_qp_, lambda_prev_, lambda_ls_;
  Eigen::Array<bool, N, 1> held_, released_;  // held at a bound; released from one in this iteration
  Eigen::Array<bool, K, 1> working_, dropped_;  // working set of inequalities; dropped in this iteration
  double mu_ = 0.0, pg_norm_ = 0.0, infeasibility_gradient_ = 0.0;
  bool b_fresh_ = true;
  int nfev_ = 0, ndev_ = 0, active_count_ = 0, active_inequality_count_ = 0;
};

}  // namespace lvtraj::optimize::detail
