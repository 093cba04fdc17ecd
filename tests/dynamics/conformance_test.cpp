// Conformance suites (manif style): every formulation and every atmosphere model passes the same typed tests.
#include <gtest/gtest.h>

#include <cmath>

#include "lvtraj/atmosphere/exponential.hpp"
#include "lvtraj/atmosphere/selectable.hpp"
#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/atmosphere/vacuum.hpp"
#include "lvtraj/dispersion/atmosphere.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"

namespace {

using namespace lvtraj;
using dynamics::cartesian_state;

const earth::spherical spherical_earth;
const cartesian_state sample{{4.1e6, -3.2e6, 4.4e6}, {-2100.0, 5300.0, 3100.0}, 1234.5};

template <class F>
class FormulationConformance : public ::testing::Test {};
using formulations = ::testing::Types<dynamics::cartesian, dynamics::inertial_orbit_plane, dynamics::planet_fixed>;
TYPED_TEST_SUITE(FormulationConformance, formulations);

TYPED_TEST(FormulationConformance, ModelsTheConcept) { static_assert(dynamics::formulation<TypeParam>); }

TYPED_TEST(FormulationConformance, RadiusAndRadialSpeedAreTheCartesianStates) {
  Eigen::Matrix<double, 7, 1> s;
  TypeParam::from_cartesian(sample, 0.0, spherical_earth, s);
  const double r = sample.position.norm();
  EXPECT_NEAR(TypeParam::radius(s), r, 1e-8);
  EXPECT_NEAR(TypeParam::radial_speed(s), sample.position.dot(sample.velocity) / r, 1e-9);
  EXPECT_EQ(s[TypeParam::size - 1], sample.mass);  // the mass is the last state
}

// Where a formulation may take over from the Cartesian chart (regular at v), it is not singular at v / 2.
TYPED_TEST(FormulationConformance, StartupChartPredicatesAgree) {
  if constexpr (TypeParam::startup_chart) {
    const double v_min = 50.0;  // simulate::options::planet_fixed_min_horizontal_speed's default
    for (const double scale : {1.0, 0.1, 0.02, 0.012}) {  // down to a few tens of m/s of horizontal speed
      cartesian_state c = sample;
      c.velocity *= scale;
      Eigen::Matrix<double, 7, 1> s;
      TypeParam::from_cartesian(c, 0.0, spherical_earth, s);
      if (TypeParam::regular(c, spherical_earth, v_min)) {
        EXPECT_FALSE(TypeParam::singular(s, 0.5 * v_min)) << scale;
      }
    }
    // rising vertically from the equator (no horizontal speed relative to the Earth, an equatorial orbit plane):
    // singular in both charts
    const double R = spherical_earth.radius();
    const cartesian_state pad{{R, 0.0, 0.0}, {10.0, spherical_earth.rotation_rate() * R, 0.0}, 1.0};
    EXPECT_FALSE(TypeParam::regular(pad, spherical_earth, v_min));
  }
}

TYPED_TEST(FormulationConformance, RoundTripsThroughCartesian) {
  for (const double t : {0.0, 1234.0}) {  // 1234 s: the Earth has turned (planet-fixed coordinates)
    Eigen::Matrix<double, 7, 1> s;
    TypeParam::from_cartesian(sample, t, spherical_earth, s);
    const auto back = TypeParam::to_cartesian(s, t, spherical_earth);
    // Round-off only: 1e-8 m on 7e6 m and 1e-11 m/s on 7e3 m/s are ~1e-15 relative.
    EXPECT_LT((back.position - sample.position).norm(), 1e-8);
    EXPECT_LT((back.velocity - sample.velocity).norm(), 1e-11);
    EXPECT_EQ(back.mass, sample.mass);
  }
}

TYPED_TEST(FormulationConformance, KinematicsAreAnOrthonormalFrameWithTheRightSpeeds) {
  Eigen::Matrix<double, 7, 1> s;
  TypeParam::from_cartesian(sample, 0.0, spherical_earth, s);
  const auto k = TypeParam::kinematics_of(s, 0.0, spherical_earth);
  constexpr double eps = 1e-12;  // round-off on unit vectors
  EXPECT_NEAR(k.up.norm(), 1.0, eps);
  EXPECT_NEAR(k.e_theta.norm(), 1.0, eps);
  EXPECT_NEAR(k.up.dot(k.e_theta), 0.0, eps);
  EXPECT_NEAR((k.e_h - k.up.cross(k.e_theta)).norm(), 0.0, eps);
  EXPECT_NEAR(k.r, sample.position.norm(), 1e-8);
  EXPECT_NEAR(k.v_inertial.norm(), sample.velocity.norm(), 1e-9);
  EXPECT_NEAR(std::hypot(k.u, k.v), sample.velocity.norm(), 1e-9);
  // The air moves with the Earth: |v_I - v_rel| = omega_E r cos(latitude).
  const double cos_lat = std::hypot(sample.position[0], sample.position[1]) / sample.position.norm();
  EXPECT_NEAR((k.v_inertial - k.v_relative).norm(), spherical_earth.rotation_rate() * k.r * cos_lat, 1e-9);
}

TYPED_TEST(FormulationConformance, GravityAloneGivesTheKeplerAcceleration) {
  // Push the state derivative of each formulation through its chart: the inertial acceleration is -mu r / r^3.
  Eigen::Matrix<double, 7, 1> s, ds;
  TypeParam::from_cartesian(sample, 0.0, spherical_earth, s);
  const auto k = TypeParam::kinematics_of(s, 0.0, spherical_earth);
  const dynamics::vec3<double> no_force = dynamics::vec3<double>::Zero();
  TypeParam::derivative(s, k, no_force, 2.0, spherical_earth, ds);
  // The state pushed by +-h along its derivative: the central difference of the inertial velocity is the
  // acceleration up to the chart's curvature, O(h^2); with h = 1 ms that is far below 1e-5 of g.
  const double h = 1e-3;
  Eigen::Matrix<double, 7, 1> sp = s + h * ds, sm = s - h * ds;
  const auto vp = TypeParam::to_cartesian(sp, h, spherical_earth).velocity, vm = TypeParam::to_cartesian(sm, -h, spherical_earth).velocity;
  const Eigen::Vector3d accel = (vp - vm) / (2 * h);
  const double r = sample.position.norm();
  const Eigen::Vector3d kepler = -spherical_earth.mu() / (r * r * r) * sample.position;
  EXPECT_LT((accel - kepler).norm(), 1e-5 * kepler.norm());
  EXPECT_EQ(ds[6], -2.0);
}

template <class A>
class AtmosphereConformance : public ::testing::Test {};
using atmospheres = ::testing::Types<atmosphere::us76, atmosphere::exponential, atmosphere::vacuum, atmosphere::selectable,
                                     dispersion::scaled_density<atmosphere::us76, 4>>;
TYPED_TEST_SUITE(AtmosphereConformance, atmospheres);

TYPED_TEST(AtmosphereConformance, ModelsTheConcept) { static_assert(atmosphere::model<TypeParam>); }

TYPED_TEST(AtmosphereConformance, KinksAscendInsideTheModel) {
  if constexpr (TypeParam::has_kinks) {
    const TypeParam a{};
    const auto kinks = a.kinks();
    for (std::size_t k = 0; k < kinks.size(); ++k) {
      EXPECT_GE(kinks[k], 0.0) << k;
      if (k > 0) {
        EXPECT_GT(kinks[k], kinks[k - 1]) << k;
      }
    }
  }
}

TYPED_TEST(AtmosphereConformance, NonNegativeNonIncreasingAndContinuous) {
  const TypeParam a{};
  auto prev = a.at(0.0);
  for (double h = 50.0; h <= 1.2e6; h += 50.0) {
    const auto s = a.at(h);
    ASSERT_GE(s.density, 0.0) << h;
    ASSERT_GE(s.pressure, 0.0) << h;
    ASSERT_GT(s.speed_of_sound, 0.0) << h;
    ASSERT_LE(s.density, prev.density) << h;
    ASSERT_LE(s.pressure, prev.pressure) << h;
    // continuity: 50 m change by less than 1 % (scale heights are >= 5 km)
    ASSERT_GE(s.density, 0.99 * prev.density) << h;
    prev = s;
  }
}

}  // namespace
