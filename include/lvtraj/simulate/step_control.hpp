#pragma once
/// \file The step-size controller of a flight: odeint's own, or a PI controller, as odeint's StepAdjuster.
///
/// odeint's `default_step_adjuster` shrinks a rejected step by 0.9 err^(-1/(p-1)) (p the error estimate's order:
/// -1/3 for Dormand-Prince 5(4)), grows an accepted one by 0.9 err^(-1/q) only if err < 0.5, and otherwise keeps
/// it: an accepted step is never shrunk, so a step that drifts towards err = 1 runs on into a rejection (an
/// accept-accept-reject cycle through VLS-1's upper stages, docs/performance.md).
///
/// The PI controller (Gustafsson 1991; Hairer & Wanner, Solving ODEs II, Sec. IV.2, Eq. 2.43c; the step control
/// of Hairer's DOPRI5 code) sets every step from the last two error estimates:
///     h_new = h * clamp(safety * err^(-alpha) * err_prev^beta, min_factor, max_factor),
/// with alpha = 1/k - 0.75 beta and k = (lowest order of the pair) + 1 (Hairer's DOPRI5: beta = 0.04 for k = 5);
/// beta = 0.02 k / 5 here, measured on VLS-1 (docs/performance.md: 4-7 % fewer right-hand sides than 0.04 at
/// rtol 1e-9 to 1e-12, still under 5 % rejected steps; 0.08 takes 10-30 % more, 0 rejects more);
/// after a rejection the step shrinks by clamp(safety err^(-1/k), min_factor, 1) and the next accepted step may
/// not grow (Hairer's "no increase after a rejection").
#include <algorithm>
#include <cmath>

#include <boost/numeric/odeint/stepper/controlled_runge_kutta.hpp>

namespace lvtraj::simulate {

/// How a flight's step size is controlled (options::controller).
enum class step_control {
  odeint,  ///< odeint's default_step_adjuster (the benchmarks' baselines use it)
  pi,      ///< PI controller, see simulate/step_control.hpp (the default)
};

/// odeint StepAdjuster for the error stepper `ErrorStepper`: odeint's own or the PI controller, chosen at run time.
template <class ErrorStepper>
class step_adjuster {
 public:
  /// k: the local error estimate is O(h^k); k = 5 for Dormand-Prince 5(4) and Cash-Karp 5(4), 8 for Fehlberg 7(8).
  static constexpr int k = std::min(ErrorStepper::stepper_order_value, ErrorStepper::error_order_value) + 1;
  static constexpr double beta = 0.02 * k / 5.0;  // see the file comment
  static constexpr double alpha = 1.0 / k - 0.75 * beta;
  static constexpr double safety = 0.9;      // Hairer's DOPRI5 defaults: safety 0.9, factors in [0.2, 10]
  static constexpr double min_factor = 0.2;
  static constexpr double max_factor = 10.0;
  static constexpr double min_error = 1e-4;  // err_prev floor (DOPRI5's facold = max(err, 1e-4))

  explicit step_adjuster(step_control c = step_control::odeint) : control_(c) {}

  double decrease_step(double dt, double err, int error_order) {
    if (control_ == step_control::odeint) return odeint_.decrease_step(dt, err, error_order);
    rejected_ = true;
    return dt * std::max(min_factor, safety * std::exp(-std::log(err) / k));  // safety err^(-1/k)
  }
  double increase_step(double dt, double err, int stepper_order) {
    if (control_ == step_control::odeint) return odeint_.increase_step(dt, err, stepper_order);
    const double log_err = std::log(std::max(err, min_error));
    const double factor = safety * std::exp(beta * log_err_prev_ - alpha * log_err);  // safety err^-alpha err_prev^beta
    log_err_prev_ = log_err;
    const bool after_rejection = rejected_;
    rejected_ = false;
    return dt * std::clamp(factor, min_factor, after_rejection ? 1.0 : max_factor);
  }
  // the flight bounds the step itself (options::max_step), so the adjuster has no limit
  bool check_step_size_limit(double) const { return true; }
  double get_max_dt() const { return 0.0; }

 private:
  step_control control_;
  double log_err_prev_ = std::log(min_error);
  bool rejected_ = false;
  boost::numeric::odeint::default_step_adjuster<double, double> odeint_{};
};

}  // namespace lvtraj::simulate
