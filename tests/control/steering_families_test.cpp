// The steering families as functions: angles at known times, continuity at the nodes, the
// parameter layouts, bad input, and control::by_phase's dispatch and segment starts. Flights: steering_flight_test.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/control/by_phase.hpp"
#include "lvtraj/control/costate_free.hpp"
#include "lvtraj/control/inertial_plane_table.hpp"
#include "lvtraj/control/linear_tangent.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"
#include "lvtraj/control/primer_vector.hpp"

namespace {

using namespace lvtraj;
using control::steering_context;
using units::deg;

constexpr double mu = earth::wgs84::mu;
const double* const none = nullptr;  // the extra states of a law without any

/// A context at time t in sub-phase `phase` (started at `start`), at radius r on the inertial X axis, moving along
/// Y tilted by `inc` towards Z: up = X, e_theta = (0, cos inc, sin inc), e_h = up x e_theta.
steering_context<double> context(double t, std::size_t phase = 0, double start = 0.0, double r = 6.9e6, double inc = 0.3) {
  steering_context<double> c;
  c.t = t;
  c.r = r;
  c.u = 100.0;
  c.v = 7000.0;
  c.altitude = r - 6.378e6;
  c.mu = mu;
  c.burning = true;
  c.phase = phase;
  c.phase_start = start;
  c.up = Eigen::Vector3d(1, 0, 0);
  c.e_theta = Eigen::Vector3d(0, std::cos(inc), std::sin(inc));
  c.e_h = c.up.cross(c.e_theta);
  c.position = r * c.up;
  c.velocity = c.u * c.up + c.v * c.e_theta;
  return c;
}

const control::angle_table<3> table{{10.0, 20.0, 40.0}, {80 * deg, 60 * deg, 20 * deg}, {0.0, 4 * deg, -2 * deg}, 0.0};

TEST(AngleTable, InterpolatesPitchAndYawLinearly) {
  const auto a = table.angles(context(15.0), none);
  EXPECT_NEAR(a.pitch, 70 * deg, 1e-15);  // round-off of one interpolation
  EXPECT_NEAR(a.yaw, 2 * deg, 1e-15);
  const auto b = table.angles(context(30.0), none);
  EXPECT_NEAR(b.pitch, 40 * deg, 1e-15);
  EXPECT_NEAR(b.yaw, 1 * deg, 1e-15);
}

TEST(AngleTable, FreeInitialDirectionAndHeldEnd) {
  // No vertical rise: at lift-off the vehicle already points along the first node's direction.
  const auto a = table.angles(context(0.0), none);
  EXPECT_EQ(a.pitch, 80 * deg);
  EXPECT_EQ(a.yaw, 0.0);
  const auto z = table.angles(context(100.0), none);
  EXPECT_EQ(z.pitch, 20 * deg);
  EXPECT_EQ(z.yaw, -2 * deg);
}

TEST(AngleTable, OptionalVerticalRiseTurnsLinearlyToTheFirstNode) {
  auto t = table;
  t.vertical_rise = 6.0;
  for (const double s : {0.0, 3.0, 6.0}) {
    EXPECT_EQ(t.angles(context(s), none).pitch, std::numbers::pi / 2) << s;
    EXPECT_EQ(t.angles(context(s), none).yaw, 0.0) << s;
  }
  const auto mid = t.angles(context(8.0), none);  // half way from (6 s, 90 deg, 0) to (10 s, 80 deg, 0)
  EXPECT_NEAR(mid.pitch, 85 * deg, 1e-15);
  EXPECT_EQ(t.breakpoints()[0], 6.0);
  EXPECT_EQ(table.breakpoints()[0], -std::numeric_limits<double>::infinity());  // no rise: no kink in flight
}

TEST(AngleTable, ContinuousAtEveryNode) {
  auto t = table;
  t.vertical_rise = 6.0;
  for (const double b : t.breakpoints()) {
    const auto l = t.angles(context(b - 1e-9), none), r = t.angles(context(b + 1e-9), none);
    // |slope| <= 2.5 deg/s: the angles move by < 1e-10 rad over 2e-9 s; a jump would be a node value's size.
    EXPECT_NEAR(l.pitch, r.pitch, 1e-10) << b;
    EXPECT_NEAR(l.yaw, r.yaw, 1e-10) << b;
  }
}

TEST(AngleTable, ParameterLayoutRoundTrips) {
  using T = control::angle_table<3>;
  static_assert(T::parameter_count == 6);
  EXPECT_EQ(T::parameter_name(0), "pitch_node[0]_deg");
  EXPECT_EQ(T::parameter_name(5), "yaw_node[2]_deg");
  const std::array<double, 6> x = table.parameters();
  EXPECT_NEAR(x[1], 60.0, 1e-12);
  const T back = T::from_parameters(table.time, x);
  for (std::size_t k = 0; k < 3; ++k) {
    EXPECT_NEAR(back.pitch[k], table.pitch[k], 1e-15);  // deg -> rad -> deg round-off
    EXPECT_NEAR(back.yaw[k], table.yaw[k], 1e-15);
  }
  EXPECT_THROW((void)T::from_parameters(table.time, std::vector<double>(5, 0.0)), invalid_input);
  EXPECT_THROW((void)T::parameter_name(6), invalid_input);
}

TEST(AngleTable, RejectsBadInput) {
  auto t = table;
  t.time[2] = 20.0;  // not strictly increasing
  EXPECT_THROW(t.validate(), invalid_input);
  t = table;
  t.pitch[1] = 95 * deg;
  EXPECT_THROW(t.validate(), invalid_input);
  t = table;
  t.yaw[0] = std::nan("");
  EXPECT_THROW(t.validate(), invalid_input);
  t = table;
  t.vertical_rise = 10.0;  // must end before the first node
  EXPECT_THROW(t.validate(), invalid_input);
  try {
    t.validate();
  } catch (const invalid_input& e) {
    EXPECT_EQ(e.parameter(), "angle_table.time[0]");
  }
}

/// The unit thrust direction of angles a in c's local basis (dynamics::thrust_direction's Eqs. 3-9).
Eigen::Vector3d direction(const steering_context<double>& c, const dynamics::thrust_angles<double>& a) {
  return std::sin(a.pitch) * std::cos(a.yaw) * c.up + std::cos(a.pitch) * std::cos(a.yaw) * c.e_theta + std::sin(a.yaw) * c.e_h;
}

// A pad on the equator at longitude 0 (up = X, north = Z, east = Y) with nodes at 10, 20 and 40 s.
const earth::site equator_pad{0.0, 0.0, 0.0};
constexpr std::array<double, 3> plane_nodes{10.0, 20.0, 40.0};

TEST(InertialPlaneTable, WithoutYawTheThrustStaysInThePlaneOfTheLaunchAzimuth) {
  using T = control::inertial_plane_table<3, false>;
  const std::vector<double> x{80.0, 60.0, 20.0, 30.0};  // pitch nodes [deg], azimuth 30 deg
  const auto law = T::from_parameters(plane_nodes, x, 0.0, equator_pad);
  // The plane through the pad heading 30 deg east of north: normal = up x (cos 30 north + sin 30 east).
  const Eigen::Vector3d up(1, 0, 0), north(0, 0, 1), east(0, 1, 0);
  const Eigen::Vector3d n = up.cross(std::cos(30 * deg) * north + std::sin(30 * deg) * east);
  EXPECT_LT((law.normal - n).norm(), 1e-15);  // a few ulps of a unit vector
  for (const double t : {0.0, 15.0, 30.0, 100.0}) {
    const auto c = context(t, 0, 0.0, 6.9e6, 0.7);  // a context whose own orbit plane is not the law's
    const auto a = law.angles(c, none);
    const Eigen::Vector3d d = direction(c, a);
    EXPECT_NEAR(d.dot(n), 0.0, 1e-14) << t;  // in the plane to round-off
    // The pitch above the plane's horizontal (here up is in the plane): the table's value.
    EXPECT_NEAR(std::asin(d.dot(c.up)), control::detail::interpolate_linear(law.time, law.pitch, t), 1e-13) << t;
  }
  EXPECT_EQ(T::parameter_name(3), "azimuth_deg");
  EXPECT_NEAR(law.parameters()[3], 30.0, 1e-13);  // through radians and back: a few ulps
}

TEST(InertialPlaneTable, YawTurnsTheThrustOutOfTheFixedPlane) {
  using T = control::inertial_plane_table<3>;
  const std::vector<double> x{80.0, 60.0, 20.0, 0.0, 4.0, -2.0, 90.0};  // azimuth 90 deg: the equatorial plane
  const auto law = T::from_parameters(plane_nodes, x, 6.0, equator_pad);
  EXPECT_LT((law.normal - Eigen::Vector3d(0, 0, 1)).norm(), 1e-15);  // due east from the equator: normal = Z
  const auto c = context(30.0, 0, 0.0, 6.9e6, 0.7);
  const auto a = law.angles(c, none);
  const Eigen::Vector3d d = direction(c, a);
  EXPECT_NEAR(std::asin(d.dot(law.normal)), 1 * deg, 1e-13);  // half way from 4 to -2 deg at 30 s
  // Vertical up to the rise's end, as angle_table's.
  const auto v = law.angles(context(5.0), none);
  EXPECT_EQ(v.pitch, std::numbers::pi / 2);
  EXPECT_EQ(T::parameter_name(4), "yaw_node[1]_deg");
  EXPECT_THROW((void)T::from_parameters(plane_nodes, std::vector<double>(6, 0.0), 6.0, equator_pad), invalid_input);
  auto bad = x;
  bad[1] = 95.0;  // a pitch node beyond 90 deg
  EXPECT_THROW((void)T::from_parameters(plane_nodes, bad, 6.0, equator_pad), invalid_input);
}

TEST(LinearTangent, TanPitchIsLinearInTheTimeSinceThePhaseStarted) {
  const control::linear_tangent l{60 * deg, 0.01, 2 * deg, 0.01 * deg};
  for (const double tau : {0.0, 50.0, 100.0, 300.0}) {
    const auto a = l.angles(context(500.0 + tau, 2, 500.0), none);
    // Bryson & Ho 1975 sec. 2.7: tan(beta) = tan(beta_0) - c tau; round-off of tan and atan only.
    EXPECT_NEAR(std::tan(a.pitch), std::tan(60 * deg) - 0.01 * tau, 1e-13) << tau;
    EXPECT_NEAR(a.yaw, (2 + 0.01 * tau) * deg, 1e-15) << tau;
  }
}

TEST(LinearTangent, ParameterLayoutAndBadInput) {
  EXPECT_EQ(control::linear_tangent::parameter_name(1), "tan_pitch_rate_per_s");
  const auto l = control::linear_tangent::from_parameters(std::vector<double>{45.0, 0.002, 1.0, 0.0});
  EXPECT_NEAR(l.pitch0, 45 * deg, 1e-16);
  EXPECT_NEAR(l.parameters()[0], 45.0, 1e-13);
  EXPECT_THROW((void)control::linear_tangent::from_parameters(std::vector<double>{90.0, 0.0, 0.0, 0.0}), invalid_input);
  EXPECT_THROW((control::linear_tangent{0.0, std::nan(""), 0.0, 0.0}.validate()), invalid_input);
  EXPECT_THROW((control::linear_tangent{0.0, 0.0, 2.0, 0.0}.validate()), invalid_input);
}

TEST(AnglesAlong, InvertsThrustDirection) {
  const auto c = context(0.0);
  dynamics::kinematics<double> k;
  k.up = c.up;
  k.e_theta = c.e_theta;
  k.e_h = c.e_h;
  for (const double pitch : {-30 * deg, 0.0, 45 * deg, 89 * deg})
    for (const double yaw : {-60 * deg, 0.0, 10 * deg}) {
      const auto a = control::angles_along(c, dynamics::thrust_direction(k, dynamics::thrust_angles<double>{pitch, yaw}));
      EXPECT_NEAR(a.pitch, pitch, 1e-14);  // round-off of sin/cos and atan2/asin
      EXPECT_NEAR(a.yaw, yaw, 1e-14);
    }
}

TEST(PrimerVector, StartsAlongItsParametersAndScalesTheRateByTheOrbitalRate) {
  const control::primer_vector p{20 * deg, 5 * deg, {0.3, -1.2, 0.1}};
  const auto c = context(0.0);
  const auto e = p.initial_extra_at(c);
  const Eigen::Vector3d p0(e[0], e[1], e[2]), p_dot0(e[3], e[4], e[5]);
  EXPECT_NEAR(p0.norm(), 1.0, 1e-15);
  const auto a = p.angles(c, e.data());
  EXPECT_NEAR(a.pitch, 20 * deg, 1e-14);
  EXPECT_NEAR(a.yaw, 5 * deg, 1e-14);
  const double n0 = std::sqrt(mu / (c.r * c.r * c.r));
  EXPECT_NEAR(p_dot0.dot(c.e_theta) / n0, -1.2, 1e-12);
  EXPECT_NEAR(p_dot0.dot(c.e_h) / n0, 0.1, 1e-12);
}

TEST(PrimerVector, FollowsTheGravityGradient) {
  // p'' = mu / r^3 (3 r_hat r_hat^T - I) p: +2 n^2 p along the vertical, -n^2 p across it (Lawden).
  const control::primer_vector law{};
  const auto c = context(0.0);
  const double n2 = mu / (c.r * c.r * c.r);
  std::array<double, 6> d{};
  const std::array<double, 6> vertical{1, 0, 0, 0.1, 0.2, 0.3}, across{0, 0, 1, 0, 0, 0};
  law.derivative(c, vertical.data(), d.data());
  EXPECT_EQ(d[0], 0.1);  // p' rides along
  EXPECT_NEAR(d[3], 2 * n2, 1e-12 * n2);
  law.derivative(c, across.data(), d.data());
  EXPECT_NEAR(d[5], -n2, 1e-12 * n2);
  EXPECT_NEAR(d[3], 0.0, 1e-12 * n2);
}

TEST(PrimerVector, ParameterLayoutAndBadInput) {
  EXPECT_EQ(control::primer_vector::parameter_name(4), "rate_h");
  const auto p = control::primer_vector::from_parameters(std::vector<double>{10.0, -3.0, 0.0, -1.0, 0.5});
  EXPECT_NEAR(p.yaw0, -3 * deg, 1e-16);
  EXPECT_EQ(p.parameters()[4], 0.5);
  EXPECT_THROW((void)control::primer_vector::from_parameters(std::vector<double>{100.0, 0, 0, 0, 0}), invalid_input);
  EXPECT_THROW((control::primer_vector{0.0, 0.0, {0.0, std::nan(""), 0.0}}.validate()), invalid_input);
}

TEST(CostateFreeScaled, TakesZ0FromTheStateWhereItStarts) {
  const control::costate_free_scaled l{0.2, -1.7};
  const auto c = context(0.0);
  const auto e = l.initial_extra_at(c);
  const auto ref = control::costate_free::from_scaled(0.2, -1.7, c.r, c.v);
  EXPECT_EQ(e[0], ref.beta0);
  EXPECT_EQ(e[1], ref.z0);
  EXPECT_EQ(control::costate_free_scaled::parameter_name(1), "zhat0");
  EXPECT_NEAR(control::costate_free_scaled::from_parameters(l.parameters()).beta0, 0.2, 1e-16);
  EXPECT_THROW((control::costate_free_scaled{1.6, 0.0}.validate()), invalid_input);
}

// Two segments: a table up to sub-phase 1, a linear tangent law from sub-phase 2, then the primer law from 3.
using chain = control::by_phase<control::angle_table<3>, control::linear_tangent, control::primer_vector>;
const chain chained = control::make_by_phase({0, 2, 3}, table, control::linear_tangent{30 * deg, 0.002, 0.0, 0.0},
                                             control::primer_vector{10 * deg, 0.0, {0.0, -1.0, 0.0}});

TEST(ByPhase, LayoutOfTheExtraStates) {
  static_assert(chain::extra_states == 6 + 1);  // the primer's six, then the segment clock
  static_assert(chain::offset_of(2) == 0 && chain::clock == 6);
  static_assert(chain::needs_inertial_state);  // because of the primer
  static_assert(!control::by_phase<control::angle_table<3>, control::linear_tangent>::needs_inertial_state);
  static_assert(control::steering_law<chain>);
  // The inertial vectors are formed only while the primer flies: the table and the linear tangent do not pay.
  EXPECT_FALSE(control::needs_inertial_state_in(chained, 1));
  EXPECT_FALSE(control::needs_inertial_state_in(chained, 2));
  EXPECT_TRUE(control::needs_inertial_state_in(chained, 3));
  EXPECT_EQ(chained.breakpoints().size(), 4u);
  EXPECT_EQ(chained.breakpoints()[1], 10.0);
}

TEST(ByPhase, SwitchesExactlyAtTheFirstSubPhaseOfEachSegment) {
  EXPECT_EQ(chained.segment_of(0), 0u);
  EXPECT_EQ(chained.segment_of(1), 0u);
  EXPECT_EQ(chained.segment_of(2), 1u);
  EXPECT_EQ(chained.segment_of(7), 2u);
  std::array<double, chain::extra_states> extra{};
  // The same instant, t = 40 s, as the last moment of sub-phase 1 and the first of sub-phase 2.
  const auto end1 = chained.angles(context(40.0, 1, 30.0), extra.data());
  EXPECT_EQ(end1.pitch, 20 * deg);  // the table's last node
  const auto start2 = context(40.0, 2, 40.0);
  chained.on_phase_start(start2, extra.data());
  EXPECT_EQ(extra[chain::clock], 40.0);  // the segment's clock starts
  EXPECT_NEAR(chained.angles(start2, extra.data()).pitch, 30 * deg, 1e-15);  // the linear tangent's beta_0
  // 100 s later, in sub-phase 2 still, tau counts from the segment start.
  EXPECT_NEAR(std::tan(chained.angles(context(140.0, 2, 40.0), extra.data()).pitch), std::tan(30 * deg) - 0.2, 1e-13);
}

TEST(ByPhase, InitialisesALawsExtraStatesWhenItsSegmentStarts) {
  std::array<double, chain::extra_states> extra{};
  const auto c = context(300.0, 3, 300.0);
  chained.on_phase_start(c, extra.data());
  const auto p0 = control::primer_vector{10 * deg, 0.0, {0.0, -1.0, 0.0}}.initial_extra_at(c);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(extra[k], p0[k]) << k;
  EXPECT_NEAR(chained.angles(c, extra.data()).pitch, 10 * deg, 1e-14);
  // A later sub-phase of the same segment (after a coast, say) keeps the states the stepper carried.
  extra[0] = 0.5;
  chained.on_phase_start(context(900.0, 4, 900.0), extra.data());
  EXPECT_EQ(extra[0], 0.5);
  EXPECT_EQ(extra[chain::clock], 300.0);
  // The rates: the active primer's, the clock's zero.
  std::array<double, chain::extra_states> d{};
  chained.derivative(c, extra.data(), d.data());
  EXPECT_EQ(d[0], extra[3]);
  EXPECT_EQ(d[chain::clock], 0.0);
}

TEST(ByPhase, RejectsBadPhaseLists) {
  auto c = chained;
  c.first = {1, 2, 3};
  EXPECT_THROW(c.validate(), invalid_input);
  c.first = {0, 3, 3};
  EXPECT_THROW(c.validate(), invalid_input);
  c = chained;
  std::get<1>(c.laws).pitch0 = 2.0;  // a law's own check runs too
  EXPECT_THROW(c.validate(), invalid_input);
  EXPECT_NO_THROW(chained.validate());
}

}  // namespace
