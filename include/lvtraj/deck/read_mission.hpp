#pragma once
/// \file Reads a mission deck's `mission` section (target, objective, variables, steering or its phases, path
/// constraints, solver) into a deck::mission_description.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <initializer_list>
#include <string>

#include "lvtraj/core/units.hpp"
#include "lvtraj/deck/description.hpp"
#include "lvtraj/deck/read_vehicle.hpp"
#include "lvtraj/deck/reader.hpp"
#include "lvtraj/mission/targets.hpp"

namespace lvtraj::deck {

namespace detail {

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

}  // namespace detail

}  // namespace lvtraj::deck
