#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/control/pitch_table.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/simulate/fly.hpp"

namespace {

using namespace lvtraj;

dynamics::environment<atmosphere::us76> vacuum_env(double mu = earth::wgs84::mu) {
  return {earth::spherical(mu), atmosphere::us76{}, earth::site{}};
}

double energy(const dynamics::cartesian_state& c, double mu) {
  return c.velocity.squaredNorm() / 2 - mu / c.position.norm();  // vis-viva specific energy
}

// Ten orbits of a 500 km circular orbit inclined 30 deg: a coast element with no drag area, so gravity alone acts.
template <class F>
void check_coast_conserves() {
  const auto env = vacuum_env();
  const double r = env.planet.radius() + 500e3, v = std::sqrt(env.planet.mu() / r), inc = 30 * units::deg;
  const double period = 2 * std::numbers::pi * std::sqrt(r * r * r / env.planet.mu());
  const auto veh = vehicle::make_vehicle(1000.0, vehicle::coast{10 * period, {}});
  const simulate::initial_condition ic{0.0, {{r, 0, 0}, {0, v * std::cos(inc), v * std::sin(inc)}, 0.0}};
  simulate::options o;
  // rtol 1e-13: dopri5's local errors add up over ~10^3 steps; at 1e-13 the drift stays ~1e-11 relative.
  o.relative_tolerance = o.absolute_tolerance = 1e-13;
  const auto res = simulate::fly<F>(veh, env, control::pitch_table<1>{}, o, ic);
  ASSERT_TRUE(res.ok()) << F::name;
  const auto& c0 = ic.state;
  const auto& c1 = res.final_inertial;
  const double h0 = c0.position.cross(c0.velocity).norm(), h1 = c1.position.cross(c1.velocity).norm();
  // The required bound: energy and angular momentum conserved to 1e-10 relative over 10 orbits.
  EXPECT_NEAR(energy(c1, env.planet.mu()) / energy(c0, env.planet.mu()), 1.0, 1e-10) << F::name;
  EXPECT_NEAR(h1 / h0, 1.0, 1e-10) << F::name;
  const auto el = dynamics::elements_of(c1, env.planet);
  EXPECT_LT(el.eccentricity, 1e-9) << F::name;  // stays circular: apsides within ~7 mm of each other
  EXPECT_NEAR(el.inclination, inc, 1e-10) << F::name;
}

TEST(VacuumCoast, CartesianConservesEnergyAndAngularMomentum) { check_coast_conserves<dynamics::cartesian>(); }
TEST(VacuumCoast, OrbitPlaneConservesEnergyAndAngularMomentum) { check_coast_conserves<dynamics::inertial_orbit_plane>(); }
TEST(VacuumCoast, PlanetFixedConservesEnergyAndAngularMomentum) { check_coast_conserves<dynamics::planet_fixed>(); }

// Tsiolkovsky: in vacuum with (almost) no gravity, a burn along the velocity gains g0 Isp ln(m0/m1).
template <class F>
void check_rocket_equation() {
  const auto env = vacuum_env(1e-6);  // mu of 1e-6 m^3/s^2 at 1e11 m: gravity ~1e-28 m/s^2
  const double isp = 320.0, prop = 2000.0, dry = 500.0, payload = 100.0, burn_time = 100.0;
  const auto st = vehicle::make_stage<propulsion::liquid_engine>({prop, dry, isp, burn_time, 0.0});
  const auto veh = vehicle::make_vehicle(payload, vehicle::burn<vehicle::liquid_stage>{st});
  // Far out, the local horizontal (the thrust axis at pitch 0) turns by only (230 km / r) during the burn, so the
  // cosine loss against a straight-line burn is ~ (2.3e5 / r)^2 / 2 ~ 3e-12 at r = 1e11 m.
  const double r = 1e11, v0 = 10.0, inc = 0.5;  // inclined: the orbit-plane formulation is singular at i = 0
  const simulate::initial_condition ic{0.0, {{r, 0, 0}, {0, v0 * std::cos(inc), v0 * std::sin(inc)}, 0.0}};
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-12;
  const auto res = simulate::fly<F>(veh, env, control::pitch_table<1>{}, o, ic);  // pitch 0: along e_theta
  ASSERT_TRUE(res.ok());
  const double m0 = prop + dry + payload, m1 = dry + payload;
  const double expected = earth::standard_gravity * isp * std::log(m0 / m1);
  const auto& burnout = res.events()[1].inertial;
  // 1e-9 relative, the required bound (integration error ~1e-12, geometry ~3e-12).
  EXPECT_NEAR((burnout.velocity.norm() - v0) / expected, 1.0, 1e-9) << F::name;
  EXPECT_NEAR(burnout.mass, m1, 1e-9);
}

TEST(RocketEquation, Cartesian) { check_rocket_equation<dynamics::cartesian>(); }
TEST(RocketEquation, OrbitPlane) { check_rocket_equation<dynamics::inertial_orbit_plane>(); }
TEST(RocketEquation, PlanetFixed) { check_rocket_equation<dynamics::planet_fixed>(); }

}  // namespace
