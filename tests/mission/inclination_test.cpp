// Launch geometry on VLS-1 (reading b, Alcantara, latitude -2.37 deg) to 500 km circular orbits: any
// inclination from the site latitude to retrograde by yaw steering, the launch azimuth of
// an in-plane steering family against the rotating-Earth launch-azimuth formula, the gain of full yaw steering over
// it, a flight's own orbit recovered as a full-element target, and an inclination below the site latitude.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/control/inertial_plane_table.hpp"
#include "lvtraj/earth/sidereal.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;
using first = dynamics::inertial_orbit_plane;
constexpr double altitude = 500e3;  // [m] the targets' circular altitude

// ---------------------------------------------------------------------------------------------------------------
// Launch-azimuth geometry (Vallado, Fundamentals of Astrodynamics and Applications, 4th ed., Sec. 6.4.1; the same
// spherical and velocity triangles in orbiterwiki.org, "Launch Azimuth"): the inertial azimuth of a plane of
// inclination i through latitude phi, sin(Az_i) = cos(i) / cos(phi); the azimuth relative to the rotating Earth,
// tan(Az_rot) = (v sin(Az_i) - v_eq cos(phi)) / (v cos(Az_i)), with v the injection speed and v_eq = omega_E R_e
// the equator's speed. The northbound branch.
double inertial_azimuth(double inclination, double latitude) { return std::asin(std::cos(inclination) / std::cos(latitude)); }
double rotating_earth_azimuth(double inclination, double latitude, double v_orbit, double v_eq) {
  const double az = inertial_azimuth(inclination, latitude);
  return std::atan2(v_orbit * std::sin(az) - v_eq * std::cos(latitude), v_orbit * std::cos(az));
}

// ---------------------------------------------------------------------------------------------------------------
// The problems: payload, the coast before the 4th stage, and a steering part (4 nodes, at the times below).
constexpr std::size_t N = 4;
constexpr std::array<double, N> node_times{10.0, 60.0, 190.0, 600.0};  // [s] the MISSION.md example's nodes

auto yaw_program() {
  return mission::make_law_program<control::angle_table<N>>(
      [](std::span<const double> x) { return control::angle_table<N>::from_parameters(node_times, x, vls1::vertical_rise); },
      {-10, -10, -30, -30, -89, -89, -89, -89}, {90, 90, 90, 90, 89, 89, 89, 89}, {1, 1, 1, 1, 1, 1, 1, 1});
}
template <bool Yaw>
auto plane_program() {
  using law = control::inertial_plane_table<N, Yaw>;  // yaw out of the fixed plane; without Yaw: in-plane
  std::array<double, law::parameter_count> min{}, max{}, typical{};
  for (std::size_t k = 0; k < N; ++k) min[k] = k < 2 ? -10 : -30, max[k] = 90;  // pitch nodes [deg]
  for (std::size_t k = N; k < N + law::yaw_count; ++k) min[k] = -89, max[k] = 89;  // yaw nodes [deg]
  min.back() = -180, max.back() = 180;                                          // azimuth [deg]
  typical.fill(1.0);
  return mission::make_law_program<law>(
      [](std::span<const double> x) { return law::from_parameters(node_times, x, vls1::vertical_rise, earth::alcantara()); },
      min, max, typical);
}
using yaw_controls = mission::controls<mission::payload_variable, mission::coast_variable<vls1::coast_index>, decltype(yaw_program())>;
template <bool Yaw>
using plane_controls = mission::controls<mission::payload_variable, mission::coast_variable<vls1::coast_index>, decltype(plane_program<Yaw>())>;
using element_controls = mission::controls<mission::payload_variable, mission::coast_variable<vls1::coast_index>,
                                           mission::launch_delay_variable, decltype(yaw_program())>;
using inclined_circular = mission::inclined<mission::circular_orbit>;
using yaw_problem = mission::trajectory_problem<first, vls1::type, atmosphere::us76, yaw_controls, inclined_circular, mission::maximum_payload>;
template <bool Yaw>
using plane_problem = mission::trajectory_problem<first, vls1::type, atmosphere::us76, plane_controls<Yaw>, inclined_circular, mission::maximum_payload>;
using element_problem = mission::trajectory_problem<first, vls1::type, atmosphere::us76, element_controls, mission::keplerian_orbit,
                                                    mission::maximum_payload>;

yaw_problem with_yaw(double inclination) {
  return {vls1::make(), vls1::environment(), yaw_controls({}, {}, yaw_program()), {{altitude}, inclination}};
}
template <bool Yaw>
plane_problem<Yaw> about_plane(double inclination) {
  return {vls1::make(), vls1::environment(), plane_controls<Yaw>({}, {}, plane_program<Yaw>()), {{altitude}, inclination}};
}

const double latitude = earth::alcantara().latitude;
const earth::spherical planet{};
const double v_orbit = planet.circular_speed(planet.radius() + altitude);  // [m/s] the injection speed
const double v_eq = planet.rotation_rate() * planet.radius();              // [m/s] the equator's speed

template <class S>
double seconds_since(S start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

// The optimum with yaw at each inclination, by continuation from 10 deg (the MISSION.md example's start): each
// solve starts from the previous one's x with its yaw nodes scaled by the ratio of the plane turns needed.
struct yaw_optimum {
  double inclination;
  mission::solution<yaw_problem> s;
  double wall_s;
};
const std::vector<yaw_optimum>& yaw_optima() {
  static const std::vector<yaw_optimum> all = [] {
    std::vector<yaw_optimum> out;
    yaw_problem::variables x;
    x << 250, 330, 80, 50, 20, 0, 5, 5, 5, 5;
    double previous = 10.0 * deg;
    for (const double i_deg : {10.0, 5.0, 30.0, 60.0, 80.0, 98.0}) {
      const double i = i_deg * deg;
      for (int k = 6; k < 10; ++k) x[k] *= (i - std::abs(latitude)) / (previous - std::abs(latitude));
      const auto t0 = std::chrono::steady_clock::now();
      const auto s = mission::solve(with_yaw(i), x);
      out.push_back({i, s, seconds_since(t0)});
      std::printf("yaw  i = %5.1f deg: %s\n   x =", i_deg, s.summary.message().c_str());
      for (int k = 0; k < 10; ++k) std::printf(" %.3f", s.x[k]);
      std::printf("\n   injected i = %.6f deg, wall %.2f s\n", s.injected.inclination / deg, out.back().wall_s);
      if (s.at_optimum()) {
        x = s.x;
        previous = i;
      }
    }
    return out;
  }();
  return all;
}

TEST(Inclination, YawSteeringReachesEveryInclinationFromTheSiteLatitudeToRetrograde) {
  for (const auto& o : yaw_optima()) {
    SCOPED_TRACE(o.inclination / deg);
    // converged, or stalled at the flights' noise floor (30 deg: ||P g|| 1.4e-4 against 1e-4) on the target
    ASSERT_TRUE(o.s.at_optimum()) << o.s.summary.message();
    EXPECT_NEAR(o.s.injected.inclination / deg, o.inclination / deg, 0.01);  // the required 0.01 deg
    // The orbit itself: 1 m and 1e-6 are the constraint tolerance's 1 cm of radius and 1e-4 m/s well inside.
    EXPECT_NEAR(o.s.injected.semi_major_axis, planet.radius() + altitude, 1.0);
    EXPECT_LT(o.s.injected.eccentricity, 1e-6);
  }
  // The further the plane from due east, the less the Earth's rotation helps: from 5 deg on (entries 1 to 5), the
  // payload falls with the inclination (by 14 to 36 kg between the targets, far beyond the solver's ~0.01 kg noise).
  for (std::size_t k = 2; k < yaw_optima().size(); ++k)
    EXPECT_LT(yaw_optima()[k].s.x[0], yaw_optima()[k - 1].s.x[0]) << yaw_optima()[k].inclination / deg;
}

const yaw_optimum& yaw_optimum_at(double i_deg) {
  for (const auto& o : yaw_optima())
    if (std::abs(o.inclination / deg - i_deg) < 1e-9) return o;
  throw std::logic_error("no yaw optimum at this inclination");
}

// The in-plane family's azimuth is the heading of the plane the thrust adds its velocity in: the formula's velocity
// triangle (v_orbit at Az_i = the pad's v_eq cos(phi) east + the gain at Az_rot). What the triangle leaves out (the
// ~3000 km downrange's curvature, gravity and drag turning the path, the plane the Earth's velocity drags the orbit
// out of) moves the optimum by 0.15 to 0.25 deg. Yaw about the same fixed plane can only add payload (its yaw 0 is
// the in-plane optimum). angle_table's yaw, out of the instantaneous orbit plane and linear between 4 nodes, is a
// family that does not contain the in-plane one: its optima are printed too (0.2 to 6.6 kg lower).
TEST(Inclination, InPlaneLaunchAzimuthFollowsTheRotatingEarthFormulaAndYawGainsPayload) {
  for (const double i_deg : {30.0, 60.0, 98.0}) {
    SCOPED_TRACE(i_deg);
    const auto& table = yaw_optimum_at(i_deg);
    ASSERT_TRUE(table.s.at_optimum()) << table.s.summary.message();
    const double az_formula = rotating_earth_azimuth(i_deg * deg, latitude, v_orbit, v_eq);
    plane_problem<false>::variables x;
    x << table.s.x[0], table.s.x[1], table.s.x[2], table.s.x[3], table.s.x[4], table.s.x[5], az_formula / deg;
    auto t0 = std::chrono::steady_clock::now();
    const auto planar = mission::solve(about_plane<false>(i_deg * deg), x);
    const double wall_planar = seconds_since(t0);
    ASSERT_TRUE(planar.converged()) << planar.summary.message();
    // The same family with yaw nodes out of the plane, from the in-plane optimum (yaw 0: a feasible start).
    plane_problem<true>::variables y;
    y << planar.x.head<6>(), 0, 0, 0, 0, planar.x[6];
    t0 = std::chrono::steady_clock::now();
    const auto yawed = mission::solve(about_plane<true>(i_deg * deg), y);
    const double wall_yawed = seconds_since(t0);
    std::printf("i = %5.1f deg: in-plane %.3f kg (%d it, %.2f s), azimuth %.3f deg vs formula %.3f (inertial %.3f);\n"
                "   with yaw %.3f kg (%d it, %.2f s): gain %.3f kg, azimuth %.3f, yaw nodes %.3f %.3f %.3f %.3f deg;\n"
                "   angle_table yaw: %.3f kg\n",
                i_deg, planar.x[0], planar.summary.iterations, wall_planar, planar.x[6], az_formula / deg,
                inertial_azimuth(i_deg * deg, latitude) / deg, yawed.x[0], yawed.summary.iterations, wall_yawed,
                yawed.x[0] - planar.x[0], yawed.x[10], yawed.x[6], yawed.x[7], yawed.x[8], yawed.x[9], table.s.x[0]);
    EXPECT_NEAR(planar.injected.inclination / deg, i_deg, 0.01);
    EXPECT_NEAR(planar.x[6], az_formula / deg, 0.5);  // the required 0.5 deg
    ASSERT_TRUE(yawed.converged()) << yawed.summary.message();
    EXPECT_NEAR(yawed.injected.inclination / deg, i_deg, 0.01);
    EXPECT_GE(yawed.x[0], planar.x[0] - 0.01);  // 0.01 kg: the solver's noise on the payload
  }
}

// No plane through the pad has an inclination below the site's latitude (2.38 deg): yaw steering flies the dog-leg
// (the plane turned on the way towards the equator), at a cost in payload.
TEST(Inclination, BelowTheSiteLatitudeYawFliesADogLeg) {
  double payload = yaw_optimum_at(5.0).s.x[0];
  auto x = yaw_optimum_at(5.0).s.x;
  for (const double i_deg : {2.0, 1.5, 1.0}) {
    SCOPED_TRACE(i_deg);
    const auto p = with_yaw(i_deg * deg);
    // The inclination residual cos(i_flown) - cos(i) has a slope sin(i): its default scale 1e-3 (0.06 deg at 90 deg)
    // is 3.3 deg of inclination at 1 deg, and the solve stalls (feasible, ||Pg|| 3e-4 to 6e-3 > 1e-4). Scaled by
    // sin(i) it means 0.06 deg at every inclination.
    auto o = mission::default_options(p);
    o.c_scale[3] = 1e-3 * std::sin(i_deg * deg);
    const auto t0 = std::chrono::steady_clock::now();
    const auto s = mission::solve(p, x, o);
    std::printf("dog-leg i = %.1f deg: %.3f kg, %d iterations, %d flights, %.2f s; yaw nodes %.3f %.3f %.3f %.3f deg\n",
                i_deg, s.x[0], s.summary.iterations, s.summary.function_evaluations, seconds_since(t0), s.x[6], s.x[7],
                s.x[8], s.x[9]);
    ASSERT_TRUE(s.converged()) << s.summary.message();
    EXPECT_NEAR(s.injected.inclination / deg, i_deg, 0.01);  // the required 0.01 deg
    EXPECT_LT(s.x[0], payload);  // each step lower costs 0.3 to 4.5 kg, far beyond the solver's ~0.01 kg noise
    payload = s.x[0];
    x = s.x;
  }
}

TEST(FullElements, AFlightsOwnOrbitIsRecoveredFromAPerturbedStart) {
  const auto& own = yaw_optimum_at(60.0);
  ASSERT_TRUE(own.s.at_optimum()) << own.s.summary.message();
  auto env = vls1::environment();
  env.greenwich_sidereal_angle = earth::greenwich_sidereal_angle(earth::julian_date(2026, 12, 15, 20, 0, 0.0));
  const double delay = 600.0;  // [s] the same flight 10 min later: its RAAN turned by omega_E * delay
  const auto& o = own.s.injected;
  const mission::keplerian_orbit target{o.semi_major_axis, o.eccentricity, o.inclination,
                                        o.raan + env.greenwich_sidereal_angle + planet.rotation_rate() * delay, o.arg_perigee};
  const element_problem p(vls1::make(), env, element_controls({}, {}, {}, yaw_program()), target);
  element_problem::variables x;
  x << own.s.x[0] - 5, own.s.x[1] + 5, 0.0, own.s.x[2] - 1, own.s.x[3] + 1, own.s.x[4] + 1, own.s.x[5] + 1,
      own.s.x[6] * 1.05, own.s.x[7] * 1.05, own.s.x[8], own.s.x[9];
  const auto t0 = std::chrono::steady_clock::now();
  const auto s = mission::solve(p, x);
  const double wall = seconds_since(t0);
  std::printf("elements: %s\n   x =", s.summary.message().c_str());
  for (int k = 0; k < 11; ++k) std::printf(" %.4f", s.x[k]);
  std::printf("\n   residuals [m/s]:");
  for (double r : s.residuals) std::printf(" %.3g", r);
  std::printf("\n   da %.4g m, de %.3g, di %.3g deg, draan %.3g deg, wall %.2f s\n", s.injected.semi_major_axis - target.semi_major_axis,
              s.injected.eccentricity - target.eccentricity, (s.injected.inclination - target.inclination) / deg,
              std::remainder(s.injected.raan - target.raan, 2 * std::numbers::pi) / deg, wall);
  ASSERT_TRUE(s.converged()) << s.summary.message();
  // The required 1 mm/s on every residual (all five are speeds: h / r_p and e v_p). Their element equivalents:
  // 1 mm/s of |h| / r_p is 2 a 1e-3 / v = 1.8 m of semi-major axis, 1.3e-7 rad of the plane's direction and 1.3e-7
  // of eccentricity; 1 m of a is the other required bound.
  for (double r : s.residuals) EXPECT_LT(std::abs(r), 1e-3);
  EXPECT_LT(std::abs(s.injected.semi_major_axis - target.semi_major_axis), 1.0);
  EXPECT_LT(std::abs(s.injected.eccentricity - target.eccentricity), 1.3e-7);
  EXPECT_LT(std::abs(s.injected.inclination - target.inclination), 1.3e-7);
  EXPECT_LT(std::abs(std::remainder(s.injected.raan - target.raan, 2 * std::numbers::pi)), 1.3e-7 / std::sin(target.inclination));
  // The same optimum: the payload within the solver's noise (0.01 kg), and the launch delay within 1 s (the delay
  // and the yaw nodes both turn the node: 1 s is 0.004 deg of RAAN, traded along a nearly flat valley of payload).
  EXPECT_NEAR(s.x[0], own.s.x[0], 0.01);
  EXPECT_NEAR(s.x[2], delay, 1.0);
}

}  // namespace
