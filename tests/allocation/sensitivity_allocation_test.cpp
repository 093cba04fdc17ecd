// The exact derivatives of a flight (the nominal flight with its step log, then the dual-number replay)
// allocate nothing once the per-thread step log is reserved (its first call).
#include <gtest/gtest.h>

#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/mission/sensitivity.hpp>
#include <lvtraj/vehicles/vls1.hpp>

#include "counter.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;

TEST(Allocation, FlightDerivativesAllocateNothing) {
  using problem =
      mission::max_payload_problem<dynamics::inertial_orbit_plane, vls1::type, atmosphere::us76, vls1::coast_index>;
  const problem p(vls1::make(), vls1::environment(), {500e3}, vls1::vertical_rise);
  problem::variables x;
  x << vls1::paper_payload, vls1::paper_coast, 72.57 * units::deg, 31.47 * units::deg, -0.08 * units::deg;
  bool ok = false;
  const auto differentiate = [&] { ok = mission::differentiate(p, x).ok; };
  (void)lvtraj_test::allocations_in(differentiate);  // reserves the step log
  const long long n = lvtraj_test::allocations_in(differentiate);
  EXPECT_TRUE(ok);
  EXPECT_EQ(n, 0) << "mission::differentiate allocated " << n << " times";
}

}  // namespace
