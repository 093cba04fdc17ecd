#pragma once
// The table-steered shapes of `lvtraj optimise` (elements.cpp, inclined.cpp: one translation unit, one problem
// instantiation each): a deck's pitch-and-yaw table (deck::padded_table, 8 nodes) as a mission::law_program, the
// problem solved by mission::solve from the deck's start values with the deck's path limits (path_limits.hpp: the
// problems always carry the four slots, +inf where the deck gives none), its optimum flown again with 1 Hz samples
// and path peaks, and the summary (summary.hpp).
#include <array>
#include <chrono>
#include <string>
#include <vector>

#include <lvtraj/deck/build.hpp>
#include <lvtraj/mission/problem.hpp>
#include <lvtraj/mission/solve.hpp>

#include "support/report.hpp"
#include "optimise.hpp"
#include "path_limits.hpp"
#include "summary.hpp"

namespace lvtraj_command {

/// The deck's table family (deck_angle_table or deck_plane_table) as a steering part: the deck's bounds, the
/// padding's entries fixed; typical moves of 10 deg for a pitch node and 1 deg for a yaw node or the azimuth (the
/// GTO demonstrator's sizes, missions/gto_demo.hpp: pitch moves by tens of degrees, yaw by a few).
template <class Table>
using table_program = lvtraj::mission::law_program<Table, lvtraj::deck::padded_table<Table>>;

template <class Table>
table_program<Table> make_table_program(const lvtraj::deck::description& d) {
  const auto& s = d.mission.steering;
  const auto make = lvtraj::deck::padded_table<Table>::of(s, d.environment.site);
  const auto box = make.box(s);
  std::array<double, Table::parameter_count> typical{};
  typical.fill(1.0);
  for (std::size_t k = 0; k < lvtraj::deck::table_nodes; ++k) typical[k] = 10.0;  // pitch nodes [deg]
  return {make, box.min, box.max, typical};
}

/// The table's start values (degrees, the law's layout) into x from `offset` on.
template <class Table, class X>
void put_table_start(const lvtraj::deck::description& d, X& x, int offset) {
  const auto box = lvtraj::deck::padded_table<Table>::of(d.mission.steering, d.environment.site).box(d.mission.steering);
  for (std::size_t k = 0; k < box.start.size(); ++k) x[offset + static_cast<int>(k)] = box.start[k];
}

/// What a shape adds to the summary: the method's row (header and values), the mission's figures, the residuals'
/// labels and JSON keys, and its own JSON keys.
struct shape_report {
  std::string row_header, row;
  std::vector<figure_row> figures;
  nlohmann::json summary = nlohmann::json::object();
  double figure = 0.0;  ///< outcome::payload: the payload, or the final mass for a fixed payload
};

/// Solves `p` from x0 (the deck's solver settings), flies the end point again with samples, and reports.
/// \param labels the residuals' table labels and JSON keys, in the target's order
/// \param report (problem, solution, flight) -> shape_report
template <class Problem, class Report>
outcome solve_table_shape(const lvtraj::deck::description& d, const Problem& p, const typename Problem::variables& x0,
                          const std::vector<std::pair<std::string, std::string>>& labels, Report report,
                          example::outputs* out, const std::string& stem, int threads) {
  auto opts = lvtraj::mission::default_options(p);
  opts.threads = threads;
  opts.max_iterations = d.mission.max_iterations;
  const auto t0 = std::chrono::steady_clock::now();
  const auto s = lvtraj::mission::solve(p, x0, opts);
  outcome o;
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  o.converged = s.at_optimum();
  o.status = std::string(to_string(s.summary.status));
  const auto plan = p.plan_at(s.x);
  lvtraj::simulate::options dense = p.flight_options();
  dense.sample_interval = 1.0;
  dense.track_path_peaks = true;  // for the summaries' peak q and axial acceleration
  const auto flight = p.fly(*plan, dense);
  std::string failure = example::flight_failure(flight, p.environment().planet.radius());
  if (example::evaluation_failed(s.summary))
    failure = o.status + (s.failure.empty() ? " (the start point flies to its end: a neighbouring difference point did not)"
                                            : ": the flight ends in " + s.failure);
  o.usable = failure.empty();
  const shape_report r = report(p, s, flight);
  o.payload = r.figure;
  appendf(o.table, "\n%-10s %s | %-10s %5s\n", "method", r.row_header.c_str(), "optimiser", "iter");
  appendf(o.table, "%-10s %s | %-10s %5d\n", "direct", r.row.c_str(), o.status.c_str(), s.summary.iterations);
  if (!o.usable) {
    appendf(o.table, "no trajectory: %s\n", failure.c_str());
    return o;
  }
  o.summary = r.summary;
  o.summary["method"] = "direct";
  std::vector<residual_entry> residuals;
  for (std::size_t k = 0; k < labels.size(); ++k) residuals.push_back({labels[k].first, labels[k].second, s.residuals[k]});
  const solver_figures solver{o.status, s.converged(), s.summary.iterations, s.summary.function_evaluations,
                              s.summary.constraint_violation};
  summarise(o, "direct method", r.figures, flight, p.injected_orbit(*plan, flight), residuals, solver, p.environment().planet,
            has_coast(d), out, stem);
  summarise_path_limits(o, d, flight.peaks.value(), s.summary.inequality_multipliers);
  return o;
}

/// The table's optimum node values (degrees) as JSON: the deck's nodes only (not the padding).
template <class Table, class X>
nlohmann::json table_json(const lvtraj::deck::description& d, const X& x, int offset) {
  const std::size_t n = d.mission.steering.node_times.size(), N = lvtraj::deck::table_nodes;
  nlohmann::json pitch = nlohmann::json::array(), yaw = nlohmann::json::array();
  for (std::size_t k = 0; k < n; ++k) {
    pitch.push_back(x[offset + static_cast<int>(k)]);
    yaw.push_back(x[offset + static_cast<int>(N + k)]);
  }
  nlohmann::json j = {{"node_times_s", d.mission.steering.node_times}, {"pitch_deg", pitch}, {"yaw_deg", yaw}};
  if constexpr (Table::parameter_count > 2 * lvtraj::deck::table_nodes) j["azimuth_deg"] = x[offset + static_cast<int>(2 * N)];
  return j;
}

}  // namespace lvtraj_command
