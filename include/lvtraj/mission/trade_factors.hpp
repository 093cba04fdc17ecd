#pragma once
/// \file Trade factors (exchange ratios) at an optimum: how much payload one kilogram of dry mass, one second of
/// Isp, one kilogram of propellant or one newton of thrust of each stage is worth.
///
/// Envelope theorem (Fiacco & McCormick 1968; Nocedal & Wright, Numerical Optimization, 2nd ed., Theorem 12.1's
/// Lagrangian with the sensitivity reading of its multipliers, Section 12.8): at an optimum x* of min f(x; p) s.t.
/// c(x; p) = 0 with multipliers lambda (grad f = J' lambda),
///     d f* / d p = df/dp - lambda' dc/dp        (partial derivatives at fixed x*),
/// so a trade factor costs two flights per parameter (central differences at x*), not a re-optimisation. For the
/// maximum-payload objective (f = -payload) the payload's trade factor is -d f*/dp. Bounds active at x* must not
/// depend on p (true of the direct method's bounds); a from_state start is not re-flown for a perturbed model.
#include <cmath>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

#include "lvtraj/mission/solve.hpp"
#include "lvtraj/vehicle/sequence.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::mission {

/// The stage parameters a trade factor is taken with respect to. Isp: vacuum Isp at the same mass flow (the
/// thrust grows with it); propellant: at the same mass flow (the burn grows); thrust: vacuum thrust at the same Isp
/// (the mass flow grows and the burn shortens).
enum class stage_parameter { dry_mass, isp, propellant, thrust };

namespace detail {

/// Changes parameter q of `s` by the fraction `rel` (thrust: scales the mass flow).
template <class Stage>
void perturb_stage(Stage& s, stage_parameter q, double rel) {
  switch (q) {
    case stage_parameter::dry_mass: s.structure_.dry_mass *= 1 + rel; break;
    case stage_parameter::isp: s.engine.isp_vacuum *= 1 + rel; break;
    case stage_parameter::propellant: s.propellant.mass *= 1 + rel; break;
    case stage_parameter::thrust: s.engine.mass_flow *= 1 + rel; break;
  }
}
/// The parameter's value [kg, s, kg, N].
template <class Stage>
[[nodiscard]] double stage_value(const Stage& s, stage_parameter q) {
  switch (q) {
    case stage_parameter::dry_mass: return s.dry_mass();
    case stage_parameter::isp: return s.engine.isp_vacuum;
    case stage_parameter::propellant: return s.propellant_mass();
    case stage_parameter::thrust: return s.engine.vacuum_thrust();
  }
  return 0.0;
}

/// Calls visit(name, element_index, member_index) for every stage of a vehicle, and perturbs one of them.
template <class Stage>
void perturb_element(vehicle::burn<Stage>& e, int, stage_parameter q, double rel) { perturb_stage(e.stage, q, rel); }
template <class... Stages>
void perturb_element(vehicle::parallel<Stages...>& e, int member, stage_parameter q, double rel) {
  int k = 0;
  boost::hana::for_each(e.stages, [&](auto& s) { if (k++ == member) perturb_stage(s, q, rel); });
}
/// A restartable stage: the propellant change goes to the second burn, at its mass flow; a thrust change shortens
/// both burns (each burn's mass flow is its propellant over its time).
template <class Stage>
void perturb_element(vehicle::restart<Stage>& e, int, stage_parameter q, double rel) {
  if (q == stage_parameter::propellant) {
    const double mdot = e.second_burn_mass_flow();
    e.stage.propellant.mass *= 1 + rel;
    e.second_burn_time = e.second_burn_propellant() / mdot;
  } else if (q == stage_parameter::thrust) {
    e.first_burn_time /= 1 + rel;
    e.second_burn_time /= 1 + rel;
  } else {
    perturb_stage(e.stage, q, rel);
  }
}
inline void perturb_element(vehicle::coast&, int, stage_parameter, double) {}

template <class E>
[[nodiscard]] double element_value(const E& e, int member, stage_parameter q) {
  if constexpr (vehicle::is_parallel_v<E>) {
    double v = 0.0;
    int k = 0;
    boost::hana::for_each(e.stages, [&](const auto& s) { if (k++ == member) v = stage_value(s, q); });
    return v;
  } else if constexpr (vehicle::is_restart_v<E>) {
    if (q == stage_parameter::thrust) return e.burn_thrust(e.second_burn_propellant(), e.second_burn_time).vacuum_thrust;
    return stage_value(e.stage, q);
  } else {
    return stage_value(e.stage, q);
  }
}

/// A sequence (a deck's vehicle): member k < num_stages is stages[k] (a burn or a restart, as above), member
/// num_stages + g booster group g, whose boosters all change together: its values are the group's (count times one
/// booster's dry mass, propellant and thrust; the Isp), as a parallel<> member holding the group is.
template <class A, std::size_t S, std::size_t G>
void perturb_element(vehicle::sequence<A, S, G>& e, int member, stage_parameter q, double rel) {
  const auto k = static_cast<std::size_t>(member);
  if (k < e.num_stages) std::visit([&](auto& f) { perturb_element(f, 0, q, rel); }, e.stages[k].flight);
  else perturb_stage(e.groups[k - e.num_stages].booster, q, rel);
}
template <class A, std::size_t S, std::size_t G>
[[nodiscard]] double element_value(const vehicle::sequence<A, S, G>& e, int member, stage_parameter q) {
  const auto k = static_cast<std::size_t>(member);
  if (k < e.num_stages) return std::visit([&](const auto& f) { return element_value(f, 0, q); }, e.stages[k].flight);
  const auto& g = e.groups[k - e.num_stages];
  return (q == stage_parameter::isp ? 1.0 : g.count) * stage_value(g.booster, q);
}

}  // namespace detail

/// d f* / d p at a solution `s` of `problem` for a perturbation `perturb(vehicle&, rel)` of the model by the
/// relative amount rel, per unit of `value` (the parameter's size): central differences at fixed x* with
/// rel = +-`step`. 1e-3 moves a residual by ~1e3 times its integration noise on VLS-1 (5 cm, 1e-4 m/s), and the
/// difference's truncation error is ~1e-6 relative. Envelope theorem on L = f - lambda' c + nu' g (the solver's
/// grad f = J' lambda - G' nu, nu >= 0 on the active path inequalities): d f*/d p = dL/dp at x*.
template <class Problem, class Perturb>
[[nodiscard]] double objective_sensitivity(const Problem& problem, const solution<Problem>& s, Perturb&& perturb,
                                           double value, double step = 1e-3) {
  double f[2];
  typename Problem::constraints c[2];
  optimize::vector<optimize::num_inequalities_v<Problem>> g[2];
  for (int k = 0; k < 2; ++k) {
    auto model = problem.model();
    perturb(model, k == 0 ? step : -step);
    if (!optimize::evaluate_problem(problem.with_model(model), s.x, f[k], c[k], g[k])) return std::nan("");
  }
  const double h = 2 * step * value;
  double df = (f[0] - f[1]) / h - s.summary.multipliers.dot((c[0] - c[1]) / h);
  if constexpr (optimize::num_inequalities_v<Problem> > 0) df += s.summary.inequality_multipliers.dot((g[0] - g[1]) / h);
  return df;
}

/// One stage's trade factors: d payload / d parameter, in kg per kg, per s, per kg and per N.
struct stage_trade_factors {
  std::string stage;  ///< "element[k]" or "element[k].member[j]" (a sequence: member j as detail::perturb_element's)
  int element = 0, member = 0;
  double per_dry_mass_kg = 0.0, per_isp_s = 0.0, per_propellant_kg = 0.0, per_thrust_n = 0.0;
};

/// The payload trade factors of every stage at a maximum-payload solution (f = -payload).
template <class Problem>
[[nodiscard]] std::vector<stage_trade_factors> payload_trade_factors(const Problem& problem, const solution<Problem>& s) {
  std::vector<stage_trade_factors> out;
  std::size_t k = 0;
  boost::hana::for_each(problem.model().elements, [&](const auto& el) {
    using E = std::decay_t<decltype(el)>;
    const int members = [&] {
      if constexpr (vehicle::is_parallel_v<E>) return static_cast<int>(E::size);
      else if constexpr (vehicle::is_sequence_v<E>) return static_cast<int>(el.num_stages + el.num_groups);
      else return 1;
    }();
    if constexpr (!std::is_same_v<E, vehicle::coast>) for (int m = 0; m < members; ++m) {
      stage_trade_factors t;
      t.stage = "element[" + std::to_string(k) + "]" + (members > 1 ? ".member[" + std::to_string(m) + "]" : "");
      t.element = static_cast<int>(k);
      t.member = m;
      auto factor = [&](stage_parameter q) {
        auto perturb = [&](auto& v, double rel) {
          boost::hana::for_each(v.elements, [&, i = std::size_t{0}](auto& e) mutable { if (i++ == k) detail::perturb_element(e, m, q, rel); });
        };
        return -objective_sensitivity(problem, s, perturb, detail::element_value(el, m, q));
      };
      t.per_dry_mass_kg = factor(stage_parameter::dry_mass);
      t.per_isp_s = factor(stage_parameter::isp);
      t.per_propellant_kg = factor(stage_parameter::propellant);
      t.per_thrust_n = factor(stage_parameter::thrust);
      out.push_back(std::move(t));
    }
    ++k;
  });
  return out;
}

}  // namespace lvtraj::mission
