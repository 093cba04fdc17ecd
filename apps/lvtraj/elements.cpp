// `lvtraj optimise DECK` for a fixed payload to all five elements of an orbit (mission.target.type "keplerian",
// mission.objective "maximum_final_mass", steering "angle_table"): the shape of tests/mission/gto_test.cpp (the
// transfer-orbit benchmark), x = [launch delay (s), the table's pitch and yaw nodes (deg), the last burn's cut-off (s)].
// One problem instantiation (~15 s of compile).
#include <lvtraj/mission/problem.hpp>

#include "optimise.hpp"
#include "table.hpp"

namespace lvtraj_command {

namespace {

using namespace lvtraj;
using angle_program = table_program<deck::deck_angle_table>;
using elements_controls = mission::controls<mission::launch_delay_variable, angle_program, mission::final_burn_variable<0>>;
using elements_problem = mission::trajectory_problem<dynamics::inertial_orbit_plane, deck::deck_vehicle, atmosphere::selectable,
                                                     elements_controls, mission::keplerian_orbit, mission::maximum_final_mass,
                                                     mission::from_pad, deck_path_limits>;
constexpr int table_offset = elements_controls::offset_of<angle_program>();
constexpr int cutoff_index = elements_problem::num_variables - 1;

elements_problem make_problem(const deck::description& d) {
  const auto& m = d.mission;
  const auto env = deck::make_environment(d.environment);
  const auto target = mission::keplerian_orbit::from_altitudes(m.target.perigee_altitude, m.target.apogee_altitude, *m.target.inclination,
                                                               m.target.raan, m.target.argument_of_perigee, env.planet);
  // no launch_delay_s: the launch epoch is fixed (bounds 0, 0)
  const mission::launch_delay_variable delay{m.launch_delay.given ? m.launch_delay.min : 0.0, m.launch_delay.given ? m.launch_delay.max : 0.0};
  // no final_burn: the last burn to depletion (its cut-off fixed there)
  const mission::final_burn_variable<0> cutoff{m.final_burn_min_fraction.value_or(1.0)};
  // 100 kg: the objective's scale (gto_demo's)
  return {deck::make_vehicle(d.vehicle), env, elements_controls(delay, make_table_program<deck::deck_angle_table>(d), cutoff), target,
          mission::maximum_final_mass{100.0}, deck::flight_options_of(d), {}, path_limits_of(d)};
}

}  // namespace

outcome solve_elements(const deck::description& d, example::outputs* out, const std::string& stem, int threads) {
  const auto p = make_problem(d);
  elements_problem::variables x0;
  x0[0] = d.mission.launch_delay.given ? d.mission.launch_delay.start : 0.0;
  put_table_start<deck::deck_angle_table>(d, x0, table_offset);
  x0[cutoff_index] = p.upper_bounds()[cutoff_index];  // the last burn to depletion
  const std::vector<std::pair<std::string, std::string>> labels{{"dh_x", "angular_momentum_x_mps"}, {"dh_y", "angular_momentum_y_mps"},
                                                                {"dh_z", "angular_momentum_z_mps"}, {"de_P", "eccentricity_p_mps"},
                                                                {"de_Q [m/s]", "eccentricity_q_mps"}};
  const auto report = [&](const elements_problem& q, const auto& s, const auto& flight) {
    shape_report r;
    const double margin = mission::final_burn_variable<0>::margin(q.vehicle_at(s.x));
    const double final_mass = flight.final_inertial.mass;
    r.figure = final_mass;
    r.row_header = "final mass [kg]  margin [kg]  launch delay [s]  cut-off [s]";
    appendf(r.row, "%15.2f  %11.2f  %16.2f  %11.2f", final_mass, margin, s.x[0], s.x[cutoff_index]);
    r.figures = {{"final mass [kg] (maximised)", printed("%.2f", final_mass)},
                 {"payload [kg] (fixed)", printed("%.2f", q.model().payload_mass)},
                 {"margin [kg] (propellant left in the last stage)", printed("%.2f", margin)},
                 {"launch delay [s] / last burn's cut-off [s]", printed("%.2f", s.x[0]) + " / " + printed("%.2f", s.x[cutoff_index])}};
    r.summary = {{"final_mass_kg", final_mass},
                 {"payload_kg", q.model().payload_mass},
                 {"margin_kg", margin},
                 {"launch_delay_s", s.x[0]},
                 {"cutoff_s", s.x[cutoff_index]},
                 {"steering", table_json<deck::deck_angle_table>(d, s.x, table_offset)}};
    return r;
  };
  return solve_table_shape(d, p, x0, labels, report, out, stem, threads);
}

}  // namespace lvtraj_command
