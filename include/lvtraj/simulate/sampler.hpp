#pragma once
/// \file The flight's dense output: samples of the trajectory at a fixed interval and at every sub-phase's ends.
///
/// With `options.sample_interval > 0` the flight (simulate/fly.hpp) samples at both ends of every sub-phase (so
/// plotted phases join) and shows every accepted step to the sampler, which samples at start + k * interval inside
/// it by the step's cubic Hermite interpolant. The sample vector is reserved once, up front (at most
/// `options.max_samples`); a push past max_samples is refused, and the flight then stops with status sample_limit.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <vector>

#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/simulate/path.hpp"
#include "lvtraj/simulate/result.hpp"

namespace lvtraj::simulate::detail {

/// The sample at t of the inertial state `c`, whose state vector `x` (any chart) carries the steering law's own
/// states; `cartesian_rhs` is the running sub-phase's right-hand side in the Cartesian chart (its force model
/// gives q, Mach and the axial acceleration), `phase_index` its running index.
template <class CartesianRhs, class State>
[[nodiscard]] sample sample_of(const CartesianRhs& cartesian_rhs, const dynamics::cartesian_state& c, double t, State x,
                               int phase_index) {
  const earth::spherical& planet = cartesian_rhs.env->planet;
  dynamics::cartesian::from_cartesian(c, t, planet, x);  // Cartesian chart, keeping the steering law's own states
  const path_point p = measure_path(cartesian_rhs, x, t);
  const auto k = dynamics::cartesian::kinematics_of(x, t, planet);
  const auto el = dynamics::elements_of(c, planet);
  const double vr = k.v_relative.norm(), vi = k.v_inertial.norm();
  return {t,
          k.r - planet.radius(),
          vr,
          vi,
          vr > 0 ? std::asin(std::clamp(k.v_relative.dot(k.up) / vr, -1.0, 1.0)) : std::numbers::pi / 2,
          std::asin(std::clamp(k.u / vi, -1.0, 1.0)),
          p.dynamic_pressure,
          p.mach,
          c.mass,
          p.axial_acceleration,
          el.semi_major_axis,
          el.eccentricity,
          el.inclination,
          el.perigee_altitude,
          el.apogee_altitude,
          cartesian_rhs.propulsion->burning(),
          phase_index};
}

class sampler {
 public:
  sampler(double interval, std::size_t max_samples) : interval_(interval), max_(max_samples) {}
  [[nodiscard]] bool enabled() const noexcept { return interval_ > 0.0; }

  /// At the flight's start at t0 (itself sampled as the first sub-phase's start), into `out`: reserves once for a
  /// flight of at most `duration` [s] plus `extra` samples, clamped to max_samples.
  void start(double t0, double duration, double extra, std::vector<sample>& out) {
    out_ = &out;
    origin_ = t0;
    intervals_ = 0;
    // clamped in double before the cast (the quotient may exceed any integer, e.g. a 1e300 s coast)
    const double wanted = duration / interval_ + extra;
    const double cap = static_cast<double>(max_);
    out.reserve(static_cast<std::size_t>(wanted < cap ? wanted : cap));  // NaN or inf: the cap
  }

  /// Appends `s`; false, and nothing appended, when max_samples are recorded.
  [[nodiscard]] bool push(const sample& s) {
    if (out_->size() >= max_) return false;
    out_->push_back(s);
    return true;
  }

  /// After the accepted step `s`: the samples due inside it, `observe(x, t)` making the sample of its interpolated
  /// state. The k-th time is computed from k (a running sum would stop advancing once interval < ulp(t)).
  /// False when max_samples stopped the sampling.
  template <class State, class Observe>
  [[nodiscard]] bool step_accepted(const step_ends<State>& s, Observe&& observe) {
    const double h = s.t1 - s.t0;
    for (double next = next_time(); next <= s.t1 + 1e-9 * h; next = next_time()) {
      if (!push(observe(s.at(next), next))) return false;
      ++intervals_;
    }
    return true;
  }

 private:
  [[nodiscard]] double next_time() const { return origin_ + static_cast<double>(intervals_ + 1) * interval_; }

  double interval_;            ///< [s] options.sample_interval; 0: no samples
  std::size_t max_;            ///< options.max_samples
  std::vector<sample>* out_ = nullptr;  ///< the flight result's samples
  double origin_ = 0.0;        ///< [s] the flight's start
  std::size_t intervals_ = 0;  ///< intervals sampled since origin_
};

}  // namespace lvtraj::simulate::detail
