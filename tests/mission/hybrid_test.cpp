#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "direct_then_hybrid.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
namespace alfa = vehicles::vls_alfa;
using first = dynamics::inertial_orbit_plane;

using test::direct_then_hybrid;
using test::vls1_case;
using test::vls_alfa_case;

void expect_injected(const std::array<double, 3>& r) {
  EXPECT_LT(std::abs(r[0]), 10.0);  // the required 10 m and 0.01 m/s
  EXPECT_LT(std::abs(r[1]), 0.01);
  EXPECT_LT(std::abs(r[2]), 0.01);
}

TEST(HybridMethod, Vls1IsAtLeastAsGoodAsTheDirectMethodAndTheModesAgree) {
  const vls1_case d(vls1::make(), 3, 270.5, 347.71);
  ASSERT_TRUE(d.direct.converged());
  const auto h = test::hybrid_method(d);
  ASSERT_TRUE(h.converged()) << h.mode_i.message() << "\n" << h.mode_ii.message();
  expect_injected(h.residuals_i);
  expect_injected(h.residuals_ii);
  // The vacuum law is optimal in vacuum: the hybrid payload is not below the direct one by more than 0.1 %.
  EXPECT_GE(h.payload_depletion, 0.999 * d.direct.payload);
  // Mode (i) at the direct payload leaves a non-negative margin; its zero-margin payload is mode (ii)'s.
  EXPECT_GE(h.margin, 0.0);
  EXPECT_NEAR(h.payload_zero_margin, h.payload_depletion, 0.5);  // the required 0.5 kg
}

TEST(HybridMethod, VlsAlfaBothPropellantReadingsInject) {
  for (const auto reading : {alfa::reading::from_text, alfa::reading::as_printed}) {
    const vls_alfa_case d(alfa::make(reading), alfa::coast_phase, 200.0, 300.0);
    ASSERT_TRUE(d.direct.converged()) << alfa::to_string(reading);
    const auto h = test::hybrid_method(d);
    EXPECT_TRUE(h.mode_i.converged()) << alfa::to_string(reading) << ": " << h.mode_i.message();
    expect_injected(h.residuals_i);
    expect_injected(h.residuals_ii);
    EXPECT_GE(h.payload_depletion, 0.999 * d.direct.payload) << alfa::to_string(reading);
    EXPECT_NEAR(h.payload_zero_margin, h.payload_depletion, 0.5) << alfa::to_string(reading);
  }
}

// Direct then polish (no swarm): mode (i) shot and polished from the direct optimum continued into the costate-free
// law at the final burn's ignition reaches the hybrid method's optimum from that one start. Measured 2026-12-20:
// VLS-1 271.691 kg, VLS-Alfa 163.597 / 163.594 kg and 50.337 / 50.336 kg (modes (i) / (ii)), as the hybrid method.
template <class Vehicle, std::size_t CoastIndex>
void expect_polish_alone_finds_the_hybrid_optimum(const direct_then_hybrid<Vehicle, CoastIndex>& d, const char* name) {
  ASSERT_TRUE(d.direct.converged()) << name;
  const auto h = test::hybrid_method(d);
  const auto p = test::direct_then_polish(d);
  ASSERT_TRUE(p.converged()) << name << ": " << p.mode_i.message() << "\n" << p.mode_ii.message();
  EXPECT_EQ(p.starts, 1) << name;  // the continued start itself reaches the constraints
  EXPECT_EQ(p.swarm.evaluations, 0) << name;
  expect_injected(p.residuals_i);
  expect_injected(p.residuals_ii);
  // Both end on the same optimum: mode (ii)'s polish stops within 0.004 kg of it (hybrid_method's measurement over
  // seeds 1-20), mode (i)'s zero-margin payload is its secant's to the 1e-3 kg margin tolerance.
  EXPECT_NEAR(p.payload_depletion, h.payload_depletion, 0.004) << name;
  EXPECT_NEAR(p.payload_zero_margin, h.payload_zero_margin, 0.004) << name;
  EXPECT_NEAR(p.margin, h.margin, 0.004) << name;
}

TEST(HybridMethod, DirectThenPolishFindsTheHybridOptimumWithoutTheSwarm) {
  expect_polish_alone_finds_the_hybrid_optimum(vls1_case(vls1::make(), 3, 270.5, 347.71),
                                               "VLS-1");
  for (const auto reading : {alfa::reading::from_text, alfa::reading::as_printed}) {
    expect_polish_alone_finds_the_hybrid_optimum(
        vls_alfa_case(alfa::make(reading), alfa::coast_phase, 200.0, 300.0),
        alfa::to_string(reading));
  }
}

TEST(HybridMethod, SwarmIsIdenticalWithOneAndTwoThreads) {
  const vls1_case d(vls1::make(), 3, 270.5, 347.71);
  using P1 = mission::min_propellant_problem<first, vls1::type, atmosphere::us76, vls1::coast_index>;
  const P1 p(d.setup, d.direct.payload);
  auto o = optimize::particle_swarm<P1>::options::constriction();
  o.max_iterations = 30;
  o.c_scale << 1000.0, 10.0, 10.0;
  o.threads = 1;
  const auto one = optimize::particle_swarm<P1>(o).solve(p);
  o.threads = 2;
  const auto two = optimize::particle_swarm<P1>(o).solve(p);
  for (int k = 0; k < 4; ++k) EXPECT_EQ(one.x[k], two.x[k]);  // bit-identical
  EXPECT_EQ(one.f, two.f);
  EXPECT_EQ(one.evaluations, two.evaluations);
}

}  // namespace
