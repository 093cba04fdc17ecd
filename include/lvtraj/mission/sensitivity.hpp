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
/// launch_delay_variable and a steering part with `law_of` (polynomial_pitch_program; costate_free_program, whose
/// z_0 takes the derivatives of beta_0, zhat_0 and the start state; law_program when its maker takes a span of any
/// scalar, as gto_demo's); a target whose residuals are templated on the scalar (circular_orbit, keplerian_orbit);
/// objectives maximum_payload, maximum_final_mass and minimum_time; no path constraints.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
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
void for_each_part_type(std::type_identity<controls<Parts...>>, F&& f) {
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
  if constexpr (requires { el.free_coast_phase(); }) {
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

/// The objective's and residuals' derivatives at x with the forward-mode scalar D (lvtraj::forward_scalar<n>, or any
/// dual number type: `seed(value, k)` makes x_k's), using `logs` for the flights' steps.
template <class Problem, class D, class Seed>
[[nodiscard]] problem_derivatives<Problem> differentiate(const Problem& p, const typename Problem::variables& x,
                                                         derivative_logs& logs, Seed&& seed) {
  using C = typename Problem::controls_type;
  using Formulation = typename Problem::formulation;
  constexpr int n = Problem::num_variables, m = Problem::num_constraints;
  problem_derivatives<Problem> out;

  // What the composition allows.
  using Start = std::decay_t<decltype(p.start_policy())>;
  constexpr bool known_start = std::is_same_v<Start, from_pad> || std::is_same_v<Start, from_state> ||
                               detail::is_after_lower_flight<Start>;
  constexpr bool no_inequalities = Problem::num_inequalities == 0;
  using steering = typename C::steering_part_type;
  using dual_start = std::optional<simulate::basic_initial_condition<D>>;
  constexpr bool dual_law = requires(const steering& s, const D* xd, const typename Problem::vehicle_type& v, const dual_start& a) {
    s.law_of(xd, v, [](const auto&, std::size_t) { return D(0.0); }, a);
  };
  constexpr bool dual_target = requires(const typename Problem::target_type& t, const dynamics::basic_cartesian_state<D>& c,
                                        const D& theta, const earth::spherical& e) {
    { t.residuals(c, theta, e) } -> std::same_as<std::array<D, m>>;
  };
  bool parts_known = true;
  detail::for_each_part_type(std::type_identity<C>{}, [&](auto tag, int) {
    using P = typename decltype(tag)::type;
    if constexpr (!(std::is_same_v<P, payload_variable> || detail::is_coast_variable<P> ||
                    detail::is_final_burn_variable<P> || std::is_same_v<P, launch_delay_variable> || steering_part<P>))
      parts_known = false;
  });
  using O = std::decay_t<decltype(p.objective())>;
  constexpr bool known_objective = std::is_same_v<O, maximum_payload> || std::is_same_v<O, maximum_final_mass> ||
                                   std::is_same_v<O, minimum_time>;
  if constexpr (!(known_start && no_inequalities && dual_law && dual_target && known_objective)) {
    out.supported = false;
    return out;
  } else {
    if (!parts_known) {
      out.supported = false;
      return out;
    }
    simulate::options lower_options = p.flight_options();
    logs.lower.clear();
    lower_options.accepted_steps = &logs.lower;
    const auto plan = p.plan_at(x, lower_options);  // a lower flight logs its steps
    if (!plan || logs.lower.overflow()) return out;
    simulate::options o = p.flight_options();
    logs.flight.clear();
    o.accepted_steps = &logs.flight;
    const auto nominal = p.fly(*plan, o);
    if (!nominal.ok() || logs.flight.overflow()) return out;
    out.steps = nominal.steps;
    const auto r = p.residuals(*plan, nominal);
    for (int i = 0; i < m; ++i) out.c[i] = r[static_cast<std::size_t>(i)];
    out.f = p.objective().value(*plan, nominal);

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
}

/// The same with lvtraj::forward_scalar<n> and a per-thread step log reserved once (no allocation after the first
/// call).
template <class Problem>
[[nodiscard]] problem_derivatives<Problem> differentiate(const Problem& p, const typename Problem::variables& x) {
  constexpr std::size_t reserved_steps = 1 << 14;  // 16384 steps (512 KiB); VLS-1 takes ~400 at rtol 1e-12
  thread_local derivative_logs logs(reserved_steps);
  constexpr int n = Problem::num_variables;
  return differentiate<Problem, forward_scalar<n>>(p, x, logs, [](double v, int k) { return seeded<n>(v, k); });
}

/// A mission problem that hands the optimiser its exact derivatives (optimize::provides_derivatives): the same
/// problem, whose derivatives() flies once and replays the flight in dual numbers (differentiate()). Where the
/// composition or the point is not supported it returns false, and the optimiser takes finite differences there.
/// With `exact = false` it always declines: the same types solved with finite differences (a baseline, or a switch
/// at run time such as hybrid_options::exact_derivatives).
template <class Problem>
class with_flight_derivatives : public Problem {
 public:
  using base_problem = Problem;
  explicit with_flight_derivatives(Problem p, bool exact = true) : Problem(std::move(p)), exact_(exact) {}

  bool derivatives(const typename Problem::variables& x, typename Problem::variables& gradient,
                   optimize::stacked_jacobian<Problem>& jacobian) const {
    if (!exact_) return false;
    if constexpr (Problem::num_inequalities > 0) {
      return false;  // path constraints are not differentiated (mission/sensitivity.hpp)
    } else {
      const auto d = differentiate(static_cast<const Problem&>(*this), x);
      if (!d.ok) return false;
      gradient = d.gradient;
      jacobian = d.jacobian;
      return true;
    }
  }

 private:
  bool exact_ = true;
};

}  // namespace lvtraj::mission
