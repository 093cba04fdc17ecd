// Reliability defect 2: the direct method from a launch site on the equator, in the 1st formulation (its orbit
// plane is singular there: the flight stays in the exact Cartesian start-up chart).
#include <gtest/gtest.h>

#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;

template <class F>
using problem = mission::max_payload_problem<F, vls1::type, atmosphere::us76, vls1::coast_index>;

template <class F>
auto maximise_from(double latitude_deg) {
  auto env = vls1::environment();
  env.site = earth::site::from_degrees(latitude_deg, env.site.longitude / deg);
  const problem<F> p(vls1::make(), env, {500e3}, vls1::vertical_rise, simulate::options{}, {});
  typename problem<F>::variables x0;
  x0 << 270.5, 347.71, 72.57 * deg, 31.47 * deg, -0.08 * deg;  // the paper's Table 3
  return mission::maximise_payload(p, x0);
}

TEST(EquatorialSite, DirectMethodConvergesInBothFormulationsToOnePayload) {
  for (const double lat_deg : {0.0, 1e-9}) {
    const auto first = maximise_from<dynamics::inertial_orbit_plane>(lat_deg);
    const auto second = maximise_from<dynamics::planet_fixed>(lat_deg);
    ASSERT_TRUE(first.converged()) << lat_deg << ": " << first.summary.message();
    ASSERT_TRUE(second.converged()) << lat_deg << ": " << second.summary.message();
    // The planet-fixed formulation's 271.64 kg (the required figure); the formulations agree to the direct tests' 0.1 %.
    EXPECT_NEAR(second.payload, 271.64, 0.01) << lat_deg;  // 0.01 kg: the optimum's stated precision
    EXPECT_NEAR(first.payload / second.payload, 1.0, 1e-3) << lat_deg;
    // The acceptance bounds on the injection residuals: 10 m, 0.01 m/s.
    EXPECT_LT(std::abs(first.residuals[0]), 10.0);
    EXPECT_LT(std::abs(first.residuals[1]), 0.01);
    EXPECT_LT(std::abs(first.residuals[2]), 0.01);
  }
}

}  // namespace
