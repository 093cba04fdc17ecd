#pragma once
/// \file gradient_projection's QP / projection kernel: the step of one iteration and its multipliers.
///   - compute_step: the equality QP  min grad_f'd + d'Bd/2  s.t.  J d = -c,  G_W d = -g_W  (N&W eq. 18.9), solved
///     in the metric B = L L' as Jacob's step  u = -(I - Jt^+ Jt) L^-1 g - Jt^+ c,  Jt = J L^-T,  d = L^-T u
///     (projection, N&W eq. 16.32, plus minimum-norm restoration), with the variables on a bound held at zero
///     (N&W §16.7);
///   - update_working_set: one change of the working set of inequalities and held bounds (N&W §16.5,
///     Algorithm 16.3; §18.2 IQP);
///   - compute_optimality: the KKT measures and least-squares multipliers (N&W Theorem 12.1, eq. 12.34);
///   - update_penalty: the L1 penalty parameter (N&W Theorem 18.2, eq. 18.29; Powell 1978).
/// The dense kernels underneath (Cholesky, triangular solves, pseudo-inverse) are in detail/linear_algebra.hpp.
#include <lvtraj/optimize/detail/gradient_projection_core.hpp>
#include <lvtraj/optimize/detail/linear_algebra.hpp>

#include <algorithm>
#include <cmath>

namespace lvtraj::optimize::detail {

/// QP step d_ (scaled), multipliers lambda_qp_, active bounds held_ and working inequalities working_.
/// restoration: g = 0 and B = I, i.e. the minimum-norm Gauss-Newton step on the violation (Jacob 1972).
/// Each pass holds bounds, releases bounds, adds one inequality or drops one; a released bound is not held again
/// and a dropped inequality not added again in the iteration, so the passes end (at most 2N + 2K + 1).
template <int N, int M, int K>
void gradient_projection_core<N, M, K>::compute_step(bool restoration) {
  for (int i = 0; i < n_; ++i) {
    held_[i] = !(hi_(i) > lo_(i));
    released_[i] = false;
  }
  for (int j = 0; j < k_; ++j) {
    working_[j] = std::abs(scaled_inequality(j)) <= opts_.constraint_tolerance;  // active
    dropped_[j] = false;
  }
  for (int pass = 0; pass <= n_ + (k_ > 0 ? n_ + 2 * k_ : 0); ++pass) {
    if (restoration || !opts_.quasi_newton) BF_.setIdentity();
    else BF_ = B_;
    if (restoration) gF_.setZero();
    else gF_ = g_;
    if constexpr (R != 0) JF_ = J_;
    for (int j = 0; j < k_; ++j) {
      if (!working_[j]) JF_.row(m_ + j).setZero();  // outside the working set: no row in the QP
    }
    for (int i = 0; i < n_; ++i) {
      if (!held_[i]) continue;  // held variable: decoupled from the others, d_i = 0
      BF_.row(i).setZero();
      BF_.col(i).setZero();
      BF_(i, i) = 1.0;
      gF_(i) = 0.0;
      if constexpr (R != 0) JF_.col(i).setZero();
    }
    // BF_ <- L with B = L L'; on loss of positive definiteness to rounding, back to Jacob's metric.
    if (!cholesky_in_place(BF_)) {
      B_.setIdentity();
      b_fresh_ = true;
      BF_.setIdentity();
    }
    ghat_ = gF_;
    solve_lower_in_place(BF_, ghat_);  // ghat = L^-1 g
    if constexpr (R != 0) {
      JtT_ = JF_.transpose();
      solve_lower_in_place(BF_, JtT_);  // Jt' = L^-1 J'
      pseudo_inverse(JtT_, opts_.rank_tolerance, Jp_, svd_w_, svd_v_);  // Jt^+ = Jt'(Jt Jt')^-1 at full rank
      cs_ = c_.cwiseQuotient(scale_);  // rows outside the working set: zero columns of Jt^+, ignored
      tmp_m_.noalias() = JtT_.transpose() * ghat_;
      u_ = ghat_;
      u_.noalias() -= Jp_ * tmp_m_;      // P ghat = (I - Jt^+ Jt) ghat   (N&W eq. 16.32)
      u_ = -u_;
      u_.noalias() -= Jp_ * cs_;         // u = -P ghat - Jt^+ c   (Jacob 1972: projection + restoration)
      tmp_n_ = ghat_ + u_;
      lambda_qp_.noalias() = Jp_.transpose() * tmp_n_;  // g + B d = J' lambda   (N&W eq. 18.9)
    } else {
      u_ = -ghat_;
    }
    d_ = u_;
    solve_lower_transpose_in_place(BF_, d_);  // d = L^-T u
    bool changed = false;
    for (int i = 0; i < n_; ++i) {
      if (held_[i] || released_[i]) continue;
      if ((at_lower(i) && d_(i) < 0.0) || (at_upper(i) && d_(i) > 0.0)) {
        held_[i] = true;  // on a bound and moving out of the box: hold (N&W §16.7)
        changed = true;
      }
    }
    if constexpr (K != 0) {
      if (k_ > 0 && !changed) changed = update_working_set(restoration);
    }
    if (!changed) break;
  }
  const double norm = d_.norm();
  if (norm > opts_.max_step) d_ *= opts_.max_step / norm;
}

/// Bound multiplier of held variable i in the QP, scaled so that > 0 is the wrong sign: z = grad + B d - A'lambda
/// (N&W eq. 16.37) is >= 0 at a lower and <= 0 at an upper bound.
template <int N, int M, int K>
double gradient_projection_core<N, M, K>::wrong_bound_sign(int i, const variables& z) const {
  return at_lower(i) ? -z(i) : z(i);
}

/// One change of the active set for the step d_ (N&W Algorithm 16.3), used with inequalities only: add the
/// inequality outside W whose linearisation g + G d <= 0 (N&W eq. 18.10) d violates most (one at a time, so that
/// violated inequalities that cannot all be tight are not forced to be); if none, drop the working inequality
/// (nu = -lambda < 0) or release the held bound with the most wrong-signed multiplier (N&W eq. 16.42): without it
/// the step keeps to its side strictly (N&W Theorem 16.5). In restoration the QP is min |d|^2 / 2 on the same
/// constraints. Returns whether the set changed.
template <int N, int M, int K>
bool gradient_projection_core<N, M, K>::update_working_set(bool restoration) {
  // A working inequality whose linearisation the step still violates cannot be met with the held bounds: release
  // the held variables along which moving into the box decreases it.
  bool released = false;
  for (int j = 0; j < k_; ++j) {
    if (!working_[j] || !(scaled_inequality(j) + J_.row(m_ + j).dot(d_) > opts_.constraint_tolerance)) continue;
    for (int i = 0; i < n_; ++i) {
      if (!held_[i] || !(hi_(i) > lo_(i))) continue;
      if ((at_lower(i) && J_(m_ + j, i) < 0.0) || (at_upper(i) && J_(m_ + j, i) > 0.0)) {
        held_[i] = false;
        released_[i] = true;
        released = true;
      }
    }
  }
  if (released) return true;
  int add = -1;
  double worst = opts_.constraint_tolerance;
  for (int j = 0; j < k_; ++j) {
    if (working_[j] || dropped_[j]) continue;
    const double linearised = scaled_inequality(j) + J_.row(m_ + j).dot(d_);
    if (linearised > worst) {
      worst = linearised;
      add = j;
    }
  }
  if (add >= 0) {
    working_[add] = true;
    return true;
  }
  int drop = -1, release = -1;
  double most = 0.0;
  for (int j = 0; j < k_; ++j) {
    if (!working_[j]) continue;
    if (lambda_qp_(m_ + j) > most) {
      most = lambda_qp_(m_ + j);
      drop = j;
    }
  }
  // z = g + B d - A'lambda on the held variables, with the metric of the step
  if (restoration || !opts_.quasi_newton) tmp_n_ = d_;
  else tmp_n_.noalias() = B_ * d_;
  if (!restoration) tmp_n_ += g_;
  tmp_n_.noalias() -= J_.transpose() * lambda_qp_;
  for (int i = 0; i < n_; ++i) {
    if (!held_[i] || !(hi_(i) > lo_(i))) continue;
    if (wrong_bound_sign(i, tmp_n_) > most) {
      most = wrong_bound_sign(i, tmp_n_);
      release = i;
    }
  }
  if (release >= 0) {
    held_[release] = false;
    released_[release] = true;
    return true;
  }
  if (drop < 0) return false;
  working_[drop] = false;
  dropped_[drop] = true;
  return true;
}

/// Euclidean (scaled) projected gradient, least-squares multipliers and ||A'v|| on the free variables, with
/// the equalities and the active working inequalities (|g_i| <= tolerance) as A; the other inequalities get
/// nu_i = 0 (complementarity, N&W eq. 12.34e).
template <int N, int M, int K>
void gradient_projection_core<N, M, K>::compute_optimality() {
  gF_ = g_;
  if constexpr (R != 0) JF_ = J_;
  active_count_ = 0;
  active_inequality_count_ = 0;
  for (int j = 0; j < k_; ++j) {
    if (working_[j] && scaled_inequality(j) >= -opts_.constraint_tolerance) ++active_inequality_count_;
    else JF_.row(m_ + j).setZero();
  }
  for (int i = 0; i < n_; ++i) {
    if (!held_[i]) continue;
    ++active_count_;
    gF_(i) = 0.0;
    if constexpr (R != 0) JF_.col(i).setZero();
  }
  if constexpr (R != 0) {
    JtT_ = JF_.transpose();
    pseudo_inverse(JtT_, opts_.rank_tolerance, Jpe_, svd_w_, svd_v_);
    lambda_ls_.noalias() = Jpe_.transpose() * gF_;  // lambda = argmin ||g - J' lambda|| = (J J')^-1 J g
    pg_ = gF_;
    pg_.noalias() -= JF_.transpose() * lambda_ls_;  // P g = g - J'(J J')^-1 J g   (N&W eq. 16.32)
    cs_ = c_.cwiseQuotient(scale_);
    if (K == 0 || k_ == 0) {
      tmp_n_.noalias() = JF_.transpose() * cs_;  // grad of ||c||^2 / 2
    } else if constexpr (K != 0) {  // grad of (||c||^2 + ||max(0, g)||^2) / 2, every violated inequality included
      tail_of<K>(cs_, k_) = tail_of<K>(cs_, k_).cwiseMax(0.0);
      tmp_n_.noalias() = J_.transpose() * cs_;
      for (int i = 0; i < n_; ++i) {
        if (held_[i]) tmp_n_(i) = 0.0;
      }
    }
    infeasibility_gradient_ = tmp_n_.template lpNorm<Eigen::Infinity>();
  } else {
    pg_ = gF_;
  }
  pg_norm_ = pg_.template lpNorm<Eigen::Infinity>();
  // Dual feasibility (N&W eq. 12.34d): nu = -lambda >= 0 of the active inequalities and the bound multipliers
  // z = grad f - A'lambda of the held variables.
  if constexpr (K != 0) {
    if (k_ > 0) {
      pg_norm_ = std::max(pg_norm_, tail_of<K>(lambda_ls_, k_).maxCoeff());
      tmp_n_ = g_;
      tmp_n_.noalias() -= J_.transpose() * lambda_ls_;
      for (int i = 0; i < n_; ++i) {
        if (held_[i] && hi_(i) > lo_(i)) pg_norm_ = std::max(pg_norm_, wrong_bound_sign(i, tmp_n_));
      }
    }
  }
}

/// Penalty parameter of the L1 merit. mu >= ||lambda||_inf makes d a descent direction of phi whenever J has
/// full rank: D(phi; d) <= -d'Bd - (mu - ||lambda||_inf) ||c||_1 (N&W Theorem 18.2, eq. 18.29). Powell's (1978)
/// rule mu+ = max(||lambda||, (mu + ||lambda||) / 2) lets an early, too large mu relax again: a mu far above the
/// multipliers makes phi reject good steps along curved constraints (Maratos effect, N&W §15.5).
template <int N, int M, int K>
void gradient_projection_core<N, M, K>::update_penalty() {
  if constexpr (R != 0) {
    if (r_ == 0) return;  // sized at run time without rows: no penalty
    const double required = lambda_qp_.template lpNorm<Eigen::Infinity>();
    mu_ = std::max(required, 0.5 * (mu_ + required));
  }
}

}  // namespace lvtraj::optimize::detail
