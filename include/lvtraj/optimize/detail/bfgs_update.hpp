#pragma once
/// \file gradient_projection's quasi-Newton update: damped BFGS (Powell 1978; N&W Procedure 18.2, eqs. 18.14-18.16)
/// of the full-space metric B on the Lagrangian L = f - lambda'[c; g] (N&W eq. 18.13), with the initial scaling
/// y'y / s'y (N&W eq. 6.20). Powell's damping keeps B positive definite whatever the curvature s'y.
#include <lvtraj/optimize/detail/gradient_projection_core.hpp>

namespace lvtraj::optimize::detail {

/// Damped BFGS update of B (n x n) from the step s and the gradient change y (N&W Procedure 18.2). `fresh`: B is
/// the identity of a (re)start, scaled first by y'y / s'y (N&W eq. 6.20) and then cleared. `Bs`, `r` are workspace.
template <class Matrix, class Vector>
void damped_bfgs_update(Matrix& B, bool& fresh, const Vector& s, const Vector& y, Vector& Bs, Vector& r) {
  const double sy = s.dot(y);
  if (fresh) {
    if (sy > 0.0) B = (y.squaredNorm() / sy) * Matrix::Identity(B.rows(), B.cols());
    fresh = false;
  }
  Bs.noalias() = B * s;
  const double sBs = s.dot(Bs);
  if (!(sBs > 1e-300)) return;
  const double theta = sy >= 0.2 * sBs ? 1.0 : 0.8 * sBs / (sBs - sy);  // Powell damping   (N&W eq. 18.15)
  r = theta * y + (1.0 - theta) * Bs;                                     // (N&W eq. 18.14)
  const double sr = s.dot(r);
  const int n = static_cast<int>(s.size());
  for (int j = 0; j < n; ++j)  // B+ = B - B s s'B / s'Bs + r r' / s'r   (N&W eq. 18.16), kept symmetric
    for (int i = 0; i < n; ++i) B(i, j) += r(i) * r(j) / sr - Bs(i) * Bs(j) / sBs;
}

/// The gradient, Jacobian and QP multipliers at the start of a step, for the y of the next update.
template <int N, int M, int K>
void gradient_projection_core<N, M, K>::remember_step_origin() {
  g_prev_ = g_;
  J_prev_ = J_;
  lambda_prev_ = lambda_qp_;
}

/// B from the last step s_: y = grad L(x+, lambda) - grad L(x, lambda) with the multipliers of the step's QP.
template <int N, int M, int K>
void gradient_projection_core<N, M, K>::bfgs_update() {
  y_ = g_ - g_prev_;  // y = grad L(x+, lambda) - grad L(x, lambda), L = f - lambda'[c; g]   (N&W eq. 18.13)
  if constexpr (R != 0) {
    J_prev_ = J_ - J_prev_;
    y_.noalias() -= J_prev_.transpose() * lambda_prev_;
  }
  damped_bfgs_update(B_, b_fresh_, s_, y_, Bs_, damped_y_);
}

}  // namespace lvtraj::optimize::detail
