#pragma once
/// \file fly<Formulation>(vehicle, environment, steering, options): phase-by-phase integration of an ascent.
///
/// Every sub-phase of every vehicle element (see vehicle/elements.hpp) is integrated with its own monomorphic
/// right-hand side (simulate/rhs.hpp) by an odeint controlled stepper in a hand-written stepping loop. The last
/// step of a sub-phase is shortened to land exactly on its end, so no step straddles an ignition, a burnout, a
/// jettison or a coast end; the event's jettison is then applied to the mass and the next sub-phase starts. A
/// fairing jettison and the steering law's `breakpoints()` (a law with traits.breakpoints: the pitch program's knots) are landed
/// on the same way. A fairing whose jettison time is at or before a phase start is jettisoned there. The flight
/// stops with a status on ground impact, a non-finite state, a collapsed step, the step limit or the sample limit.
///
/// Observers: the loop shows every accepted step (simulate/path.hpp's step_ends) to plain member objects, each
/// called at fixed points and inlined, a no-op where its feature is off: the fairing rule
/// (simulate/fairing_rule.hpp, whose heat-flux crossing re-takes the step to end there), the path-peak tracker
/// (simulate/observe_path_peaks.hpp, also told where a smooth stretch ends), the sampler (simulate/sampler.hpp,
/// also fed at both ends of every sub-phase) and the kink predictor (simulate/kink_predictor.hpp).
///
/// Step control: the step size comes from options.controller (the PI controller of
/// simulate/step_control.hpp by default), and, with options.land_on_atmosphere_kinks, a step that would cross an
/// altitude where the atmosphere has a kink is shortened to end there; a step so shortened, like one shortened to
/// a boundary, leaves the controller's proposal for the next one. Steps are taken out of place from the saved
/// previous state, so an accepted step is not copied back.
///
/// Steering: the law sees the running sub-phase index and the sub-phase's start time in its context; at every
/// sub-phase start it may (re)initialise its extra states (initial_extra_at at the first one flown, then
/// on_phase_start at each: control/steering.hpp, control/by_phase.hpp).
///
/// Formulations with a singular start are started in the Cartesian chart and switched exactly once they are
/// regular (simulate/startup_chart.hpp); event and final states are reported in the formulation's coordinates.
///
/// Allocation: without dense output, a flight allocates nothing (the stepper, states, event table and observers
/// are fixed size); with it, the sample vector is reserved once, up front (simulate/sampler.hpp).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <optional>
#include <tuple>
#include <type_traits>
#include <boost/hana.hpp>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/simulate/fairing_rule.hpp"
#include "lvtraj/simulate/initial_condition.hpp"
#include "lvtraj/simulate/kink_predictor.hpp"
#include "lvtraj/simulate/observe_path_peaks.hpp"
#include "lvtraj/simulate/options.hpp"
#include "lvtraj/simulate/path.hpp"
#include "lvtraj/simulate/result.hpp"
#include "lvtraj/simulate/rhs.hpp"
#include "lvtraj/simulate/sampler.hpp"
#include "lvtraj/simulate/startup_chart.hpp"
#include "lvtraj/simulate/step_log.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::simulate {

/// What fly<Formulation>(vehicle, env, steering, ...) returns.
template <class Formulation, class Vehicle, class Steering>
using flight_result_of = flight_result<state_size<Formulation, Steering>, Vehicle::max_events>;

namespace detail {

template <class Formulation, class Stepper, class Vehicle, class Atmosphere, class Steering>
class flight {
 public:
  static constexpr int n = state_size<Formulation, Steering>;
  using state_type = state_vector<Formulation, Steering>;
  using result_type = flight_result<n, Vehicle::max_events>;
  using stepper_type = decltype(Stepper::template make<state_type>(1.0, 1.0));
  static constexpr std::size_t max_breakpoints = [] {
    if constexpr (Steering::traits.breakpoints)
      return std::tuple_size_v<std::decay_t<decltype(std::declval<const Steering&>().breakpoints())>>;
    else
      return std::size_t{0};
  }();
  static constexpr bool fsal =
      std::is_same_v<typename stepper_type::stepper_type::stepper_category, odeint::explicit_error_stepper_fsal_tag>;

  flight(const Vehicle& v, const dynamics::environment<Atmosphere>& env, const Steering& s, const options& o)
      : vehicle_(v), env_(env), steering_(s), opt_(o),
        stepper_(Stepper::template make<state_type>(o.absolute_tolerance, o.relative_tolerance, o.controller)),
        fairing_(v.payload_fairing), sampler_(o.sample_interval, o.max_samples), kinks_(o.land_on_atmosphere_kinks) {}

  result_type run(const std::optional<initial_condition>& ic) {
    const double m0 = vehicle_.liftoff_mass();
    dynamics::cartesian_state c0 = ic ? ic->state : on_pad(env_.planet, env_.site, m0);
    first_phase_ = ic ? ic->first_phase : 0;
    if (first_phase_ == 0) c0.mass = m0;
    t_ = ic ? ic->time : 0.0;
    x_.setZero();
    chart_.start(c0, t_, env_.planet, opt_.planet_fixed_min_horizontal_speed, x_);
    const double r0 = c0.position.norm();
    kinks_.start(r0, c0.position.dot(c0.velocity) / r0);
    if constexpr (Steering::traits.start == control::extra_start::fixed) {  // else initial_extra_at(), when the first phase starts
      const auto e = steering_.initial_extra();
      for (int j = 0; j < Steering::extra_states; ++j) x_[Formulation::size + j] = e[j];
    }
    dt_ = opt_.initial_step;
    fairing_.start(first_phase_ > 0);
    peaks_.start(opt_.track_path_peaks, res_.peaks);
    if (sampler_.enabled()) sampler_.start(t_, estimated_duration(), 4.0 * Vehicle::max_events, res_.samples);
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

  [[nodiscard]] dynamics::cartesian_state inertial() const { return chart_.to_cartesian(x_, t_, env_.planet); }
  [[nodiscard]] state_type formulation_state() const { return chart_.in_formulation(x_, t_, env_.planet); }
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
    if (!sample_here(ph)) return;  // phase start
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
    const double fairing_time = vehicle_.payload_fairing.jettison_time;
    const bool fairing_here = fairing_.on_before(t_end);
    if (fairing_here && fairing_time > t_) cuts[n++] = fairing_time;
    for (std::size_t i = 1; i < n; ++i)  // insertion sort of a handful of times
      for (std::size_t j = i; j > 0 && cuts[j] < cuts[j - 1]; --j) std::swap(cuts[j], cuts[j - 1]);
    for (std::size_t i = 0; i <= n && res_.status == status::ok; ++i) {
      // at a phase boundary or at 0 too; on the heat-flux rule, only if the flux is already down
      if (fairing_here && fairing_.due_at(t_, [&] { return measure(x_, t_, ph).heat_flux(); })) drop_fairing();
      const double cut = i < n ? cuts[i] : t_end;
      integrate_to(cut, ph);
      while (res_.status == status::ok && fairing_.due()) {  // stopped on the heat-flux crossing: drop it, go on
        exact_mass(t_ - t_start);
        drop_fairing();
        integrate_to(cut, ph);
      }
      // At the phase end, the duration itself: event masses are exact sums of the vehicle's data.
      if (res_.status == status::ok) exact_mass(i < n ? cuts[i] - t_start : ph.duration);
    }
    if (res_.status != status::ok) return;
    record(ph.end, element, ph.member, ph.drop_mass);
    if (!sample_here(ph)) return;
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
      const auto ctx = chart_.cartesian() ? startup_rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, t_}.context_at(x_, t_)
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
    fairing_.jettisoned();
  }

  /// Integrates to t_end, or to the heat-flux fairing crossing before it (then the fairing is due).
  template <class Aero>
  void integrate_to(double t_end, const vehicle::phase<Aero>& ph) {
    rhs_for<Aero> main{&env_, &ph.propulsion, ph.aero, &steering_, &res_.rhs_evaluations, phase_, phase_start_};
    startup_rhs_for<Aero> start{&env_, &ph.propulsion, ph.aero, &steering_, &res_.rhs_evaluations, phase_, phase_start_};
    if (chart_.cartesian()) start(x_, dxdt_, t_);
    else main(x_, dxdt_, t_);
    const auto measure_here = [&](const state_type& x, double t) { return measure(x, t, ph); };
    const auto sample_at = [&](const state_type& x, double t) {
      return observe(chart_.to_cartesian(x, t, env_.planet), t, ph, x);
    };
    const bool watch = peaks_.enabled() || fairing_.watching();  // decided once per segment
    while (t_ < t_end) {
      if (res_.steps + res_.rejected_steps >= opt_.max_steps) return fail(status::step_limit);
      double dt = opt_.max_step > 0.0 ? std::min(dt_, opt_.max_step) : dt_;
      bool last = t_ + dt >= t_end;
      if (last) dt = t_end - t_;
      const double kink = kinks_.shorten(env_.atmosphere, env_.planet.radius(), dt, last);  // NaN: not shortened
      const bool to_kink = kink == kink;
      x_prev_ = x_;
      dxdt_prev_ = dxdt_;
      const double t_prev = t_;
      const double h = dt;  // try_step shrinks dt on a rejection
      const bool chart = chart_.cartesian();  // the step's chart (it may switch at the step's end)
      // Out of place, from the copy into x_ (and dx/dt for an FSAL stepper): an accepted step is not copied back.
      odeint::controlled_step_result outcome;
      if constexpr (fsal)
        outcome = chart ? stepper_.try_step(start, x_prev_, dxdt_prev_, t_, x_, dxdt_, dt)
                        : stepper_.try_step(main, x_prev_, dxdt_prev_, t_, x_, dxdt_, dt);
      else
        outcome = chart ? stepper_.try_step(start, x_prev_, dxdt_prev_, t_, x_, dt)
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
        if (chart_.cartesian()) stepper_.stepper().do_step(start, x_, dxdt_, t_, h);
        else stepper_.stepper().do_step(main, x_, dxdt_, t_, h);
      }
      ++res_.steps;
      if (last) t_ = t_end;  // land exactly on the boundary: event times are exact sums of durations
      if constexpr (!fsal) {  // an FSAL stepper (dopri5) hands back dx/dt at the new point; others need a call
        if (chart_.cartesian()) start(x_, dxdt_, t_);
        else main(x_, dxdt_, t_);
      }
      // the controller's proposal; a step shortened to a boundary or a kink keeps the old one
      if (!last && !to_kink) dt_ = dt;
      if (!x_.allFinite()) return fail(status::integration_failure);
      const step_ends<state_type> step{t_prev, x_prev_, dxdt_prev_, t_, x_, dxdt_};
      if (watch) {  // the step's end measured once for both
        const path_point p = measure(x_, t_, ph);
        if (const auto t_cross = fairing_.step_accepted(step, p, measure_here)) {
          if (*t_cross < t_) {  // re-take the step to end at the crossing (not counted in the peaks: its re-take is)
            x_ = x_prev_;
            dxdt_ = dxdt_prev_;
            t_ = t_prev;
            t_end = *t_cross;
            continue;
          }
          t_end = t_;  // the crossing is this step's end
        }
        peaks_.step_accepted(step, p, measure_here);
      }
      if (sampler_.enabled() && !sampler_.step_accepted(step, sample_at)) return fail(status::sample_limit);
      // Ground impact: below the surface and not climbing. On the pad r is the surface radius to roundoff and
      // the first steps of a small initial step move the vehicle less than that roundoff, so the height alone
      // would report an impact at t = h0; the radial speed of a vehicle lifting off is positive from the first
      // step, that of one sinking into the pad negative.
      const double r = chart_.radius(x_), r_dot = chart_.radial_speed(x_);
      kinks_.step_accepted(r, r_dot, t_ - t_prev);
      if (r < env_.planet.radius() && !(r_dot > 0.0)) {
        record(vehicle::event_kind::ground_impact, -1, 0, 0.0);
        return fail(status::ground_impact);
      }
      // at the switch to the formulation's chart the interpolant's chart changes: the peaks' segment ends there
      if (chart_.step_accepted(x_, t_, env_.planet, opt_.planet_fixed_min_horizontal_speed,
                               [&] { peaks_.segment_end(measure_here); })) {
        if (chart_.cartesian()) start(x_, dxdt_, t_);
        else main(x_, dxdt_, t_);
      }
      if (opt_.accepted_steps != nullptr) opt_.accepted_steps->add({t_prev, h, last, chart, chart_.cartesian(), kink});
    }
    peaks_.segment_end(measure_here);
  }

  /// The path quantities of a state of the current chart at t, under phase `ph`.
  template <class Aero>
  [[nodiscard]] path_point measure(const state_type& x, double t, const vehicle::phase<Aero>& ph) const {
    if (chart_.cartesian()) return measure_path(startup_rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, phase_start_}, x, t);
    return measure_path(rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, phase_start_}, x, t);
  }

  void fail(status s) { res_.status = s; }

  /// With dense output, samples the current state; false when the sample limit stopped the flight.
  template <class Aero>
  [[nodiscard]] bool sample_here(const vehicle::phase<Aero>& ph) {
    if (!sampler_.enabled() || sampler_.push(observe(inertial(), t_, ph, x_))) return true;
    fail(status::sample_limit);
    return false;
  }

  /// The sample at t of the inertial state c, whose state vector xs (current chart) holds the steering's states.
  template <class Aero>
  [[nodiscard]] sample observe(const dynamics::cartesian_state& c, double t, const vehicle::phase<Aero>& ph,
                               const state_type& xs) const {
    return sample_of(startup_rhs_for<Aero>{&env_, &ph.propulsion, ph.aero, &steering_, nullptr, phase_, phase_start_}, c, t, xs,
                     phase_index_);
  }

  const Vehicle& vehicle_;
  const dynamics::environment<Atmosphere>& env_;
  const Steering& steering_;
  const options& opt_;
  stepper_type stepper_;
  result_type res_{};
  state_type x_, dxdt_, x_prev_, dxdt_prev_;
  double t_ = 0.0, dt_ = 0.0, pending_drop_ = 0.0;
  fairing_rule fairing_;
  path_peak_observer<state_type> peaks_{};
  sampler sampler_;
  kink_predictor kinks_;
  std::size_t first_phase_ = 0;
  startup_chart<Formulation> chart_{};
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
