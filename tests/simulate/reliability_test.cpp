// The simulation kernel's reliability defects, one numbered section each: each test fails without its fix.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/vls1.hpp"

#include "expect_rejected.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using first = dynamics::inertial_orbit_plane;
using second = dynamics::planet_fixed;
using reference = dynamics::cartesian;

template <class F, class Vehicle>
auto fly(const Vehicle& v, const simulate::options& o = {}, const earth::site& s = earth::alcantara()) {
  auto env = vls1::environment();
  env.site = s;
  return simulate::fly<F>(v, env, vls1::paper_pitch(), o);
}

// ---- Defect 1: dense output is bounded ----------------------------------------------------------------------

/// VLS-1 followed by a coast of `coast_s` in the orbit it reaches (perigee ~500 km with the paper's parameters).
auto vls1_then_coast(double coast_s) {
  const auto st = [](const vehicle::table_row& r) { return vehicle::burn<vehicle::solid_stage>{vehicle::make_stage<propulsion::solid_motor>(r)}; };
  return vehicle::make_vehicle(vls1::paper_payload, st(vls1::stage1), st(vls1::stage2), st(vls1::stage3),
                               vehicle::coast{vls1::paper_coast, {}}, st(vls1::stage4), vehicle::coast{coast_s, {}});
}

TEST(DenseOutput, HugeCoastEndsWithSampleLimitInBoundedMemory) {
  // A 1e300 s coast in orbit sampled every second: the reserve's quotient exceeds any integer, and the samples
  // alone would never end. The flight stops at options.max_samples with its own status.
  simulate::options o;
  o.sample_interval = 1.0;
  o.max_samples = 5000;
  const auto res = fly<first>(vls1_then_coast(1e300), o);
  EXPECT_EQ(res.status, simulate::status::sample_limit);
  EXPECT_EQ(res.samples.size(), o.max_samples);
  EXPECT_LE(res.samples.capacity(), o.max_samples);  // reserved once, clamped to the cap
  for (std::size_t k = 1; k < res.samples.size(); ++k) ASSERT_GE(res.samples[k].t, res.samples[k - 1].t);
  EXPECT_TRUE(res.final_state.allFinite());
  EXPECT_GT(res.final_inertial.position.norm(), earth::wgs84::equatorial_radius + 400e3);  // still in orbit
}

TEST(DenseOutput, DefaultLimitsBoundAnyFlight) {
  simulate::options o;
  o.sample_interval = 1.0;
  const auto coast = fly<second>(vls1_then_coast(1e300), o);
  EXPECT_EQ(coast.status, simulate::status::sample_limit);
  EXPECT_EQ(coast.samples.size(), simulate::options{}.max_samples);
  // Without samples the same coast ends at the step limit.
  simulate::options few;
  few.max_steps = 20'000;
  EXPECT_EQ(fly<second>(vls1_then_coast(1e300), few).status, simulate::status::step_limit);
  // A 1e9 s first stage (stage1.burn_time_s=1e9 as reported: thrust/weight 1e-7) sinks into the pad at once.
  vehicle::table_row slow = vls1::stage1;
  slow.burn_time = 1e9;
  const auto v = vehicle::make_vehicle(100.0, vehicle::burn<vehicle::solid_stage>{vehicle::make_stage<propulsion::solid_motor>(slow)});
  const auto sink = fly<reference>(v, o);
  EXPECT_EQ(sink.status, simulate::status::ground_impact);
  EXPECT_LE(sink.samples.capacity(), simulate::options{}.max_samples);
}

TEST(DenseOutput, SampleTimesAdvanceWhereTheIntervalIsBelowTheClockRoundoff) {
  // Resumed at t = 1e12 s (ulp 1.2e-4 s) with a 1e-5 s interval: a running sum t + interval would stand still.
  const auto base = fly<reference>(vls1::make(), {});
  ASSERT_TRUE(base.ok());
  simulate::options o;
  o.sample_interval = 1e-5;
  o.max_samples = 1000;
  const simulate::initial_condition ic{1e12, base.events()[4].inertial, 4};  // at the 4th stage's ignition
  const auto res = simulate::fly<reference>(vls1::make(), vls1::environment(), vls1::paper_pitch(), o, ic);
  EXPECT_EQ(res.status, simulate::status::sample_limit);
  ASSERT_EQ(res.samples.size(), o.max_samples);
  // 999 intervals are 9.99 ms; rounded to the clock's 1.2e-4 s grid they still span more than 9.8 ms.
  EXPECT_GT(res.samples.back().t - res.samples.front().t, 9.8e-3);
}

TEST(DenseOutput, MaxSamplesIsValidated) {
  simulate::options o;
  o.max_samples = 0;
  expect_rejected([&] { (void)fly<first>(vls1::make(), o); }, "options.max_samples");
}

// ---- Defect 2: launch sites on the equator and at the poles --------------------------------------------------

template <class A, class B>
void expect_same_events(const A& a, const B& b, const char* what) {
  ASSERT_EQ(a.status, b.status) << what;
  ASSERT_EQ(a.events().size(), b.events().size()) << what;
  for (std::size_t k = 0; k < a.events().size(); ++k) {
    const auto& x = a.events()[k].inertial;
    const auto& y = b.events()[k].inertial;
    // The equivalence tests' bounds (tests/dynamics/equivalence_test.cpp): 1 m and 1 mm/s at every event.
    EXPECT_LT((x.position - y.position).norm(), 1.0) << what << ", event " << k;
    EXPECT_LT((x.velocity - y.velocity).norm(), 1e-3) << what << ", event " << k;
    EXPECT_NEAR(x.mass, y.mass, 1e-6) << what << ", event " << k;
  }
}

TEST(Sites, EquatorAndNearEquatorFlyTheSameInEveryFormulation) {
  // 0 and 1e-9 deg (a plane the 1st formulation cannot integrate: sin i = 0 or 1.7e-11), 0.05 and 0.06 deg
  // either side of inertial_orbit_plane::min_sin_inclination (sin i = 8.7e-4 and 1.05e-3): the charts' switch
  // is exact, so the result does not depend on which side the site is.
  for (const double lat_deg : {0.0, 1e-9, -1e-9, 0.05, 0.06}) {
    const auto site = earth::site::from_degrees(lat_deg, -44.4);
    const auto c = fly<reference>(vls1::make(), {}, site);
    const auto a = fly<first>(vls1::make(), {}, site);
    const auto b = fly<second>(vls1::make(), {}, site);
    ASSERT_TRUE(c.ok()) << lat_deg;
    expect_same_events(a, c, "1st vs Cartesian");
    expect_same_events(b, c, "2nd vs Cartesian");
    // The 1st formulation's final state is in its own coordinates, and means the inertial final state.
    ASSERT_TRUE(a.final_state.allFinite()) << lat_deg;
    const auto back = first::to_cartesian(a.final_state, a.final_time, earth::spherical());
    EXPECT_LT((back.position - a.final_inertial.position).norm(), 1e-6) << lat_deg;  // roundoff of 7e6 m
    EXPECT_NEAR(a.final_state[first::inclination], std::abs(lat_deg) * units::deg, 1e-3) << lat_deg;
  }
}

TEST(Sites, PolesAreRejectedWithANamedError) {
  for (const double lat_deg : {90.0, -90.0, 89.99999, -89.99999}) {  // 89.99999 deg is 1.7e-7 rad off the pole
    const auto site = earth::site::from_degrees(lat_deg, 0.0);
    expect_rejected([&] { (void)fly<first>(vls1::make(), {}, site); }, "site.latitude");
  }
  // 1e-4 deg (1.7e-6 rad, 11 m off the axis) is a site: the three formulations agree there.
  const auto site = earth::site::from_degrees(90.0 - 1e-4, 10.0);
  const auto c = fly<reference>(vls1::make(), {}, site);
  ASSERT_TRUE(c.ok());
  expect_same_events(fly<first>(vls1::make(), {}, site), c, "1st vs Cartesian");
  expect_same_events(fly<second>(vls1::make(), {}, site), c, "2nd vs Cartesian");
}

// ---- Defect 3: tolerances must mean something --------------------------------------------------------------

TEST(Tolerances, OutsideTheMeaningfulRangeAreRejected) {
  for (const double bad : {1e-15, 1e-20, 1e-6, 1e-3, 10.0}) {
    simulate::options o;
    o.relative_tolerance = bad;
    expect_rejected([&] { (void)fly<first>(vls1::make(), o); }, "options.relative_tolerance");
  }
  for (const double bad : {1e-15, 1e-20, 1e-3, 1.0}) {
    simulate::options o;
    o.absolute_tolerance = bad;
    expect_rejected([&] { (void)fly<first>(vls1::make(), o); }, "options.absolute_tolerance");
  }
}

TEST(Tolerances, TheRangeEndsGiveMeaningfulFlights) {
  simulate::options tight;
  tight.relative_tolerance = tight.absolute_tolerance = 1e-12;
  const auto ref = fly<first>(vls1::make(), tight);
  simulate::options loose;  // the two ceilings together
  loose.relative_tolerance = simulate::max_relative_tolerance;
  loose.absolute_tolerance = simulate::max_absolute_tolerance;
  const auto coarse = fly<first>(vls1::make(), loose);
  ASSERT_TRUE(ref.ok() && coarse.ok());
  // The direct method's acceptance bounds on injection (10 m, 0.01 m/s; measured 3.2 m and 6.5 mm/s).
  EXPECT_LT((coarse.final_inertial.position - ref.final_inertial.position).norm(), 10.0);
  EXPECT_LT((coarse.final_inertial.velocity - ref.final_inertial.velocity).norm(), 0.01);
  simulate::options floor;
  floor.relative_tolerance = floor.absolute_tolerance = simulate::min_tolerance;
  const auto fine = fly<first>(vls1::make(), floor);
  ASSERT_TRUE(fine.ok());
  // At the floor the flight is at its roundoff level (measured 1.5e-4 m and 3e-7 m/s from the 1e-12 flight,
  // whose own error is ~1e-4 m): 1 mm and 1e-5 m/s leave a factor 5 or more.
  EXPECT_LT((fine.final_inertial.position - ref.final_inertial.position).norm(), 1e-3);
  EXPECT_LT((fine.final_inertial.velocity - ref.final_inertial.velocity).norm(), 1e-5);
}

// ---- Defect 6: no false ground impact on a small initial step -----------------------------------------------

template <class F>
void expect_no_false_impact() {
  const auto base = fly<F>(vls1::make());
  ASSERT_TRUE(base.ok());
  for (int k = 0; k <= 120; ++k) {  // 121 initial steps, 1e-9 to 1e-3 s, 20 per decade
    simulate::options o;
    o.initial_step = std::pow(10.0, -9.0 + 6.0 * k / 120.0);
    const auto res = fly<F>(vls1::make(), o);
    ASSERT_TRUE(res.ok()) << F::name << ", h0 = " << o.initial_step << ": " << to_string(res.status) << " at t = "
                          << res.final_time;
    // Only the step sequence differs: the integration error at rtol 1e-10 is ~5 mm and 1e-5 m/s (options.hpp).
    EXPECT_LT((res.final_inertial.position - base.final_inertial.position).norm(), 1.0) << o.initial_step;
    EXPECT_LT((res.final_inertial.velocity - base.final_inertial.velocity).norm(), 1e-3) << o.initial_step;
  }
}
TEST(GroundImpact, NoFalseImpactForAnyInitialStepCartesian) { expect_no_false_impact<reference>(); }
TEST(GroundImpact, NoFalseImpactForAnyInitialStepPlanetFixed) { expect_no_false_impact<second>(); }
TEST(GroundImpact, NoFalseImpactForAnyInitialStepFirst) { expect_no_false_impact<first>(); }

TEST(GroundImpact, AVehicleSinkingIntoThePadStillImpactsOnATinyFirstStep) {
  const auto st = vehicle::make_stage<propulsion::solid_motor>({1000, 100, 250, 100, 1.0});  // 24.5 kN
  const auto v = vehicle::make_vehicle(3900.0, vehicle::burn<vehicle::solid_stage>{st});   // 49 kN of weight
  simulate::options o;
  o.initial_step = 1e-9;
  for (const auto& res : {fly<reference>(v, o).status, fly<second>(v, o).status, fly<first>(v, o).status})
    EXPECT_EQ(res, simulate::status::ground_impact);
}

// ---- Defect 11: a resumed flight's mass is validated --------------------------------------------------------

TEST(Resume, MeaninglessMassIsRejected) {
  const auto base = fly<first>(vls1::make());
  ASSERT_TRUE(base.ok());
  for (const double m : {-1.0, 0.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    simulate::initial_condition ic{base.events()[2].t, base.events()[2].inertial, 2};
    ic.state.mass = m;
    expect_rejected([&] { (void)simulate::fly<first>(vls1::make(), vls1::environment(), vls1::paper_pitch(), {}, ic); },
                    "initial_condition.state.mass");
  }
}

// ---- Defect 14: mass is conserved exactly at every event ----------------------------------------------------

/// The mass at every event from the vehicle's data alone: m_end = m_start - mdot * duration per sub-phase.
template <class Result, class Vehicle>
void expect_exact_masses(const Result& res, const Vehicle& v, const char* what) {
  ASSERT_TRUE(res.ok()) << what << ": " << to_string(res.status);
  const auto ev = res.events();
  double m = v.liftoff_mass();
  std::size_t k = 1;  // after lift-off
  // Roundoff of a few subtractions on a ~50 t mass: 1e-12 relative (a few ulps).
  const double tol = 1e-12 * v.liftoff_mass();
  boost::hana::for_each(v.elements, [&](const auto& el) {
    el.for_each_phase([&](const auto& ph) {
      ASSERT_LT(k, ev.size());
      EXPECT_NEAR(ev[k].mass_before, m - ph.propulsion.mass_flow * ph.duration, tol) << what << ", event " << k;
      m = ev[k].mass_before - ph.drop_mass;
      EXPECT_NEAR(ev[k].mass_after, m, tol) << what << ", event " << k;
      ++k;
    });
  });
}

template <class F>
void expect_mass_conserved_for_burn_time(double burn_time) {
  vehicle::table_row s4 = vls1::stage4;
  s4.burn_time = burn_time;
  const auto v = vehicle::make_vehicle(
      vls1::paper_payload, vehicle::burn<vehicle::solid_stage>{vehicle::make_stage<propulsion::solid_motor>(vls1::stage1)},
      vehicle::burn<vehicle::solid_stage>{vehicle::make_stage<propulsion::solid_motor>(vls1::stage2)},
      vehicle::burn<vehicle::solid_stage>{vehicle::make_stage<propulsion::solid_motor>(vls1::stage3)},
      vehicle::coast{vls1::paper_coast, {}}, vehicle::burn<vehicle::solid_stage>{vehicle::make_stage<propulsion::solid_motor>(s4)});
  expect_exact_masses(fly<F>(v), v, F::name);
}

TEST(MassConservation, ExactAtEveryEventForTinyAndOrdinaryBurns) {
  // 6e-11 s (the reported case: 820 kg at 1.4e13 kg/s land on a t_end whose roundoff is ~1e-4 of the burn), then 1e-6 s,
  // 1 s and the table's 74.546 s.
  for (const double tb : {6e-11, 1e-6, 1.0, vls1::stage4.burn_time}) {
    expect_mass_conserved_for_burn_time<first>(tb);
    expect_mass_conserved_for_burn_time<second>(tb);
    expect_mass_conserved_for_burn_time<reference>(tb);
  }
}

TEST(MassConservation, ExactAcrossAFairingJettison) {
  auto v = vls1::make();
  v.payload_fairing = {300.0, 100.0};
  const auto res = fly<first>(v);
  ASSERT_TRUE(res.ok());
  const auto ev = res.events();
  ASSERT_EQ(ev[2].kind, vehicle::event_kind::fairing_jettison);
  const double mdot2 = vls1::stage2.propellant_mass / vls1::stage2.burn_time;
  const double t1 = ev[1].t;
  const double tol = 1e-12 * v.liftoff_mass();  // a few ulps, as above
  EXPECT_NEAR(ev[2].mass_before, ev[1].mass_after - mdot2 * (100.0 - t1), tol);
  EXPECT_NEAR(ev[3].mass_before, ev[1].mass_after - 300.0 - mdot2 * (ev[3].t - t1), 1e-9);  // t_end's roundoff
}

}  // namespace
