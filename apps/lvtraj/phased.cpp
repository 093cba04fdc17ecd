// `lvtraj optimise DECK` with a per-phase steering (mission.steering.phases): maximum payload to a circular orbit
// without an inclination, the paper's polynomial pitch (Eq. 24, knot at the first burnout, t_bf where the next law
// starts) from lift-off, then the in-plane linear tangent tan(pitch) = tan(pitch0) - c tau (Bryson & Ho 1975, sec.
// 2.7, the vacuum optimum over a flat Earth) from a named stage's ignition to injection, by the direct method in the
// 1st formulation, with or without the vehicle's one free coast and with the deck's path limits (path_limits.hpp:
// four slots, +inf where the deck gives none). x = [payload (kg), (coast (s),) beta1..3 (rad), pitch0 (deg), c (1/s),
// yaw0 and its rate (held at 0)]. Its own translation unit: two problem instantiations, 31 CPU-s of compile (measured
// with /usr/bin/time on its make target, Release).
#include <string>
#include <type_traits>

#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/mission/problem.hpp>

#include "optimise.hpp"
#include "phased.hpp"
#include "table.hpp"

namespace lvtraj_command {

namespace {

using namespace lvtraj;

template <std::size_t CoastIndex>
using phased_controls =
    std::conditional_t<CoastIndex == mission::no_coast, mission::controls<mission::payload_variable, phased_steering>,
                       mission::controls<mission::payload_variable, mission::coast_variable<CoastIndex>, phased_steering>>;
template <std::size_t CoastIndex>
using phased_problem = mission::trajectory_problem<dynamics::inertial_orbit_plane, deck::deck_vehicle, atmosphere::selectable,
                                                   phased_controls<CoastIndex>, mission::circular_orbit, mission::maximum_payload,
                                                   mission::from_pad, deck_path_limits>;

template <std::size_t CoastIndex>
phased_problem<CoastIndex> make_problem(const deck::description& d) {
  const auto& m = d.mission;
  auto v = deck::make_vehicle(d.vehicle);
  const mission::payload_variable payload{m.payload.min, m.payload.max};
  const phased_steering steering = phased_steering_of(d, v);
  auto controls = [&] {
    if constexpr (CoastIndex == mission::no_coast) return phased_controls<CoastIndex>(payload, steering);
    else return phased_controls<CoastIndex>(payload, mission::coast_variable<CoastIndex>{m.coast.min, m.coast.max}, steering);
  }();
  return {std::move(v), deck::make_environment(d.environment), std::move(controls), {m.target.altitude}, mission::maximum_payload{}, deck::flight_options_of(d),
          {}, path_limits_of(d)};
}

template <std::size_t CoastIndex>
outcome solve_phased_with(const deck::description& d, example::outputs* out, const std::string& stem, int threads) {
  using problem = phased_problem<CoastIndex>;
  using C = typename problem::controls_type;
  constexpr int steering = C::template offset_of<phased_steering>();
  constexpr bool has_coast = CoastIndex != mission::no_coast;
  const auto p = make_problem<CoastIndex>(d);
  typename problem::variables x0;
  x0[0] = d.mission.payload.start;
  if constexpr (has_coast) x0[1] = d.mission.coast.start;
  const auto start = phased_start(d);
  for (std::size_t k = 0; k < start.size(); ++k) x0[steering + static_cast<int>(k)] = start[k];
  const std::vector<std::pair<std::string, std::string>> labels{
      {"dr [m]", "radius_m"}, {"du [m/s]", "radial_speed_mps"}, {"dv [m/s]", "speed_mps"}};
  const auto report = [&](const problem& q, const auto& s, const auto&) {
    using units::rad_to_deg;
    const auto& x = s.x;
    const double coast = has_coast ? x[1] : 0.0;
    const int b = steering, lt = steering + 3;
    const auto& part = q.controls().template part<phased_steering>();
    const std::string stage = deck::part_name(d.vehicle, d.mission.steering.linear_tangent_stage);
    shape_report r;
    r.figure = x[0];
    r.row_header = "payload [kg]  t_coast [s]  b1 [deg]  b2 [deg]  b3 [deg]  pitch0 [deg]  c [1/s]";
    appendf(r.row, "%12.2f  %11.2f  %8.2f  %8.2f  %8.2f  %12.3f  %9.6f", x[0], coast, rad_to_deg(x[b]), rad_to_deg(x[b + 1]),
            rad_to_deg(x[b + 2]), x[lt], x[lt + 1]);
    r.figures = {{"payload [kg]", printed("%.2f", x[0])},
                 {"margin [kg]", "0 (the last stage burns to depletion)"},
                 {"linear tangent from " + stage + " (sub-phase " + std::to_string(part.second_from) + "): pitch0 [deg], c [1/s]",
                  printed("%.3f", x[lt]) + ", " + printed("%.6f", x[lt + 1])}};
    r.summary = {{"payload_kg", x[0]},
                 {"t_coast_s", coast},
                 {"steering",
                  {{"phases",
                    {{{"family", "polynomial_pitch"},
                      {"t_v_s", d.mission.steering.vertical_rise},
                      {"beta_deg", {rad_to_deg(x[b]), rad_to_deg(x[b + 1]), rad_to_deg(x[b + 2])}}},
                     {{"family", "linear_tangent"},
                      {"from_stage", stage},
                      {"first_sub_phase", part.second_from},
                      {"pitch0_deg", x[lt]},
                      {"tan_pitch_rate_per_s", x[lt + 1]}}}}}}};
    return r;
  };
  return solve_table_shape(d, p, x0, labels, report, out, stem, threads);
}

}  // namespace

outcome solve_phased(const deck::description& d, example::outputs* out, const std::string& stem, int threads) {
  return d.mission.coast.given ? solve_phased_with<0>(d, out, stem, threads) : solve_phased_with<mission::no_coast>(d, out, stem, threads);
}

}  // namespace lvtraj_command
