#pragma once
/// \file fly<Formulation>(vehicle, environment, steering, options): phase-by-phase integration of an ascent.
///
/// Every sub-phase of every vehicle element (see vehicle/elements.hpp) is integrated with its own monomorphic
/// right-hand side (simulate/rhs.hpp) by an odeint controlled stepper in a hand-written stepping loop. The last
/// step of a sub-phase is shortened to land exactly on its end, so no step straddles an ignition, a burnout, a
/// jettison or a coast end; the event's jettison is then applied to the mass and the next sub-phase starts. A
/// fairing jettison and the steering law's `breakpoints()` (a law with traits.breakpoints: the pitch program's
/// knots) are landed on the same way. A fairing whose jettison time is at or before a phase start is jettisoned there. A fairing on
/// the heat-flux rule (vehicle/vehicle.hpp) is watched at every step end; the step in which q V_rel falls through
/// the limit is re-taken to the crossing time, located on the step's interpolant, and the jettison lands there.
/// The flight stops with a status on ground impact, a non-finite state, a collapsed step, the step limit or the
/// sample limit.
///
/// Step control: the step size comes from options.controller (the PI controller of
/// simulate/step_control.hpp by default), and, with options.land_on_atmosphere_kinks, a step that would cross an
/// altitude where the atmosphere has a kink (an atmosphere with `has_kinks`: `kinks()`, US76's layer bases) is
/// shortened to end there, the crossing time predicted from the radial speed and its change over the last step; a
/// step so shortened, like one shortened to a boundary, leaves the controller's proposal for the next one. Steps are taken out of place from the saved
/// previous state, so an accepted step is not copied back.
///
/// Steering: the law sees the running sub-phase index and the sub-phase's start time in its context; at every
/// sub-phase start it may (re)initialise its extra states, as its traits say (initial_extra_at at the first one
/// flown, then on_phase_start at each: control/steering.hpp, control/by_phase.hpp).
///
/// Formulations with a singular start (`F::startup_chart`, dynamics/concepts.hpp: the planet-fixed one at V = 0
/// and gamma = 90 deg, the 1st one in an equatorial orbit plane) are started in the Cartesian chart and switched
/// exactly once their `regular()` predicate holds; a flight that never becomes regular (due east from the equator)
/// stays in the Cartesian chart, which is exact. A flight that meets a singularity later (a vertical fall, an
/// orbit plane turned equatorial) goes back to the Cartesian chart there (`singular()`). Event and final states
/// are reported in the formulation's coordinates all the same.
///
/// Allocation: without dense output, a flight allocates nothing (the stepper, states and event table are fixed
/// size). With `options.sample_interval > 0` the sample vector is reserved once, up front (at most
/// `options.max_samples`); samples are taken every interval after the start and at both ends of every sub-phase
/// (so plotted phases join), and the flight stops with status sample_limit once max_samples are recorded.
///
/// Path peaks (`options.track_path_peaks`, simulate/path.hpp): the path quantities are measured at every step end
/// and their maxima refined between steps; fixed-size scratch, no allocation.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <span>
#include <tuple>
#include <type_traits>
#include <boost/hana.hpp>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/simulate/initial_condition.hpp"
#include "lvtraj/simulate/options.hpp"
#include "lvtraj/simulate/path.hpp"
#include "lvtraj/simulate/result.hpp"
#include "lvtraj/simulate/rhs.hpp"
#include "lvtraj/simulate/step_log.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::simulate {

/// Inertial state of a vehicle standing on the pad at t = 0: position on the sphere, velocity omega_E x r.
[[nodiscard]] inline dynamics::cartesian_state on_pad(const earth::spherical& planet, const earth::site& s, double mass) {
  const double r = planet.radius() + s.altitude;
  const Eigen::Vector3d R(r * std::cos(s.latitude) * std::cos(s.longitude), r * std::cos(s.latitude) * std::sin(s.longitude),
                          r * std::sin(s.latitude));
  return {R, Eigen::Vector3d(-planet.rotation_rate() * R[1], planet.rotation_rate() * R[0], 0.0), mass};
}

/// What fly<Formulation>(vehicle, env, steering, ...) returns.
template <class Formulation, class Vehicle, class Steering>
using flight_result_of = flight_result<state_size<Formulation, Steering>, Vehicle::max_events>;

namespace detail {

template <class Formulation, class Stepper, class Vehicle, class Atmosphere, class Steering>
class flight {
 public:
  static constexpr int n = state_size<Formulation, Steering>;
  using state_type = state_vector<Formulation, Steering>;
  using result_type = flight_result_of<Formulation, Vehicle, Steering>;
  using stepper_type = decltype(Stepper::template make<state_type>(1.0, 1.0));
  static constexpr std::size_t max_breakpoints = control::breakpoint_count<Steering>;
  static constexpr bool fsal =
      std::is_same_v<typename stepper_type::stepper_type::stepper_category, odeint::explicit_error_stepper_fsal_tag>;

  flight(const Vehicle& v, const dynamics::environment<Atmosphere>& env, const Steering& s, const options& o)
      : vehicle_(v), env_(env), steering_(s), opt_(o),
        stepper_(Stepper::template make<state_type>(o.absolute_tolerance, o.relative_tolerance, o.controller)) {}

  result_type run(const std::optional<initial_condition>& ic) {
    const double m0 = vehicle_.liftoff_mass();
    dynamics::cartesian_state c0 = ic ? ic->state : on_pad(env_.planet, env_.site, m0);
    first_phase_ = ic ? ic->first_phase : 0;
    if (first_phase_ == 0) c0.mass = m0;
    t_ = ic ? ic->time : 0.0;
    x_.setZero();
    startup_ = false;
    if constexpr (Formulation::startup_chart) startup_ = !Formulation::regular(c0, env_.planet, opt_.planet_fixed_min_horizontal_speed);
    if (startup_) dynamics::cartesian::from_cartesian(c0, t_, env_.planet, x_);
    else Formulation::from_cartesian(c0, t_, env_.planet, x_);
    r_ = c0.position.norm();
    r_dot_ = c0.position.dot(c0.velocity) / r_;
    r_ddot_ = 0.0;
    if constexpr (Steering::traits.start == control::extra_start::fixed) {  // else initial_extra_at(), at the first phase
      const auto e = steering_.initial_extra();
      for (int j = 0; j < Steering::extra_states; ++j) x_[Formulation::size + j] = e[j];
    }
    dt_ = opt_.initial_step;
    fairing_armed_ = first_phase_ > 0;  // a resumed flight counts the heat-flux peak as passed
    if (opt_.track_path_peaks) res_.peaks.emplace();
    if (opt_.sample_interval > 0.0) {
      sample_origin_ = t_;  // the start itself is sampled as the first phase's start
      intervals_sampled_ = 0;
      // clamped in double before the cast (the quotient may exceed any integer, e.g. a 1e300 s coast)
      const double wanted = estimated_duration() / opt_.sample_interval + 4.0 * Vehicle::max_events;
      const double cap = static_cast<double>(opt_.max_samples);
      res_.samples.reserve(static_cast<std::size_t>(wanted < cap ? wanted : cap));  // NaN or inf: the cap
    }
    record(first_phase_ == 0 ? vehicle::event_kind::liftoff : vehicle::event_kind::resume, -1, 0, 0.0);

    int element = 0;
    std::size_t k = 0;  // running sub-phase index
    boost::hana::for_each(vehicle_.elements, [&](const auto& el) {
      el.for_each_phase([&](const auto& ph) {
        if (res_.status == status::ok && k >= first_phase_ && k < opt_.phase_limit) {
          phase_ = k;
          fly_phase(ph, element);
        }
        ++k;
      });
      ++element;
    });
    res_.final_time = t_;
    res_.final_state = formulation_state();
    res_.final_inertial = inertial();
    // the terminal event; its mass still includes the last stage (or anything a phase limit left unjettisoned)
    if (res_.status == status::ok) record(vehicle::event_kind::injection, -1, 0, 0.0);
    return std::move(res_);
  }

 private:
  template <class Aero>
  using rhs_for = phase_rhs<Formulation, Atmosphere, Aero, Steering>;
  template <class Aero>
  using startup_rhs_for = phase_rhs<dynamics::cartesian, Atmosphere, Aero, Steering>;

  [[nodiscard]] double estimated_duration() const {
    double d = 0.0;
    boost::hana::for_each(vehicle_.elements, [&](const auto& el) { el.for_each_phase([&](const auto& ph) { d += ph.duration; }); });  // upper bound
    return d;
  }

  [[nodiscard]] dynamics::cartesian_state inertial() const {
    return startup_ ? dynamics::cartesian::to_cartesian(x_, t_, env_.planet) : Formulation::to_cartesian(x_, t_, env_.planet);
  }
  [[nodiscard]] state_type formulation_state() const {
    if (!startup_) return x_;
    state_type y = x_;
    Formulation::from_cartesian(dynamics::cartesian::to_cartesian(x_, t_, env_.planet), t_, env_.planet, y);
    return y;
  }
  [[nodiscard]] double mass() const { return x_[Formulation::size - 1]; }  // the mass is the last state of every chart
  void set_mass(double m) { x_[Formulation::size - 1] = m; }

  void record(vehicle::event_kind kind, int element, int member, double drop) {
    if (res_.event_count >= res_.event_storage.size()) return;  // cannot happen: capacity is max_events
    auto& e = res_.event_storage[res_.event_count++];
    e.t = t_;
    e.kind = kind;
    e.element = element;
    e.member = member;
    e.mass_before = mass();
    e.mass_after = mass() - drop;
    e.state = formulation_state();
    e.inertial = inertial();
  }

  template <class Aero>
  void fly_phase(const vehicle::phase<Aero>& ph, int element) {
    set_mass(mass() - pending_drop_);
    pending_drop_ = 0.0;
    phase_start_ = t_;
    start_steering(ph);
    if (opt_.sample_interval > 0.0 && !push_sample(observe(inertial(), t_, ph, x_))) return;  // phase start
    const double t_start = t_, m_start = mass(), t_end = t_ + ph.duration;
    double jettisoned = 0.0;
    // The mass flow is constant within a sub-phase, so its mass is exact: m = m_start - mdot (t - t_start), not the
    // integrator's sum of steps (a 6e-11 s burn lands on a t_end whose roundoff is ~1e-4 of its duration).
    const auto exact_mass = [&](double elapsed) { set_mass(m_start - jettisoned - ph.propulsion.mass_flow * elapsed); };
    const auto drop_fairing = [&] {
      jettison_fairing();
      jettisoned += vehicle_.payload_fairing.mass;
    };
    // Interior boundaries: the fairing jettison (an event) and the steering law's breakpoints (kinks of the pitch
    // program), so that no step straddles a mass or a control discontinuity.
    std::array<double, max_breakpoints + 1> cuts{};
    std::size_t n = 0;
    if constexpr (Steering::traits.breakpoints)
      for (const double b : steering_.breakpoints())
        if (b > t_ && b < t_end) cuts[n++] = b;
    const auto& fairing = vehicle_.payload_fairing;
    const bool fairing_here = fairing.mass > 0.0 && !fairing_gone_ && fairing.jettison_time < t_end;
    if (fairing_here && fairing.jettison_time > t_) cuts[n++] = fairing.jettison_time;
    for (std::size_t i = 1; i < n; ++i)  // insertion sort of a handful of times
      for (std::size_t j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
    for (std::size_t i = 0; i <= n && res_.status == status::ok; ++i) {
      // at a phase boundary or at 0 too; on the heat-flux rule, only if the flux is already down
      if (fairing_here && !fairing_gone_ && fairing.jettison_time <= t_ &&
          (!fairing.on_heat_flux() || (fairing_armed_ && measure(x_, t_, ph).heat_flux() <= fairing.heat_flux_limit)))
        drop_fairing();
      const double cut = i < n ? cuts[i] : t_end;
      integrate_to(cut, ph);
      while (res_.status == status::ok && fairing_due_) {  // stopped on the heat-flux crossing: drop it, go on
        exact_mass(t_ - t_start);
        drop_fairing();
        integrate_to(cut, ph);
      }
      // At the phase end, the duration itself: event masses are exact sums of the vehicle's data.
      if (res_.status == status::ok) exact_mass(i < n ? cuts[i] - t_start : ph.duration);
    }
    if (res_.status != status::ok) return;
    record(ph.end, element, ph.member, ph.drop_mass);
    if (opt_.sample_interval > 0.0 && !push_sample(observe(inertial(), t_, ph, x_))) return;
    pending_drop_ = ph.drop_mass;  // applied when the next phase starts: the final state keeps the last stage
    ++phase_index_;
  }

  /// At a sub-phase start: the steering law's extra states from the state where the flight starts (a law with
  /// initial_extra_at), then its on_phase_start hook (control::by_phase starts a segment's law there).
  template <class Aero>
  void start_steering(const vehicle::phase<Aero>& ph) {
    constexpr bool at_start = Steering::traits.start == control::extra_start::from_state;
    constexpr bool hook = Steering::traits.phase_hook;
    if constexpr (at_start || hook) {
      double* extra = x_.data() + Formulation::size;
      const auto ctx = startup_ ? startup_rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, t_}.context_at(x_, t_)
                                : rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, t_}.context_at(x_, t_);
      if constexpr (at_start) {
        if (phase_ == first_phase_) {
          const auto e = steering_.initial_extra_at(ctx);
          for (int j = 0; j < Steering::extra_states; ++j) extra[j] = e[j];
        }
      }
      if constexpr (hook) steering_.on_phase_start(ctx, extra);
    }
  }

  void jettison_fairing() {
    record(vehicle::event_kind::fairing_jettison, -1, 0, vehicle_.payload_fairing.mass);
    set_mass(mass() - vehicle_.payload_fairing.mass);
    fairing_gone_ = true;
    fairing_due_ = false;
  }

  /// Integrates to t_end, or to the heat-flux fairing crossing before it (then fairing_due_ is set).
  template <class Aero>
  void integrate_to(double t_end, const vehicle::phase<Aero>& ph) {
    rhs_for<Aero> main{&env_, &ph.propulsion, ph.aero, &steering_, &res_.rhs_evaluations, phase_, phase_start_};
    startup_rhs_for<Aero> start{&env_, &ph.propulsion, ph.aero, &steering_, &res_.rhs_evaluations, phase_, phase_start_};
    if (startup_) start(x_, dxdt_, t_);
    else main(x_, dxdt_, t_);
    const bool watch = opt_.track_path_peaks || heat_flux_fairing_pending();  // decided once per segment
    while (t_ < t_end) {
      if (res_.steps + res_.rejected_steps >= opt_.max_steps) return fail(status::step_limit);
      double dt = opt_.max_step > 0.0 ? std::min(dt_, opt_.max_step) : dt_;
      bool last = t_ + dt >= t_end;
      if (last) dt = t_end - t_;
      double kink = std::numeric_limits<double>::quiet_NaN();  // the kink altitude the step is shortened to land on
      if constexpr (Atmosphere::has_kinks) {
        if (opt_.land_on_atmosphere_kinks) {
          double k = 0.0;
          const double tau = time_to_kink(dt, k);
          if (tau < dt) {
            dt = tau;
            last = false;
            kink = k;
          }
        }
      }
      const bool to_kink = kink == kink;
      x_prev_ = x_;
      dxdt_prev_ = dxdt_;
      const double t_prev = t_;
      const double h = dt;  // try_step shrinks dt on a rejection
      const bool chart = startup_;
      // Out of place, from the copy into x_ (and dx/dt for an FSAL stepper): an accepted step is not copied back.
      odeint::controlled_step_result outcome;
      if constexpr (fsal)
        outcome = startup_ ? stepper_.try_step(start, x_prev_, dxdt_prev_, t_, x_, dxdt_, dt)
                           : stepper_.try_step(main, x_prev_, dxdt_prev_, t_, x_, dxdt_, dt);
      else
        outcome = startup_ ? stepper_.try_step(start, x_prev_, dxdt_prev_, t_, x_, dt)
                           : stepper_.try_step(main, x_prev_, dxdt_prev_, t_, x_, dt);
      if (outcome != odeint::success) {
        x_ = x_prev_;  // the rejected attempt wrote its end here
        dxdt_ = dxdt_prev_;
        ++res_.rejected_steps;
        dt_ = dt;
        // 8 ulps of the clock: a burn far shorter than a step is still subdivided where the clock can resolve it
        const double min_step = 8.0 * std::numeric_limits<double>::epsilon() * (1.0 + std::abs(t_));
        if (dt_ > min_step) continue;
        // The step collapsed. A sub-phase remainder itself below the clock's resolution cannot be subdivided: it
        // is one unchecked step, whose end mass fly_phase sets exactly.
        if (!(last && h <= min_step)) return fail(status::integration_failure);
        if (startup_) stepper_.stepper().do_step(start, x_, dxdt_, t_, h);
        else stepper_.stepper().do_step(main, x_, dxdt_, t_, h);
      }
      ++res_.steps;
      if (last) t_ = t_end;  // land exactly on the boundary: event times are exact sums of durations
      if constexpr (!fsal) {  // an FSAL stepper (dopri5) hands back dx/dt at the new point; others need a call
        if (startup_) start(x_, dxdt_, t_);
        else main(x_, dxdt_, t_);
      }
      // the controller's proposal; a step shortened to a boundary or a kink keeps the old one
      if (!last && !to_kink) dt_ = dt;
      if (!x_.allFinite()) return fail(status::integration_failure);
      if (watch && watch_path(t_prev, ph, t_end)) continue;  // re-take the step to the fairing's crossing time
      if (opt_.sample_interval > 0.0 && !emit_samples(t_prev, ph)) return;
      // Ground impact: below the surface and not climbing. On the pad r is the surface radius to roundoff and
      // the first steps of a small initial step move the vehicle less than that roundoff, so the height alone
      // would report an impact at t = h0; the radial speed of a vehicle lifting off is positive from the first
      // step, that of one sinking into the pad negative.
      const double r = startup_ ? dynamics::cartesian::radius(x_) : Formulation::radius(x_);
      const double r_dot = startup_ ? dynamics::cartesian::radial_speed(x_) : Formulation::radial_speed(x_);
      r_ddot_ = (r_dot - r_dot_) / (t_ - t_prev);  // over the step: the kink predictor's 2nd-order term
      r_ = r;
      r_dot_ = r_dot;
      if (r < env_.planet.radius() && !(r_dot > 0.0)) {
        record(vehicle::event_kind::ground_impact, -1, 0, 0.0);
        return fail(status::ground_impact);
      }
      if constexpr (Formulation::startup_chart) {
        if (startup_) {
          const auto c = dynamics::cartesian::to_cartesian(x_, t_, env_.planet);
          if (Formulation::regular(c, env_.planet, opt_.planet_fixed_min_horizontal_speed)) {
            close_path_segment(ph);  // the interpolant's chart changes here
            Formulation::from_cartesian(c, t_, env_.planet, x_);
            startup_ = false;
            main(x_, dxdt_, t_);
          }
        } else if (Formulation::singular(x_, 0.5 * opt_.planet_fixed_min_horizontal_speed)) {
          // A singularity met in flight (vertical flight, an equatorial plane): back to the Cartesian chart, as
          // exactly; the factor 2 between the two thresholds keeps the charts from alternating step by step.
          dynamics::cartesian::from_cartesian(Formulation::to_cartesian(x_, t_, env_.planet), t_, env_.planet, x_);
          startup_ = true;
          start(x_, dxdt_, t_);
        }
      }
      if (opt_.accepted_steps != nullptr) opt_.accepted_steps->add({t_prev, h, last, chart, startup_, kink});
    }
    close_path_segment(ph);
  }

  /// [s] until the altitude reaches the atmosphere's next kink in the direction of flight, predicted to 2nd order
  /// from the radial speed at the last step end and its change over that step (h + r_dot tau + r_ddot tau^2 / 2 =
  /// h_kink); infinity if no kink is reached within dt, or if it lies within the first kink_skip of the step: a
  /// kink that close to a step's start costs the step nothing (its error grows as the square of that distance).
  /// `kink` is set to the kink's altitude. simulate/sensitivity.hpp differentiates the same prediction.
  [[nodiscard]] double time_to_kink(double dt, double& kink) const {
    constexpr double inf = std::numeric_limits<double>::infinity();
    const auto kinks = env_.atmosphere.kinks();
    const double h = r_ - env_.planet.radius();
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

  [[nodiscard]] bool heat_flux_fairing_pending() const noexcept {
    const auto& f = vehicle_.payload_fairing;
    return f.on_heat_flux() && f.mass > 0.0 && !fairing_gone_;
  }

  /// The path quantities of a state of the current chart at t, under phase `ph`.
  template <class Aero>
  [[nodiscard]] path_point measure(const state_type& x, double t, const vehicle::phase<Aero>& ph) const {
    if (startup_) return measure_path(startup_rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, phase_start_}, x, t);
    return measure_path(rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, phase_start_}, x, t);
  }

  /// After the accepted step [t_prev, t_]: measures its end once for the heat-flux fairing and the peak finder.
  /// If the fairing's flux fell through its limit in this step, the crossing is located on the step's interpolant;
  /// the step is then rolled back and `t_end` moved to it, and true is returned (the step is not counted in the
  /// peaks: its re-take is). fairing_due_ says the jettison is due when the segment stops at t_end.
  template <class Aero>
  bool watch_path(double t_prev, const vehicle::phase<Aero>& ph, double& t_end) {
    const path_point p = measure(x_, t_, ph);
    const auto& fairing = vehicle_.payload_fairing;
    if (heat_flux_fairing_pending() && !fairing_due_) {
      const double limit = fairing.heat_flux_limit;
      if (fairing_armed_ && t_prev >= fairing.jettison_time && p.heat_flux() <= limit) {
        const auto excess = [&](double t) {  // q V - limit on the step's interpolant
          return measure(hermite(t_prev, x_prev_, dxdt_prev_, t_, x_, dxdt_, t), t, ph).heat_flux() - limit;
        };
        const double t_cross = crossing_time(excess, t_prev, excess(t_prev), t_, p.heat_flux() - limit);
        fairing_due_ = true;
        if (t_cross < t_) {
          x_ = x_prev_;
          dxdt_ = dxdt_prev_;
          t_ = t_prev;
          t_end = t_cross;
          return true;
        }
        t_end = t_;  // the crossing is this step's end
      } else if (p.heat_flux() > limit) {
        fairing_armed_ = true;
      }
    }
    if (opt_.track_path_peaks)
      peaks_.add_step(t_prev, x_prev_, dxdt_prev_, t_, x_, dxdt_, p,
                      [&](const state_type& x, double t) { return measure(x, t, ph); }, *res_.peaks);
    return false;
  }

  /// Ends a smooth stretch for the peak finder (phase boundary, fairing jettison, breakpoint or chart switch).
  template <class Aero>
  void close_path_segment(const vehicle::phase<Aero>& ph) {
    if (opt_.track_path_peaks) peaks_.close([&](const state_type& x, double t) { return measure(x, t, ph); }, *res_.peaks);
  }

  void fail(status s) { res_.status = s; }

  /// Appends a sample, or stops the flight with status sample_limit when options.max_samples are recorded.
  [[nodiscard]] bool push_sample(const sample& s) {
    if (res_.samples.size() >= opt_.max_samples) {
      fail(status::sample_limit);
      return false;
    }
    res_.samples.push_back(s);
    return true;
  }

  /// Samples at start + k * interval inside the step just taken, by cubic Hermite interpolation of (x, dx/dt) at
  /// its ends. The k-th time is computed from k (a running sum would stop advancing once interval < ulp(t)).
  /// Returns false when the sample limit stopped the flight.
  template <class Aero>
  [[nodiscard]] bool emit_samples(double t_prev, const vehicle::phase<Aero>& ph) {
    const double h = t_ - t_prev;
    for (double next = next_sample(); next <= t_ + 1e-9 * h; next = next_sample()) {
      const state_type xs = hermite(t_prev, x_prev_, dxdt_prev_, t_, x_, dxdt_, next);
      const auto c = startup_ ? dynamics::cartesian::to_cartesian(xs, next, env_.planet)
                              : Formulation::to_cartesian(xs, next, env_.planet);
      if (!push_sample(observe(c, next, ph, xs))) return false;
      ++intervals_sampled_;
    }
    return true;
  }
  [[nodiscard]] double next_sample() const {
    return sample_origin_ + static_cast<double>(intervals_sampled_ + 1) * opt_.sample_interval;
  }

  template <class Aero>
  [[nodiscard]] sample observe(const dynamics::cartesian_state& c, double t, const vehicle::phase<Aero>& ph,
                               const state_type& xs) const {
    state_type xc = xs;  // Cartesian chart, keeping the steering law's own states
    dynamics::cartesian::from_cartesian(c, t, env_.planet, xc);
    const path_point p = measure_path(startup_rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, phase_start_}, xc, t);
    const auto k = dynamics::cartesian::kinematics_of(xc, t, env_.planet);
    const auto el = dynamics::elements_of(c, env_.planet);
    const double vr = k.v_relative.norm(), vi = k.v_inertial.norm();
    return {t,
            k.r - env_.planet.radius(),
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
            ph.propulsion.burning(),
            phase_index_};
  }

  const Vehicle& vehicle_;
  const dynamics::environment<Atmosphere>& env_;
  const Steering& steering_;
  const options& opt_;
  stepper_type stepper_;
  result_type res_{};
  state_type x_, dxdt_, x_prev_, dxdt_prev_;
  double t_ = 0.0, dt_ = 0.0, sample_origin_ = 0.0, pending_drop_ = 0.0;
  double r_ = 0.0, r_dot_ = 0.0, r_ddot_ = 0.0;  // [m, m/s, m/s^2] radius and its rates at the last step end
  std::size_t intervals_sampled_ = 0;
  bool fairing_gone_ = false;
  bool fairing_armed_ = false;  ///< heat-flux rule: the flux has been above the limit (or the flight resumed)
  bool fairing_due_ = false;    ///< heat-flux rule: the segment stopped at the crossing, the jettison is due
  peak_finder<state_type> peaks_{};
  std::size_t first_phase_ = 0;
  bool startup_ = false;
  int phase_index_ = 0;
  std::size_t phase_ = 0;     // running sub-phase index of the phase being flown (the steering context's)
  double phase_start_ = 0.0;  // [s] when it started
};

}  // namespace detail

/// Flies `vehicle` in `env` under `steering`, in the coordinates of `Formulation` (dynamics::inertial_orbit_plane,
/// dynamics::planet_fixed or dynamics::cartesian), with the odeint stepper policy `Stepper`.
/// Throws lvtraj::invalid_input for a meaningless vehicle, site or option, before flying.
template <dynamics::formulation Formulation, class Stepper = dormand_prince5, class Vehicle, class Atmosphere, class Steering>
[[nodiscard]] auto fly(const Vehicle& vehicle, const dynamics::environment<Atmosphere>& env, const Steering& steering,
                       const options& opt = {}, const std::optional<initial_condition>& ic = std::nullopt) {
  static_assert(control::steering_law<Steering>, "the steering argument does not model lvtraj::control::steering_law");
  opt.validate();
  env.validate();
  vehicle.validate();
  steering.validate();
  if (ic) {
    check::finite("initial_condition.time", ic->time);
    if (!ic->state.position.allFinite() || !ic->state.velocity.allFinite())
      throw invalid_input("initial_condition.state", std::nan(""), "finite");
    if (ic->first_phase > 0) check::positive("initial_condition.state.mass", ic->state.mass);  // resumed: its own mass
  }
  detail::flight<Formulation, Stepper, Vehicle, Atmosphere, Steering> f(vehicle, env, steering, opt);
  return f.run(ic);
}

}  // namespace lvtraj::simulate
