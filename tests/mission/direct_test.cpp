#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;

template <class F>
using problem = mission::max_payload_problem<F, vls1::type, atmosphere::us76, vls1::coast_index>;
using first = dynamics::inertial_orbit_plane;
using second = dynamics::planet_fixed;

template <class F>
problem<F> make_problem(vls1::reading r = vls1::reading::pressure_thrust, double rtol = 1e-10,
                        mission::direct_bounds b = {}, double altitude = 500e3) {
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = rtol;
  return problem<F>(vls1::make(r), vls1::environment(), {altitude}, vls1::vertical_rise, o, b);
}

template <class F>
typename problem<F>::variables start(double payload, double coast, double b1, double b2, double b3) {
  typename problem<F>::variables x;
  x << payload, coast, b1 * deg, b2 * deg, b3 * deg;
  return x;
}
template <class F>
typename problem<F>::variables paper_start() {
  return start<F>(270.5, 347.71, 72.57, 31.47, -0.08);
}

void expect_injected(const std::array<double, 3>& res) {
  // The acceptance bounds.
  EXPECT_LT(std::abs(res[0]), 10.0);
  EXPECT_LT(std::abs(res[1]), 0.01);
  EXPECT_LT(std::abs(res[2]), 0.01);
}

TEST(DirectMethod, BothFormulationsInjectAndAgree) {
  const auto r1 = mission::maximise_payload(make_problem<first>(), paper_start<first>());
  const auto r2 = mission::maximise_payload(make_problem<second>(), paper_start<second>());
  ASSERT_TRUE(r1.converged()) << r1.summary.message();
  ASSERT_TRUE(r2.converged()) << r2.summary.message();
  expect_injected(r1.residuals);
  expect_injected(r2.residuals);
  EXPECT_NEAR(r2.payload / r1.payload, 1.0, 1e-3);  // the required 0.1 %
  // Reading (b) is within 3 % of the paper's 270.5 kg.
  EXPECT_NEAR(r1.payload / vls1::paper_payload, 1.0, 0.03);
  // A higher orbit costs payload; a faster injection too (the multipliers' signs).
  EXPECT_LT(r1.sensitivity[0], 0.0);
  EXPECT_LT(r1.sensitivity[2], 0.0);
}

TEST(DirectMethod, SamePayloadFromThreeStartingPoints) {
  const auto p = make_problem<first>();
  const auto a = mission::maximise_payload(p, paper_start<first>());
  const auto b = mission::maximise_payload(p, start<first>(200, 300, 60, 25, 0));
  const auto c = mission::maximise_payload(p, start<first>(350, 400, 80, 35, -3));
  ASSERT_TRUE(a.converged() && b.converged() && c.converged());
  EXPECT_NEAR(b.payload, a.payload, 0.1);  // the required 0.1 kg
  EXPECT_NEAR(c.payload, a.payload, 0.1);
}

TEST(DirectMethod, PayloadIsConvergedInTheIntegrationTolerance) {
  const auto fine = mission::maximise_payload(make_problem<first>(vls1::reading::pressure_thrust, 1e-10), paper_start<first>());
  const auto coarse = mission::maximise_payload(make_problem<first>(vls1::reading::pressure_thrust, 1e-8), paper_start<first>());
  ASSERT_TRUE(fine.converged() && coarse.converged());
  EXPECT_NEAR(coarse.payload, fine.payload, 0.01);  // the required 0.01 kg from rtol 1e-8 to 1e-10
}

TEST(DirectMethod, ReadingBFliesThePapersParametersOntoTable1) {
  const auto p = make_problem<first>(vls1::reading::pressure_thrust);
  const auto f = p.fly(paper_start<first>());
  ASSERT_TRUE(f.ok());
  const std::array<double, 6> table1_h_km{0.0, 23.5, 75.4, 154.5, 498.1, 499.8};
  for (std::size_t k = 0; k < 6; ++k) {
    const double h_km = (f.events()[k].inertial.position.norm() - earth::wgs84::equatorial_radius) / 1000.0;
    EXPECT_NEAR(h_km, table1_h_km[k], 2.0) << "event " << k;  // the required 2 km
  }
  // Reading (a) (the table as printed) misses the orbit by ~100 km with the same parameters.
  const auto fa = make_problem<first>(vls1::reading::as_printed).fly(paper_start<first>());
  EXPECT_GT((fa.final_inertial.position.norm() - earth::wgs84::equatorial_radius) / 1000.0 - 499.8, 50.0);
}

TEST(DirectMethod, Beta3HeldAtThePapersValueGivesThePapersCoast) {
  mission::direct_bounds b;
  b.beta3_min = b.beta3_max = -0.08 * deg;
  const auto r = mission::maximise_payload(make_problem<first>(vls1::reading::pressure_thrust, 1e-10, b), paper_start<first>());
  ASSERT_TRUE(r.converged()) << r.summary.message();
  expect_injected(r.residuals);
  EXPECT_NEAR(r.coast, 347.71, 5.0);  // the required 5 s
  EXPECT_DOUBLE_EQ(r.beta[2], -0.08 * deg);
}

TEST(DirectMethod, UnreachableOrbitIsInfeasibleNotANegativePayload) {
  // 3000 km is beyond what VLS-1 can reach with payload >= 0.
  const auto r = mission::maximise_payload(make_problem<first>(vls1::reading::pressure_thrust, 1e-10, {}, 3000e3),
                                           paper_start<first>());
  EXPECT_EQ(r.summary.status, decltype(r)::solver::status::infeasible) << r.summary.message();
  EXPECT_GE(r.payload, 0.0);
}

TEST(DirectMethod, BoundsExcludingEveryFeasiblePointAreInfeasible) {
  mission::direct_bounds b;
  b.payload_min = 2000.0;  // far more than the 4th stage can carry to orbit
  b.payload_max = 3000.0;
  auto x0 = paper_start<first>();
  x0[0] = 2500.0;
  const auto r = mission::maximise_payload(make_problem<first>(vls1::reading::pressure_thrust, 1e-10, b), x0);
  EXPECT_EQ(r.summary.status, decltype(r)::solver::status::infeasible) << r.summary.message();
}

TEST(DirectMethod, NonPositiveTargetAltitudeIsRejected) {
  EXPECT_THROW((void)make_problem<first>(vls1::reading::pressure_thrust, 1e-10, {}, 0.0), invalid_input);
  EXPECT_THROW((void)make_problem<first>(vls1::reading::pressure_thrust, 1e-10, {}, -100e3), invalid_input);
}

}  // namespace
