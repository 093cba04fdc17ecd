// The step control of a flight (simulate/step_control.hpp, simulate/fly.hpp): the PI
// controller's formula, US76's kink altitudes, and what landing steps on them does to a flight's accuracy and
// smoothness (docs/performance.md, "Step control").
#include <gtest/gtest.h>

#include <cmath>

#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
namespace odeint = simulate::odeint;
using state = Eigen::Matrix<double, 7, 1>;
using dopri5 = odeint::runge_kutta_dopri5<state, double, state, double, odeint::vector_space_algebra>;
using adjuster = simulate::step_adjuster<dopri5>;

TEST(StepControl, PiControllerFollowsItsFormula) {
  adjuster a(simulate::step_control::pi);
  static_assert(adjuster::k == 5);  // Dormand-Prince 5(4): the local error estimate is O(h^5)
  const double al = adjuster::alpha, be = adjuster::beta;
  // exp(log) against pow: a few ulps
  constexpr double ulps = 1e-14;
  // the first accepted step: err_prev starts at DOPRI5's 1e-4
  EXPECT_NEAR(a.increase_step(1.0, 0.5, 5), 0.9 * std::pow(0.5, -al) * std::pow(1e-4, be), ulps);
  EXPECT_NEAR(a.increase_step(2.0, 0.25, 5), 2.0 * 0.9 * std::pow(0.25, -al) * std::pow(0.5, be), ulps);
  EXPECT_NEAR(a.increase_step(1.0, 1e-12, 5), 0.9 * std::pow(1e-4, -al) * std::pow(0.25, be), ulps);  // err floor
  // a rejection shrinks by 0.9 err^(-1/5), at most 5x
  EXPECT_NEAR(a.decrease_step(1.0, 2.0, 4), 0.9 * std::pow(2.0, -0.2), ulps);
  EXPECT_DOUBLE_EQ(a.decrease_step(1.0, 1e9, 4), 0.2);
  // and the next accepted step does not grow, however small its error
  EXPECT_DOUBLE_EQ(a.increase_step(1.0, 1e-6, 5), 1.0);
  // then it may again
  EXPECT_GT(a.increase_step(1.0, 1e-6, 5), 1.0);
}

TEST(StepControl, OdeintModeIsOdeintsOwnAdjuster) {
  adjuster a(simulate::step_control::odeint);
  const odeint::default_step_adjuster<double, double> d;
  for (const double err : {1e-6, 0.3, 0.7, 0.99}) EXPECT_EQ(a.increase_step(1.5, err, 5), d.increase_step(1.5, err, 5));
  for (const double err : {1.01, 3.0, 1e6}) EXPECT_EQ(a.decrease_step(1.5, err, 4), d.decrease_step(1.5, err, 4));
}

/// d ln(rho) / dh of US76 from one-sided differences over [h, h + 2 m] (above) or [h - 2 m, h] (below).
double log_density_slope(double h, bool above) {
  const atmosphere::us76 a;
  const double d = 1.0, s = above ? 1.0 : -1.0;
  return s * (std::log(a.at(h + s * 2 * d).density) - std::log(a.at(h + s * d).density)) / d;
}

TEST(StepControl, Us76KinksAreWhereTheDensitySlopeJumps) {
  const auto kinks = atmosphere::us76{}.kinks();
  ASSERT_EQ(kinks.size(), 7u);
  double previous = 0.0;
  for (const double k : kinks) {
    // the lapse-rate changes move d ln(rho)/dh by 2.3 % (71 km) to 23 % (11 km); smooth stretches by < 1e-5 over 4 m
    const double below = log_density_slope(k, false), above = log_density_slope(k, true);
    EXPECT_GT(std::abs(above / below - 1.0), 0.01) << k;
    const double middle = 0.5 * (previous + k);
    EXPECT_LT(std::abs(log_density_slope(middle, true) / log_density_slope(middle, false) - 1.0), 1e-3) << middle;
    EXPECT_GT(k, previous);
    previous = k;
  }
  EXPECT_NEAR(kinks[0], 11019.1, 0.1);  // 11 km geopotential (US76 Eq. 18)
  EXPECT_EQ(kinks.back(), atmosphere::us76::top_of_layers);
}

template <class F>
simulate::flight_result<7, vls1::type::max_events> fly_vls1(double rtol, double payload = vls1::paper_payload) {
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = rtol;
  return simulate::fly<F>(vls1::make(vls1::reading::pressure_thrust, payload), vls1::environment(), vls1::paper_pitch(), o);
}

template <class F>
void expect_accurate_at_1e9() {
  const auto ref = fly_vls1<dynamics::cartesian>(1e-12);  // ~1e-6 m from the converged flight
  const auto res = fly_vls1<F>(1e-9);
  ASSERT_TRUE(ref.ok() && res.ok());
  // Measured 0.2-2.5 mm and 2-5e-6 m/s (4-10 cm and 4e-5 to 2e-4 m/s when the steps straddle the kinks under
  // odeint's control): 1 cm and 2e-5 m/s.
  EXPECT_LT((res.final_inertial.position - ref.final_inertial.position).norm(), 1e-2) << F::name;
  EXPECT_LT((res.final_inertial.velocity - ref.final_inertial.velocity).norm(), 2e-5) << F::name;
}
TEST(StepControl, Vls1AtRtol1e9IsWithin1cmOfTheConvergedFlight) {
  expect_accurate_at_1e9<dynamics::cartesian>();
  expect_accurate_at_1e9<dynamics::inertial_orbit_plane>();
  expect_accurate_at_1e9<dynamics::planet_fixed>();
}

template <class F>
void expect_smooth_in_the_payload() {
  // The injection radius over the payload at the tests' rtol 1e-10: its second difference over 0.01 kg bounds the
  // noise central differences see. Measured at most 1.7e-5 m; 1.5-1.7 cm with steps across the kinks (the step
  // sequence jumps there): 1e-4 m.
  constexpr double dm = 0.01;
  for (int k = -2; k <= 2; ++k) {
    const double m = vls1::paper_payload + 0.1 * k;
    const double r0 = fly_vls1<F>(1e-10, m - dm).final_inertial.position.norm();
    const double r1 = fly_vls1<F>(1e-10, m).final_inertial.position.norm();
    const double r2 = fly_vls1<F>(1e-10, m + dm).final_inertial.position.norm();
    EXPECT_LT(std::abs(r2 - 2 * r1 + r0), 1e-4) << F::name << ", payload " << m;
  }
}
TEST(StepControl, FlightsAreSmoothInThePayload) {
  expect_smooth_in_the_payload<dynamics::inertial_orbit_plane>();
  expect_smooth_in_the_payload<dynamics::planet_fixed>();
}

}  // namespace
