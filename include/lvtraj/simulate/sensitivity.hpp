#pragma once
/// \file Forward sensitivities of a flight: the nominal flight's accepted steps (simulate/step_log.hpp) replayed
/// with dual numbers (core/autodiff.hpp) through the same templated right-hand sides (simulate/rhs.hpp) and the same
/// Dormand-Prince 5(4) tableau as odeint's runge_kutta_dopri5 (Dormand & Prince 1980), in the same order of
/// operations. The step sizes are the nominal flight's, held fixed: the derivatives are those of the discrete
/// solution the optimiser sees (internal numerical differentiation, Bock 1981), smooth and free of the error
/// controller's noise, and the real parts reproduce the nominal flight to roundoff.
///
/// Event times carry derivatives: a sub-phase's duration is a dual number (a coast's length, a final burn's
/// cut-off), so its end time is one, and the step that lands on it has the dual length t_end - t; the steps after
/// it start at dual times. The mass at every segment end is the exact m_start - mdot (t - t_start), as in the
/// nominal flight, with its derivative. The lift-off mass (the payload) and each sub-phase's jettisoned mass are
/// dual too. Branches (atmosphere layers, pitch segments, the chart) follow the nominal flight.
///
/// A flight may start at a resumed state (basic_initial_condition, its time and state dual: the end of a lower
/// flight replayed before it) and stop at a phase limit, as fly() does. A steering law with states of its own (the
/// costate-free law's beta and z) has them appended to the replayed state, starting at its initial_extra(), which
/// is dual when the law's parameters are.
///
/// Not replayed (the replay reports `supported = false` and the caller falls back to finite differences): a
/// heat-flux fairing rule (its jettison time is a root of the flight), a law whose states start at
/// initial_extra_at() or are reset on_phase_start() (control::by_phase).
/// Allocation: none (fixed-size duals, states and per-phase tables; the step log is reserved by its owner).
#include <algorithm>
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <span>
#include <tuple>
#include <type_traits>
#include <utility>
#include <boost/hana.hpp>

#include "lvtraj/core/config.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/concepts.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/simulate/rhs.hpp"
#include "lvtraj/simulate/step_log.hpp"

namespace lvtraj::simulate {

/// The number of sub-phases a vehicle type can emit.
template <class Vehicle>
inline constexpr std::size_t max_phases_of = Vehicle::max_events - 3;

/// What the decision variables change in the vehicle, with their derivatives: the lift-off mass and, per
/// sub-phase (running index), its duration and the mass jettisoned at its end.
template <class D, std::size_t MaxPhases>
struct dual_vehicle_terms {
  D liftoff_mass = 0.0;
  std::array<D, MaxPhases> duration{};
  std::array<D, MaxPhases> drop{};
};

/// The terms of a vehicle with no derivatives (constants), to be seeded by the caller.
template <class D, class Vehicle>
[[nodiscard]] dual_vehicle_terms<D, max_phases_of<Vehicle>> constant_terms(const Vehicle& v) {
  dual_vehicle_terms<D, max_phases_of<Vehicle>> t;
  t.liftoff_mass = D(v.liftoff_mass());
  std::size_t k = 0;
  boost::hana::for_each(v.elements, [&](const auto& el) {
    el.for_each_phase([&](const auto& ph) {
      t.duration[k] = D(ph.duration);
      t.drop[k] = D(ph.drop_mass);
      ++k;
    });
  });
  return t;
}

/// A fixed start (no derivatives) in dual numbers.
template <class D>
[[nodiscard]] basic_initial_condition<D> constant_start(const initial_condition& ic) {
  return {D(ic.time), {ic.state.position.template cast<D>(), ic.state.velocity.template cast<D>(), D(ic.state.mass)}, ic.first_phase};
}

/// The replayed flight's end, in dual numbers.
template <class D, int N>
struct dual_flight_end {
  bool supported = true;  ///< false: the flight has a feature the replay does not differentiate (see the file)
  bool matched = true;    ///< false: the log does not belong to this flight (a step's start time differs)
  D final_time = 0.0;
  Eigen::Matrix<D, N, 1> final_state = Eigen::Matrix<D, N, 1>::Zero();  ///< in the chart it ended in
  dynamics::basic_cartesian_state<D> final_inertial{};
  D pending_drop = 0.0;  ///< [kg] the mass jettisoned at the end of the last sub-phase flown (not yet subtracted)
  [[nodiscard]] bool ok() const noexcept { return supported && matched; }
};

/// Where the next sub-phase resumes after a replayed flight that stopped at a phase limit: its end, after the last
/// sub-phase's jettison (as mission::resume_after does for a flight).
template <class D, int N>
[[nodiscard]] basic_initial_condition<D> resume_after(const dual_flight_end<D, N>& lower, std::size_t next_phase) {
  basic_initial_condition<D> ic{lower.final_time, lower.final_inertial, next_phase};
  ic.state.mass = lower.final_inertial.mass - lower.pending_drop;
  return ic;
}

namespace detail {

/// out = x + sum_j a_j k_j, summed left to right as odeint's scale_sum operations (so the real parts are the same),
/// in place, one component at a time (no vector temporaries of dual numbers).
template <class State, class D, std::size_t K>
LVTRAJ_FLATTEN void combine(State& out, const State& x, const std::array<D, K>& a, const std::array<const State*, K>& k) {
  for (int i = 0; i < x.size(); ++i) {
    D sum = x[i];
    for (std::size_t j = 0; j < K; ++j) sum += a[j] * (*k[j])[i];
    out[i] = sum;
  }
}

/// One Dormand-Prince 5(4) step of length h from (x, dxdt, t) to (out, dxdt_out): odeint's runge_kutta_dopri5
/// do_step_impl, coefficient for coefficient and sum for sum (Dormand & Prince 1980, Table 2).
template <class Rhs, class State, class D>
void dormand_prince5_step(const Rhs& f, const State& x, const State& dxdt, const D& t, const D& h, State& out,
                          State& dxdt_out) {
  constexpr double a2 = 1.0 / 5, a3 = 3.0 / 10, a4 = 4.0 / 5, a5 = 8.0 / 9;
  constexpr double b21 = 1.0 / 5;
  constexpr double b31 = 3.0 / 40, b32 = 9.0 / 40;
  constexpr double b41 = 44.0 / 45, b42 = -56.0 / 15, b43 = 32.0 / 9;
  constexpr double b51 = 19372.0 / 6561, b52 = -25360.0 / 2187, b53 = 64448.0 / 6561, b54 = -212.0 / 729;
  constexpr double b61 = 9017.0 / 3168, b62 = -355.0 / 33, b63 = 46732.0 / 5247, b64 = 49.0 / 176, b65 = -5103.0 / 18656;
  constexpr double c1 = 35.0 / 384, c3 = 500.0 / 1113, c4 = 125.0 / 192, c5 = -2187.0 / 6784, c6 = 11.0 / 84;
  State xt, k2, k3, k4, k5, k6;
  combine(xt, x, std::array<D, 1>{D(h * b21)}, std::array<const State*, 1>{&dxdt});
  f(xt, k2, D(t + h * a2));
  combine(xt, x, std::array<D, 2>{D(h * b31), D(h * b32)}, std::array<const State*, 2>{&dxdt, &k2});
  f(xt, k3, D(t + h * a3));
  combine(xt, x, std::array<D, 3>{D(h * b41), D(h * b42), D(h * b43)}, std::array<const State*, 3>{&dxdt, &k2, &k3});
  f(xt, k4, D(t + h * a4));
  combine(xt, x, std::array<D, 4>{D(h * b51), D(h * b52), D(h * b53), D(h * b54)},
          std::array<const State*, 4>{&dxdt, &k2, &k3, &k4});
  f(xt, k5, D(t + h * a5));
  combine(xt, x, std::array<D, 5>{D(h * b61), D(h * b62), D(h * b63), D(h * b64), D(h * b65)},
          std::array<const State*, 5>{&dxdt, &k2, &k3, &k4, &k5});
  f(xt, k6, D(t + h));
  combine(out, x, std::array<D, 5>{D(h * c1), D(h * c3), D(h * c4), D(h * c5), D(h * c6)},
          std::array<const State*, 5>{&dxdt, &k3, &k4, &k5, &k6});
  f(out, dxdt_out, D(t + h));
}

template <dynamics::formulation Formulation, class Vehicle, class Atmosphere, class Law, class D>
class dual_replay {
 public:
  static constexpr int n = state_size<Formulation, Law>;
  using state_type = Eigen::Matrix<D, n, 1>;
  using terms_type = dual_vehicle_terms<D, max_phases_of<Vehicle>>;
  static constexpr bool starts_own_states = Law::traits.start == control::extra_start::from_state || Law::traits.phase_hook;
  static constexpr std::size_t max_breakpoints = control::breakpoint_count<Law>;

  dual_replay(const Vehicle& v, const dynamics::environment<Atmosphere>& env, const Law& law, const terms_type& terms,
              const step_log& log, const std::optional<basic_initial_condition<D>>& start, std::size_t phase_limit)
      : vehicle_(v), env_(env), law_(law), terms_(terms), steps_(log.steps()), start_(start), phase_limit_(phase_limit) {}

  dual_flight_end<D, n> run() {
    if (vehicle_.payload_fairing.mass > 0.0 && vehicle_.payload_fairing.on_heat_flux()) end_.supported = false;
    if constexpr (starts_own_states) end_.supported = false;
    if (!end_.ok()) return end_;
    // The start as in fly(): the pad, whose state depends on the decision variables through its mass only, or the
    // resumed state, dual all through (first_phase > 0: with its own mass).
    dynamics::basic_cartesian_state<D> c0;
    if (start_) {
      c0 = start_->state;
      t_ = start_->time;
    } else {
      const dynamics::cartesian_state pad = on_pad(env_.planet, env_.site, 0.0);
      c0.position = pad.position.template cast<D>();
      c0.velocity = pad.velocity.template cast<D>();
    }
    const std::size_t first_phase = start_ ? start_->first_phase : 0;
    if (first_phase == 0) c0.mass = terms_.liftoff_mass;
    startup_ = !steps_.empty() && steps_.front().startup_chart;
    // the formulation's coordinate changes are templates on the scalar (dynamics::formulation)
    if (startup_) dynamics::cartesian::from_cartesian(c0, t_, env_.planet, x_);
    else Formulation::from_cartesian(c0, t_, env_.planet, x_);
    if constexpr (Law::traits.start == control::extra_start::fixed) {  // the law's own states, as fly() starts them
      const auto e = law_.initial_extra();
      for (int j = 0; j < Law::extra_states; ++j) x_[Formulation::size + j] = D(e[static_cast<std::size_t>(j)]);
    }
    r_ = c0.position.norm();  // as fly(): the kink predictor's radius and rates at the start
    r_dot_ = D(c0.position.dot(c0.velocity)) / r_;
    r_ddot_ = D(0.0);
    std::size_t k = 0;
    boost::hana::for_each(vehicle_.elements, [&](const auto& el) {
      el.for_each_phase([&](const auto& ph) {
        if (end_.ok() && k >= first_phase && k < phase_limit_) fly_phase(ph, k);
        ++k;
      });
    });
    if (!end_.ok()) return end_;
    end_.final_time = t_;
    end_.final_state = x_;
    end_.final_inertial = startup_ ? dynamics::cartesian::to_cartesian(x_, t_, env_.planet)
                                   : Formulation::to_cartesian(x_, t_, env_.planet);
    end_.pending_drop = pending_drop_;
    return end_;
  }

 private:
  D& mass() { return x_[Formulation::size - 1]; }

  template <class Aero>
  void fly_phase(const vehicle::phase<Aero>& ph, std::size_t k) {
    mass() -= pending_drop_;
    pending_drop_ = D(0.0);
    const D t_start = t_, m_start = mass(), t_end = t_ + terms_.duration[k];
    phase_ = k;
    phase_start_ = value(t_);
    D jettisoned = 0.0;
    // The cuts of fly_phase: the law's breakpoints and a timed fairing jettison inside the sub-phase.
    // Unused slots are +inf, so the whole array sorts (a fixed-length sort: GCC 12 misreads a sort of the first
    // `count` as out of bounds, -Warray-bounds) and the cuts come first.
    std::array<D, max_breakpoints + 1> cuts;
    cuts.fill(D(std::numeric_limits<double>::infinity()));
    std::size_t count = 0;
    if constexpr (max_breakpoints > 0)
      for (const auto& b : law_.breakpoints())
        if (value(b) > value(t_) && value(b) < value(t_end)) cuts[count++] = b;
    const auto& fairing = vehicle_.payload_fairing;
    const bool fairing_here = fairing.mass > 0.0 && !fairing_gone_ && fairing.jettison_time < value(t_end);
    if (fairing_here && fairing.jettison_time > value(t_)) cuts[count++] = D(fairing.jettison_time);
    std::sort(cuts.begin(), cuts.end(), [](const D& a, const D& b) { return value(a) < value(b); });
    for (std::size_t i = 0; i <= count && end_.ok(); ++i) {
      if (fairing_here && !fairing_gone_ && fairing.jettison_time <= value(t_)) {
        mass() -= fairing.mass;
        jettisoned += fairing.mass;
        fairing_gone_ = true;
      }
      const D cut = i < count ? cuts[i] : t_end;
      integrate_to(cut, ph);
      if (end_.ok()) mass() = m_start - jettisoned - ph.propulsion.mass_flow * (i < count ? D(cuts[i] - t_start) : terms_.duration[k]);
    }
    pending_drop_ = terms_.drop[k];
  }

  template <class F, class Aero>
  [[nodiscard]] phase_rhs<F, Atmosphere, Aero, Law> rhs(const vehicle::phase<Aero>& ph) const {
    return {&env_, &ph.propulsion, ph.aero, &law_, nullptr, phase_, phase_start_};
  }

  template <class Aero>
  LVTRAJ_FLATTEN void evaluate(const vehicle::phase<Aero>& ph, const state_type& x, state_type& dxdt, const D& t) const {
    if (startup_) rhs<dynamics::cartesian>(ph).template eval<D>(x, dxdt, t);
    else rhs<Formulation>(ph).template eval<D>(x, dxdt, t);
  }

  template <class Aero>
  void integrate_to(const D& t_end, const vehicle::phase<Aero>& ph) {
    evaluate(ph, x_, dxdt_, t_);
    const auto f = [&](const state_type& x, state_type& dxdt, const D& t) { evaluate(ph, x, dxdt, t); };
    while (value(t_) < value(t_end)) {
      if (next_ >= steps_.size() || steps_[next_].t0 != value(t_) || steps_[next_].startup_chart != startup_) {
        end_.matched = false;
        return;
      }
      const step_log::step& s = steps_[next_++];
      D h = s.last ? D(t_end - t_) : D(s.h);  // the step onto an event: its length carries the event's derivative
      // A step landed on an atmosphere kink: its length is fly()'s predicted crossing time, whose derivative it
      // carries (the nominal length exactly, plus the prediction's derivative part).
      if (!s.last && s.kink == s.kink) {
        const D tau = kink_time(s.kink);
        h = D(s.h) + (tau - D(value(tau)));
      }
      const D t_before = t_;
      dormand_prince5_step(f, x_, dxdt_, t_, h, x_new_, dxdt_new_);
      x_ = x_new_;
      dxdt_ = dxdt_new_;
      t_ = s.last ? t_end : D(t_ + h);
      track_radius(t_before);
      if (s.startup_after != startup_) {
        switch_chart();
        evaluate(ph, x_, dxdt_, t_);
      }
    }
  }

  /// fly()'s kink predictor (simulate/kink_predictor.hpp) in dual numbers: the time until the altitude reaches
  /// `kink` from h + r_dot tau + r_ddot tau^2 / 2.
  [[nodiscard]] D kink_time(double kink) const {
    using std::sqrt;
    const D d = D(kink) - (r_ - env_.planet.radius());
    const D root = sqrt(r_dot_ * r_dot_ + 2.0 * r_ddot_ * d);
    return 2.0 * d / (value(r_dot_) >= 0.0 ? D(r_dot_ + root) : D(r_dot_ - root));
  }
  /// After a step from t_before: the radius and its rates, as fly() keeps them for the kink predictor.
  void track_radius(const D& t_before) {
    const auto c = startup_ ? dynamics::cartesian::to_cartesian(x_, t_, env_.planet) : Formulation::to_cartesian(x_, t_, env_.planet);
    const D r = c.position.norm();
    const D r_dot = D(c.position.dot(c.velocity)) / r;
    r_ddot_ = (r_dot - r_dot_) / (t_ - t_before);
    r_ = r;
    r_dot_ = r_dot;
  }

  /// The chart switch the nominal flight made after this step, as an exact change of coordinates in dual numbers.
  void switch_chart() {
    if (startup_) Formulation::from_cartesian(dynamics::cartesian::to_cartesian(x_, t_, env_.planet), t_, env_.planet, x_);
    else dynamics::cartesian::from_cartesian(Formulation::to_cartesian(x_, t_, env_.planet), t_, env_.planet, x_);
    startup_ = !startup_;
  }

  const Vehicle& vehicle_;
  const dynamics::environment<Atmosphere>& env_;
  const Law& law_;
  const terms_type& terms_;
  std::span<const step_log::step> steps_;
  std::optional<basic_initial_condition<D>> start_;
  std::size_t phase_limit_;
  std::size_t next_ = 0;
  dual_flight_end<D, n> end_{};
  state_type x_ = state_type::Zero(), dxdt_ = state_type::Zero(), x_new_ = state_type::Zero(), dxdt_new_ = state_type::Zero();
  D t_ = 0.0, pending_drop_ = 0.0;
  D r_ = 0.0, r_dot_ = 0.0, r_ddot_ = 0.0;  // [m, m/s, m/s^2] fly()'s kink predictor's radius and rates
  bool startup_ = false, fairing_gone_ = false;
  std::size_t phase_ = 0;
  double phase_start_ = 0.0;
};

}  // namespace detail

/// Replays the flight whose accepted steps are `log` (flown by fly<Formulation>() with the vehicle `v` and the
/// steering law whose dual-number twin is `law`, from the pad or from `start`, up to `phase_limit`) with dual
/// numbers D; `terms` are the vehicle's lift-off mass and sub-phase durations and drops with their derivatives
/// (constant_terms(), then seeded).
template <dynamics::formulation Formulation, class Vehicle, class Atmosphere, class Law, class D>
[[nodiscard]] auto replay(const Vehicle& v, const dynamics::environment<Atmosphere>& env, const Law& law,
                          const dual_vehicle_terms<D, max_phases_of<Vehicle>>& terms, const step_log& log,
                          const std::optional<basic_initial_condition<D>>& start = std::nullopt,
                          std::size_t phase_limit = std::numeric_limits<std::size_t>::max()) {
  return detail::dual_replay<Formulation, Vehicle, Atmosphere, Law, D>(v, env, law, terms, log, start, phase_limit).run();
}

}  // namespace lvtraj::simulate
