// `lvtraj optimise DECK` for the maximum payload to a circular orbit of a given inclination (mission.target "circular"
// with inclination_deg, steering "inertial_plane_table": pitch, and optionally yaw, nodes about the fixed inertial
// plane of a launch azimuth, the azimuth free: the family tests/mission/inclination_test.cpp finds best for inclined
// targets), x = [payload (kg), the table's pitch and yaw nodes (deg), azimuth (deg)]. One problem instantiation.
#include <lvtraj/mission/problem.hpp>

#include "optimise.hpp"
#include "table.hpp"

namespace lvtraj_command {

namespace {

using namespace lvtraj;
using plane_program = table_program<deck::deck_plane_table>;
using inclined_controls = mission::controls<mission::payload_variable, plane_program>;
using inclined_problem = mission::trajectory_problem<dynamics::inertial_orbit_plane, deck::deck_vehicle, atmosphere::selectable,
                                                     inclined_controls, mission::inclined<mission::circular_orbit>, mission::maximum_payload,
                                                     mission::from_pad, deck_path_limits>;
constexpr int table_offset = inclined_controls::offset_of<plane_program>();
constexpr int azimuth_index = inclined_problem::num_variables - 1;

inclined_problem make_problem(const deck::description& d) {
  const auto& m = d.mission;
  return {deck::make_vehicle(d.vehicle), deck::make_environment(d.environment),
          inclined_controls({m.payload.min, m.payload.max}, make_table_program<deck::deck_plane_table>(d)),
          {{m.target.altitude}, *m.target.inclination}, mission::maximum_payload{}, deck::flight_options_of(d), {}, path_limits_of(d)};
}

}  // namespace

outcome solve_inclined(const deck::description& d, example::outputs* out, const std::string& stem, int threads) {
  const auto p = make_problem(d);
  inclined_problem::variables x0;
  x0[0] = d.mission.payload.start;
  put_table_start<deck::deck_plane_table>(d, x0, table_offset);
  const std::vector<std::pair<std::string, std::string>> labels{
      {"dr [m]", "radius_m"}, {"du [m/s]", "radial_speed_mps"}, {"dv [m/s]", "speed_mps"}, {"dcos(i) [-]", "cos_inclination"}};
  const auto report = [&](const inclined_problem&, const auto& s, const auto&) {
    shape_report r;
    r.figure = s.x[0];
    r.row_header = "payload [kg]  azimuth [deg]";
    appendf(r.row, "%12.2f  %13.3f", s.x[0], s.x[azimuth_index]);
    r.figures = {{"payload [kg]", printed("%.2f", s.x[0])},
                 {"margin [kg]", "0 (the last stage burns to depletion)"},
                 {"launch azimuth [deg] (the fixed plane's heading)", printed("%.3f", s.x[azimuth_index])}};
    r.summary = {{"payload_kg", s.x[0]}, {"steering", table_json<deck::deck_plane_table>(d, s.x, table_offset)}};
    return r;
  };
  return solve_table_shape(d, p, x0, labels, report, out, stem, threads);
}

}  // namespace lvtraj_command
