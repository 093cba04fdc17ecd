#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "lvtraj/atmosphere/us76.hpp"

namespace {

using lvtraj::atmosphere::us76;

struct table_point {
  double geopotential_km, temperature, pressure, density;
};
// U.S. Standard Atmosphere 1976, Table I, at the layer bases (geopotential altitude).
constexpr std::array<table_point, 8> published{{{0.0, 288.15, 101325.0, 1.2250},
                                                {11.0, 216.65, 22632.1, 0.36392},
                                                {20.0, 216.65, 5474.89, 0.088035},
                                                {32.0, 228.65, 868.019, 0.013225},
                                                {47.0, 270.65, 110.906, 0.0014275},
                                                {51.0, 270.65, 66.9389, 8.6160e-4},
                                                {71.0, 214.65, 3.95642, 6.4211e-5},
                                                {84.852, 186.946, 0.373384, 6.9578e-6}}};

TEST(Us76, MatchesPublishedTableAtLayerBases) {
  // 0.1 %: the required bound; the table is printed to 5-6 significant digits, so agreement is ~1e-5.
  for (const auto& p : published) {
    const auto s = us76::layered(p.geopotential_km * 1000.0);
    EXPECT_NEAR(s.temperature / p.temperature, 1.0, 1e-3) << p.geopotential_km;
    EXPECT_NEAR(s.pressure / p.pressure, 1.0, 1e-3) << p.geopotential_km;
    EXPECT_NEAR(s.density / p.density, 1.0, 1e-3) << p.geopotential_km;
  }
}

TEST(Us76, GeometricAltitudeGoesThroughGeopotential) {
  const us76 a;
  // 11.019 km geometric is 11 km geopotential (US76 Eq. 18).
  EXPECT_NEAR(us76::geopotential(11019.1), 11000.0, 0.1);
  EXPECT_DOUBLE_EQ(a.at(11019.1).pressure, us76::layered(us76::geopotential(11019.1)).pressure);
  EXPECT_NEAR(a.at(0.0).speed_of_sound, 340.294, 1e-3);  // US76 Table I sea-level speed of sound
}

TEST(Us76, ContinuousAt86km) {
  const us76 a;
  const auto below = a.at(86000.0 - 1e-6), above = a.at(86000.0 + 1e-6);
  // 1e-9 relative: a 2-micrometre step changes density by ~ 2e-6 m / 5 km scale height = 4e-10.
  EXPECT_NEAR(above.density / below.density, 1.0, 1e-9);
  EXPECT_NEAR(above.pressure / below.pressure, 1.0, 1e-9);
}

TEST(Us76, UpperAtmosphereDecaysMonotonicallyAndContinuously) {
  const us76 a;
  double previous_rho = a.at(85000.0).density, previous_p = a.at(85000.0).pressure;
  for (double h = 85100.0; h <= 1'500'000.0; h += 100.0) {
    const auto s = a.at(h);
    ASSERT_GT(s.density, 0.0) << h;
    ASSERT_LT(s.density, previous_rho) << h;
    ASSERT_LT(s.pressure, previous_p) << h;
    // No jump larger than the local exponential decay over 100 m allows (scale height >= 5 km: < 2.1 %).
    ASSERT_GT(s.density / previous_rho, 0.979) << h;
    previous_rho = s.density;
    previous_p = s.pressure;
  }
  // Tabulated US76 density at 500 km and 1000 km, reproduced at the nodes.
  EXPECT_NEAR(a.at(500e3).density / 5.215e-13, 1.0, 1e-9);
  EXPECT_NEAR(a.at(1000e3).density / 3.561e-15, 1.0, 1e-9);
  EXPECT_LT(a.at(5000e3).density, 1e-20);
}

}  // namespace
