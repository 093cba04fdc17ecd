#pragma once
/// \file gradient_projection's line search: backtracking on the exact L1 merit  phi = f + mu (||c||_1 +
/// sum max(0, g_i))  (N&W eq. 15.24) along the path projected onto the box (N&W Algorithm 18.3), with the Armijo
/// condition (N&W eq. 3.4), a quadratic-interpolation step (N&W eq. 3.57), a noise allowance, and one second-order
/// correction of a rejected full step (N&W §15.5, eq. 15.36).
#include <lvtraj/optimize/detail/gradient_projection_core.hpp>
#include <lvtraj/optimize/detail/linear_algebra.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvtraj::optimize::detail {

/// Next backtracking step: minimiser of the quadratic through phi0, slope -pred / alpha and phi(alpha), kept in
/// [0.1, 0.5] alpha (N&W eq. 3.57); halving when the trial point could not be evaluated.
inline double backtrack(double alpha, double pred, double phi0, double phi) {
  const double curvature = phi - phi0 + pred;  // phi(a) ~ phi0 - pred (a / alpha) + curvature (a / alpha)^2
  if (!std::isfinite(phi) || !(curvature > 0.0)) return 0.5 * alpha;
  return std::clamp(0.5 * pred / curvature, 0.1, 0.5) * alpha;
}

/// Trial point xout = projection of x_ + x_scale .* step onto the box, s = its scaled step from x_.
template <int N, int M, int K>
void gradient_projection_core<N, M, K>::trial_point(const variables& step, variables& xout, variables& s) const {
  xout = (x_ + step.cwiseProduct(opts_.x_scale)).cwiseMax(lo_).cwiseMin(hi_);
  s = (xout - x_).cwiseQuotient(opts_.x_scale);
}

/// Sets xtrial_, strial_ for x_ + alpha d_ and returns the reduction of the merit predicted by the linear model,
/// -wf g's + mu (v(c, g) - v(c + J s, g + G s)), v the L1 violation (N&W eq. 18.29); NaN if the step is below
/// step_tolerance.
template <int N, int M, int K>
double gradient_projection_core<N, M, K>::prepare_trial(double alpha, double wf, double mu) {
  step_ = alpha * d_;
  trial_point(step_, xtrial_, strial_);
  if (strial_.template lpNorm<Eigen::Infinity>() <= opts_.step_tolerance)
    return std::numeric_limits<double>::quiet_NaN();
  double pred = -wf * g_.dot(strial_);
  if constexpr (R != 0) {
    cs_ = c_.cwiseQuotient(scale_);
    cs_.noalias() += J_ * strial_;
    pred += mu * (violation_1(c_) - l1_violation(cs_));
  }
  return pred;
}

/// Sets xsoc_, ssoc_ for the second-order correction of the full step, d + dsoc with
/// dsoc = -L^-T Jt^+ c(x + d) (N&W eq. 15.36), from the constraint values ctrial_ at x + d.
template <int N, int M, int K>
void gradient_projection_core<N, M, K>::prepare_second_order_correction() {
  if constexpr (R != 0) {
    cs_ = ctrial_.cwiseQuotient(scale_);
    u_soc_.noalias() = Jp_ * cs_;
    u_soc_ = -u_soc_;
    solve_lower_transpose_in_place(BF_, u_soc_);
    step_ = d_ + u_soc_;
    trial_point(step_, xsoc_, ssoc_);
  }
}

template <int N, int M, int K>
void gradient_projection_core<N, M, K>::accept(const variables& x, double f, const rows& c, const variables& s) {
  x_ = x;
  f_ = f;
  c_ = c;
  s_ = s;
}

/// Backtracking on phi = wf f + mu v(c, g) along the projected path (N&W Algorithm 18.3), with one second-order
/// correction of the full step. `evaluate(x, f, c)` evaluates (and counts) a trial point into the stacked rows
/// [c; g]. On success x_, f_, c_ and s_ (the scaled step taken) are updated.
template <int N, int M, int K>
template <class Evaluate>
bool gradient_projection_core<N, M, K>::line_search(double wf, double mu, Evaluate&& evaluate) {
  const double phi0 = merit(f_, c_, wf, mu);
  // Noise floor: relative to f, and absolute (per constraint, in units of c_scale) for c.
  const double allowance =
      2.0 * opts_.function_noise * (wf * std::abs(f_) / opts_.f_scale + mu * (r_ + violation_1(c_)));
  double alpha = 1.0;
  for (int t = 0; t < opts_.max_line_search_steps; ++t) {
    const double pred = prepare_trial(alpha, wf, mu);
    if (std::isnan(pred)) return false;  // step below step_tolerance
    if (!(pred > 0.0)) {                 // the projection onto the box spoilt the direction: shorten
      alpha *= 0.5;
      continue;
    }
    const bool ok = evaluate(xtrial_, ftrial_, ctrial_);
    const double phi = ok ? merit(ftrial_, ctrial_, wf, mu) : std::numeric_limits<double>::infinity();
    const double target = phi0 - opts_.armijo * pred + allowance;  // Armijo condition (N&W eq. 3.4)
    if (phi <= target) {
      accept(xtrial_, ftrial_, ctrial_, strial_);
      return true;
    }
    if (r_ > 0 && t == 0 && ok && opts_.second_order_correction) {
      prepare_second_order_correction();
      if (evaluate(xsoc_, fsoc_, csoc_) && merit(fsoc_, csoc_, wf, mu) <= target) {
        accept(xsoc_, fsoc_, csoc_, ssoc_);
        return true;
      }
    }
    alpha = backtrack(alpha, pred, phi0, phi);
  }
  return false;
}

}  // namespace lvtraj::optimize::detail
