// A deck's vehicle (vehicle::sequence, its stages in fixed-size arrays) in a deck's environment (the
// run-time atmosphere::selectable) flies without a heap allocation, as the type lists do.
#include <gtest/gtest.h>

#include <lvtraj/atmosphere/selectable.hpp>
#include <lvtraj/dynamics/inertial_orbit_plane.hpp>
#include <lvtraj/simulate/fly.hpp>
#include <lvtraj/vehicles/sequences.hpp>

#include "counter.hpp"

namespace {

using namespace lvtraj;

TEST(Allocation, ASequenceVehicleInARunTimeAtmosphereFliesWithoutAllocating) {
  const auto vehicle = vehicles::sequences::vls1();
  const auto e = vehicles::vls1::environment();
  const dynamics::environment<atmosphere::selectable> env{e.planet, e.atmosphere, e.site};
  const auto pitch = vehicles::vls1::paper_pitch();
  std::size_t steps = 0;
  const auto fly = [&] {
    const auto res = simulate::fly<dynamics::inertial_orbit_plane>(vehicle, env, pitch);
    ASSERT_TRUE(res.ok());
    steps = res.steps;
  };
  (void)lvtraj_test::allocations_in(fly);  // whatever the first call in the process needs
  const long long n = lvtraj_test::allocations_in(fly);
  EXPECT_GT(steps, 100u);
  EXPECT_EQ(n, 0) << "a sequence vehicle's flight allocated " << n << " times";
}

}  // namespace
