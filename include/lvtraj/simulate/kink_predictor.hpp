#pragma once
/// \file Where a flight's next step would cross a kink of the atmosphere (options.land_on_atmosphere_kinks).
///
/// The flight (simulate/fly.hpp) shows every accepted step end's radius and radial speed to the predictor and,
/// before each step, lets it shorten the step to the predicted crossing of a kink altitude (`kinks()`: US76's
/// layer bases). simulate/sensitivity.hpp differentiates the same prediction.
#include <cmath>
#include <limits>
#include <span>

namespace lvtraj::simulate::detail {

class kink_predictor {
 public:
  /// `enabled`: options.land_on_atmosphere_kinks (without kinks in the atmosphere, no step is shortened).
  explicit kink_predictor(bool enabled) noexcept : enabled_(enabled) {}

  /// At the flight's start: radius [m] and radial speed [m/s] there.
  void start(double r, double r_dot) noexcept {
    r_ = r;
    r_dot_ = r_dot;
    r_ddot_ = 0.0;
  }

  /// After an accepted step of length h [s], ending at radius r with radial speed r_dot.
  void step_accepted(double r, double r_dot, double h) noexcept {
    r_ddot_ = (r_dot - r_dot_) / h;  // over the step: the prediction's 2nd-order term
    r_ = r;
    r_dot_ = r_dot;
  }

  /// Before a step of dt [s] from the last step end: shortens it to land on the next kink of `atmosphere` if it
  /// would cross one (then `last`, that it ends a segment, is cleared) and returns the kink's altitude, else NaN.
  template <class Atmosphere>
  double shorten(const Atmosphere& atmosphere, double planet_radius, double& dt, bool& last) const {
    if constexpr (Atmosphere::has_kinks) {  // it lists its kinks' altitudes (atmosphere/concepts.hpp)
      if (enabled_) {
        double kink = 0.0;
        const double tau = time_to_kink(atmosphere.kinks(), planet_radius, dt, kink);
        if (tau < dt) {
          dt = tau;
          last = false;
          return kink;
        }
      }
    }
    return std::numeric_limits<double>::quiet_NaN();
  }

 private:
  /// [s] until the altitude reaches the next of the ascending `kinks` in the direction of flight, predicted to 2nd
  /// order from the radial speed at the last step end and its change over that step (h + r_dot tau + r_ddot tau^2
  /// / 2 = h_kink, over a sphere of `planet_radius`); infinity if no kink is reached within dt, or if it lies
  /// within the first kink_skip of the step: a kink that close to a step's start costs the step nothing (its error
  /// grows as the square of that distance). `kink` is set to the kink's altitude.
  [[nodiscard]] double time_to_kink(std::span<const double> kinks, double planet_radius, double dt, double& kink) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const double h = r_ - planet_radius;
    double d = inf;  // altitude still to go, signed as r_dot
    if (r_dot_ > 0.0) {
      for (const double k : kinks)
        if (k > h) {
          d = k - h;
          kink = k;
          break;
        }
    } else if (r_dot_ < 0.0) {
      for (auto k = kinks.rbegin(); k != kinks.rend(); ++k)
        if (*k < h) {
          d = *k - h;
          kink = *k;
          break;
        }
    }
    if (!(std::abs(d) < std::abs(r_dot_) * dt + std::abs(r_ddot_) * dt * dt)) return inf;  // out of reach (or no kink)
    const double disc = r_dot_ * r_dot_ + 2.0 * r_ddot_ * d;
    if (!(disc >= 0.0)) return inf;  // turns back before it
    const double tau = 2.0 * d / (r_dot_ + std::copysign(std::sqrt(disc), r_dot_));  // the root nearer 0, stably
    return tau > kink_skip * dt ? tau : inf;
  }
  static constexpr double kink_skip = 0.05;

  bool enabled_;
  double r_ = 0.0, r_dot_ = 0.0, r_ddot_ = 0.0;  // [m, m/s, m/s^2] radius and its rates at the last step end
};

}  // namespace lvtraj::simulate::detail
