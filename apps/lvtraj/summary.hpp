#pragma once
// The summary every `lvtraj optimise` shape prints and writes after its method's row (direct.hpp, table.hpp): the
// mission's figures, the injected orbit, the residuals, the path peaks, the solver's status and time, the JSON
// summary's common keys, and (with outputs) the trajectory CSV and the four figures.
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

#include <lvtraj/core/units.hpp>
#include <lvtraj/deck/description.hpp>
#include <lvtraj/dynamics/orbital_elements.hpp>
#include <lvtraj/earth/spherical.hpp>

#include "support/report.hpp"
#include "optimise.hpp"

namespace lvtraj_command {

/// Appends printf-style text to `s`.
template <class... Args>
void appendf(std::string& s, const char* format, Args... args) {
  const int n = std::snprintf(nullptr, 0, format, args...);
  const auto at = s.size();
  s.resize(at + static_cast<std::size_t>(n) + 1);
  std::snprintf(s.data() + at, static_cast<std::size_t>(n) + 1, format, args...);
  s.resize(at + static_cast<std::size_t>(n));
}

/// One row of the summary's mission figures: its label (with unit) and its value as printed.
struct figure_row {
  std::string label, value;
};
/// One injection residual: its label in the table ("dr [m]"), its key in the JSON ("radius_m") and its value.
struct residual_entry {
  std::string label, key;
  double value = 0.0;
};
/// What the optimiser reports.
struct solver_figures {
  std::string status;
  bool converged = false;
  int iterations = 0, evaluations = 0;
  double constraint_violation = 0.0;
};

/// Appends the summary (titled with `method`) to o.table and its common keys (residuals, injected_orbit, peaks,
/// optimizer, events) to o.summary; with `out`, stages `stem`_optimise.csv and the figures.
/// \param flight the optimum flown with 1 Hz samples and path peaks
/// \param el the injected orbit's elements
/// \param has_coast the vehicle has an unpowered arc (the figures draw and list it)
template <class Flight>
void summarise(outcome& o, const char* method, const std::vector<figure_row>& figures, const Flight& flight,
               const lvtraj::dynamics::orbital_elements& el, const std::vector<residual_entry>& residuals,
               const solver_figures& solver, const lvtraj::earth::spherical& planet, bool has_coast,
               example::outputs* out, const std::string& stem) {
  using lvtraj::units::rad_to_deg;
  const auto& pk = flight.peaks.value();  // the caller tracks the path peaks
  const double g0 = lvtraj::earth::standard_gravity;
  appendf(o.table, "\n%-48s %s\n", ("summary (" + std::string(method) + ")").c_str(), "value");
  for (const auto& f : figures) appendf(o.table, "%-48s %s\n", f.label.c_str(), f.value.c_str());
  appendf(o.table, "%-48s %.3f / %.3f / %.3f\n", "injected orbit: perigee / apogee / a [km]", el.perigee_altitude / 1000.0,
          el.apogee_altitude / 1000.0, el.semi_major_axis / 1000.0);
  appendf(o.table, "%-48s %.2e / %.4f\n", "injected orbit: eccentricity / inclination [deg]", el.eccentricity,
          rad_to_deg(el.inclination));
  std::string labels = "residuals", values;
  nlohmann::json residual_json = nlohmann::json::object();
  for (std::size_t k = 0; k < residuals.size(); ++k) {
    labels += (k == 0 ? " " : " / ") + residuals[k].label;
    appendf(values, k == 0 ? "%.1e" : " / %.1e", residuals[k].value);
    residual_json[residuals[k].key] = residuals[k].value;
  }
  appendf(o.table, "%-48s %s\n", labels.c_str(), values.c_str());
  appendf(o.table, "%-48s %.2f at t = %.1f s, %.2f km\n", "peak dynamic pressure [kPa]", pk.dynamic_pressure.value / 1000.0,
          pk.dynamic_pressure.t, pk.dynamic_pressure.altitude / 1000.0);
  appendf(o.table, "%-48s %.2f (%.2f g0) at t = %.1f s\n", "peak axial acceleration [m/s^2]", pk.axial_acceleration.value,
          pk.axial_acceleration.value / g0, pk.axial_acceleration.t);
  appendf(o.table, "%-48s %s, %d iterations, %d evaluations, %.2f s\n", "solver", solver.status.c_str(), solver.iterations,
          solver.evaluations, o.seconds);
  o.summary["residuals"] = residual_json;
  o.summary["injected_orbit"] = {{"perigee_altitude_km", el.perigee_altitude / 1000.0},
                                 {"apogee_altitude_km", el.apogee_altitude / 1000.0},
                                 {"semi_major_axis_km", el.semi_major_axis / 1000.0},
                                 {"eccentricity", el.eccentricity},
                                 {"inclination_deg", rad_to_deg(el.inclination)},
                                 {"raan_deg", rad_to_deg(el.raan)},
                                 {"argument_of_perigee_deg", rad_to_deg(el.arg_perigee)}};
  o.summary["peaks"] = {{"dynamic_pressure_kpa", pk.dynamic_pressure.value / 1000.0},
                        {"dynamic_pressure_t_s", pk.dynamic_pressure.t},
                        {"axial_acceleration_mps2", pk.axial_acceleration.value},
                        {"axial_acceleration_t_s", pk.axial_acceleration.t}};
  o.summary["optimizer"] = {{"status", solver.status},
                            {"converged", solver.converged},
                            {"iterations", solver.iterations},
                            {"evaluations", solver.evaluations},
                            {"constraint_violation", solver.constraint_violation},
                            {"seconds", o.seconds}};
  o.summary["events"] = example::events_json(flight.events(), planet.radius());
  if (out == nullptr) return;
  const auto csv = out->csv(stem + "_optimise.csv", flight.samples);
  if (out->plotting()) {
    const std::vector<example::series> curves{{csv, std::string(method), has_coast}};
    out->plot(stem + "_optimise_velocity.png", "optimised ascent: velocity relative to the Earth", 3, "relative speed [m/s]", curves);
    out->plot(stem + "_optimise_altitude.png", "optimised ascent: altitude", 2, "altitude [km]", curves);
    out->plot(stem + "_optimise_dynamic_pressure.png", "optimised ascent: dynamic pressure", 7, "dynamic pressure [kPa]", curves);
    out->plot(stem + "_optimise_axial_acceleration.png", "optimised ascent: axial acceleration", 10, "axial acceleration [m/s^2]", curves);
  }
}

/// The deck's vehicle has a coast (a coast_after_s or a restart's coast).
inline bool has_coast(const lvtraj::deck::description& d) {
  for (const auto& s : d.vehicle.stages)
    if (s.coast_after || s.restart) return true;
  return false;
}

/// A number as the table prints it.
inline std::string printed(const char* format, double v) {
  std::string s;
  appendf(s, format, v);
  return s;
}

}  // namespace lvtraj_command
