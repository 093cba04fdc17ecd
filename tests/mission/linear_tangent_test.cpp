// Acceptance test of the optimal-control steering: in vacuum over a flat Earth in uniform gravity with a fixed thrust,
// the optimal steering is the linear tangent law (Bryson & Ho, Applied Optimal Control, 1975, sec. 2.7). A free
// piecewise-linear pitch table must find it by itself: every node within 0.1 deg of the best linear-tangent law,
// and both objectives equal within 1e-4 relative.
//
// Problem (Bryson & Ho 2.7, "maximum velocity transfer to a given altitude"): one stage burns to depletion (fixed
// burn time T); maximise the final horizontal speed with the final altitude gain and zero vertical speed imposed,
// downrange free. With the downrange free its costate is zero, so the horizontal-velocity costate is constant and
// tan(pitch) = lambda_vy(t) / lambda_vx is linear in t (whatever the mass history does to the thrust acceleration).
//
// Flat uniform gravity: a non-rotating sphere of radius R = 1e11 m with mu = g0 R^2. The test measures what is left
// of its curvature (downrange angle, centrifugal relief v^2 / (g R), gravity change 2 h / R) and shows it is orders
// below the tolerances. The flight starts from 100 m/s horizontal at altitude 0: a vehicle at rest would have no
// horizontal direction along its velocity to measure the pitch from (steering_context::e_theta), and the linear
// tangent law holds for any initial velocity.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <span>
#include <string_view>

#include "lvtraj/atmosphere/vacuum.hpp"
#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/control/linear_tangent.hpp"
#include "lvtraj/mission/problem.hpp"
#include "lvtraj/mission/solve.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace {

using namespace lvtraj;
using units::deg;

constexpr double g0 = earth::standard_gravity;
constexpr double planet_radius = 1e11;  // [m] curvature below 1e-5 of everything the test measures (see Flatness)
constexpr double initial_speed = 100.0;  // [m/s] horizontal, at lift-off
constexpr double altitude_gain = 40e3;   // [m]
constexpr double burn_time = 150.0;      // [s]

/// The big, non-rotating, uniform-gravity planet: g = mu / R^2 = g0 at the surface.
earth::spherical flat_planet() { return earth::spherical(g0 * planet_radius * planet_radius, planet_radius, 0.0); }

dynamics::environment<atmosphere::vacuum> flat_environment() {
  dynamics::environment<atmosphere::vacuum> env;
  env.planet = flat_planet();
  env.site = earth::site{0.0, 0.0, 0.0};  // latitude 0 on the big sphere
  return env;
}

/// One liquid stage: 9 t at lift-off, thrust 157 kN (1.78 g rising to 16 g at burnout), Isp 300 s, burn 150 s.
auto single_stage() {
  const vehicle::table_row row{8000.0, 800.0, 300.0, burn_time, 1.0};
  return vehicle::make_vehicle(200.0, vehicle::burn<vehicle::liquid_stage>{
                                          vehicle::make_stage<propulsion::liquid_engine>(row, "flat.stage")});
}
using vehicle_type = decltype(single_stage());

/// Where the flight starts: altitude 0 at latitude and longitude 0, moving east at initial_speed.
simulate::initial_condition start_state() {
  return {0.0, {{planet_radius, 0.0, 0.0}, {0.0, initial_speed, 0.0}, 0.0}, 0};
}

/// Target: the altitude gain reached with zero vertical speed (downrange and horizontal speed free).
struct level_at_altitude {
  static constexpr int num_residuals = 2;
  static constexpr bool differentiable = false;  ///< residuals in double only
  double altitude = 0.0;  ///< [m]
  void validate(const earth::spherical&) const { check::positive("target.altitude", altitude); }
  /// [radius error (m), radial speed (m/s)]
  [[nodiscard]] std::array<double, 2> residuals(const dynamics::cartesian_state& c, double theta_g,
                                                const earth::spherical& e) const {
    const auto o = mission::orbit_vectors::of(c, theta_g, e);
    return {o.r - (e.radius() + altitude), o.radial_speed};
  }
  [[nodiscard]] static std::array<double, 2> scales() noexcept { return {1000.0, 10.0}; }  // 1 km, 10 m/s
};

/// Objective: f = -(horizontal inertial speed at burnout), |r x v| / r.
struct maximum_horizontal_speed {
  static constexpr std::string_view name = "maximum horizontal speed";
  template <class Plan, class Flight>
  [[nodiscard]] double value(const Plan&, const Flight& flight) const {
    const auto& c = flight.final_inertial;
    return -c.position.cross(c.velocity).norm() / c.position.norm();
  }
  [[nodiscard]] static double scale() noexcept { return 10.0; }  // m/s
};

template <class Program>
using flat_problem =
    mission::trajectory_problem<dynamics::cartesian, vehicle_type, atmosphere::vacuum, mission::controls<Program>,
                                level_at_altitude, maximum_horizontal_speed, mission::from_state>;

template <class Program>
flat_problem<Program> make_problem(Program program) {
  return {single_stage(), flat_environment(), mission::controls<Program>(std::move(program)), {altitude_gain},
          {},             {},                 mission::from_state{start_state()}};
}

// --- the linear tangent family: pitch0 and the tan rate free, yaw held at 0 ------------------------------------
auto tangent_program() {
  return mission::make_law_program<control::linear_tangent>(
      [](std::span<const double> x) { return control::linear_tangent::from_parameters(x); },
      /*min*/ {0.0, -0.2, 0.0, 0.0}, /*max*/ {89.0, 0.2, 0.0, 0.0}, /*typical*/ {1.0, 1e-3, 1.0, 1.0});
}

// --- the pitch table: N nodes evenly over the burn, values free, yaw held at 0 -----------------------------------
constexpr std::size_t N = 20;  // the acceptance test's fewest nodes: the largest interpolation error
std::array<double, N> node_times() {
  std::array<double, N> t{};
  for (std::size_t k = 0; k < N; ++k) t[k] = burn_time * static_cast<double>(k) / (N - 1);
  return t;
}
auto table_program() {
  std::array<double, 2 * N> lo{}, hi{}, typical{};
  for (std::size_t k = 0; k < N; ++k) {
    lo[k] = -80.0;
    hi[k] = 89.0;
    typical[k] = typical[N + k] = 1.0;  // deg
  }
  const auto times = node_times();
  return mission::make_law_program<control::angle_table<N>>(
      [times](std::span<const double> x) { return control::angle_table<N>::from_parameters(times, x); }, lo, hi,
      typical);
}

using tangent_problem = flat_problem<decltype(tangent_program())>;
using table_problem = flat_problem<decltype(table_program())>;

const mission::solution<tangent_problem>& tangent_optimum() {
  static const auto s = [] {
    const auto p = make_problem(tangent_program());
    tangent_problem::variables x0;
    x0 << 60.0, 0.01, 0.0, 0.0;  // a generic guess: 60 deg, tan falling by 0.01 a second (too high: 112 km)
    return mission::solve(p, x0);
  }();
  return s;
}

const mission::solution<table_problem>& table_optimum() {
  static const auto s = [] {
    const auto p = make_problem(table_program());
    table_problem::variables x0 = table_problem::variables::Zero();
    for (std::size_t k = 0; k < N; ++k) x0[static_cast<int>(k)] = 60.0 - 60.0 * static_cast<double>(k) / (N - 1);
    return mission::solve(p, x0);  // a generic guess: a linear ramp from 60 to 0 deg
  }();
  return s;
}

/// [rad] the linear tangent law's pitch at t (its phase starts at lift-off).
double tangent_pitch(const control::linear_tangent& law, double t) {
  control::steering_context<double> c{};
  c.t = t;
  c.phase_start = 0.0;
  return law.angles(c, static_cast<const double*>(nullptr)).pitch;
}

TEST(LinearTangent, BothFamiliesConverge) {
  const auto& lt = tangent_optimum();
  const auto& tab = table_optimum();
  ASSERT_TRUE(lt.converged()) << lt.summary.message();
  ASSERT_TRUE(tab.converged()) << tab.summary.message();
  std::printf("linear tangent: pitch0 %.6f deg, tan rate %.6e /s, v_h %.4f m/s, %d iterations, %d flights\n",
              lt.x[0], lt.x[1], -lt.f, lt.summary.iterations, lt.summary.function_evaluations);
  std::printf("table (%zu nodes): v_h %.4f m/s, %d iterations, %d flights\n", N, -tab.f, tab.summary.iterations,
              tab.summary.function_evaluations);
  // Both meet the target to the solver's constraint tolerance (1e-5 scaled: 1 cm, 1e-4 m/s).
  for (const auto* r : {&lt.residuals, &tab.residuals}) {
    EXPECT_LT(std::abs((*r)[0]), 0.1);   // m: 10 x the constraint tolerance
    EXPECT_LT(std::abs((*r)[1]), 1e-3);  // m/s: likewise
  }
}

// What is left of the sphere's curvature on the optimal flight, as relative perturbations of flat uniform gravity:
// the local horizontal turns by the downrange angle x / R, the centrifugal relief is v^2 / (g R) and gravity falls by
// 2 h / R. Each perturbs the optimal pitch by about its own size in radians and the objective by about its own size
// relatively (for both laws alike, so their difference only at second order): at 1e-4 that is 0.006 deg and 1e-4,
// against the 0.1 deg and 1e-4 asserted. Measured: 2.8e-6, 3.8e-5 and 8.0e-7.
TEST(LinearTangent, FlatnessOfTheBigPlanet) {
  const auto& lt = tangent_optimum();
  ASSERT_TRUE(lt.converged());
  const auto p = make_problem(tangent_program());
  const auto plan = p.plan_at(lt.x);
  ASSERT_TRUE(plan.has_value());
  simulate::options sampled = p.flight_options();
  sampled.sample_interval = 1.0;  // s
  const auto flight = p.fly(*plan, sampled);
  ASSERT_TRUE(flight.ok());
  double max_speed = 0.0, max_altitude = 0.0;
  for (const auto& s : flight.samples) {
    max_speed = std::max(max_speed, s.inertial_speed);
    max_altitude = std::max(max_altitude, s.altitude);
  }
  const auto& end = flight.final_inertial.position;
  const double downrange_angle = std::atan2(end[1], end[0]);             // rad: turn of the local horizontal
  const double centrifugal = max_speed * max_speed / (g0 * planet_radius);  // v^2 / R relative to g
  const double gravity_change = 2 * max_altitude / planet_radius;         // 1 - (R / (R + h))^2
  std::printf("non-flatness: downrange angle %.2e rad, v^2/(g R) %.2e, 2 h / R %.2e\n", downrange_angle, centrifugal,
              gravity_change);
  EXPECT_LT(downrange_angle, 1e-4);  // see above: 1e-4 keeps the pitch within 0.006 deg of the flat optimum
  EXPECT_LT(centrifugal, 1e-4);
  EXPECT_LT(gravity_change, 1e-4);
}

// The same problem solved on a truly flat Earth, independently of lvtraj: x-y plane, constant g0, the thrust and
// mass flow of single_stage(), RK4 with 3000 steps of 0.05 s (6000 steps change no printed digit) and Newton on
// (pitch0, c) for y(T) = 40 km, v_y(T) = 0. lvtraj's linear-tangent optimum on the big sphere must be that law.
TEST(LinearTangent, MatchesTheFlatEarthSolution) {
  const auto& lt = tangent_optimum();
  ASSERT_TRUE(lt.converged());
  constexpr double flat_pitch0_deg = 50.356574, flat_tan_rate = 9.15532835e-3, flat_speed = 6070.56777;
  // 1e-4 rad / relative: the non-flatness bound of FlatnessOfTheBigPlanet (measured: 7e-6 deg, 2e-6, 4e-8).
  EXPECT_NEAR(lt.x[0], flat_pitch0_deg, 1e-4 / deg);
  EXPECT_NEAR(lt.x[1], flat_tan_rate, 1e-4 * flat_tan_rate);
  EXPECT_NEAR(-lt.f, flat_speed, 1e-4 * flat_speed);
}

/// [rad] where a piecewise-linear optimum puts its node at t, relative to the smooth optimum `law`, with nodes h
/// apart: -h^2 beta''(t) / 12. A chord between nodes deviates from a curve of second derivative beta'' by
/// (h^2 / 12) beta'' on average over the interval; the optimum shifts its nodes to cancel that mean. Here
/// beta = atan(s), s = tan(beta_0) - c t, so beta'' = -2 c^2 s / (1 + s^2)^2.
double interpolation_offset(const control::linear_tangent& law, double t, double h) {
  const double s = std::tan(law.pitch0) - law.tan_rate * t;
  const double curvature = -2 * law.tan_rate * law.tan_rate * s / ((1 + s * s) * (1 + s * s));
  return -h * h * curvature / 12;
}

// Tolerance: the table cannot follow the curved law exactly; its nodes sit off it by interpolation_offset, at most
// 0.016 deg here with 20 nodes (printed). The rest is the optimiser's tolerance, which lets the nodes wander along
// directions in which the objective is flat (measured: within 0.015 deg of the offset). 0.1 deg (the bound) is 3.6 x
// the largest measured difference and far below what a wrong law shows: the guess, a linear ramp, is 10 deg off.
// The offset grows like (sweep of tan(beta) / (N - 1))^2: the same test to 100 km (pitch 72 -> -35 deg) puts it,
// and the measured nodes, at 0.125 deg with 20 nodes (predicted 0.054 deg with 30), so the bound needs a moderate sweep.
TEST(LinearTangent, TableNodesLieOnTheLinearTangentLaw) {
  const auto& lt = tangent_optimum();
  const auto& tab = table_optimum();
  ASSERT_TRUE(lt.converged() && tab.converged());
  const auto law = control::linear_tangent::from_parameters(std::span<const double>(lt.x.data(), 4));
  const auto times = node_times();
  double worst = 0.0;
  for (std::size_t k = 0; k < N; ++k) {
    const double table_deg = tab.x[static_cast<int>(k)];
    const double tangent_deg = tangent_pitch(law, times[k]) / deg;
    const double offset_deg = interpolation_offset(law, times[k], times[1] - times[0]) / deg;
    worst = std::max(worst, std::abs(table_deg - tangent_deg));
    std::printf("node %2zu  t %6.2f s  table %8.4f deg  linear tangent %8.4f deg  diff %+7.4f deg  offset %+7.4f deg\n",
                k, times[k], table_deg, tangent_deg, table_deg - tangent_deg, offset_deg);
    EXPECT_LT(std::abs(table_deg - tangent_deg), 0.1);  // deg: the acceptance bound (see above)
  }
  std::printf("largest node difference %.4f deg\n", worst);
}

TEST(LinearTangent, ObjectivesAgree) {
  const auto& lt = tangent_optimum();
  const auto& tab = table_optimum();
  ASSERT_TRUE(lt.converged() && tab.converged());
  const double relative = std::abs(tab.f - lt.f) / std::abs(lt.f);
  std::printf("objectives: linear tangent %.5f m/s, table %.5f m/s, relative difference %.3e\n", -lt.f, -tab.f,
              relative);
  // The acceptance bound. Near the optimum the objective is flat in the steering: the table's node
  // offsets (< 3e-4 rad) cost it a second-order amount, ~1e-7 at most; measured 5e-9.
  EXPECT_LT(relative, 1e-4);
}

}  // namespace
