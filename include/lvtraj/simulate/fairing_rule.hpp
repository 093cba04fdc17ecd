#pragma once
/// \file The payload fairing's jettison rule as a flight applies it: where in the flight the fairing goes.
///
/// The rules are vehicle/vehicle.hpp's. The flight (simulate/fly.hpp) cuts a sub-phase at the fairing's
/// `jettison_time` and asks `due_at` at every cut, the sub-phase's start included. On the heat-flux rule it shows
/// every accepted step to `step_accepted`: the step in which q V_rel falls through the limit brackets the
/// crossing, located on the step's interpolant by TOMS 748 (crossing_time, simulate/path.hpp); the flight re-takes
/// the step to end there, and the jettison is then `due()`.
#include <optional>

#include "lvtraj/simulate/path.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::simulate::detail {

class fairing_rule {
 public:
  explicit fairing_rule(const vehicle::fairing& f) : f_(f) {}

  /// At the flight's start; a resumed flight counts the heat-flux peak as passed.
  void start(bool resumed) noexcept { armed_ = resumed; }

  /// The fairing is still on and its (earliest) jettison time is before t_end: a sub-phase ending there looks at it.
  [[nodiscard]] bool on_before(double t_end) const noexcept { return f_.mass > 0.0 && !gone_ && f_.jettison_time < t_end; }

  /// On the heat-flux rule with the fairing still on: the accepted steps are to be shown to step_accepted.
  [[nodiscard]] bool watching() const noexcept { return f_.on_heat_flux() && f_.mass > 0.0 && !gone_; }

  /// At a cut at t (a sub-phase start, at 0 too): the fairing goes here if its time has come and, on the heat-flux
  /// rule, the flux `heat_flux()` (evaluated only then) is already down.
  template <class HeatFlux>
  [[nodiscard]] bool due_at(double t, HeatFlux&& heat_flux) const {
    return !gone_ && f_.jettison_time <= t && (!f_.on_heat_flux() || (armed_ && heat_flux() <= f_.heat_flux_limit));
  }

  /// After the accepted step `s`, whose end was measured as `p`; `measure(x, t)` measures any state of the step.
  /// Arms the rule once the flux has been above the limit. Once armed, a step not before the earliest jettison
  /// time that ends at or below the limit brackets the crossing: the jettison becomes due and the crossing time is
  /// returned (the step's end when the flux is exactly at the limit there).
  template <class State, class Measure>
  [[nodiscard]] std::optional<double> step_accepted(const step_ends<State>& s, const path_point& p, Measure&& measure) {
    if (!watching() || due_) return std::nullopt;
    const double limit = f_.heat_flux_limit;
    if (armed_ && s.t0 >= f_.jettison_time && p.heat_flux() <= limit) {
      const auto excess = [&](double t) { return measure(s.at(t), t).heat_flux() - limit; };  // q V - limit
      due_ = true;
      return crossing_time(excess, s.t0, excess(s.t0), s.t1, p.heat_flux() - limit);
    }
    if (p.heat_flux() > limit) armed_ = true;
    return std::nullopt;
  }

  /// The flight stopped a segment at the heat-flux crossing: the jettison is due there.
  [[nodiscard]] bool due() const noexcept { return due_; }
  /// The flight has jettisoned the fairing.
  void jettisoned() noexcept {
    gone_ = true;
    due_ = false;
  }

 private:
  const vehicle::fairing& f_;
  bool gone_ = false;
  bool armed_ = false;  ///< heat-flux rule: the flux has been above the limit (or the flight resumed)
  bool due_ = false;    ///< heat-flux rule: the segment stopped at the crossing, the jettison is due
};

}  // namespace lvtraj::simulate::detail
