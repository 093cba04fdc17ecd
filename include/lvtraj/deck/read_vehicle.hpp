#pragma once
/// \file Reads a mission deck's `vehicle` section (payload, fairing, stages, booster groups, their engines and
/// aero) into a deck::vehicle_description.
#include <cstddef>
#include <optional>
#include <string>

#include "lvtraj/deck/description.hpp"
#include "lvtraj/deck/reader.hpp"
#include "lvtraj/earth/spherical.hpp"
#include "lvtraj/vehicle/sequence.hpp"

namespace lvtraj::deck {

namespace detail {

using vehicle::engine_type;

inline constexpr std::size_t max_drag_points = vehicle::sequence<>::aero_type::capacity;

inline aero_description parse_aero(object_reader a) {
  aero_description d;
  if (a.has("mach") || a.has("cd")) {
    d.mach = a.numbers("mach", 2, max_drag_points, bound::non_negative());
    d.cd = a.numbers("cd", d.mach.size(), d.mach.size(), bound::non_negative());
    for (std::size_t k = 1; k < d.mach.size(); ++k)
      if (!(d.mach[k] > d.mach[k - 1])) fail(a.path_of("mach") + "[" + std::to_string(k) + "]", d.mach[k], "> the previous Mach number (strictly increasing)");
    d.reference_area = a.number("reference_area_m2", bound::non_negative());
    d.cl_alpha_s = a.number_or("cl_alpha_s_m2_rad", 0.0, bound::any());
    a.finish({"mach", "cd", "reference_area_m2", "cl_alpha_s_m2_rad"});
  } else {
    d.cd_s = a.number("cd_s_m2", bound::non_negative());
    d.cl_alpha_s = a.number_or("cl_alpha_s_m2_rad", 0.0, bound::any());
    a.finish({"cd_s_m2", "cl_alpha_s_m2_rad"});
  }
  d.cd_s = d.mach.empty() ? d.cd_s : 0.0;
  return d;
}

/// The engine in one of its three forms, into the row's vacuum Isp, burn time, sea-level Isp and exit area.
/// `first_burn_mass_flow` (a restart's first burn, kg/s; 0: none) gives the burn time when the engine has none.
inline void parse_engine(object_reader e, vehicle::table_row& row, double first_burn_mass_flow) {
  const bool by_isp = e.has("isp_vacuum_s"), by_thrust = e.has("thrust_vacuum_N");
  if (by_isp == by_thrust)
    throw deck_error(e.path_of("isp_vacuum_s"), e.path() + ": must have exactly one of isp_vacuum_s (with burn_time_s) or "
                                                            "thrust_vacuum_N (with mass_flow_kg_s)" + (by_isp ? ", not both" : ""));
  if (by_isp) {
    row.isp_vacuum = e.number("isp_vacuum_s", bound::positive());
    if (e.has("burn_time_s") || first_burn_mass_flow == 0.0) row.burn_time = e.number("burn_time_s", bound::positive());
    else row.burn_time = row.propellant_mass / first_burn_mass_flow;  // a restart's stage: its first burn's mass flow
  } else {
    const double thrust = e.number("thrust_vacuum_N", bound::positive());
    const double mdot = e.number("mass_flow_kg_s", bound::positive());
    row.isp_vacuum = thrust / (mdot * earth::standard_gravity);  // F_vac = mdot g0 Isp_vac
    row.burn_time = row.propellant_mass / mdot;
  }
  if (e.has("isp_sea_level_s") && e.has("exit_area_m2"))
    fail(e.path_of("exit_area_m2"), e.get("exit_area_m2", ""), "absent when isp_sea_level_s is given (either fixes the other)");
  row.isp_sea_level = e.number_or("isp_sea_level_s", 0.0, bound::positive());
  row.exit_area = e.number_or("exit_area_m2", 0.0, bound::non_negative());
  if (row.isp_sea_level > row.isp_vacuum)
    fail(e.path_of("isp_sea_level_s"), row.isp_sea_level, "<= isp_vacuum_s = " + shortest(row.isp_vacuum) + " (ambient pressure only lowers the thrust)");
  e.finish({"isp_vacuum_s", "burn_time_s", "thrust_vacuum_N", "mass_flow_kg_s", "isp_sea_level_s", "exit_area_m2"});
}

inline engine_type parse_engine_type(object_reader& o) {
  return o.choice("engine_type", {"solid", "liquid"}) == "solid" ? engine_type::solid : engine_type::liquid;
}

/// The keys a stage and a booster share: name, engine_type, dry_mass_kg, propellant_kg, engine, aero.
inline stage_description parse_stage_body(object_reader& o, double first_burn_mass_flow = 0.0) {
  stage_description s;
  s.name = o.has("name") ? o.string("name") : "";
  s.engine = parse_engine_type(o);
  s.row.dry_mass = o.number("dry_mass_kg", bound::positive());
  s.row.propellant_mass = o.number("propellant_kg", bound::positive());
  parse_engine(o.object("engine"), s.row, first_burn_mass_flow);
  if (o.has("aero")) s.aero = parse_aero(o.object("aero"));
  s.row.cd_s = s.aero.cd_s;
  return s;
}

inline stage_description parse_stage(object_reader o) {
  std::optional<restart_description> restart;
  if (o.has("restart")) {
    auto r = o.object("restart");
    restart_description d;
    d.first_burn_propellant = r.number("first_burn_propellant_kg", bound::positive());
    d.first_burn_time = r.number("first_burn_time_s", bound::positive());
    d.coast = r.number("coast_s", bound::non_negative());
    d.second_burn_time = r.number("second_burn_time_s", bound::positive());
    r.finish({"first_burn_propellant_kg", "first_burn_time_s", "coast_s", "second_burn_time_s"});
    restart = d;
  }
  stage_description s = parse_stage_body(o, restart ? restart->first_burn_propellant / restart->first_burn_time : 0.0);
  if (restart) {
    if (s.engine != engine_type::liquid)
      fail(o.path_of("restart"), o.get("restart", ""), "absent for a solid motor (only a liquid engine restarts)");
    if (!(restart->first_burn_propellant < s.row.propellant_mass))
      fail(o.path_of("restart") + ".first_burn_propellant_kg", restart->first_burn_propellant,
           "< propellant_kg = " + shortest(s.row.propellant_mass) + " (the second burn needs some)");
  }
  s.restart = restart;
  if (o.has("coast_after_s")) s.coast_after = o.number("coast_after_s", bound::non_negative());
  o.finish({"name", "engine_type", "dry_mass_kg", "propellant_kg", "engine", "aero", "coast_after_s", "restart"});
  return s;
}

inline booster_group_description parse_booster_group(object_reader o) {
  booster_group_description g;
  g.booster = parse_stage_body(o);
  g.count = o.integer("count", 1, 64);
  g.ignition_time = o.number_or("ignition_time_s", 0.0, bound::non_negative());
  o.finish({"name", "engine_type", "dry_mass_kg", "propellant_kg", "engine", "aero", "count", "ignition_time_s"});
  return g;
}

inline vehicle_description parse_vehicle(object_reader o) {
  using seq = vehicle::sequence<>;
  vehicle_description v;
  v.payload = o.number("payload_kg", bound::non_negative());
  if (o.has("fairing")) {
    auto f = o.object("fairing");
    v.fairing.mass = f.number("mass_kg", bound::non_negative());
    v.fairing.jettison_time = f.number_or("jettison_time_s", 0.0, bound::non_negative());
    v.fairing.heat_flux_limit = f.number_or("heat_flux_limit_W_m2", 0.0, bound::positive());
    if (!f.has("jettison_time_s") && !f.has("heat_flux_limit_W_m2"))
      throw deck_error(f.path_of("jettison_time_s"), f.path() + ": must have jettison_time_s, heat_flux_limit_W_m2 or both (the earliest time)");
    f.finish({"mass_kg", "jettison_time_s", "heat_flux_limit_W_m2"});
  }
  const json& stages = o.array("stages", 1, seq::max_stages, "stages (the supported shape: 1 to " + std::to_string(seq::max_stages) + " serial stages)");
  for (std::size_t k = 0; k < stages.size(); ++k) v.stages.push_back(parse_stage({stages[k], o.path_of("stages") + "[" + std::to_string(k) + "]"}));
  if (o.has("booster_groups")) {
    const json& groups = o.array("booster_groups", 0, seq::max_booster_groups,
                                 "booster groups (the supported shape: 0 to " + std::to_string(seq::max_booster_groups) + ")");
    for (std::size_t g = 0; g < groups.size(); ++g)
      v.booster_groups.push_back(parse_booster_group({groups[g], o.path_of("booster_groups") + "[" + std::to_string(g) + "]"}));
  }
  const std::string last = o.path_of("stages") + "[" + std::to_string(v.stages.size() - 1) + "]";
  if (v.stages.back().coast_after)
    fail(last + ".coast_after_s", *v.stages.back().coast_after, "absent: coasts are supported between two stages, not after the last");
  if (!v.booster_groups.empty() && v.stages.front().restart)
    fail(o.path_of("stages") + "[0].restart", json::object(), "absent: the first stage burns beside booster groups (restart is supported on stages[1] on)");
  if (o.has("free_coast_stage")) {
    v.free_coast_stage = o.integer("free_coast_stage", 0, static_cast<int>(v.stages.size()) - 1);
    const auto& s = v.stages[static_cast<std::size_t>(v.free_coast_stage)];
    if (!s.coast_after && !s.restart)
      fail(o.path_of("free_coast_stage"), v.free_coast_stage, "the index of a stage with coast_after_s or a restart");
  }
  o.finish({"payload_kg", "fairing", "stages", "booster_groups", "free_coast_stage"});
  return v;
}

/// The stage a key names (dispersions.stages, a phase's from_stage): its name, or its index ("0", "1", ...).
inline std::size_t stage_named(const std::string& key, const vehicle_description& v, const std::string& path) {
  std::string known;
  for (std::size_t k = 0; k < v.stages.size(); ++k) {
    if (v.stages[k].name == key || std::to_string(k) == key) return k;
    known += (known.empty() ? "" : ", ") + (v.stages[k].name.empty() ? std::to_string(k) : v.stages[k].name + " or " + std::to_string(k));
  }
  throw deck_error(path, path + ": no such stage (must be a stage's name or index: " + known + ")");
}

}  // namespace detail

}  // namespace lvtraj::deck
