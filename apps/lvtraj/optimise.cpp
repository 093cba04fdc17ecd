// `lvtraj optimise DECK`: the deck's mission mapped onto one of the precompiled trajectory_problem shapes and solved.
// Each shape is one problem instantiation in its own translation unit (~15 s of compile each), chosen by the deck's
// steering family:
//   polynomial_pitch      the direct method (mission/max_payload.hpp, 1st formulation): maximum payload to a circular
//                         orbit without an inclination, the paper's pitch (knot at the first burnout, or at the first
//                         stage's end with the direct method), with or without
//                         the vehicle's one free coast (this file), with path constraints (path.cpp), or to an
//                         elliptic orbit injected at perigee (elliptic.cpp); and the hybrid method or its polish
//                         alone (direct_then_polish) after it (hybrid.cpp);
//   angle_table           a fixed payload to all five elements of an orbit, maximum final mass, launch delay and the
//                         last burn's cut-off free (elements.cpp: tests/mission/gto_test.cpp's shape);
//   inertial_plane_table  maximum payload to an inclined circular orbit, the launch azimuth free (inclined.cpp);
//   phases                (mission.steering.phases) the polynomial pitch, then the linear tangent from a named stage:
//                         maximum payload to a circular orbit without an inclination, direct method (phased.cpp).
// Anything else is refused by JSON path, naming this set.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>
#include <thread>

#include <lvtraj/deck/description.hpp>
#include <lvtraj/deck/reader.hpp>

#include "direct.hpp"
#include "optimise.hpp"

namespace lvtraj_command {

namespace {

using namespace lvtraj;

const char* supported =
    "four shapes, by mission.steering.family (or phases): polynomial_pitch (knot first_burnout, or first_stage_end with "
    "method direct) with objective maximum_payload to a "
    "circular target without inclination_deg, method direct, hybrid or direct_then_polish, optionally variables.coast_s "
    "(required by hybrid and direct_then_polish), or to an elliptic target with injection at_perigee without "
    "inclination_deg, method direct without path_constraints; "
    "angle_table with objective maximum_final_mass to a keplerian target, method direct, optionally variables.launch_delay_s "
    "and variables.final_burn; inertial_plane_table with objective maximum_payload to a circular target with "
    "inclination_deg, method direct; phases [polynomial_pitch, linear_tangent] with objective maximum_payload to a circular "
    "target without inclination_deg, method direct, optionally variables.coast_s; path_constraints with method direct";

void require(bool ok, const std::string& path, const deck::json& value, const std::string& what) {
  if (!ok) deck::fail(path, value, what + " (lvtraj optimise supports " + supported + ")");
}

}  // namespace

void require_supported(const deck::description& d) {
  const auto& m = d.mission;
  const std::string& family = m.steering.family;
  const bool polynomial = family == "polynomial_pitch";
  const std::string with = " with steering " + family;
  const bool hybrid = m.method != "direct";  // hybrid or direct_then_polish: both polish the costate-free law
  require(!hybrid || polynomial, "mission.solver.method", m.method, "\"direct\"" + with);
  require(m.path_limits.empty() || m.method == "direct", "mission.path_constraints", deck::json::object(),
          "absent with method " + m.method);
  if (polynomial) {
    require(m.objective == "maximum_payload", "mission.objective", m.objective, "\"maximum_payload\"" + with);
    const bool elliptic = m.target.type == "elliptic";
    require((m.target.type == "circular" || (elliptic && m.target.injection == "at_perigee")) && !m.target.inclination,
            "mission.target", m.target.type, "a circular target, or an elliptic one injected at_perigee, without inclination_deg" + with);
    require(!elliptic || (m.method == "direct" && m.path_limits.empty()), "mission.target.type", m.target.type,
            "\"circular\" with " + (m.method != "direct" ? "method " + m.method : std::string("path_constraints")));
    require(m.steering.knot == "first_burnout" || m.method == "direct", "mission.steering.knot", m.steering.knot,
            "\"first_burnout\" with method " + m.method);
    require(!m.launch_delay.given && (!m.final_burn_min_fraction || hybrid), "mission.variables", deck::json::object(),
            "only payload_kg and coast_s (and final_burn with the methods hybrid and direct_then_polish)" + with);
    require(!hybrid || m.coast.given, "mission.variables.coast_s", deck::json::object(), "given with the method " + m.method);
  } else if (family == deck::phased_family) {
    require(m.objective == "maximum_payload", "mission.objective", m.objective, "\"maximum_payload\"" + with);
    require(m.target.type == "circular" && !m.target.inclination, "mission.target", m.target.type,
            "a circular target without inclination_deg" + with);
    require(!m.launch_delay.given && !m.final_burn_min_fraction, "mission.variables", deck::json::object(),
            "only payload_kg and coast_s" + with);
  } else if (family == "angle_table") {
    require(m.objective == "maximum_final_mass", "mission.objective", m.objective, "\"maximum_final_mass\"" + with);
    require(m.target.type == "keplerian", "mission.target.type", m.target.type, "\"keplerian\"" + with);
    require(!m.payload.given && !m.coast.given, "mission.variables", deck::json::object(),
            "only launch_delay_s and final_burn" + with + " (the payload is fixed, the coasts as the vehicle gives them)");
  } else {
    require(m.objective == "maximum_payload", "mission.objective", m.objective, "\"maximum_payload\"" + with);
    require(m.target.type == "circular" && m.target.inclination, "mission.target", m.target.type,
            "a circular target with inclination_deg" + with);
    require(!m.coast.given && !m.launch_delay.given && !m.final_burn_min_fraction, "mission.variables", deck::json::object(),
            "only payload_kg" + with);
  }
  if (polynomial || family == deck::phased_family) {
    // the pitch's knot after the vertical rise and (phases) the linear tangent's sub-phase, on the deck's vehicle:
    // named by their JSON paths before any output, not by the kernel during the solve
    const auto v = deck::make_vehicle(d.vehicle);
    (void)deck::polynomial_pitch_of(m.steering, v);
    if (!polynomial) (void)deck::linear_tangent_phase_of(m.steering, v);
  }
}

figure_name figure_of(const deck::description& d) {
  if (d.mission.objective == "maximum_final_mass") return {"final_mass_kg", "final mass [kg]", "maximum final mass"};
  return {"payload_kg", "payload [kg]", "maximum payload"};
}

outcome solve(const deck::description& d, example::outputs* out, const std::string& stem, int threads) {
  const std::string& family = d.mission.steering.family;
  if (family == "angle_table") return solve_elements(d, out, stem, threads);
  if (family == "inertial_plane_table") return solve_inclined(d, out, stem, threads);
  if (family == deck::phased_family) return solve_phased(d, out, stem, threads);
  if (d.mission.method != "direct") return solve_hybrid(d, out, stem, threads);  // hybrid, direct_then_polish
  if (!d.mission.path_limits.empty()) return solve_direct_with_path(d, out, stem);
  if (d.mission.target.type == "elliptic") return solve_direct_elliptic(d, out, stem);
  return d.mission.coast.given ? direct_outcome<0>(d, out, stem) : direct_outcome<mission::no_coast>(d, out, stem);
}

/// What the deck asks, in one line.
std::string mission_line(const deck::description& d) {
  const auto& t = d.mission.target;
  std::string s = d.mission.objective == "maximum_final_mass" ? "maximum final mass" : "maximum payload";
  if (t.type == "circular") appendf(s, " to a %.3f km circular orbit", t.altitude / 1000.0);
  else appendf(s, " to a %.3f x %.3f km orbit", t.perigee_altitude / 1000.0, t.apogee_altitude / 1000.0);
  if (t.inclination) appendf(s, ", inclination %.3f deg", units::rad_to_deg(*t.inclination));
  if (t.type == "keplerian")
    appendf(s, ", RAAN %.3f deg, argument of perigee %.3f deg", units::rad_to_deg(t.raan), units::rad_to_deg(t.argument_of_perigee));
  const auto& steering = d.mission.steering;
  if (steering.family == deck::phased_family)
    return s + ", steering phases: polynomial_pitch, then linear_tangent from " + deck::part_name(d.vehicle, steering.linear_tangent_stage);
  return s + ", steering " + steering.family;
}

int optimise(const std::string& file, const std::vector<std::string>& sets, const output_request& request) {
  const auto d = lvtraj_command::load(file, sets);
  require_supported(d);
  const auto& m = d.mission;
  example::cli where;  // the examples' output checks: the directory and gnuplot, before any work
  where.out_dir = request.dir;
  where.plots = request.plots;
  const std::string stem = std::filesystem::path(file).stem().string();
  example::outputs out(where, stem + "_optimise.json");
  std::printf("%s: %s, %s method, rtol %g\n", file.c_str(), mission_line(d).c_str(), m.method.c_str(), m.relative_tolerance);
  for (const auto& s : sets) std::printf("  --set %s\n", s.c_str());
  const int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  auto o = solve(d, &out, stem, threads);
  std::fputs(o.table.c_str(), stdout);
  if (!o.usable || !o.converged) {
    std::printf("\nNo output written (the previous files in %s are untouched): the optimisation %s.\n", request.dir.c_str(),
                o.usable ? "did not converge" : "gave no trajectory");
    return 2;
  }
  o.summary["deck"] = file;
  o.summary["overrides"] = sets;
  out.json(o.summary);
  out.commit();
  const std::string figures =
      out.plotting() ? " and the figures " + stem + "_optimise_{velocity,altitude,dynamic_pressure,axial_acceleration}.png" : "";
  std::printf("\nwrote %s, %s_optimise.csv%s in %s\n", out.json_path().c_str(), stem.c_str(), figures.c_str(),
              request.dir.c_str());
  return 0;
}

}  // namespace lvtraj_command
