#include <gtest/gtest.h>

#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;

template <class F>
auto fly_vls1(double min_horizontal_speed = 5.0) {
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-10;
  o.planet_fixed_min_horizontal_speed = min_horizontal_speed;
  return simulate::fly<F>(vls1::make(), vls1::environment(), vls1::paper_pitch(), o);
}

// VLS-1 (Table 5) under one physical steering law (pitch above the local horizontal in the orbit plane), flown in
// all three formulations. The required bounds: 1 m and 1 mm/s at every event, at rtol 1e-10.
TEST(FormulationEquivalence, Vls1EventsAgreeInInertialSpace) {
  const auto ref = fly_vls1<dynamics::cartesian>();
  const auto first = fly_vls1<dynamics::inertial_orbit_plane>();
  const auto second = fly_vls1<dynamics::planet_fixed>();
  ASSERT_TRUE(ref.ok() && first.ok() && second.ok());
  ASSERT_EQ(ref.events().size(), first.events().size());
  ASSERT_EQ(ref.events().size(), second.events().size());
  for (std::size_t k = 0; k < ref.events().size(); ++k) {
    const auto& c = ref.events()[k].inertial;
    for (const auto* other : {&first.events()[k].inertial, &second.events()[k].inertial}) {
      EXPECT_LT((other->position - c.position).norm(), 1.0) << "event " << k;
      EXPECT_LT((other->velocity - c.velocity).norm(), 1e-3) << "event " << k;
      EXPECT_NEAR(other->mass, c.mass, 1e-6) << "event " << k;
    }
  }
}

// The planet-fixed formulation starts in the Cartesian chart (V = 0 and gamma = 90 deg are singular) and switches
// once the horizontal relative speed exceeds a threshold. The switch is exact, so the threshold must not matter.
TEST(FormulationEquivalence, PlanetFixedStartUpThresholdDoesNotMatter) {
  const auto base = fly_vls1<dynamics::planet_fixed>(5.0);
  for (const double threshold : {1.0, 20.0, 100.0}) {
    const auto other = fly_vls1<dynamics::planet_fixed>(threshold);
    ASSERT_TRUE(other.ok());
    // Same 1 m / 1 mm/s bound as between formulations: only integration error differs.
    EXPECT_LT((other.final_inertial.position - base.final_inertial.position).norm(), 1.0) << threshold;
    EXPECT_LT((other.final_inertial.velocity - base.final_inertial.velocity).norm(), 1e-3) << threshold;
  }
}

}  // namespace
