#pragma once
/// \file gradient_projection<P>'s definitions (declared, with the method documented, in gradient_projection.hpp):
/// solve(), the iteration of steps 1-5 with the restoration phase (Jacob 1972), and the finite differences of
/// step 1 (N&W §8.1), run on the thread pool.
#include <lvtraj/optimize/gradient_projection.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace lvtraj::optimize {

/// The iteration (see the file comment of gradient_projection.hpp): derivatives, BFGS update, QP step, line search,
/// and the restoration phase when the violation stops halving.
template <constrained_problem P>
template <class Callback>
typename gradient_projection<P>::summary gradient_projection<P>::solve(const variables& x0, Callback&& callback) {
  summary out = this->make_summary();
  solve_into(x0, out, std::forward<Callback>(callback));
  return out;
}

template <constrained_problem P>
template <class Callback>
typename gradient_projection<P>::summary& gradient_projection<P>::solve_into(const variables& x0, summary& out,
                                                                              Callback&& callback) {
  this->set_bounds(problem_.lower_bounds(), problem_.upper_bounds());
  this->start(x0);
  const auto counted = [this](const variables& x, double& f, rows& c) { return evaluate(x, f, c); };
  if (!evaluate(x_, f_, c_)) {
    this->fill(out, status::evaluation_failed, 0, std::numeric_limits<double>::quiet_NaN());
    out.f = std::numeric_limits<double>::quiet_NaN();
    out.c.setConstant(std::numeric_limits<double>::quiet_NaN());
    out.g.setConstant(std::numeric_limits<double>::quiet_NaN());
    return out;
  }

  bool have_step = false;  // s_, g_prev_, J_prev_, lambda_prev_ describe the last step (for BFGS)
  bool restoring = false;  // in a restoration phase: steps reduce ||c||_1 only
  bool give_up = false;    // the restoration phase failed: report infeasible at this (differentiated) point
  int stall_count = 0, restoration_steps = 0;
  double reference_violation = this->violation_inf(c_);
  double violation = 0.0;
  int k = 0;
  for (;; ++k) {
    violation = this->violation_inf(c_);
    if (!differentiate()) {
      this->pg_norm_ = std::numeric_limits<double>::quiet_NaN();
      this->lambda_ls_.setConstant(std::numeric_limits<double>::quiet_NaN());
      this->fill(out, status::evaluation_failed, k, violation);
      return out;
    }
    if (have_step && opts_.quasi_newton) this->bfgs_update();
    this->compute_step(false);
    this->compute_optimality();
    callback(k, f_, violation);

    if (this->pg_norm_ <= opts_.optimality_tolerance && violation <= opts_.constraint_tolerance) break;
    if (give_up) return finish(out, give_up_status(violation), k, violation);
    if (k >= opts_.max_iterations) return finish(out, status::iteration_limit, k, violation);
    // Stationary point of the squared violation that is not feasible (locally infeasible problem).
    if (this->r_ > 0 && violation > opts_.constraint_tolerance &&
        this->infeasibility_gradient_ <= opts_.infeasibility_tolerance * violation)
      return finish(out, status::infeasible, k, violation);
    // The violation must halve every restoration_trigger iterations while it is above the tolerance, otherwise
    // a restoration phase (Jacob's restoration steps alone) takes over.
    if (violation <= opts_.constraint_tolerance || violation <= 0.5 * reference_violation) {
      reference_violation = std::max(violation, opts_.constraint_tolerance);
      stall_count = 0;
      restoring = false;
    } else if (!restoring && ++stall_count >= opts_.restoration_trigger) {
      restoring = true;
      restoration_steps = 0;
    }

    bool accepted = false;
    if (!restoring) {
      this->remember_step_origin();
      this->update_penalty();
      accepted = this->line_search(1.0, this->mu_, counted);
      if (!accepted && opts_.quasi_newton && !this->b_fresh_) {  // a poor metric: restart from Jacob's step
        this->B_.setIdentity();
        this->b_fresh_ = true;
        this->compute_step(false);
        this->remember_step_origin();
        this->update_penalty();
        accepted = this->line_search(1.0, this->mu_, counted);
      }
      have_step = accepted;
    }
    if (!accepted && this->r_ > 0 && violation > opts_.constraint_tolerance) {
      this->compute_step(true);  // minimum-norm (Gauss-Newton) restoration step on the violation (Jacob 1972)
      accepted = this->line_search(0.0, 1.0, counted);
      have_step = false;
      if (restoring && accepted && ++restoration_steps >= opts_.restoration_trigger &&
          this->violation_inf(c_) > 0.5 * reference_violation)
        give_up = true;
    }
    if (!accepted) return finish(out, give_up_status(violation), k, violation);
  }
  return finish(out, status::converged, k, violation);
}

template <constrained_problem P>
bool gradient_projection<P>::evaluate_point(const variables& x, double& f, rows& c, workspace& ws) const {
  const int m = this->m_, k = this->k_;
  // A run-time sized problem writes into the vectors it is given and must not resize them.
  [[maybe_unused]] const auto unresized = [](const char* name, Eigen::Index size, int count, const char* what) {
    if (size != count) throw invalid_input(name, static_cast<double>(size), what);
  };
  if constexpr (!has_inequalities_v<P>) {
    if (!problem_.evaluate(x, f, c)) return false;
    if constexpr (R == Eigen::Dynamic) unresized("evaluate(): c.size()", c.size(), m, "constraint_count()");
  } else {
    if (!problem_.evaluate(x, f, ws.ce, ws.gi)) return false;
    if constexpr (R == Eigen::Dynamic) {
      unresized("evaluate(): c.size()", ws.ce.size(), m, "constraint_count()");
      unresized("evaluate(): g.size()", ws.gi.size(), k, "inequality_count()");
    }
    if (m > 0) detail::head_of<M>(c, m) = ws.ce;
    detail::tail_of<K>(c, k) = ws.gi;
  }
  if constexpr (R != 0) {
    if (!c.allFinite()) return false;
  }
  return std::isfinite(f);
}

template <constrained_problem P>
bool gradient_projection<P>::probe(int i, double v, double& f, rows& c, int& evaluations, workspace& ws) const {
  ws.x = x_;
  ws.x(i) = v;
  ++evaluations;
  return evaluate_point(ws.x, f, c, ws);
}

template <constrained_problem P>
bool gradient_projection<P>::partial(int i, double h, double& gi, rows& ji, int& evaluations, workspace& ws) const {
  const double xi = x_(i);
  const bool up = xi + h <= hi_(i);
  const bool down = xi - h >= lo_(i);
  double f1 = 0.0, f2 = 0.0;
  rows& c1 = ws.c1;
  rows& c2 = ws.c2;
  const auto one_sided = [&](double xp, double fp, const rows& cp) {
    const double step = xp - xi;  // the representable difference
    gi = (fp - f_) / step;        // forward / backward difference (N&W eq. 8.1)
    ji = (cp - c_) / step;
    return true;
  };
  if (opts_.differences == difference_scheme::central) {
    if (up && down) {
      const double xp = xi + h, xm = xi - h;
      const bool okp = probe(i, xp, f1, c1, evaluations, ws);
      const bool okm = probe(i, xm, f2, c2, evaluations, ws);
      if (okp && okm) {
        gi = (f1 - f2) / (xp - xm);  // central difference (N&W eq. 8.7)
        ji = (c1 - c2) / (xp - xm);
        return true;
      }
      if (okp) return one_sided(xp, f1, c1);
      if (okm) return one_sided(xm, f2, c2);
      return false;
    }
    // Within h of a bound (the box is >= 4h wide): one-sided three-point formula, also O(h^2).
    const double sgn = up ? 1.0 : -1.0;
    const double x1 = xi + sgn * h, x2 = xi + 2.0 * sgn * h;
    const bool ok1 = probe(i, x1, f1, c1, evaluations, ws);
    if (ok1 && probe(i, x2, f2, c2, evaluations, ws)) {
      const double step = x1 - xi;
      gi = (-3.0 * f_ + 4.0 * f1 - f2) / (2.0 * step);  // f'(x) = (-3 f0 + 4 f1 - f2) / 2h + O(h^2)
      ji = (-3.0 * c_ + 4.0 * c1 - c2) / (2.0 * step);
      return true;
    }
    if (ok1) return one_sided(x1, f1, c1);
    return false;
  }
  // Forward differences; backward at the upper bound or where the forward point fails.
  if (up && probe(i, xi + h, f1, c1, evaluations, ws)) return one_sided(xi + h, f1, c1);
  if (down && probe(i, xi - h, f1, c1, evaluations, ws)) return one_sided(xi - h, f1, c1);
  return false;
}

/// Finite differences (N&W §8.1) run on the pool: thread t takes the variables i = t, t + T, ... (a static
/// partition), each stopping at its first variable that cannot be differenced.
template <constrained_problem P>
bool gradient_projection<P>::differentiate() {
  if constexpr (provides_derivatives<P>) {
    ++this->ndev_;
    if (problem_.derivatives(x_, exact_g_, exact_j_)) {
      for (int i = 0; i < this->n_; ++i) {
        if (hi_(i) > lo_(i)) this->set_partial(i, exact_g_(i), exact_j_.col(i));
        else this->set_partial(i, 0.0, rows::Zero(this->r_));  // a fixed variable has zero partials, as differenced
      }
      return true;
    }
  }
  const int T = pool_.size();
  fd_ok_.setConstant(false);
  fd_evaluations_.setZero();
  auto job = [&](int t) {
    workspace& ws = ws_[static_cast<std::size_t>(t)];
    for (int i = t; i < this->n_; i += T) {
      fd_g_[i] = 0.0;  // a fixed variable (lower = upper) has zero partials
      fd_j_.col(i).setZero();
      const bool fixed = !(hi_(i) > lo_(i));
      fd_ok_[i] = fixed || partial(i, this->fd_step(i), fd_g_[i], ws.ji, fd_evaluations_[i], ws);
      if (!fd_ok_[i]) return;
      if (!fixed) fd_j_.col(i) = ws.ji;
    }
  };
  pool_.run(job);
  bool ok = true;
  for (int i = 0; i < this->n_; ++i) {
    this->nfev_ += fd_evaluations_[i];
    if (!fd_ok_[i]) ok = false;
    else if (ok) this->set_partial(i, fd_g_[i], fd_j_.col(i));
  }
  return ok;
}

}  // namespace lvtraj::optimize
