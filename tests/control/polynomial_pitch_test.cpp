#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lvtraj/control/pitch_table.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"

namespace {

using lvtraj::control::polynomial_pitch;
using lvtraj::units::deg;

const polynomial_pitch law = polynomial_pitch::from_degrees(6.0, 62.826, 605.436, 72.57, 31.47, -0.08);

TEST(PolynomialPitch, VerticalUntilTv) {
  EXPECT_EQ(law.pitch_at(0.0), std::numbers::pi / 2);
  EXPECT_EQ(law.pitch_at(6.0), std::numbers::pi / 2);
}

TEST(PolynomialPitch, KnotValues) {
  // Round-off only: the polynomials are evaluated at their own knots.
  EXPECT_NEAR(law.pitch_at(62.826), 31.47 * deg, 1e-14);
  EXPECT_NEAR(law.pitch_at(605.436), 0.0, 1e-14);
  EXPECT_NEAR(law.pitch_at(900.0), 0.0, 1e-14);  // held after the final burnout
}

TEST(PolynomialPitch, ContinuousAtEveryKnot) {
  for (const double t : {6.0, 62.826, 605.436}) {
    // A quadratic with |slope| < 2 deg/s moves by < 1e-9 rad over 1e-9 s on either side.
    EXPECT_NEAR(law.pitch_at(t - 1e-9), law.pitch_at(t + 1e-9), 1e-9) << t;
  }
}

TEST(PolynomialPitch, Beta1AndBeta3SetTheInitialRates) {
  const double h = 1e-6;
  // beta1 = 72.57 deg over (t_b1 - t_v): initial rate -beta1 / (t_b1 - t_v); forward difference error ~ b2 h.
  EXPECT_NEAR((law.pitch_at(6.0 + h) - law.pitch_at(6.0)) / h, -72.57 * deg / (62.826 - 6.0), 1e-6);
  EXPECT_NEAR((law.pitch_at(62.826 + h) - law.pitch_at(62.826)) / h, 0.08 * deg / (605.436 - 62.826), 1e-6);
}

TEST(PolynomialPitch, PitchRateIsTheDerivativeOfThePitch) {
  // Central differences of a quadratic are exact up to round-off: |beta| ~ 1.6 rad, so ~1e-16 / 1e-4 s = 1e-12 rad/s.
  const double h = 1e-4;
  for (const double t : {10.0, 40.0, 62.0, 100.0, 400.0, 600.0}) {
    EXPECT_NEAR(law.pitch_rate_at(t), (law.pitch_at(t + h) - law.pitch_at(t - h)) / (2 * h), 1e-10) << t;
  }
  // The segments' initial rates (Eq. 24: -beta1 / (t_b1 - t_v) and -beta3 / (t_bf - t_b1)), and no rate where
  // beta is held (vertical rise, after t_bf).
  EXPECT_NEAR(law.pitch_rate_at(6.0 + 1e-12), -72.57 * deg / (62.826 - 6.0), 1e-12);
  EXPECT_NEAR(law.pitch_rate_at(62.826 + 1e-12), 0.08 * deg / (605.436 - 62.826), 1e-12);
  EXPECT_EQ(law.pitch_rate_at(3.0), 0.0);
  EXPECT_EQ(law.pitch_rate_at(700.0), 0.0);
}

TEST(PitchTable, InterpolatesLinearlyAndHoldsItsEnds) {
  const lvtraj::control::pitch_table<3> t{{0.0, 10.0, 20.0}, {1.0, 0.5, 0.0}, 0.0};
  EXPECT_DOUBLE_EQ(t.pitch_at(-1.0), 1.0);
  EXPECT_DOUBLE_EQ(t.pitch_at(5.0), 0.75);
  EXPECT_DOUBLE_EQ(t.pitch_at(15.0), 0.25);
  EXPECT_DOUBLE_EQ(t.pitch_at(25.0), 0.0);
}

}  // namespace
