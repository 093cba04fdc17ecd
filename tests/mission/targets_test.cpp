#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <numbers>

#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/earth/sidereal.hpp"
#include "lvtraj/mission/controls.hpp"
#include "lvtraj/mission/targets.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
using units::deg;
const earth::spherical planet{};
constexpr double pi = std::numbers::pi;

dynamics::cartesian_state on_orbit(double a, double e, double i, double raan, double argp, double nu) {
  return dynamics::state_of({a, e, i, raan, argp, nu, 0.0, 0.0}, planet);
}

template <class A>
double largest(const A& r) {
  double m = 0.0;
  for (double x : r) m = std::max(m, std::abs(x));
  return m;
}

// A state on the target orbit has zero residuals: 1e-6 m and 1e-6 m/s is ~1e-13 of the radius and the speed,
// i.e. a few roundoffs of the element-to-state conversion.
constexpr double on_target = 1e-6;

TEST(Targets, CircularOrbitResidualsVanishOnTheOrbitAtAnyPoint) {
  const mission::circular_orbit t{500e3};
  for (const double nu : {0.0, 1.0, 3.0, 5.5})
    EXPECT_LT(largest(t.residuals(on_orbit(planet.radius() + 500e3, 0.0, 51.6 * deg, 0.3, 0.0, nu), 0.0, planet)), on_target);
  // 1 km higher: the radius residual is 1 km, the speed residual the circular-speed difference at the new radius
  const auto r = t.residuals(on_orbit(planet.radius() + 501e3, 0.0, 0.2, 0.0, 0.0, 0.0), 0.0, planet);
  EXPECT_NEAR(r[0], 1000.0, on_target);
  EXPECT_NEAR(r[1], 0.0, on_target);
  EXPECT_NEAR(r[2], 0.0, on_target);
}

TEST(Targets, EllipticOrbitAtPerigeeAndFree) {
  const double rp = planet.radius() + 200e3, ra = planet.radius() + 35786e3;
  const double a = (rp + ra) / 2, e = (ra - rp) / (ra + rp);
  const mission::elliptic_orbit<mission::injection_point::at_perigee> at_perigee{200e3, 35786e3};
  const mission::elliptic_orbit<mission::injection_point::free> anywhere{200e3, 35786e3};
  EXPECT_LT(largest(at_perigee.residuals(on_orbit(a, e, 7 * deg, 1.0, 2.0, 0.0), 0.0, planet)), on_target);
  for (const double nu : {0.0, 0.5, 2.0, pi, 4.0})
    EXPECT_LT(largest(anywhere.residuals(on_orbit(a, e, 7 * deg, 1.0, 2.0, nu), 0.0, planet)), on_target) << nu;
  // Away from perigee the at-perigee target sees the radial speed.
  EXPECT_GT(std::abs(at_perigee.residuals(on_orbit(a, e, 7 * deg, 1.0, 2.0, 0.5), 0.0, planet)[1]), 100.0);
}

TEST(Targets, KeplerianOrbitIsRecoveredAtAnyTrueAnomalyAndIsFreeOfAngleWrap) {
  const auto t = mission::keplerian_orbit::from_altitudes(250e3, 35786e3, 6 * deg, 2 * pi - 1e-4, 178 * deg, planet);
  t.validate(planet);
  for (const double nu : {0.0, 0.1, 2.0, pi, 5.0})
    EXPECT_LT(largest(t.residuals(on_orbit(t.semi_major_axis, t.eccentricity, t.inclination, t.raan, t.arg_perigee, nu), 0.0, planet)),
              on_target);
  // The same orbit with RAAN written as -1e-4 rad and the argument of perigee 360 deg further on: same residuals
  // (nothing wraps), and a state with RAAN on the other side of 0 gives a small residual, not a 360 deg jump.
  auto t2 = t;
  t2.raan = -1e-4;
  t2.arg_perigee += 2 * pi;
  const auto c = on_orbit(t.semi_major_axis, t.eccentricity, t.inclination, 2e-4, t.arg_perigee, 1.0);
  const auto r1 = t.residuals(c, 0.0, planet), r2 = t2.residuals(c, 0.0, planet);
  for (std::size_t k = 0; k < 5; ++k) EXPECT_NEAR(r1[k], r2[k], 1e-6) << k;
  EXPECT_LT(largest(r1), 10.0);  // 3e-4 rad of RAAN: |h| * 3e-4 * sin(i) / r_p ~ 1 m/s
}

TEST(Targets, TheSiderealAngleTurnsTheFrameOfTheRaan) {
  // lvtraj's frame is Greenwich at lift-off; with theta_g the same orbit has RAAN + theta_g in the true-equator frame.
  const double theta = 1.2;
  const auto t = mission::keplerian_orbit::from_altitudes(400e3, 420e3, 51.6 * deg, 0.5 + theta, 1.0, planet);
  const auto c = on_orbit(t.semi_major_axis, t.eccentricity, t.inclination, 0.5, 1.0, 0.7);
  EXPECT_LT(largest(t.residuals(c, theta, planet)), on_target);
  EXPECT_GT(largest(t.residuals(c, 0.0, planet)), 1000.0);
}

TEST(Targets, InclinationIsOneMoreResidual) {
  const mission::inclined<mission::circular_orbit> t{{500e3}, 98 * deg};
  const auto r = t.residuals(on_orbit(planet.radius() + 500e3, 0.0, 98 * deg, 2.0, 0.0, 1.0), 0.0, planet);
  static_assert(std::tuple_size_v<decltype(r)> == 4);
  EXPECT_LT(largest(r), on_target);
  const auto off = t.residuals(on_orbit(planet.radius() + 500e3, 0.0, 98.01 * deg, 2.0, 0.0, 1.0), 0.0, planet);
  EXPECT_NEAR(off[3], std::cos(98.01 * deg) - std::cos(98 * deg), 1e-15);  // h_z/|h| - cos(i), a roundoff off
}

TEST(Targets, MeaninglessTargetsAreNamedErrors) {
  auto expect_error = [](auto&& f, const char* name) {
    try {
      f();
      ADD_FAILURE() << "no error for " << name;
    } catch (const invalid_input& e) {
      EXPECT_EQ(e.parameter(), name) << e.what();
    }
  };
  expect_error([] { mission::circular_orbit{30e3}.validate(planet); }, "target.altitude");  // inside the atmosphere
  expect_error([] { mission::circular_orbit{std::nan("")}.validate(planet); }, "target.altitude");
  expect_error([] { mission::elliptic_orbit<>{-50e3, 1000e3}.validate(planet); }, "target.perigee_altitude");
  expect_error([] { mission::elliptic_orbit<>{500e3, 400e3}.validate(planet); }, "target.apogee_altitude");
  expect_error([] { mission::elliptic_orbit<>{500e3, 500e3}.validate(planet); }, "target.apogee_altitude");
  expect_error([] { mission::keplerian_orbit{8000e3, 1.0, 0.5, 0, 0}.validate(planet); }, "target.eccentricity");
  expect_error([] { mission::keplerian_orbit{8000e3, 0.0, -0.1, 0, 0}.validate(planet); }, "target.inclination");
  expect_error([] { mission::keplerian_orbit{8000e3, 0.0, 3.2, 0, 0}.validate(planet); }, "target.inclination");
  expect_error([] { mission::keplerian_orbit{6400e3, 0.0, 0.5, 0, 0}.validate(planet); }, "target.perigee_altitude");
  expect_error([] { mission::inclined<mission::circular_orbit>{{500e3}, 181 * deg}.validate(planet); }, "target.inclination");
}

TEST(LaunchEpoch, GreenwichSiderealAngleOfVallado) {
  // Vallado, Fundamentals of Astrodynamics, Example 3-5: 1992 August 20, 12:14 UT1 -> JD 2448855.009722,
  // GMST 152.578787886 deg (printed to 1e-9 deg; 1e-6 deg allows for the JD's printed digits).
  const double jd = earth::julian_date(1992, 8, 20, 12, 14, 0.0);
  EXPECT_NEAR(jd, 2448855.009722, 1e-6);
  EXPECT_NEAR(earth::greenwich_sidereal_angle(jd) / deg, 152.578787886, 1e-6);
  EXPECT_THROW((void)earth::julian_date(1992, 13, 1), invalid_input);
}

TEST(Controls, PartsAreLaidOutInOrderWithTheirBoundsAndNames) {
  using C = mission::controls<mission::payload_variable, mission::coast_variable<3>, mission::polynomial_pitch_program,
                              mission::final_burn_variable<4>>;
  static_assert(C::num_variables == 6);
  static_assert(C::offsets[2] == 2 && C::offset_of<mission::final_burn_variable<4>>() == 5);
  const C c({0.0, 500.0}, {10.0, 400.0}, {6.0}, {0.8});
  const auto v = vehicles::vls1::make();
  EXPECT_EQ(c.name(0), "payload_kg");
  EXPECT_EQ(c.name(3), "beta2_rad");
  EXPECT_EQ(c.name(5), "final_burn_s");
  EXPECT_DOUBLE_EQ(c.upper(v)[0], 500.0);
  EXPECT_DOUBLE_EQ(c.lower(v)[1], 10.0);
  EXPECT_DOUBLE_EQ(c.upper(v)[5], 820.0 / (820.0 / 74.546));  // the 4th stage's burn to depletion [s]
  EXPECT_DOUBLE_EQ(c.lower(v)[5], 0.8 * c.upper(v)[5]);
}

TEST(Cutoff, ShutdownKeepsTheDryMassAndNamesTheFinalBurnTime) {
  auto v = vehicles::vls1::make();
  auto& last = v.element<4>();
  const double dry = last.stage.dry_mass(), full = vehicle::final_burn_time(last);
  vehicle::set_final_burn_time(last, 60.0);
  EXPECT_EQ(last.stage.dry_mass(), dry);  // not relabelled as structure
  EXPECT_NEAR(last.unburnt_propellant(), (full - 60.0) * last.stage.engine.mass_flow, 1e-9);
  vehicle::set_final_burn_time(last, full);
  EXPECT_EQ(last.unburnt_propellant(), 0.0);
  try {
    vehicle::set_final_burn_time(last, full + 100.0);
    ADD_FAILURE() << "no error";
  } catch (const invalid_input& e) {
    EXPECT_EQ(e.parameter(), "final_burn_time");
    EXPECT_NE(std::string(e.what()).find("74.546"), std::string::npos) << e.what();  // names the burn time
  }
}

}  // namespace
