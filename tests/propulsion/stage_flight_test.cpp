#include <gtest/gtest.h>

#include <cmath>

#include "l75_design.hpp"
#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/control/pitch_table.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/simulate/fly.hpp"

namespace {

using namespace lvtraj;

// A stage built from components is an ordinary vehicle::liquid_stage: in vacuum, far from any mass (the pattern of
// tests/dynamics/conservation_test.cpp), its burn gains g0 Isp ln(m0/m1) with the cycle's engine Isp.
TEST(LiquidStage, FromComponentsFliesTheRocketEquation) {
  const auto s = vehicle::design_liquid_stage(propulsion::thermochemistry(propulsion::cea::lox_ethanol), lvtraj_test::l75_stage());
  const double payload = 300.0;
  const auto veh = vehicle::make_vehicle(payload, vehicle::burn<vehicle::liquid_stage>{s.stage});
  const dynamics::environment<atmosphere::us76> env{earth::spherical(1e-6), atmosphere::us76{}, earth::site{}};
  // mu 1e-6 m^3/s^2 at r = 1e11 m: gravity ~1e-28 m/s^2; the local horizontal turns by ~(burn length / r), a
  // cosine loss ~1e-11 relative for the ~1000 km this burn covers
  const double r = 1e11, v0 = 10.0, inc = 0.5;
  const simulate::initial_condition ic{0.0, {{r, 0, 0}, {0, v0 * std::cos(inc), v0 * std::sin(inc)}, 0.0}};
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-12;
  const auto res = simulate::fly<dynamics::cartesian>(veh, env, control::pitch_table<1>{}, o, ic);
  ASSERT_TRUE(res.ok());
  const double m0 = s.stage.mass() + payload, m1 = s.dry_mass() + payload;
  const double expected = earth::standard_gravity * s.engine.vacuum_isp() * std::log(m0 / m1);
  const auto& burnout = res.events()[1].inertial;
  // 1e-9 relative, the required bound (integration ~1e-12, geometry ~1e-11)
  EXPECT_NEAR((burnout.velocity.norm() - v0) / expected, 1.0, 1e-9);
  EXPECT_NEAR(burnout.mass, m1, 1e-9);
}

}  // namespace
