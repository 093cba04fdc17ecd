#pragma once
/// \file A mission deck (JSON, schema in docs/deck.md) to a validated deck::description, and `--set key=value`
/// overrides by JSON path. Every check happens here, before anything is built or flown; every error is a
/// deck::deck_error naming the JSON path, the value and what was expected.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iterator>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>

#include "lvtraj/core/units.hpp"
#include "lvtraj/deck/description.hpp"
#include "lvtraj/deck/reader.hpp"
#include "lvtraj/earth/sidereal.hpp"
#include "lvtraj/mission/targets.hpp"

namespace lvtraj::deck {

namespace detail {

using vehicle::engine_type;

inline constexpr std::size_t max_drag_points = vehicle::sequence<>::aero_type::capacity;

/// "2026-03-20T12:00:00" (UTC) to a Julian date.
inline double julian_date_of(const std::string& text, const std::string& path) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0.0;
  char tail = 0;
  const json shown = text;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%c", &y, &mo, &d, &h, &mi, &s, &tail) != 6 || mo < 1 || mo > 12 ||
      d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || !(s >= 0.0 && s < 61.0) || y < 1900 || y > 2199)
    fail(path, shown, "a UTC date and time \"YYYY-MM-DDTHH:MM:SS\" (years 1900-2199)");
  return earth::julian_date(y, mo, d, h, mi, s);
}

/// An angle given as `<key>_deg` (decimal degrees) or `<key>_dms` ([degrees, minutes, seconds], the sign on the
/// degrees), in radians.
inline double angle(object_reader& o, const std::string& key, double lo_deg, double hi_deg) {
  const bool deg = o.has(key + "_deg"), dms = o.has(key + "_dms");
  if (deg == dms)
    throw deck_error(o.path_of(key + "_deg"), o.path_of(key + "_deg") + ": " + (deg ? "given together with " + key + "_dms" : "missing") +
                                                   " (must be exactly one of " + key + "_deg or " + key + "_dms)");
  if (deg) return units::deg_to_rad(o.number(key + "_deg", bound::closed(lo_deg, hi_deg)));
  const auto v = o.numbers(key + "_dms", 3, 3);
  const std::string p = o.path_of(key + "_dms");
  if (!(std::abs(v[0]) <= std::max(std::abs(lo_deg), hi_deg)) || v[1] < 0 || v[1] >= 60 || v[2] < 0 || v[2] >= 60)
    fail(p, json(v), "[degrees, minutes in [0, 60), seconds in [0, 60)]");
  const double r = units::dms_to_rad(v[0], v[1], v[2]);
  if (!(r >= units::deg_to_rad(lo_deg) && r <= units::deg_to_rad(hi_deg)))
    fail(p, json(v), "an angle in [" + shortest(lo_deg) + ", " + shortest(hi_deg) + "] deg");
  return r;
}

inline environment_description parse_environment(object_reader o) {
  environment_description e;
  if (o.has("planet")) {
    auto p = o.object("planet");
    e.mu = p.number_or("mu_m3_s2", e.mu, bound::positive());
    e.radius = p.number_or("radius_m", e.radius, bound::positive());
    e.rotation_rate = p.number_or("rotation_rate_rad_s", e.rotation_rate, bound::any());
    if (p.has("g0_m_s2")) {
      const double g0 = p.number("g0_m_s2", bound::positive());
      if (g0 != earth::standard_gravity)
        fail(p.path_of("g0_m_s2"), g0, shortest(earth::standard_gravity) + " (the standard gravity of Isp in seconds; no other is supported)");
    }
    p.finish({"mu_m3_s2", "radius_m", "rotation_rate_rad_s", "g0_m_s2"});
  }
  {
    auto a = o.object("atmosphere");
    e.atmosphere = a.choice("model", {"us76", "exponential", "vacuum"});
    if (e.atmosphere == "exponential") {
      e.sea_level_density = a.number("sea_level_density_kg_m3", bound::positive());
      e.scale_height = a.number("scale_height_m", bound::positive());
      e.temperature = a.number_or("temperature_K", e.temperature, bound::positive());
      a.finish({"model", "sea_level_density_kg_m3", "scale_height_m", "temperature_K"});
    } else {
      a.finish({"model"});
    }
  }
  {
    auto s = o.object("site");
    e.site.latitude = angle(s, "latitude", -90.0, 90.0);
    e.site.longitude = angle(s, "longitude", -360.0, 360.0);
    e.site.altitude = s.number_or("altitude_m", 0.0, bound::closed(0.0, 9000.0));
    if (!(std::abs(e.site.latitude) <= std::numbers::pi / 2 - earth::site::pole_margin))
      fail(s.path_of(s.has("latitude_deg") ? "latitude_deg" : "latitude_dms"), units::rad_to_deg(e.site.latitude),
           "at least 1e-6 rad (5.7e-5 deg) from a pole: due east is undefined there");
    s.finish({"latitude_deg", "latitude_dms", "longitude_deg", "longitude_dms", "altitude_m"});
  }
  if (o.has("launch_epoch_utc"))
    e.greenwich_sidereal_angle = earth::greenwich_sidereal_angle(julian_date_of(o.string("launch_epoch_utc"), o.path_of("launch_epoch_utc")));
  o.finish({"planet", "atmosphere", "site", "launch_epoch_utc"});
  return e;
}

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

/// start, min and max of `n` values (deg in the deck; radians out, or degrees with `radians` false), start within
/// the bounds.
inline bounded parse_bounded_angles(object_reader b, std::size_t n_min, std::size_t n_max, double lo_deg, double hi_deg,
                                    bool radians = true) {
  bounded out;
  const bound range = bound::closed(lo_deg, hi_deg);
  const auto start = b.numbers("start", n_min, n_max, range);
  const auto min = b.numbers("min", start.size(), start.size(), range);
  const auto max = b.numbers("max", start.size(), start.size(), range);
  for (std::size_t k = 0; k < start.size(); ++k) {
    if (!(min[k] <= max[k])) fail(b.path_of("max") + "[" + std::to_string(k) + "]", max[k], ">= min[" + std::to_string(k) + "] = " + shortest(min[k]));
    if (!(start[k] >= min[k] && start[k] <= max[k]))
      fail(b.path_of("start") + "[" + std::to_string(k) + "]", start[k], "in [min, max] = [" + shortest(min[k]) + ", " + shortest(max[k]) + "]");
    out.start.push_back(radians ? units::deg_to_rad(start[k]) : start[k]);
    out.min.push_back(radians ? units::deg_to_rad(min[k]) : min[k]);
    out.max.push_back(radians ? units::deg_to_rad(max[k]) : max[k]);
  }
  b.finish({"start", "min", "max"});
  return out;
}

inline variable_description parse_variable(object_reader v, const bound& range) {
  variable_description d{true, v.number("start", range), v.number("min", range), v.number("max", range)};
  if (!(d.min <= d.max)) fail(v.path_of("max"), d.max, ">= min = " + shortest(d.min));
  if (!(d.start >= d.min && d.start <= d.max)) fail(v.path_of("start"), d.start, "in [min, max] = [" + shortest(d.min) + ", " + shortest(d.max) + "]");
  v.finish({"start", "min", "max"});
  return d;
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

/// mission.steering.phases: the paper's polynomial pitch (Eq. 24, knot at the first burnout) from lift-off, then the
/// linear tangent (control::linear_tangent, in-plane: yaw 0) from the ignition of a later stage to injection.
inline steering_description parse_phases(object_reader o, const vehicle_description& v) {
  steering_description s;
  s.family = phased_family;
  const std::string path = o.path_of("phases");
  const json& phases = o.array("phases", 2, 2, "steering phases (the supported set: [polynomial_pitch, linear_tangent])");
  object_reader pitch{phases[0], path + "[0]"};
  (void)pitch.choice("family", {"polynomial_pitch"});
  s.vertical_rise = pitch.number("vertical_rise_s", bound::non_negative());
  s.last_knot = pitch.choice_or("last_knot", {"segment_end", "final_burnout"}, "segment_end");
  s.beta = parse_bounded_angles(pitch.object("beta_deg"), 3, 3, -180.0, 360.0);
  pitch.finish({"family", "vertical_rise_s", "last_knot", "beta_deg"});
  object_reader tangent{phases[1], path + "[1]"};
  (void)tangent.choice("family", {"linear_tangent"});
  const std::string from = tangent.path_of("from_stage");
  const json& stage = tangent.get("from_stage", "a stage's name or index");
  const int last = static_cast<int>(v.stages.size()) - 1;
  if (stage.is_string()) s.linear_tangent_stage = static_cast<int>(stage_named(stage.get<std::string>(), v, from));
  else if (stage.is_number_integer()) s.linear_tangent_stage = tangent.integer("from_stage", 1, std::max(1, last));
  else fail(from, stage, "a stage's name or index (got " + type_of(stage) + ")");
  if (s.linear_tangent_stage == 0) fail(from, stage, "a stage after the first (the polynomial pitch flies from lift-off)");
  if (s.linear_tangent_stage > last) fail(from, stage, "the index of a stage after the first, in [1, " + std::to_string(last) + "]");
  // the law's layout is in degrees (control::linear_tangent::from_parameters); its pitch is tan-defined only inside (-90, 90)
  s.pitch0 = parse_variable(tangent.object("pitch0_deg"), {-90.0, 90.0, true, true});
  s.tan_pitch_rate = parse_variable(tangent.object("tan_pitch_rate_per_s"), bound::any());
  tangent.finish({"family", "from_stage", "pitch0_deg", "tan_pitch_rate_per_s"});
  o.finish({"phases"});
  return s;
}

inline steering_description parse_steering(object_reader o, const vehicle_description& v) {
  if (o.has("phases")) {
    if (o.has("family")) fail(o.path_of("family"), o.get("family", ""), "absent with phases (each phase names its family)");
    return parse_phases(o, v);
  }
  steering_description s;
  s.family = o.choice("family", {"polynomial_pitch", "angle_table", "inertial_plane_table"});
  s.vertical_rise = o.number("vertical_rise_s", bound::non_negative());
  if (s.family == "polynomial_pitch") {
    s.knot = o.choice_or("knot", {"first_burnout", "first_stage_end"}, "first_burnout");
    s.beta = parse_bounded_angles(o.object("beta_deg"), 3, 3, -180.0, 360.0);
    o.finish({"family", "vertical_rise_s", "knot", "beta_deg"});
    return s;
  }
  constexpr std::size_t max_nodes = 8;  // the precompiled table size (deck/build.hpp's table_nodes): 2 to 8 nodes
  s.node_times = o.numbers("node_times_s", 2, max_nodes, bound::positive());
  for (std::size_t k = 1; k < s.node_times.size(); ++k)
    if (!(s.node_times[k] > s.node_times[k - 1]))
      fail(o.path_of("node_times_s") + "[" + std::to_string(k) + "]", s.node_times[k], "> the previous node time (strictly increasing)");
  if (!(s.vertical_rise < s.node_times[0])) fail(o.path_of("vertical_rise_s"), s.vertical_rise, "< node_times_s[0] = " + shortest(s.node_times[0]));
  const std::size_t n = s.node_times.size();
  // the tables' laws take degrees (their parameter layout): kept as typed
  s.pitch = parse_bounded_angles(o.object("pitch_deg"), n, n, -90.0, 90.0, false);
  if (s.family == "angle_table" || o.has("yaw_deg")) {
    s.yaw = parse_bounded_angles(o.object("yaw_deg"), n, n, -90.0, 90.0, false);
  } else {  // in-plane: no yaw out of the fixed plane
    s.yaw.start.assign(n, 0.0);
    s.yaw.min = s.yaw.max = s.yaw.start;
  }
  if (s.family == "angle_table") {
    o.finish({"family", "vertical_rise_s", "node_times_s", "pitch_deg", "yaw_deg"});
    return s;
  }
  s.azimuth = parse_variable(o.object("azimuth_deg"), bound::closed(-180.0, 180.0));
  o.finish({"family", "vertical_rise_s", "node_times_s", "pitch_deg", "yaw_deg", "azimuth_deg"});
  return s;
}

inline target_description parse_target(object_reader o) {
  target_description t;
  t.type = o.choice("type", {"circular", "elliptic", "keplerian"});
  // below 100 km the atmosphere is not negligible (mission/targets.hpp); that also keeps every target above the surface
  const bound orbit = bound::at_least(mission::minimum_perigee_altitude / 1000.0);
  const std::string why = " (above the surface and the sensible atmosphere)";
  const auto altitude = [&](const char* key) {
    const std::string p = o.path_of(key);
    const json& v = o.get(key, "a number" + orbit.str());
    if (v.is_number() && std::isfinite(v.get<double>()) && !orbit.contains(v.get<double>())) fail(p, v, orbit.str().substr(1) + " km" + why);
    return units::km_to_m(read_number(v, p, orbit));
  };
  if (t.type == "circular") {
    t.altitude = altitude("altitude_km");
  } else {
    t.perigee_altitude = altitude("perigee_altitude_km");
    t.apogee_altitude = altitude("apogee_altitude_km");
    if (!(t.apogee_altitude >= t.perigee_altitude))
      fail(o.path_of("apogee_altitude_km"), units::m_to_km(t.apogee_altitude), ">= perigee_altitude_km = " + shortest(units::m_to_km(t.perigee_altitude)));
    if (t.type == "elliptic") t.injection = o.choice_or("injection", {"at_perigee", "free"}, "at_perigee");
  }
  if (t.type == "keplerian" || o.has("inclination_deg")) t.inclination = units::deg_to_rad(o.number("inclination_deg", bound::closed(0.0, 180.0)));
  if (t.type == "keplerian") {
    t.raan = units::deg_to_rad(o.number("raan_deg", bound::closed(-360.0, 360.0)));
    t.argument_of_perigee = units::deg_to_rad(o.number("argument_of_perigee_deg", bound::closed(-360.0, 360.0)));
  }
  o.finish(t.type == "circular"   ? std::initializer_list<const char*>{"type", "altitude_km", "inclination_deg"}
           : t.type == "elliptic" ? std::initializer_list<const char*>{"type", "perigee_altitude_km", "apogee_altitude_km", "injection", "inclination_deg"}
                                  : std::initializer_list<const char*>{"type", "perigee_altitude_km", "apogee_altitude_km", "inclination_deg",
                                                                       "raan_deg", "argument_of_perigee_deg"});
  return t;
}

inline mission_description parse_mission(object_reader o, const vehicle_description& v) {
  mission_description m;
  m.target = parse_target(o.object("target"));
  m.objective = o.choice("objective", {"maximum_payload", "maximum_final_mass", "minimum_time"});
  if (o.has("variables")) {
    auto x = o.object("variables");
    if (x.has("payload_kg")) m.payload = parse_variable(x.object("payload_kg"), bound::non_negative());
    if (x.has("coast_s")) m.coast = parse_variable(x.object("coast_s"), bound::non_negative());
    if (x.has("launch_delay_s")) m.launch_delay = parse_variable(x.object("launch_delay_s"), bound::closed(-86400.0, 86400.0));
    if (x.has("final_burn")) {
      auto f = x.object("final_burn");
      m.final_burn_min_fraction = f.number("min_fraction", {0.0, 1.0, true, false});
      f.finish({"min_fraction"});
    }
    x.finish({"payload_kg", "coast_s", "launch_delay_s", "final_burn"});
  }
  if (m.objective == "maximum_payload" && !m.payload.given)
    throw deck_error(o.path_of("variables.payload_kg"), o.path_of("variables.payload_kg") + ": missing (must be given: the objective maximum_payload varies it)");
  if (m.coast.given) {
    int coasts = 0;
    for (const auto& s : v.stages) coasts += (s.coast_after || s.restart) ? 1 : 0;
    if (coasts == 0 || (coasts > 1 && v.free_coast_stage < 0))
      fail(o.path_of("variables.coast_s"), json::object(),
           "absent, or the vehicle needs exactly one coast (it has " + std::to_string(coasts) + "; vehicle.free_coast_stage names one)");
  }
  m.steering = parse_steering(o.object("steering"), v);
  if (o.has("path_constraints")) {
    auto p = o.object("path_constraints");
    using q = simulate::path_quantity;
    for (const q quantity : {q::dynamic_pressure, q::axial_acceleration, q::q_alpha, q::heat_flux})
      if (p.has(path_limit_key(quantity))) m.path_limits.emplace_back(quantity, p.number(path_limit_key(quantity), bound::positive()));
    p.finish({path_limit_key(q::dynamic_pressure), path_limit_key(q::axial_acceleration), path_limit_key(q::q_alpha),
              path_limit_key(q::heat_flux)});
  }
  if (o.has("solver")) {
    auto s = o.object("solver");
    m.method = s.choice_or("method", {"direct", "hybrid", "direct_then_polish"}, "direct");
    m.relative_tolerance = s.number_or("relative_tolerance", m.relative_tolerance, bound::closed(1e-14, 1e-7));
    if (s.has("max_iterations")) m.max_iterations = s.integer("max_iterations", 1, 100000);
    s.finish({"method", "relative_tolerance", "max_iterations"});
  }
  o.finish({"target", "objective", "variables", "steering", "path_constraints", "solver"});
  return m;
}

/// A dispersed quantity: {"distribution": "normal", "three_sigma": s, "mean": m (0)} or {"distribution":
/// "uniform", "min": a, "max": b}; `value` bounds the mean and the ends, `spread` the 3-sigma value.
inline dispersion::distribution parse_distribution(object_reader o, const bound& value, const bound& spread) {
  const std::string kind = o.choice("distribution", {"normal", "uniform"});
  if (kind == "normal") {
    const double mean = o.number_or("mean", 0.0, value);
    const double three_sigma = o.number("three_sigma", spread);
    o.finish({"distribution", "mean", "three_sigma"});
    return dispersion::distribution::normal_3sigma(mean, three_sigma);
  }
  const double lo = o.number("min", value), hi = o.number("max", value);
  if (!(hi >= lo)) fail(o.path_of("max"), hi, ">= min = " + shortest(lo));
  o.finish({"distribution", "min", "max"});
  return dispersion::distribution::uniform(lo, hi);
}

/// The values of a relative deviation (0.02 = +2 %): a mean or end in (-1, 1), a 3-sigma value in [0, 1).
inline const bound relative_value{-1.0, 1.0, true, true}, relative_spread{0.0, 1.0, false, true};
/// A time error [s]: within a minute.
inline const bound time_value = bound::closed(-60.0, 60.0), time_spread = bound::closed(0.0, 60.0);

inline dispersion_description parse_dispersions(object_reader o, const vehicle_description& v) {
  dispersion_description d;
  d.reserve = o.number("reserve_kg", bound::positive());
  if (o.has("reserve_probabilities")) {
    d.probabilities = o.numbers("reserve_probabilities", 1, 10, {0.0, 1.0, true, true});
    if (std::find(d.probabilities.begin(), d.probabilities.end(), 0.9973) == d.probabilities.end()) d.probabilities.push_back(0.9973);
  }
  d.stages.resize(v.stages.size());
  if (o.has("stages")) {
    auto st = o.object("stages");
    const json& stages = o.get("stages", "");
    std::vector<bool> seen(v.stages.size(), false);
    for (const auto& [key, value] : stages.items()) {
      const std::size_t k = stage_named(key, v, st.path_of(key));
      if (seen[k]) fail(st.path_of(key), value, "absent: stage " + std::to_string(k) + " is given twice (by its name and its index)");
      seen[k] = true;
      auto s = st.object(key);
      auto& out = d.stages[k];
      const std::pair<const char*, dispersion::distribution*> keys[] = {{"mass_flow_relative", &out.mass_flow}, {"isp_relative", &out.isp},
                                                                       {"propellant_relative", &out.propellant}, {"dry_mass_relative", &out.dry_mass}};
      for (const auto& [name, target] : keys)
        if (s.has(name)) *target = parse_distribution(s.object(name), relative_value, relative_spread);
      s.finish({"mass_flow_relative", "isp_relative", "propellant_relative", "dry_mass_relative"});
    }
    st.finish({});
  }
  const std::pair<const char*, dispersion::distribution*> relative[] = {{"drag_relative", &d.drag}, {"density_scale_relative", &d.density_scale},
                                                                        {"pitch_over_rate_relative", &d.pitch_over_rate}};
  for (const auto& [name, target] : relative)
    if (o.has(name)) *target = parse_distribution(o.object(name), relative_value, relative_spread);
  const std::pair<const char*, dispersion::distribution*> times[] = {{"liftoff_delay_s", &d.liftoff_delay}, {"pitch_over_time_s", &d.pitch_over_time}};
  for (const auto& [name, target] : times)
    if (o.has(name)) *target = parse_distribution(o.object(name), time_value, time_spread);
  {
    auto p = o.object("density_profile");
    const auto h = p.numbers("altitude_km", 2, max_profile_nodes, bound::closed(0.0, 1000.0));
    for (std::size_t k = 1; k < h.size(); ++k)
      if (!(h[k] > h[k - 1])) fail(p.path_of("altitude_km") + "[" + std::to_string(k) + "]", h[k], "> the previous altitude (strictly increasing)");
    d.profile_three_sigma = p.numbers("three_sigma_relative", h.size(), h.size(), relative_spread);
    for (const double x : h) d.profile_altitude.push_back(units::km_to_m(x));
    d.correlation_length = units::km_to_m(p.number("correlation_length_km", bound::positive()));
    p.finish({"altitude_km", "three_sigma_relative", "correlation_length_km"});
  }
  if (o.has("guidance")) {
    auto g = o.object("guidance");
    const auto range = [&](const char* key, const bound& b, double scale, double& lo, double& hi) {
      if (!g.has(key)) return;
      auto r = g.object(key);
      const double a = r.number("min", b), z = r.number("max", b);
      if (!(z > a)) fail(r.path_of("max"), z, "> min = " + shortest(a));
      r.finish({"min", "max"});
      lo = a * scale;
      hi = z * scale;
    };
    range("beta0_deg", bound::closed(-90.0, 90.0), units::deg, d.beta0_min, d.beta0_max);
    range("zhat0", bound::closed(-100.0, 100.0), 1.0, d.zhat0_min, d.zhat0_max);
    g.finish({"beta0_deg", "zhat0"});
  }
  o.finish({"reserve_kg", "reserve_probabilities", "stages", "drag_relative", "density_scale_relative", "density_profile",
            "liftoff_delay_s", "pitch_over_time_s", "pitch_over_rate_relative", "guidance"});
  return d;
}

}  // namespace detail

/// Parses and validates a deck.
/// \param deck the deck's JSON document
/// \returns its description, in SI units
/// \throws deck_error naming the first bad value's JSON path, the value and what was expected
[[nodiscard]] inline description parse(const json& deck) {
  object_reader top(deck, "");
  description d;
  d.environment = detail::parse_environment(top.object("environment"));
  d.vehicle = detail::parse_vehicle(top.object("vehicle"));
  d.mission = detail::parse_mission(top.object("mission"), d.vehicle);
  if (top.has("dispersions")) d.dispersions = detail::parse_dispersions(top.object("dispersions"), d.vehicle);
  if (top.has("description")) (void)top.string("description");  // free text
  top.finish({"environment", "vehicle", "mission", "dispersions", "description"});
  return d;
}

/// Reads a deck file's JSON (not yet parsed into a description: overrides go in between).
/// \throws deck_error for a missing or empty file or one that is not JSON
[[nodiscard]] inline json read_json(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw deck_error(file, file + ": cannot be read (must be a readable mission deck file)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw deck_error(file, file + ": empty file (must be a JSON object)");
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw deck_error(file, file + ": not JSON (" + e.what() + ")");
  }
}

/// Applies one override "key=value" to a deck's JSON: the key is a JSON path ("vehicle.stages[1].propellant_kg") or
/// starts with a stage's or booster group's name ("stage2.propellant_kg" for the stage named "stage2"). The value
/// takes the type of the value it replaces: a number must be a whole decimal number (no trailing characters, finite),
/// an integer an integer, a string any text; a key absent from the deck takes the value as JSON (else as a string).
/// The deck is parsed afterwards (parse), with every check.
/// \param deck the deck's JSON, changed in place
/// \param assignment "key=value"
/// \returns the JSON path that was set
/// \throws deck_error naming the key, the value as typed and what was expected
inline std::string apply_override(json& deck, std::string_view assignment) {
  const std::string text(assignment);
  const auto eq = text.find('=');
  const auto bad = [&](const std::string& what) -> deck_error { return {text, "--set " + text + ": " + what}; };
  if (eq == std::string::npos || eq == 0) throw bad("must be key=value");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  // the path's parts: names and [indices]
  std::vector<std::string> parts;
  {
    std::string part;
    for (std::size_t i = 0; i <= key.size(); ++i) {
      const char c = i < key.size() ? key[i] : '.';
      if (c == '.' || c == '[') {
        if (!part.empty()) parts.push_back(part);
        else if (c == '.' && (i == 0 || key[i - 1] != ']')) throw bad("the key has an empty part");
        part.clear();
        if (c == '[') {
          const auto close = key.find(']', i);
          if (close == std::string::npos || close == i + 1) throw bad("the key has an unclosed or empty [index]");
          parts.push_back(key.substr(i, close - i + 1));
          i = close;
        }
      } else {
        part += c;
      }
    }
  }
  if (parts.empty()) throw bad("the key is empty");
  json* node = &deck;
  std::string path;
  if (!deck.is_object()) throw bad("the deck is not a JSON object");
  if (parts[0] != "environment" && parts[0] != "vehicle" && parts[0] != "mission" && parts[0] != "dispersions") {
    // a stage's or booster group's name
    std::string names;
    json* found = nullptr;
    for (const char* list : {"stages", "booster_groups"}) {
      if (!deck.contains("vehicle") || !deck["vehicle"].is_object() || !deck["vehicle"].contains(list) || !deck["vehicle"][list].is_array()) continue;
      auto& a = deck["vehicle"][list];
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!a[k].is_object() || !a[k].contains("name") || !a[k]["name"].is_string()) continue;
        const std::string n = a[k]["name"].get<std::string>();
        names += (names.empty() ? "" : ", ") + n;
        if (n == parts[0] && found == nullptr) {
          found = &a[k];
          path = std::string("vehicle.") + list + "[" + std::to_string(k) + "]";
        }
      }
    }
    if (found == nullptr)
      throw bad("unknown key: it must start with environment, vehicle, mission, dispersions or a stage's or booster group's name" +
                (names.empty() ? std::string() : " (" + names + ")"));
    node = found;
    parts.erase(parts.begin());
    if (parts.empty()) throw bad("the key names a stage, not one of its values");
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    if (p.front() == '[') {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(p.data() + 1, p.data() + p.size() - 1, index);
      if (ec != std::errc{} || end != p.data() + p.size() - 1) throw bad(path + p + ": the index must be a whole number");
      if (!node->is_array() || index >= node->size())
        throw bad(path + p + ": no such element (" + path + " has " + (node->is_array() ? std::to_string(node->size()) + " elements" : "no elements: it is not an array") + ")");
      node = &(*node)[index];
      path += p;
    } else {
      if (!node->is_object()) throw bad((path.empty() ? p : path) + ": " + path + " is not an object");
      path += (path.empty() ? "" : ".") + p;
      if (!node->contains(p) && !last) throw bad(path + ": no such object in the deck");
      node = &(*node)[p];
    }
  }
  json& target = *node;
  // a number: a whole decimal number (an integer stays one, so that count or max_iterations keep their type)
  const auto number = [&] {
    const std::string expected = "a finite decimal number";
    if (value.empty()) throw bad(path + " must be " + expected + ", got an empty value");
    const char* first = value.data() + (value[0] == '+' ? 1 : 0);
    const char* end_of = value.data() + value.size();
    long long i = 0;
    if (const auto [end, ec] = std::from_chars(first, end_of, i); ec == std::errc{} && end == end_of) {
      target = i;
      return;
    }
    double v = 0.0;
    const auto [end, ec] = std::from_chars(first, end_of, v);
    if (ec != std::errc{} || end != end_of || !std::isfinite(v)) throw bad(path + " must be " + expected + ", got \"" + value + "\"");
    target = v;
  };
  if (target.is_number()) number();
  else if (target.is_boolean()) {
    if (value != "true" && value != "false") throw bad(path + " must be true or false, got \"" + value + "\"");
    target = value == "true";
  } else if (target.is_string()) {
    target = value;
  } else {
    const json parsed = json::parse(value, nullptr, false);
    target = parsed.is_discarded() ? json(value) : parsed;
  }
  return path;
}

/// Reads a deck file, applies the overrides in order and parses it.
/// \param file the deck's path
/// \param overrides "key=value" assignments (apply_override)
/// \returns the validated description
/// \throws deck_error for any bad file, override or value
[[nodiscard]] inline description load(const std::string& file, const std::vector<std::string>& overrides = {}) {
  json j = read_json(file);
  for (const auto& o : overrides) apply_override(j, o);
  return parse(j);
}

}  // namespace lvtraj::deck
