#pragma once
/// \file The transfer-orbit mission of the GTO demonstrator (vehicles/gto_demo.hpp), the benchmark's: all five
/// elements of a 250 x 35786 km, 6 deg orbit from Kourou, a fixed payload, maximum final mass, a pitch-and-yaw table.
#include <array>
#include <cstddef>
#include <span>

#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/core/units.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/mission/problem.hpp"
#include "lvtraj/vehicles/gto_demo.hpp"

namespace lvtraj::missions::gto_demo {

/// The transfer orbit: 250 x 35786 km, 6 deg (Ariane 5's standard GTO from Kourou).
inline constexpr double perigee_altitude = 250e3;   ///< [m]
inline constexpr double apogee_altitude = 35786e3;  ///< [m] geostationary altitude

/// Steering: a pitch-and-yaw table (control::angle_table) of N nodes after a vertical rise, at the times
/// steering_nodes<N>::times; tables of 5 and 9 nodes are defined.
template <std::size_t N>
struct steering_nodes;
/// 5 nodes (12 variables, the benchmark's): at the strap-ons' events, the core's burnout and the upper stage's
/// burnout.
template <>
struct steering_nodes<5> {
  static constexpr std::array<double, 5> times{20.0, 66.0, 131.0, 260.0, 760.0};  ///< [s]
};
/// 9 nodes (20 variables, for exact derivatives): the 5 above, where thrust, mass flow or drag area jump (an optimal
/// steering has its kinks there), and
///  - 45 s, between the pitch-over and the ground-lit burnout: the transonic and maximum-dynamic-pressure stretch,
///    flown as a gravity turn at small angle of attack;
///  - 195 s, the middle of the core's 129 s alone, where the vehicle leaves the sensible atmosphere and the
///    attitude becomes free to depart from the velocity;
///  - 427 and 593 s, the upper stage's 500 s burn in thirds: in vacuum the optimal pitch follows the linear-tangent
///    law (tan beta linear in time), a curve that one straight segment over 500 s approximates poorly.
template <>
struct steering_nodes<9> {
  static constexpr std::array<double, 9> times{20.0, 45.0, 66.0, 131.0, 195.0, 260.0, 427.0, 593.0, 760.0};  ///< [s]
};
inline constexpr std::size_t nodes = 5;  ///< the 5-node table, the default below
inline constexpr std::array<double, nodes> node_times = steering_nodes<nodes>::times;
inline constexpr double vertical_rise = 8.0;  ///< [s]

/// Builds the N-node table from its decision variables (pitch then yaw node values, degrees).
template <std::size_t N = nodes>
struct table_from_parameters {
  template <class P>  // double, or a dual number (mission/sensitivity.hpp)
  [[nodiscard]] control::angle_table<N, P> operator()(std::span<const P> x) const {
    return control::angle_table<N, P>::from_parameters(steering_nodes<N>::times, x, vertical_rise);
  }
};
template <std::size_t N = nodes>
using steering = mission::law_program<control::angle_table<N>, table_from_parameters<N>>;
/// x = [launch delay (s), N pitch nodes (deg), N yaw nodes (deg), upper stage's cut-off (s)]: 2 N + 2 variables
template <std::size_t N = nodes>
using controls = mission::controls<mission::launch_delay_variable, steering<N>,
                                   mission::final_burn_variable<vehicles::gto_demo::upper_index>>;
template <std::size_t N = nodes>
using problem_of = mission::trajectory_problem<dynamics::inertial_orbit_plane, vehicles::gto_demo::type, atmosphere::us76,
                                               controls<N>, mission::keplerian_orbit, mission::maximum_final_mass>;
using problem = problem_of<nodes>;

/// [deg] the benchmark's RAAN (true-equator frame, Greenwich at 0 at the nominal lift-off) and argument of perigee.
/// The crude start's orbit has RAAN 217.3 deg; 130 deg puts the perigee close to where a direct ascent injects
/// (no coast needed: the injection's true anomaly is ~7 deg).
inline constexpr double target_raan_deg = 200.0;
inline constexpr double target_arg_perigee_deg = 130.0;

/// The target: 250 x 35786 km, i = 6 deg, with the given RAAN (true-equator frame at the nominal lift-off, Greenwich
/// at 0) and argument of perigee [deg].
[[nodiscard]] inline mission::keplerian_orbit transfer_orbit(double raan_deg, double arg_perigee_deg) {
  return mission::keplerian_orbit::from_altitudes(perigee_altitude, apogee_altitude, 6.0 * units::deg,
                                                  raan_deg * units::deg, arg_perigee_deg * units::deg);
}

/// The mission problem to `target` with a 3 t payload, steered by the N-node table; pitch nodes in [-20, 90] deg, yaw
/// nodes in [-20, 20] deg, the launch delay within half a day, the upper stage cut off no earlier than 70 % of its
/// burn.
/// \param target the transfer orbit (e.g. transfer_orbit(target_raan_deg, target_arg_perigee_deg))
/// \param flight the flights' settings (default: rtol 1e-10)
/// \returns the problem, flown in the inertial orbit-plane formulation
template <std::size_t N = nodes>
[[nodiscard]] problem_of<N> make_problem(const mission::keplerian_orbit& target, const simulate::options& flight = {}) {
  const auto pitch_then_yaw = [](double pitch_deg, double yaw_deg) {
    std::array<double, 2 * N> x{};
    for (std::size_t k = 0; k < N; ++k) {
      x[k] = pitch_deg;
      x[N + k] = yaw_deg;
    }
    return x;
  };
  const steering<N> table{table_from_parameters<N>{}, pitch_then_yaw(-20, -20), pitch_then_yaw(90, 20),
                          pitch_then_yaw(10, 1)};  // deg: how far the nodes move from the crude start
  // (pitch by tens of degrees, yaw by a few). Measured from the crude start with 5 nodes: 35 iterations with these
  // sizes, 156 with 1 deg for every node (same optimum).
  return problem_of<N>(vehicles::gto_demo::make(), vehicles::gto_demo::environment(), controls<N>({}, table, {0.7}), target,
                       mission::maximum_final_mass{100.0}, flight);
}

/// The crude start: launch at the nominal epoch, pitch falling on a straight line from 90 deg at lift-off to
/// `final_pitch_deg` at the last node, no yaw, the upper stage burnt to depletion.
/// \param p the problem (for the upper stage's full burn time)
/// \param final_pitch_deg the straight line's pitch at the last node
/// \returns the decision vector (launch delay, pitch and yaw nodes, cut-off)
template <std::size_t N>
[[nodiscard]] typename problem_of<N>::variables crude_start(const problem_of<N>& p, double final_pitch_deg = 0.0) {
  constexpr int n = problem_of<N>::num_variables;
  constexpr auto& times = steering_nodes<N>::times;
  auto x = problem_of<N>::variables::Zero().eval();
  for (std::size_t k = 0; k < N; ++k) x[1 + static_cast<int>(k)] = 90.0 + (final_pitch_deg - 90.0) * times[k] / times.back();
  x[n - 1] = p.upper_bounds()[n - 1];
  return x;
}

}  // namespace lvtraj::missions::gto_demo
