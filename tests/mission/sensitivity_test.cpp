// Exact derivatives of a flight (mission/sensitivity.hpp) against central differences of whole flights.
#include <gtest/gtest.h>

#include <cmath>

#include "central_differences.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/vehicles/ariane5.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;
using derivative_checks::expect_central_differences_agree;
namespace a5 = vehicles::ariane5;
using first = dynamics::inertial_orbit_plane;
template <class F>
using vls1_problem_in = mission::max_payload_problem<F, vls1::type, atmosphere::us76, vls1::coast_index>;
using vls1_problem = vls1_problem_in<first>;

simulate::options flights_at(double rtol) {
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = rtol;
  return o;
}
template <class F = first>
vls1_problem_in<F> make_vls1(double rtol) {
  return vls1_problem_in<F>(vls1::make(), vls1::environment(), {500e3}, vls1::vertical_rise, flights_at(rtol));
}

template <class F = first>
typename vls1_problem_in<F>::variables paper_point() {
  typename vls1_problem_in<F>::variables x;
  x << 270.5, 347.71, 72.57 * deg, 31.47 * deg, -0.08 * deg;
  return x;
}

// Tolerance: the required 1e-5 relative on every component. What is left of it is the central differences' own
// error: the stencil's truncation (h^4 f^(5) / 30, ~1e-9 with these steps, the residuals varying on scales of
// ~100 kg, ~100 s and ~1 rad) and the flights' noise at rtol 1e-12 (the step sequence changes with x) over h.
// Measured: at most 6e-6 (d radial speed / d beta1; the output prints the table).
TEST(FlightSensitivities, Vls1MatchesCentralDifferences) {
  vls1_problem::variables h;
  h << 1.0, 1.0, 1e-2, 1e-2, 1e-2;  // kg, s, rad
  expect_central_differences_agree(make_vls1(1e-12), paper_point(), h);
}

// The 2nd formulation starts in the Cartesian chart and switches at 5 m/s horizontal speed: the switch is replayed
// as the same change of coordinates in dual numbers.
TEST(FlightSensitivities, Vls1In2ndFormulationMatchesCentralDifferences) {
  using second = dynamics::planet_fixed;
  typename vls1_problem_in<second>::variables h;
  h << 1.0, 1.0, 1e-2, 1e-2, 1e-2;  // kg, s, rad (as in the 1st formulation)
  expect_central_differences_agree(make_vls1<second>(1e-12), paper_point<second>(), h);
}

// Ariane 5 (no coast; the boosters' separation is a sub-phase end inside the parallel group), from the example's
// start that reaches space; steps 10 kg (of ~10 t) and 0.01 rad.
TEST(FlightSensitivities, Ariane5MatchesCentralDifferences) {
  using problem = mission::max_payload_problem<first, a5::type, atmosphere::us76>;
  const problem p(a5::make(), a5::environment(), {a5::target_altitude}, a5::vertical_rise, flights_at(1e-12));
  problem::variables x, h;
  x << 5000.0, 60.0 * deg, 30.0 * deg, 0.0 * deg;
  h << 10.0, 1e-2, 1e-2, 1e-2;
  expect_central_differences_agree(p, x, h);
}

// The transfer-orbit mission (missions/gto_demo.hpp: launch delay, 5 pitch and 5 yaw nodes, the upper stage's
// cut-off; five elements; maximum final mass), at a point off the crude start with yaw and a cut-off before
// depletion (central_differences.hpp; gto_test.cpp checks the 9-node table there).
TEST(FlightSensitivities, TransferOrbitMatchesCentralDifferences) {
  derivative_checks::expect_transfer_orbit_matches_central_differences<missions::gto_demo::nodes>();
}

}  // namespace

namespace {

// with_flight_derivatives remembers the flight evaluate() flew last on the thread and, when asked for the
// derivatives at that point, replays it instead of flying it again. The derivatives must be bit for bit those of a
// derivative call that flies (differentiate()), and a remembered flight must never stand in for another point or
// another problem of the same type (here: the same vehicle and x at another tolerance, whose steps differ).
TEST(FlightSensitivities, ADerivativeCallReplaysTheLastEvaluatedFlightOnlyAtItsPointAndProblem) {
  const mission::with_flight_derivatives<vls1_problem> loose(make_vls1(1e-10)), tight(make_vls1(1e-12));
  const auto x = paper_point();
  auto y = x;
  y[0] += 1.0;  // 1 kg more payload
  const auto expect_flown = [](const auto& problem, const vls1_problem::variables& at) {
    vls1_problem::variables g;
    optimize::stacked_jacobian<vls1_problem> j;
    ASSERT_TRUE(problem.derivatives(at, g, j));
    const auto flown = mission::differentiate(static_cast<const vls1_problem&>(problem), at);
    ASSERT_TRUE(flown.ok);
    for (int i = 0; i < vls1_problem::num_variables; ++i) EXPECT_EQ(g[i], flown.gradient[i]) << "df/dx_" << i;
    for (int r = 0; r < vls1_problem::num_constraints; ++r)
      for (int i = 0; i < vls1_problem::num_variables; ++i) EXPECT_EQ(j(r, i), flown.jacobian(r, i)) << "dc_" << r << "/dx_" << i;
  };
  double f = 0.0;
  vls1_problem::constraints c;
  ASSERT_TRUE(loose.evaluate(x, f, c));
  expect_flown(loose, x);  // the remembered flight
  ASSERT_TRUE(loose.evaluate(x, f, c));
  expect_flown(loose, y);  // another point: flown
  ASSERT_TRUE(loose.evaluate(x, f, c));
  expect_flown(tight, x);  // another problem at the same point: flown
  // and the two problems' derivatives do differ (the check above can tell them apart)
  vls1_problem::variables g_loose, g_tight;
  optimize::stacked_jacobian<vls1_problem> j_loose, j_tight;
  ASSERT_TRUE(loose.evaluate(x, f, c) && loose.derivatives(x, g_loose, j_loose));
  ASSERT_TRUE(tight.derivatives(x, g_tight, j_tight));
  EXPECT_NE(j_loose, j_tight);
  // evaluate() gives what the problem without derivatives gives
  double f_plain = 0.0;
  vls1_problem::constraints c_plain;
  ASSERT_TRUE(static_cast<const vls1_problem&>(loose).evaluate(x, f_plain, c_plain) && loose.evaluate(x, f, c));
  EXPECT_EQ(f, f_plain);
  EXPECT_EQ(c, c_plain);
}

TEST(FlightSensitivities, Vls1OptimiserWithExactDerivativesFindsTheSamePayload) {
  const auto p = make_vls1(1e-10);  // today's setting of the main job
  const mission::with_flight_derivatives<vls1_problem> exact(p);
  const auto fd = mission::maximise_payload(p, paper_point());
  const auto ad = mission::maximise_payload(exact, paper_point());
  ASSERT_TRUE(fd.converged()) << fd.summary.message();
  ASSERT_TRUE(ad.converged()) << ad.summary.message();
  std::cout << "finite differences: " << fd.summary.message() << "\nexact: " << ad.summary.message() << " ("
            << ad.summary.derivative_evaluations << " derivative evaluations)\n";
  EXPECT_NEAR(ad.payload, fd.payload, 0.01);  // the required 0.01 kg
}

TEST(FlightSensitivities, TransferOrbitOptimiserWithExactDerivatives) {
  derivative_checks::expect_transfer_orbit_optima_agree<missions::gto_demo::nodes>();
}

TEST(FlightSensitivities, Vls1ConvergesBelowTheFiniteDifferenceNoiseAtRtol1e12) {
  const mission::with_flight_derivatives<vls1_problem> exact(make_vls1(1e-12));
  auto o = mission::default_options(exact);
  o.constraint_tolerance = 1e-7;   // scaled by 1 km and 10 m/s: 0.1 mm and 1e-6 m/s
  o.optimality_tolerance = 1e-6;
  const auto r = mission::maximise_payload(exact, paper_point(), o);
  ASSERT_TRUE(r.converged()) << r.summary.message();
  std::cout << r.summary.message() << "; payload " << r.payload << " kg; residuals " << r.residuals[0] << " m, "
            << r.residuals[1] << " m/s, " << r.residuals[2] << " m/s\n";
  EXPECT_LT(std::abs(r.residuals[0]), 1e-3);  // the required 1 mm
  EXPECT_LT(std::abs(r.residuals[1]), 1e-6);  // and 1e-6 m/s
  EXPECT_LT(std::abs(r.residuals[2]), 1e-6);
}

}  // namespace
