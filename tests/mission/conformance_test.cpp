// Conformance suites of the mission layer's concepts (manif style, as tests/dynamics/conformance_test.cpp for the
// formulations and atmospheres): every target, objective, start policy and control part of the library passes the
// same typed tests, a static_assert of its concept and a run-time check of its laws. No flight is flown.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <type_traits>

#include "lvtraj/control/linear_tangent.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/mission/problem.hpp"
#include "lvtraj/missions/gto_demo.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using vls1_t = vls1::type;
using environment_t = dynamics::environment<atmosphere::us76>;
constexpr double deg = units::deg;

const earth::spherical planet;

// --- targets ----------------------------------------------------------------------------------------------------

/// The state at perigee of the orbit rp x ra (altitudes [m]) with the given angles [rad] (RAAN in the
/// true-equator frame), in lvtraj's frame at Greenwich's sidereal angle theta_g.
dynamics::cartesian_state at_perigee(double hp, double ha, double i, double raan, double argp, double theta_g) {
  const auto o = mission::keplerian_orbit::from_altitudes(hp, ha, i, raan, argp, planet);
  const auto [P, Q, W] = o.perifocal();
  const double rp = o.semi_major_axis * (1 - o.eccentricity);
  const double vp = std::sqrt(planet.mu() * (2 / rp - 1 / o.semi_major_axis));
  const Eigen::Matrix3d to_lvtraj = Eigen::AngleAxisd(-theta_g, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  return {to_lvtraj * (rp * P), to_lvtraj * (vp * Q), 1000.0};
}

constexpr double theta_g = 0.7, inclination = 30 * deg, raan = 40 * deg, arg_perigee = 20 * deg;

/// Each target with a state on it.
template <class T>
struct on_target;
template <>
struct on_target<mission::circular_orbit> {
  static mission::circular_orbit target() { return {400e3}; }
  static dynamics::cartesian_state state() { return at_perigee(400e3, 400e3, inclination, raan, 0.0, theta_g); }
};
template <mission::injection_point Where>
struct on_target<mission::elliptic_orbit<Where>> {
  static mission::elliptic_orbit<Where> target() { return {200e3, 800e3}; }
  static dynamics::cartesian_state state() { return at_perigee(200e3, 800e3, inclination, raan, arg_perigee, theta_g); }
};
template <>
struct on_target<mission::keplerian_orbit> {
  static mission::keplerian_orbit target() {
    return mission::keplerian_orbit::from_altitudes(200e3, 800e3, inclination, raan, arg_perigee, planet);
  }
  static dynamics::cartesian_state state() { return at_perigee(200e3, 800e3, inclination, raan, arg_perigee, theta_g); }
};
template <class T>
struct on_target<mission::inclined<T>> {
  static mission::inclined<T> target() { return {on_target<T>::target(), inclination}; }
  static dynamics::cartesian_state state() { return on_target<T>::state(); }
};

template <class T>
class TargetConformance : public ::testing::Test {};
using targets = ::testing::Types<mission::circular_orbit, mission::elliptic_orbit<mission::injection_point::free>,
                                 mission::elliptic_orbit<mission::injection_point::at_perigee>, mission::keplerian_orbit,
                                 mission::inclined<mission::circular_orbit>, mission::inclined<mission::keplerian_orbit>>;
TYPED_TEST_SUITE(TargetConformance, targets);

TYPED_TEST(TargetConformance, ModelsTheConcept) { static_assert(mission::target<TypeParam>); }

TYPED_TEST(TargetConformance, ZeroOnTheTargetAndLargeOffIt) {
  const TypeParam t = on_target<TypeParam>::target();
  EXPECT_NO_THROW(t.validate(planet));
  const auto s = t.scales();
  for (const double k : s) EXPECT_GT(k, 0.0);
  const auto c = on_target<TypeParam>::state();
  const auto r = t.residuals(c, theta_g, planet);
  for (std::size_t k = 0; k < r.size(); ++k) EXPECT_LT(std::abs(r[k]) / s[k], 1e-6) << k;
  // 2 % of the speed (~150 m/s) off the target: some residual is many scales off
  auto off = c;
  off.velocity *= 1.02;
  const auto r_off = t.residuals(off, theta_g, planet);
  double worst = 0.0;
  for (std::size_t k = 0; k < r_off.size(); ++k) worst = std::max(worst, std::abs(r_off[k]) / s[k]);
  EXPECT_GT(worst, 10.0);
}

TYPED_TEST(TargetConformance, DifferentiableResidualsAreTheDoubleOnesInAnotherScalar) {
  if constexpr (TypeParam::differentiable) {
    const TypeParam t = on_target<TypeParam>::target();
    auto c = on_target<TypeParam>::state();
    c.velocity *= 1.001;  // off the target: residuals of a few scales
    const dynamics::basic_cartesian_state<long double> cl{c.position.template cast<long double>(),
                                                          c.velocity.template cast<long double>(), c.mass};
    const auto r = t.residuals(c, theta_g, planet);
    const auto rl = t.residuals(cl, static_cast<long double>(theta_g), planet);
    static_assert(std::is_same_v<typename decltype(rl)::value_type, long double>);
    for (std::size_t k = 0; k < r.size(); ++k) EXPECT_NEAR(static_cast<double>(rl[k]), r[k], 1e-9 * (1.0 + std::abs(r[k])));
  }
}

// --- objectives -------------------------------------------------------------------------------------------------

using plan_t = mission::flight_plan<vls1_t, control::polynomial_pitch>;
using flight_t = simulate::flight_result_of<dynamics::inertial_orbit_plane, vls1_t, control::polynomial_pitch>;
static_assert(std::is_same_v<mission::max_payload_problem<dynamics::inertial_orbit_plane, vls1_t, atmosphere::us76,
                                                          vls1::coast_index>::plan,
                             mission::flight_plan<vls1_t, control::polynomial_pitch>>);

template <class O>
class ObjectiveConformance : public ::testing::Test {};
using objectives = ::testing::Types<mission::maximum_payload, mission::maximum_final_mass, mission::minimum_time>;
TYPED_TEST_SUITE(ObjectiveConformance, objectives);

TYPED_TEST(ObjectiveConformance, ModelsTheConcept) {
  static_assert(mission::objective<TypeParam>);
  static_assert(mission::objective_for<TypeParam, plan_t, flight_t>);
}

// f does not grow with the injected mass nor with a shorter flight, and it responds to the payload, the injected
// mass or the time.
TYPED_TEST(ObjectiveConformance, ABetterFlightIsNoLargerF) {
  const TypeParam o{};
  EXPECT_GT(o.scale(), 0.0);
  EXPECT_FALSE(std::string_view(TypeParam::name).empty());
  const plan_t plan{vls1::make(), vls1::paper_pitch(), std::nullopt, 0.0};
  flight_t flight;
  flight.final_inertial.mass = 500.0;
  flight.final_time = 800.0;
  const double f = o.value(plan, flight);
  ASSERT_TRUE(std::isfinite(f));
  plan_t heavier = plan;  // more payload
  heavier.vehicle.payload_mass += 10.0;
  flight_t more_mass = flight, sooner = flight;
  more_mass.final_inertial.mass += 10.0;
  sooner.final_time -= 10.0;
  const double f_mass = o.value(plan, more_mass), f_time = o.value(plan, sooner);
  EXPECT_LE(f_mass, f);
  EXPECT_LE(f_time, f);
  EXPECT_TRUE(o.value(heavier, flight) != f || f_mass < f || f_time < f)
      << "the objective responds to none of payload, injected mass, time";
}

// --- start policies ---------------------------------------------------------------------------------------------

template <class S>
class StartPolicyConformance : public ::testing::Test {};
using start_policies = ::testing::Types<mission::from_pad, mission::from_state, mission::after_lower_flight<control::polynomial_pitch>>;
TYPED_TEST_SUITE(StartPolicyConformance, start_policies);

TYPED_TEST(StartPolicyConformance, ModelsTheConceptInEveryFormulation) {
  static_assert(mission::start_policy<TypeParam, dynamics::inertial_orbit_plane, vls1_t, environment_t>);
  static_assert(mission::start_policy<TypeParam, dynamics::planet_fixed, vls1_t, environment_t>);
  static_assert(mission::start_policy<TypeParam, dynamics::cartesian, vls1_t, environment_t>);
}

// Run time: the policies that fly nothing (after_lower_flight's lower flight is the hybrid tests').
template <class S>
class StartPolicyLaws : public ::testing::Test {};
using flightless_start_policies = ::testing::Types<mission::from_pad, mission::from_state>;
TYPED_TEST_SUITE(StartPolicyLaws, flightless_start_policies);

TYPED_TEST(StartPolicyLaws, PureAndReachable) {
  TypeParam s{};
  if constexpr (std::is_same_v<TypeParam, mission::from_state>)
    s.at = {100.0, at_perigee(200e3, 800e3, inclination, raan, arg_perigee, 0.0), 4};
  const auto v = vls1::make();
  const auto env = vls1::environment();
  const auto a = s.template start<dynamics::inertial_orbit_plane>(v, env, simulate::options{});
  const auto b = s.template start<dynamics::inertial_orbit_plane>(v, env, simulate::options{});
  EXPECT_TRUE(a.ok);
  ASSERT_EQ(a.at.has_value(), b.at.has_value());
  if (a.at) {
    EXPECT_EQ(a.at->time, b.at->time);
    EXPECT_EQ(a.at->first_phase, b.at->first_phase);
    EXPECT_EQ(a.at->state.position, b.at->state.position);
    EXPECT_EQ(a.at->state.velocity, b.at->state.velocity);
    if (a.at->first_phase > 0) {
      EXPECT_GT(a.at->state.mass, 0.0);  // resumed: with its own mass
    }
  }
}

// --- control parts ----------------------------------------------------------------------------------------------

using tangent_maker = control::linear_tangent (*)(std::span<const double>);
using tangent_program = mission::law_program<control::linear_tangent, tangent_maker>;
using table_program = missions::gto_demo::steering<5>;
using phased_t = mission::phased_program<mission::polynomial_pitch_program, tangent_program>;

tangent_program tangent() {
  return {[](std::span<const double> x) { return control::linear_tangent::from_parameters(x); },
          {0.0, -0.02, -5.0, -0.01}, {60.0, 0.02, 5.0, 0.01}, {1.0, 1e-3, 1.0, 1e-3}};
}

/// Each part with sample settings.
template <class P>
P sample_part() {
  return {};
}
template <>
mission::polynomial_pitch_program sample_part<mission::polynomial_pitch_program>() {
  mission::polynomial_pitch_program p;
  p.vertical_rise = vls1::vertical_rise;
  return p;
}
template <>
tangent_program sample_part<tangent_program>() {
  return tangent();
}
template <>
table_program sample_part<table_program>() {
  std::array<double, 10> lo{}, hi{}, typical{};
  for (std::size_t k = 0; k < 10; ++k) {  // pitch nodes, then yaw nodes [deg]
    lo[k] = -20.0;
    hi[k] = k < 5 ? 90.0 : 20.0;
    typical[k] = k < 5 ? 10.0 : 1.0;
  }
  return {missions::gto_demo::table_from_parameters<5>{}, lo, hi, typical};
}
template <>
phased_t sample_part<phased_t>() {
  return {sample_part<mission::polynomial_pitch_program>(), tangent(), 4};
}

template <class P>
class ControlPartConformance : public ::testing::Test {};
using control_parts = ::testing::Types<mission::payload_variable, mission::coast_variable<vls1::coast_index>,
                                       mission::final_burn_variable<4>, mission::launch_delay_variable,
                                       mission::polynomial_pitch_program, mission::costate_free_program,
                                       tangent_program, table_program, phased_t>;
TYPED_TEST_SUITE(ControlPartConformance, control_parts);

TYPED_TEST(ControlPartConformance, ModelsTheConcept) {
  static_assert(mission::control_part<TypeParam>);
  static_assert(mission::control_part_for<TypeParam, vls1_t>);
}

TYPED_TEST(ControlPartConformance, BoundsScalesAndNames) {
  const TypeParam p = sample_part<TypeParam>();
  const auto v = vls1::make();
  const auto lo = p.lower(v), hi = p.upper(v), s = p.scale(v);
  for (int k = 0; k < TypeParam::size; ++k) {
    const auto j = static_cast<std::size_t>(k);
    EXPECT_LE(lo[j], hi[j]) << k;
    EXPECT_GT(s[j], 0.0) << k;
    EXPECT_FALSE(std::string(p.name(k)).empty()) << k;
  }
}

/// A context 100 s into the flight, in vacuum, in the first sub-phase (inertial vectors filled).
control::steering_context<double> sample_context() {
  const auto c = at_perigee(200e3, 800e3, inclination, raan, arg_perigee, 0.0);
  control::steering_context<double> ctx{};
  ctx.t = 100.0;
  ctx.r = c.position.norm();
  ctx.up = c.position / ctx.r;
  ctx.u = c.velocity.dot(ctx.up);
  const Eigen::Vector3d horizontal = c.velocity - ctx.u * ctx.up;
  ctx.v = horizontal.norm();
  ctx.e_theta = horizontal / ctx.v;
  ctx.e_h = ctx.up.cross(ctx.e_theta);
  ctx.altitude = ctx.r - planet.radius();
  ctx.mu = planet.mu();
  ctx.burning = true;
  ctx.phase = 0;
  ctx.phase_start = 0.0;
  ctx.position = c.position;
  ctx.velocity = c.velocity;
  return ctx;
}

template <class Law>
dynamics::thrust_angles<double> angles_of(const Law& law, const control::steering_context<double>& c) {
  if constexpr (Law::extra_states > 0) {
    const auto e = control::start_extra(law, c);
    return law.angles(c, e.data());
  } else {
    return law.angles(c, static_cast<const double*>(nullptr));
  }
}

// The part's kind says what it does, and at its two bounds it does something different: nothing is skipped.
TYPED_TEST(ControlPartConformance, ItsKindActsOnTheFlight) {
  const TypeParam p = sample_part<TypeParam>();
  const auto model = vls1::make();
  const auto lo = p.lower(model), hi = p.upper(model);
  const simulate::initial_condition start{100.0, at_perigee(200e3, 800e3, inclination, raan, arg_perigee, 0.0), 4};
  if constexpr (TypeParam::kind == mission::control_kind::vehicle) {
    // the lift-off mass and the sub-phases' durations and drops of the vehicle as configured
    const auto signature = [&](const std::array<double, TypeParam::size>& x) {
      auto v = model;
      p.apply(x.data(), v);
      v.validate();
      double sum = v.liftoff_mass();
      boost::hana::for_each(v.elements, [&](const auto& el) { el.for_each_phase([&](const auto& ph) { sum += ph.duration + ph.drop_mass; }); });
      return sum;
    };
    EXPECT_NE(signature(lo), signature(hi));
  } else if constexpr (TypeParam::kind == mission::control_kind::steering) {
    const auto ctx = sample_context();
    const auto law_lo = p.law(lo.data(), model, start), law_hi = p.law(hi.data(), model, start);
    law_lo.validate();
    law_hi.validate();
    const auto a = angles_of(law_lo, ctx), b = angles_of(law_hi, ctx);
    ASSERT_TRUE(std::isfinite(a.pitch) && std::isfinite(a.yaw));
    EXPECT_TRUE(a.pitch != b.pitch || a.yaw != b.yaw);
    if constexpr (TypeParam::differentiable) {  // law_of in double is law
      const auto same = p.law_of(hi.data(), model, [](const auto& ph, std::size_t) { return ph.duration; },
                                 std::optional<simulate::initial_condition>(start));
      const auto c = angles_of(same, ctx);
      EXPECT_EQ(c.pitch, b.pitch);
      EXPECT_EQ(c.yaw, b.yaw);
    }
  } else {
    static_assert(TypeParam::kind == mission::control_kind::launch_delay);
    EXPECT_LT(p.delay(lo.data()), p.delay(hi.data()));
  }
}

// --- parameterisations: controls<Parts...> for a vehicle ---------------------------------------------------------

static_assert(mission::parameterisation_for<mission::direct_controls<vls1::coast_index>, vls1_t>);
static_assert(mission::parameterisation_for<missions::gto_demo::controls<5>, vehicles::gto_demo::type>);
static_assert(mission::parameterisation_for<mission::controls<mission::costate_free_program, mission::coast_variable<3>,
                                                              mission::final_burn_variable<4>>, vls1_t>);
static_assert(mission::parameterisation_for<mission::controls<phased_t, mission::payload_variable>, vls1_t>);

}  // namespace
