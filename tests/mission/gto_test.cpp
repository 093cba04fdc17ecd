// The transfer-orbit mission (missions/gto_demo.hpp): a two-stage vehicle with ground-lit and air-lit strap-ons
// (vehicles/gto_demo.hpp) from Kourou to a 250 x 35786 km, 6 deg transfer orbit with all five elements given,
// maximum final mass with a fixed payload, optimised from a crude start (straight-line pitch, no yaw, upper stage
// burnt to depletion).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "central_differences.hpp"
#include "lvtraj/mission/solve.hpp"
#include "lvtraj/missions/gto_demo.hpp"
#include "lvtraj/vehicles/gto_demo.hpp"

namespace {

using namespace lvtraj;
namespace gto = missions::gto_demo;
namespace gto_vehicle = vehicles::gto_demo;
using units::deg;

TEST(GtoDemo, AllFiveElementsFromACrudeStart) {
  const auto target = gto::transfer_orbit(gto::target_raan_deg, gto::target_arg_perigee_deg);
  const auto p = gto::make_problem(target);
  const auto x0 = gto::crude_start(p);
  {
    // The crude start is far off: a lofted flight, at the site's latitude as inclination (no yaw).
    const auto plan = p.plan_at(x0);
    const auto f = p.fly(*plan);
    ASSERT_TRUE(f.ok());
    EXPECT_LT(p.injected_orbit(*plan, f).apogee_altitude, 10000e3);
  }
  const auto s = mission::solve(p, x0);
  ASSERT_TRUE(s.converged()) << s.summary.message();
  // The solver's constraint tolerance is 1e-5 of the 10 m/s scale (1e-4 m/s per residual); 1e-3 m/s leaves a
  // factor of ten for the scaled norm versus each component.
  for (const double r : s.residuals) EXPECT_LT(std::abs(r), 1e-3);
  const auto& e = s.injected;
  // 1e-3 m/s of angular momentum / eccentricity residual is ~ 1 m of perigee and ~ 30 m of apogee radius and
  // ~1e-7 rad of the angles: the required 1 km and 0.01 deg are far looser than what the residuals allow.
  EXPECT_NEAR(e.perigee_altitude, gto::perigee_altitude, 1e3);
  EXPECT_NEAR(e.apogee_altitude, gto::apogee_altitude, 1e3);
  EXPECT_NEAR(e.inclination / deg, 6.0, 0.01);
  EXPECT_NEAR(std::remainder(e.raan - target.raan, 2 * std::numbers::pi) / deg, 0.0, 0.01);
  EXPECT_NEAR(std::remainder(e.arg_perigee - target.arg_perigee, 2 * std::numbers::pi) / deg, 0.0, 0.01);
  {
    // The staging as designed: the air-lit pair ignites at 66 s and the upper stage is cut off (not depleted).
    const auto f = p.fly(*p.plan_at(s.x));
    int air_lit_ignitions = 0;
    for (const auto& ev : f.events())
      if (ev.kind == vehicle::event_kind::ignition && ev.element == 0 && ev.member == 2 &&
          std::abs(ev.t - gto_vehicle::air_lit_ignition) < 1e-9)  // a sum of sub-phase durations: roundoff
        ++air_lit_ignitions;
    EXPECT_EQ(air_lit_ignitions, 1);
    EXPECT_EQ(f.events()[f.events().size() - 2].kind, vehicle::event_kind::cutoff);
  }
  const double margin = mission::final_burn_variable<gto_vehicle::upper_index>::margin(p.vehicle_at(s.x));
  EXPECT_GE(margin, 0.0);
  std::printf("%s\ninjected %.3f x %.3f km, i %.4f deg, RAAN %.4f deg, argp %.4f deg, true anomaly %.3f deg; "
              "launch delay %.1f s, margin %.1f kg\n",
              s.summary.message().c_str(), e.perigee_altitude / 1e3, e.apogee_altitude / 1e3, e.inclination / deg,
              e.raan / deg, e.arg_perigee / deg, e.true_anomaly / deg, s.x[0], margin);
}

// A problem of 19 or more variables: the same mission steered by the 9-node table (20 variables). Its exact
// gradient and Jacobian against fourth-order central differences at rtol 1e-12, 1e-5 relative on every component
// (central_differences.hpp: what is left of 1e-5 is the differences' truncation and the flights' noise over h, as
// for the 5-node table in sensitivity_test.cpp). Measured: at most 1.2e-8 (d e.Q / d the first yaw node), apart
// from h_z by the launch delay, zero by symmetry and covered by the floor.
TEST(GtoDemo, NineNodeTableExactDerivativesMatchCentralDifferences) {
  derivative_checks::expect_transfer_orbit_matches_central_differences<9>();
}

// And both gradients lead the solver from the crude start to the same optimum within the required 0.01 kg.
TEST(GtoDemo, NineNodeTableExactAndFiniteDifferenceOptimaAgree) { derivative_checks::expect_transfer_orbit_optima_agree<9>(); }

}  // namespace
