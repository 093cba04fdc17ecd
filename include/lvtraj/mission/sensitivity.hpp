#pragma once
/// \file Exact derivatives of a mission problem's objective and target residuals with respect to its decision
/// variables, from one nominal flight and one dual-number replay of its steps (simulate/sensitivity.hpp): the
/// derivatives of the discrete solution the optimiser sees, free of the finite differences' truncation error and
/// integration noise. The scalar is Eigen's AutoDiffScalar with a fixed-size derivative vector (core/autodiff.hpp).
///
/// The decision variables are seeded where they enter the flight: the payload in the lift-off mass, a coast's
/// length in its sub-phase's duration (so in every later event time, and in the pitch program's t_bf), the
/// steering part's parameters in its dual-number law, a final burn's cut-off in its duration and its jettisoned
/// propellant, a launch delay in Greenwich's sidereal angle. A flight resumed after a lower flight flown again for
/// every x (after_lower_flight, the hybrid method's mode (ii)) is replayed in two parts: the lower flight from the
/// pad, whose end (carrying the payload's derivatives) is the dual start of the upper one. Supported compositions
/// (others return `supported = false`, and the caller falls back to finite differences): starts from_pad,
/// from_state and after_lower_flight; parts payload_variable, coast_variable<I>, final_burn_variable<I>,
/// launch_delay_variable and a steering part that is `differentiable` (its law_of: polynomial_pitch_program;
/// costate_free_program, whose z_0 takes the derivatives of beta_0, zhat_0 and the start state; law_program when
/// its maker takes a span of any scalar, as gto_demo's); a `differentiable` target (circular_orbit,
/// keplerian_orbit); objectives maximum_payload, maximum_final_mass and minimum_time; no path constraints.
#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <optional>
#include <type_traits>
#include <utility>

#include "lvtraj/core/autodiff.hpp"
#include "lvtraj/mission/problem.hpp"
#include "lvtraj/optimize/concepts.hpp"
#include "lvtraj/simulate/sensitivity.hpp"
#include "lvtraj/simulate/step_log.hpp"

namespace lvtraj::mission {

/// f, the residuals c and their derivatives at one x.
template <class Problem>
struct problem_derivatives {
  static constexpr int n = Problem::num_variables, m = Problem::num_constraints;
  bool supported = true;  ///< false: a part the replay cannot differentiate (see the file comment)
  bool ok = false;        ///< the flight reached its end and its replay matched it
  double f = 0.0;                                       ///< the objective, as evaluate() gives it
  typename Problem::constraints c = Problem::constraints::Zero();  ///< the residuals, as evaluate() gives them
  typename Problem::variables gradient = Problem::variables::Zero();  ///< df/dx
  Eigen::Matrix<double, m, n> jacobian = Eigen::Matrix<double, m, n>::Zero();  ///< dc/dx
  /// The replay's real parts against the nominal flight: max |c_replay - c| (roundoff: a check of the replay).
  double replay_residual_mismatch = 0.0;
  std::size_t steps = 0;  ///< accepted steps of the nominal flight (the replay takes the same)
};

namespace detail {

template <class S>
inline constexpr bool is_after_lower_flight = false;
template <class Law>
inline constexpr bool is_after_lower_flight<after_lower_flight<Law>> = true;

template <class P>
inline constexpr bool is_coast_variable = false;
template <std::size_t I>
inline constexpr bool is_coast_variable<coast_variable<I>> = true;
template <class P>
inline constexpr bool is_final_burn_variable = false;
template <std::size_t I>
inline constexpr bool is_final_burn_variable<final_burn_variable<I>> = true;
/// The element a coast_variable<I> or final_burn_variable<I> acts on.
template <class P>
inline constexpr std::size_t element_of = 0;
template <std::size_t I>
inline constexpr std::size_t element_of<coast_variable<I>> = I;
template <std::size_t I>
inline constexpr std::size_t element_of<final_burn_variable<I>> = I;

/// Calls f(type_identity<Part>, offset) for every part of a controls<Parts...>.
template <class... Parts, class F>
constexpr void for_each_part_type(std::type_identity<controls<Parts...>>, F&& f) {
  [&]<std::size_t... K>(std::index_sequence<K...>) {
    (f(std::type_identity<Parts>{}, controls<Parts...>::offsets[K]), ...);
  }(std::index_sequence_for<Parts...>{});
}

/// The running indices of element I's first and last sub-phases.
template <std::size_t I, class Vehicle>
[[nodiscard]] std::pair<std::size_t, std::size_t> phases_of(const Vehicle& v) {
  std::size_t k = 0, first = 0, last = 0, e = 0;
  boost::hana::for_each(v.elements, [&](const auto& el) {
    if (e == I) first = k;
    el.for_each_phase([&](const auto&) { ++k; });
    if (e++ == I) last = k - 1;
  });
  return {first, last};
}
/// The running index of the sub-phase in which element I's coast is flown: a sequence's free coast
/// (sequence::free_coast_phase), else the element's first sub-phase that ends a coast (a coast element's only one, a
/// restartable stage's second); nullopt if it has none.
template <std::size_t I, class Vehicle>
[[nodiscard]] std::optional<std::size_t> coast_phase_of(const Vehicle& v) {
  const auto& el = v.template element<I>();
  const std::size_t first = phases_of<I>(v).first;
  if constexpr (vehicle::is_sequence_v<std::decay_t<decltype(el)>>) {
    return first + el.free_coast_phase();
  } else {
    std::optional<std::size_t> at;
    std::size_t k = first;
    el.for_each_phase([&](const auto& ph) {
      if (!at && ph.end == vehicle::event_kind::coast_end) at = k;
      ++k;
    });
    return at;
  }
}
/// The running index of element I's final burn, the one final_burn_variable<I> cuts off: its last sub-phase that
/// ends in a burnout or a cut-off (a sequence's last stage may have a coast after it); nullopt if it has none.
template <std::size_t I, class Vehicle>
[[nodiscard]] std::optional<std::size_t> final_burn_phase_of(const Vehicle& v) {
  std::optional<std::size_t> at;
  std::size_t k = phases_of<I>(v).first;
  v.template element<I>().for_each_phase([&](const auto& ph) {
    if (ph.end == vehicle::event_kind::burnout || ph.end == vehicle::event_kind::cutoff) at = k;
    ++k;
  });
  return at;
}

}  // namespace detail

/// The step logs of a derivative call, reserved by the caller: the nominal flight's and its lower flight's
/// (after_lower_flight; unused otherwise).
struct derivative_logs {
  simulate::step_log flight, lower;
  explicit derivative_logs(std::size_t capacity) : flight(capacity), lower(capacity) {}
};

/// Whether differentiate() can replay Problem's flights with the scalar D (the compositions of the file comment).
template <class Problem, class D>
[[nodiscard]] consteval bool replayable() {
  using C = typename Problem::controls_type;
  using Start = typename Problem::start_type;
  constexpr bool known_start = std::is_same_v<Start, from_pad> || std::is_same_v<Start, from_state> ||
                               detail::is_after_lower_flight<Start>;
  // the traits the parts declare (mission/concepts/control_part.hpp, mission/concepts/target.hpp)
  constexpr bool dual_law = C::steering_part_type::differentiable;
  constexpr bool dual_target = Problem::target_type::differentiable;
  bool parts_known = true;
  detail::for_each_part_type(std::type_identity<C>{}, [&](auto tag, int) {
    using P = typename decltype(tag)::type;
    if constexpr (!(std::is_same_v<P, payload_variable> || detail::is_coast_variable<P> ||
                    detail::is_final_burn_variable<P> || std::is_same_v<P, launch_delay_variable> || steering_part<P>))
      parts_known = false;
  });
  using O = typename Problem::objective_type;
  constexpr bool known_objective = std::is_same_v<O, maximum_payload> || std::is_same_v<O, maximum_final_mass> ||
                                   std::is_same_v<O, minimum_time>;
  return known_start && Problem::num_inequalities == 0 && dual_law && dual_target && known_objective && parts_known;
}

/// A derivative call's nominal flight: the plan at x, f and the residuals as evaluate() gives them, the accepted
/// steps; its steps (and its lower flight's) are in the derivative_logs it was flown with.
template <class Problem>
struct nominal_point {
  std::optional<typename Problem::plan> plan;  ///< nullopt: the flight (or its lower part) did not reach its end
  bool logged = false;                         ///< every step fitted in the logs (the replay needs them all)
  double f = 0.0;
  typename Problem::constraints c = Problem::constraints::Zero();
  std::size_t steps = 0;
};

/// Flies x as evaluate() does, logging the accepted steps of the flight and of its lower flight in `logs`.
template <class Problem>
[[nodiscard]] nominal_point<Problem> fly_logged(const Problem& p, const typename Problem::variables& x, derivative_logs& logs) {
  nominal_point<Problem> out;
  simulate::options lower = p.flight_options(), flight = p.flight_options();
  logs.lower.clear();
  logs.flight.clear();
  lower.accepted_steps = &logs.lower;
  flight.accepted_steps = &logs.flight;
  typename Problem::inequalities none;
  out.plan = p.evaluate_with(x, out.f, out.c, none, lower, flight, &out.steps);
  out.logged = !logs.lower.overflow() && !logs.flight.overflow();
  return out;
}

/// The derivatives at x from its nominal flight `point`, flown by fly_logged() into `logs`: one dual-number replay
/// of the logged steps, the decision variables seeded where they enter the flight.
template <class Problem, class D, class Seed>
[[nodiscard]] problem_derivatives<Problem> replay_point(const Problem& p, const typename Problem::variables& x,
                                                        const nominal_point<Problem>& point, const derivative_logs& logs,
                                                        Seed&& seed) {
  using C = typename Problem::controls_type;
  using Formulation = typename Problem::formulation;
  using Start = typename Problem::start_type;
  using O = typename Problem::objective_type;
  using steering = typename C::steering_part_type;
  using dual_start = std::optional<simulate::basic_initial_condition<D>>;
  constexpr int n = Problem::num_variables, m = Problem::num_constraints;
  static_assert(replayable<Problem, D>());
  problem_derivatives<Problem> out;
  if (!point.plan || !point.logged) return out;
  const auto& plan = point.plan;
  out.steps = point.steps;
  out.c = point.c;
  out.f = point.f;

  // Seed the decision variables where they enter the flight.
  std::array<D, n> xd{};
  for (int j = 0; j < n; ++j) xd[static_cast<std::size_t>(j)] = seed(x[j], j);
  const auto unit = [&](int j) { return D(xd[static_cast<std::size_t>(j)] - x[j]); };  // value 0, derivative e_j
  auto terms = simulate::constant_terms<D>(plan->vehicle);
  D payload = plan->vehicle.payload_mass;
  D theta = plan->greenwich_sidereal_angle;
  bool phases_found = true;
  detail::for_each_part_type(std::type_identity<C>{}, [&](auto tag, int offset) {
    using P = typename decltype(tag)::type;
    const D& xj = xd[static_cast<std::size_t>(offset)];
    if constexpr (std::is_same_v<P, payload_variable>) {
      terms.liftoff_mass = D(terms.liftoff_mass + unit(offset));  // m0 = payload + the rest
      payload = xj;
    } else if constexpr (detail::is_coast_variable<P>) {
      const auto k = detail::coast_phase_of<detail::element_of<P>>(plan->vehicle);
      if (k) terms.duration[*k] = xj;
      else phases_found = false;
    } else if constexpr (detail::is_final_burn_variable<P>) {
      // The cut-off is the final burn's duration; what it leaves unburnt, m_p - mdot t_c, is jettisoned at its
      // end (vehicle/elements.hpp): d drop / d t_c = -mdot (from below at depletion, the variable's upper bound).
      const auto found = detail::final_burn_phase_of<detail::element_of<P>>(plan->vehicle);
      if (!found) {
        phases_found = false;
        return;
      }
      const std::size_t k = *found;
      terms.duration[k] = xj;
      double mdot = 0.0;
      std::size_t i = 0;
      boost::hana::for_each(plan->vehicle.elements, [&](const auto& el) {
        el.for_each_phase([&](const auto& ph) {
          if (i++ == k) mdot = ph.propulsion.mass_flow;
        });
      });
      terms.drop[k] = D(terms.drop[k] - mdot * unit(offset));
    } else if constexpr (std::is_same_v<P, launch_delay_variable>) {
      theta = D(theta + p.environment().planet.rotation_rate() * unit(offset));  // theta_g + omega_E delay
    }
  });
  if (!phases_found) {  // a coast or final burn the replay cannot place
    out.supported = false;
    return out;
  }
  // Where the flight starts, with its derivatives: the pad, a fixed state, or the replayed lower flight's end.
  dual_start start;
  if constexpr (std::is_same_v<Start, from_state>) {
    start = simulate::constant_start<D>(*plan->start);
  } else if constexpr (detail::is_after_lower_flight<Start>) {
    const auto lower = simulate::replay<Formulation>(plan->vehicle, p.environment(), p.start_policy().law, terms,
                                                     logs.lower, dual_start{}, p.start_policy().phase);
    if (!lower.supported) {
      out.supported = false;
      return out;
    }
    if (!lower.matched) return out;
    start = simulate::resume_after(lower, p.start_policy().phase);
  }
  const auto law = p.controls().template part<steering>().law_of(
      xd.data() + C::template offset_of<steering>(), plan->vehicle,
      [&](const auto&, std::size_t k) { return terms.duration[k]; }, start);
  const auto end = simulate::replay<Formulation>(plan->vehicle, p.environment(), law, terms, logs.flight, start);
  if (!end.supported) {
    out.supported = false;
    return out;
  }
  if (!end.matched) return out;

  const auto rd = p.target().residuals(end.final_inertial, theta, p.environment().planet);
  D fd;
  if constexpr (std::is_same_v<O, maximum_payload>) fd = -payload;                                       // f = -payload
  else if constexpr (std::is_same_v<O, maximum_final_mass>)  // m(start) - m_f
    fd = (start ? start->state.mass : terms.liftoff_mass) - end.final_inertial.mass;
  else fd = end.final_time;                                                                              // minimum time
  const auto derivative = [](const D& y, int j) -> double {
    if constexpr (requires { y.d; }) return y.d[static_cast<std::size_t>(j)];
    else return y.derivatives()[j];
  };
  for (int j = 0; j < n; ++j) {
    out.gradient[j] = derivative(fd, j);
    for (int i = 0; i < m; ++i) out.jacobian(i, j) = derivative(rd[static_cast<std::size_t>(i)], j);
  }
  for (int i = 0; i < m; ++i)
    out.replay_residual_mismatch = std::max(out.replay_residual_mismatch, std::abs(value(rd[static_cast<std::size_t>(i)]) - out.c[i]));
  out.ok = true;
  return out;
}

/// The objective's and residuals' derivatives at x with the forward-mode scalar D (lvtraj::forward_scalar<n>, or any
/// dual number type: `seed(value, k)` makes x_k's), using `logs` for the flights' steps.
template <class Problem, class D, class Seed>
[[nodiscard]] problem_derivatives<Problem> differentiate(const Problem& p, const typename Problem::variables& x,
                                                         derivative_logs& logs, Seed&& seed) {
  if constexpr (!replayable<Problem, D>()) {
    problem_derivatives<Problem> out;
    out.supported = false;
    return out;
  } else {
    return replay_point<Problem, D>(p, x, fly_logged(p, x, logs), logs, std::forward<Seed>(seed));
  }
}

/// The step logs a derivative call reserves: 16384 steps (512 KiB) each; VLS-1 takes ~400 at rtol 1e-12.
inline constexpr std::size_t reserved_steps = 1 << 14;

/// The same with lvtraj::forward_scalar<n> and a per-thread step log reserved once (no allocation after the first
/// call).
template <class Problem>
[[nodiscard]] problem_derivatives<Problem> differentiate(const Problem& p, const typename Problem::variables& x) {
  thread_local derivative_logs logs(reserved_steps);
  constexpr int n = Problem::num_variables;
  return differentiate<Problem, forward_scalar<n>>(p, x, logs, [](double v, int k) { return seeded<n>(v, k); });
}

/// A mission problem that hands the optimiser its exact derivatives (optimize::provides_derivatives): the same
/// problem, whose derivatives() replays the flight in dual numbers (replay_point()). Its evaluate() logs the
/// flight's steps on the calling thread, so a derivative call at the point evaluated last on that thread (the
/// optimisers differentiate where the line search stopped) replays that flight instead of flying it again; at any
/// other point it flies first (differentiate()). Where the composition or the point is not supported it returns
/// false, and the optimiser takes finite differences there. With `exact = false` it always declines, and
/// evaluates as Problem does: the same types solved with finite differences (a baseline, or a switch at run time
/// such as hybrid_options::exact_derivatives).
///
/// The last point is remembered per thread and per problem type, keyed by x (bit for bit) and by a token each
/// constructed problem draws (copies share it: a problem is immutable, so a copy flies the same flights).
template <class Problem>
class with_flight_derivatives : public Problem {
  static constexpr int n = Problem::num_variables;
  using scalar = forward_scalar<n>;

 public:
  using base_problem = Problem;
  explicit with_flight_derivatives(Problem p, bool exact = true) : Problem(std::move(p)), exact_(exact) {}

  bool evaluate(const typename Problem::variables& x, double& f, typename Problem::constraints& c) const
    requires(Problem::num_inequalities == 0)
  {
    if constexpr (replayable<Problem, scalar>()) {
      if (exact_) {
        last_point& last = last_point_here();
        last.token = 0;  // the logs are overwritten
        last.point = fly_logged(base(), x, last.logs);
        if (!last.point.plan) return false;
        f = last.point.f;
        c = last.point.c;
        last.x = x;
        last.token = token_;
        return true;
      }
    }
    return Problem::evaluate(x, f, c);
  }
  bool evaluate(const typename Problem::variables& x, double& f, typename Problem::constraints& c,
                typename Problem::inequalities& g) const
    requires(Problem::num_inequalities > 0)
  {
    return Problem::evaluate(x, f, c, g);  // path constraints are not differentiated (mission/sensitivity.hpp)
  }

  bool derivatives(const typename Problem::variables& x, typename Problem::variables& gradient,
                   optimize::stacked_jacobian<Problem>& jacobian) const {
    if constexpr (!replayable<Problem, scalar>()) {
      return false;
    } else {
      if (!exact_) return false;
      last_point& last = last_point_here();
      const auto seed = [](double v, int k) { return seeded<n>(v, k); };
      const bool remembered = last.token == token_ && std::memcmp(last.x.data(), x.data(), sizeof(double) * n) == 0;
      last.token = 0;  // a flight at x overwrites the logs
      const auto d = remembered ? replay_point<Problem, scalar>(base(), x, last.point, last.logs, seed)
                                : differentiate<Problem, scalar>(base(), x, last.logs, seed);
      if (!d.ok) return false;
      gradient = d.gradient;
      jacobian = d.jacobian;
      return true;
    }
  }

 private:
  /// The flight evaluate() flew last on this thread.
  struct last_point {
    derivative_logs logs{reserved_steps};
    nominal_point<Problem> point;
    typename Problem::variables x = Problem::variables::Zero();
    std::uint64_t token = 0;  ///< the problem that flew it; 0: none (the logs hold another flight)
  };
  static last_point& last_point_here() {
    thread_local last_point last;
    return last;
  }
  static std::uint64_t next_token() {
    static std::atomic<std::uint64_t> count{0};
    return ++count;
  }
  [[nodiscard]] const Problem& base() const noexcept { return *this; }

  bool exact_ = true;
  std::uint64_t token_ = next_token();
};

}  // namespace lvtraj::mission
