#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <boost/numeric/odeint.hpp>

#include "lvtraj/atmosphere/vacuum.hpp"
#include "lvtraj/control/costate_free.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/simulate/fly.hpp"

namespace {

using namespace lvtraj;
namespace ode = boost::numeric::odeint;

constexpr double mu = earth::wgs84::mu;

// The planar vacuum equations (Eqs. 32-34, Eq. 34 corrected) with the full costates (Eqs. 36-38, Eq. 38's left side
// corrected) and tan(beta) = lambda_u / lambda_v (Eq. 40): the reference the costate-free law must reproduce.
struct costate_system {
  double accel_numerator;  // F [N] (0 on a coast)
  double mdot;             // [kg/s]
  void operator()(const std::array<double, 7>& y, std::array<double, 7>& dy, double) const {
    const double r = y[0], u = y[1], v = y[2], m = y[3], lr = y[4], lu = y[5], lv = y[6];
    const double beta = std::atan2(lu, lv);  // lambda_v > 0 here: beta in (-90, 90) deg
    const double a = accel_numerator / m;
    dy[0] = u;                                                        // Eq. 32
    dy[1] = v * v / r - mu / (r * r) + a * std::sin(beta);            // Eq. 33
    dy[2] = -u * v / r + a * std::cos(beta);                          // Eq. 34 (corrected)
    dy[3] = -mdot;
    dy[4] = lu * (v * v / (r * r) - 2 * mu / (r * r * r)) - lv * u * v / (r * r);  // Eq. 38 (lambda_r)
    dy[5] = (v / r) * lv - lr;                                        // Eq. 36
    dy[6] = -2 * (v / r) * lu + (u / r) * lv;                         // Eq. 37
  }
};

TEST(CostateFreeLaw, MatchesTheFullCostateEquationsOnABurnCoastBurnArc) {
  // A restartable liquid upper stage in vacuum: 120 s burn, 400 s coast, 60 s burn (its dry mass stays on).
  const double isp = 315.0, mdot = 23.8;
  const auto stage = vehicle::make_stage<propulsion::liquid_engine>({mdot * 180.0, 500.0, isp, 180.0, 0.0});
  const auto veh = vehicle::make_vehicle(300.0, vehicle::restart<vehicle::liquid_stage>{stage, mdot * 120.0, 120.0, 400.0, 60.0});
  const dynamics::environment<atmosphere::vacuum> env{earth::spherical(), {}, {}};
  const double r0 = env.planet.radius() + 180e3, u0 = 600.0, v0 = 5200.0, inc = 0.3;
  const simulate::initial_condition ic{0.0, {{r0, 0, 0}, {0, v0 * std::cos(inc), v0 * std::sin(inc)}, 0.0}, 0};
  const auto law = control::costate_free::from_scaled(12.0 * units::deg, -1.3, r0, v0);
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-13;
  auto start = ic;
  start.state.velocity += u0 * Eigen::Vector3d(1, 0, 0);
  const auto res = simulate::fly<dynamics::inertial_orbit_plane>(veh, env, law, o, start);
  ASSERT_TRUE(res.ok());

  // Reference costates from (beta_0, beta_dot_0): scale lambda_u^2 + lambda_v^2 = 1 and solve for lambda_r.
  const double b0 = law.beta0, c = std::cos(b0), s = std::sin(b0);
  const double beta_dot0 = v0 / r0 + law.z0 * c * c / (r0 * r0);  // Eq. 42
  const double lr0 = ((v0 / r0) * (c * c + 2 * s * s) - (u0 / r0) * s * c - beta_dot0) / c;
  std::array<double, 7> y{r0, u0, v0, veh.liftoff_mass(), lr0, s, c};
  const std::array<double, 3> durations{120.0, 400.0, 60.0};
  const std::array<double, 3> thrust{mdot * earth::standard_gravity * isp, 0.0, mdot * earth::standard_gravity * isp};
  double t = 0.0;
  for (int k = 0; k < 3; ++k) {
    const costate_system sys{thrust[k], thrust[k] > 0 ? mdot : 0.0};
    ode::integrate_adaptive(ode::make_controlled<ode::runge_kutta_fehlberg78<std::array<double, 7>>>(1e-14, 1e-14), sys, y, t,
                            t + durations[k], 0.1);
    t += durations[k];
    const auto& ev = res.events()[k + 1];
    const double beta_law = ev.state[dynamics::inertial_orbit_plane::size];
    const double beta_ref = std::atan2(y[5], y[6]);
    // The required bound: 1e-6 deg. Both integrations run at ~1e-13, so agreement is limited by the law only.
    EXPECT_NEAR(beta_law / units::deg, beta_ref / units::deg, 1e-6) << "end of arc " << k;
    EXPECT_NEAR(ev.state[dynamics::inertial_orbit_plane::r], y[0], 1e-3) << "end of arc " << k;  // same trajectory
  }
}

TEST(CostateFreeLaw, ScaledParameterRoundTrips) {
  const auto law = control::costate_free::from_scaled(0.2, -1.7, 6.8e6, 7400.0);
  EXPECT_NEAR(law.zhat0(6.8e6, 7400.0), -1.7, 1e-14);
  // zhat_0 = -1 holds beta on the local horizontal at the start: beta_dot_0 = 0 (Eq. 42 with z_0 = -r v / cos^2).
  const auto level = control::costate_free::from_scaled(0.0, -1.0, 6.8e6, 7400.0);
  EXPECT_NEAR(7400.0 / 6.8e6 + level.z0 / (6.8e6 * 6.8e6), 0.0, 1e-18);
}

TEST(CostateFreeLaw, RejectsAVerticalStart) {
  EXPECT_THROW((void)control::costate_free::from_scaled(1.6, -1.0, 6.8e6, 7400.0), invalid_input);
}

}  // namespace
