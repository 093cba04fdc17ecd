#pragma once
// The direct method's problem for a deck (shared by optimise.cpp, path.cpp, elliptic.cpp and hybrid.cpp): maximum
// payload to a circular orbit (or an elliptic one injected at perigee: Target), the paper's polynomial pitch (knot at
// the deck's mission.steering.knot), with the vehicle's free coast (CoastIndex 0: the sequence's element) or without
// (mission::no_coast), in the 1st formulation; with the deck's path constraints (deck_path_limits: one slot per path
// quantity) or none.
#include <chrono>
#include <string>
#include <type_traits>
#include <vector>

#include <lvtraj/deck/build.hpp>
#include <lvtraj/dynamics/inertial_orbit_plane.hpp>
#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/mission/trade_factors.hpp>

#include "support/report.hpp"
#include "optimise.hpp"
#include "path_limits.hpp"
#include "summary.hpp"

namespace lvtraj_command {

template <std::size_t CoastIndex, class Path = lvtraj::mission::no_path_constraints, class Target = lvtraj::mission::circular_orbit>
using direct_problem = lvtraj::mission::max_payload_problem<lvtraj::dynamics::inertial_orbit_plane, lvtraj::deck::deck_vehicle,
                                                            lvtraj::atmosphere::selectable, CoastIndex, Path, Target>;

/// An elliptic orbit injected at its perigee (the direct method's other target).
using perigee_injection = lvtraj::mission::elliptic_orbit<lvtraj::mission::injection_point::at_perigee>;

/// The deck's target as Target: its altitude (circular_orbit) or its perigee and apogee altitudes.
template <class Target>
Target target_of(const lvtraj::deck::target_description& t) {
  if constexpr (std::is_same_v<Target, lvtraj::mission::circular_orbit>) return {t.altitude};
  else return {t.perigee_altitude, t.apogee_altitude};
}

/// The direct method's bounds from the deck: payload, coast, beta1..3.
inline lvtraj::mission::direct_bounds direct_bounds_of(const lvtraj::deck::description& d) {
  const auto& m = d.mission;
  lvtraj::mission::direct_bounds b;
  b.payload_min = m.payload.min;
  b.payload_max = m.payload.max;
  if (m.coast.given) {
    b.coast_min = m.coast.min;
    b.coast_max = m.coast.max;
  }
  const auto& beta = m.steering.beta;
  b.beta1_min = beta.min[0], b.beta2_min = beta.min[1], b.beta3_min = beta.min[2];
  b.beta1_max = beta.max[0], b.beta2_max = beta.max[1], b.beta3_max = beta.max[2];
  return b;
}

/// The problem with the deck's target, bounds, flight tolerance and (Path = deck_path_limits) path limits.
template <std::size_t CoastIndex, class Path = lvtraj::mission::no_path_constraints, class Target = lvtraj::mission::circular_orbit>
direct_problem<CoastIndex, Path, Target> make_direct_problem(const lvtraj::deck::description& d) {
  Path path{};
  if constexpr (Path::count > 0) path = path_limits_of(d);
  return {lvtraj::deck::make_vehicle(d.vehicle), lvtraj::deck::make_environment(d.environment), target_of<Target>(d.mission.target),
          d.mission.steering.vertical_rise, lvtraj::deck::flight_options_of(d), direct_bounds_of(d), lvtraj::deck::pitch_knot_of(d.mission.steering),
          path};
}

/// The deck's start values: payload, (coast,) beta1..3.
template <std::size_t CoastIndex>
typename direct_problem<CoastIndex>::variables direct_start(const lvtraj::deck::description& d) {
  const auto& m = d.mission;
  const auto& beta = m.steering.beta.start;
  typename direct_problem<CoastIndex>::variables x0;
  if constexpr (CoastIndex == lvtraj::mission::no_coast) x0 << m.payload.start, beta[0], beta[1], beta[2];
  else x0 << m.payload.start, m.coast.start, beta[0], beta[1], beta[2];
  return x0;
}

/// The direct method on the deck: optimised, its optimum flown again with 1 Hz samples and path peaks; the summary
/// table (the method's row, then the injected orbit, residuals, peaks, solver status and time) and the JSON
/// summary; with `out`, the trajectory CSV and the figures (velocity, altitude, dynamic pressure, axial
/// acceleration: io::trajectory_csv_header's columns, the examples' style) staged as `stem`_optimise*.
/// With Path = deck_path_limits, the deck's path limits: each with its peak and multiplier in the table and JSON.
/// \param x_opt if given, receives the optimum's variables (the hybrid method starts from them)
template <std::size_t CoastIndex, class Path = lvtraj::mission::no_path_constraints, class Target = lvtraj::mission::circular_orbit>
outcome direct_outcome(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem,
                       typename direct_problem<CoastIndex>::variables* x_opt = nullptr) {
  using lvtraj::units::rad_to_deg;
  const auto p = make_direct_problem<CoastIndex, Path, Target>(d);
  const auto t0 = std::chrono::steady_clock::now();
  const auto s = example::optimise_and_sample(p, direct_start<CoastIndex>(d));
  outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const auto& r = s.opt;
  if (x_opt != nullptr) *x_opt = r.x;
  o.payload = r.payload;
  o.converged = r.at_optimum();
  o.usable = s.usable();
  o.status = std::string(to_string(r.summary.status));
  appendf(o.table, "\n%-10s %12s %12s %10s %10s %10s | %-10s %5s | %s\n", "method", "payload [kg]", "t_coast [s]", "b1 [deg]",
          "b2 [deg]", "b3 [deg]", "optimiser", "iter", "residuals dr [m], du, dv [m/s]");
  appendf(o.table, "%-10s %12.2f %12.2f %10.2f %10.2f %10.2f | %-10s %5d | %8.1e %8.1e %8.1e\n", "direct", r.payload, r.coast,
          rad_to_deg(r.beta[0]), rad_to_deg(r.beta[1]), rad_to_deg(r.beta[2]), o.status.c_str(), r.summary.iterations,
          r.residuals[0], r.residuals[1], r.residuals[2]);
  if (!s.usable()) {
    appendf(o.table, "no trajectory: %s\n", s.failure.c_str());
    return o;
  }
  o.summary = {{"method", "direct"},
               {"payload_kg", r.payload},
               {"t_coast_s", r.coast},
               {"t_v_s", r.vertical_rise},
               {"beta_deg", {rad_to_deg(r.beta[0]), rad_to_deg(r.beta[1]), rad_to_deg(r.beta[2])}}};
  const std::vector<figure_row> figures{{"payload [kg]", printed("%.2f", r.payload)},
                                        {"margin [kg]", "0 (the last stage burns to depletion; the hybrid method reports one)"}};
  const std::vector<residual_entry> residuals{{"dr [m]", "radius_m", r.residuals[0]},
                                              {"du [m/s]", "radial_speed_mps", r.residuals[1]},
                                              {"dv [m/s]", "speed_mps", r.residuals[2]}};
  const solver_figures solver{o.status, r.converged(), r.summary.iterations, r.summary.function_evaluations,
                              r.summary.constraint_violation};
  summarise(o, "direct method", figures, s.flight, p.injected_orbit(*p.plan_at(r.x), s.flight), residuals, solver,
            p.environment().planet, has_coast(d), out, stem);
  if constexpr (Path::count > 0) summarise_path_limits(o, d, s.flight.peaks.value(), r.summary.inequality_multipliers);
  if (!o.converged) return o;  // the envelope theorem holds only at an optimum
  // trade factors at the optimum (mission/trade_factors.hpp: the envelope theorem, two flights per parameter)
  appendf(o.table, "\n%-16s %18s %14s %18s %14s\n", "trade factors", "d payload / d dry", "d / d Isp", "d / d propellant",
          "d / d thrust");
  appendf(o.table, "%-16s %18s %14s %18s %14s\n", "(stage)", "mass [kg/kg]", "[kg/s]", "[kg/kg]", "[kg/N]");
  o.summary["trade_factors"] = nlohmann::json::array();
  for (const auto& t : lvtraj::mission::payload_trade_factors(p, r)) {
    const std::string name = lvtraj::deck::part_name(d.vehicle, t.member);
    appendf(o.table, "%-16s %18.4f %14.3f %18.4f %14.3e\n", name.c_str(), t.per_dry_mass_kg, t.per_isp_s, t.per_propellant_kg,
            t.per_thrust_n);
    o.summary["trade_factors"].push_back({{"stage", name},
                                          {"per_dry_mass_kg_kg", t.per_dry_mass_kg},
                                          {"per_isp_kg_s", t.per_isp_s},
                                          {"per_propellant_kg_kg", t.per_propellant_kg},
                                          {"per_thrust_kg_n", t.per_thrust_n}});
  }
  return o;
}

}  // namespace lvtraj_command
