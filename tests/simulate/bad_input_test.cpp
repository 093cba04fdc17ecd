#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/vls1.hpp"

#include "expect_rejected.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;

void fly(const vls1::type& v, const simulate::options& o = {}) {
  (void)simulate::fly<dynamics::inertial_orbit_plane>(v, vls1::environment(), vls1::paper_pitch(), o);
}

TEST(BadInput, NonPositiveMasses) {
  auto v = vls1::make();
  v.element<0>().stage.structure_.dry_mass = -5.0;
  expect_rejected([&] { fly(v); }, "element[0].dry_mass");
  v = vls1::make();
  v.element<4>().stage.propellant.mass = 0.0;
  expect_rejected([&] { fly(v); }, "element[4].propellant_mass");
  v = vls1::make();
  v.payload_mass = -1.0;
  expect_rejected([&] { fly(v); }, "vehicle.payload_mass");
  expect_rejected([] { (void)vehicle::make_stage<propulsion::solid_motor>({-1.0, 100, 250, 10, 0}); }, "propellant_mass");
}

TEST(BadInput, NonPositiveBurnTime) {
  expect_rejected([] { (void)vehicle::make_stage<propulsion::solid_motor>({1000, 100, 250, 0.0, 0}); }, "burn_time");
  expect_rejected([] { (void)vehicle::make_stage<propulsion::solid_motor>({1000, 100, 250, -3.0, 0}); }, "burn_time");
  auto v = vls1::make();
  v.element<2>().stage.engine.mass_flow = 0.0;  // a zero mass flow is an infinite burn time
  expect_rejected([&] { fly(v); }, "element[2].mass_flow");
}

TEST(BadInput, NonPositiveIsp) {
  expect_rejected([] { (void)vehicle::make_stage<propulsion::solid_motor>({1000, 100, 0.0, 10, 0}); }, "isp_vacuum");
  auto v = vls1::make();
  v.element<1>().stage.engine.isp_vacuum = -279.1;
  expect_rejected([&] { fly(v); }, "element[1].isp_vacuum");
}

TEST(BadInput, NanOrInfiniteInput) {
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto v = vls1::make();
  v.element<0>().stage.structure_.dry_mass = nan;
  expect_rejected([&] { fly(v); }, "element[0].dry_mass");
  v = vls1::make();
  v.element<3>().duration = inf;
  expect_rejected([&] { fly(v); }, "element[3].duration");
  expect_rejected([&] { (void)vehicle::make_stage<propulsion::solid_motor>({1000, 100, nan, 10, 0}); }, "isp_vacuum");
  auto env = vls1::environment();
  env.site.latitude = nan;
  expect_rejected([&] { (void)simulate::fly<dynamics::inertial_orbit_plane>(vls1::make(), env, vls1::paper_pitch()); },
                  "site.latitude");
}

TEST(BadInput, SeaLevelIspAboveVacuumIsp) {
  expect_rejected([] { (void)vehicle::make_stage<propulsion::liquid_engine>({1000, 100, 300, 10, 0, 310}); }, "isp_sea_level");
  expect_rejected([] { (void)propulsion::engine<propulsion::liquid_engine>::from_isp(300, 10, 340); }, "isp_sea_level");
}

TEST(BadInput, NonPositiveTolerance) {
  simulate::options o;
  o.relative_tolerance = 0.0;
  expect_rejected([&] { fly(vls1::make(), o); }, "options.relative_tolerance");
  o = {};
  o.absolute_tolerance = -1e-9;
  expect_rejected([&] { fly(vls1::make(), o); }, "options.absolute_tolerance");
}

TEST(BadInput, MeaninglessSteering) {
  auto pitch = vls1::paper_pitch();
  pitch.t_bf = pitch.t_b1 - 1.0;
  expect_rejected([&] { (void)simulate::fly<dynamics::inertial_orbit_plane>(vls1::make(), vls1::environment(), pitch); },
                  "polynomial_pitch.t_bf");
}

}  // namespace
