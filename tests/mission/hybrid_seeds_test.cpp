// Reliability defect 8: the hybrid method reaches the same optimum from any PSO seed. Without the fix, 6 of 30
// solves with seeds 1-10 did not converge on VLS-Alfa (mode (i) at its iteration limit, or infeasible after Newton
// shooting from a swarm best in a local minimum of ||c||), and mode (i)'s payload varied by 0.22 kg.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cmath>
#include <string>
#include <utility>

#include "direct_then_hybrid.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
namespace alfa = vehicles::vls_alfa;

constexpr int seeds = 20;  // 40 hybrid runs, about 15 s of CPU on 2 threads

struct spread {
  double lo = 1e300, hi = -1e300;
  void add(double v) {
    lo = std::min(lo, v);
    hi = std::max(hi, v);
  }
  [[nodiscard]] double width() const { return hi - lo; }
};

template <class Case>
void expect_same_optimum_from_every_seed(const std::string& name, typename Case::vehicle_type v, std::size_t coast_phase,
                                         double payload_guess, double coast_guess) {
  const Case d(std::move(v), coast_phase, payload_guess, coast_guess);
  ASSERT_TRUE(d.direct.converged()) << name;
  spread margin, zero_margin, depletion, modes;
  for (int seed = 1; seed <= seeds; ++seed) {
    mission::hybrid_options o;
    o.threads = 2;
    o.seed = static_cast<std::uint64_t>(seed);
    const auto h = test::hybrid_method(d, o);
    EXPECT_TRUE(h.converged()) << name << " seed " << seed << ": " << h.mode_i.message() << " / " << h.mode_ii.message();
    margin.add(h.margin);
    zero_margin.add(h.payload_zero_margin);
    depletion.add(h.payload_depletion);
    modes.add(h.payload_zero_margin - h.payload_depletion);
  }
  // Measured over seeds 1-20 (VLS-1, VLS-Alfa text reading): margin spread 1e-5 kg, zero-margin and depletion
  // payload spreads 2e-4 kg, modes (i) - (ii) 0.000-0.0033 kg. "The same optimum" is asserted at 0.01 kg, the
  // printed digit of docs/paper.md: mode (ii) stops at the noise floor of its gradient (the atmospheric flight is flown
  // again in each evaluation), which from a start 0.2 kg away left up to 0.014 kg; 0.01 kg is below that and 50x
  // above the seeds' spread.
  EXPECT_LT(margin.width(), 0.01) << name;
  EXPECT_LT(zero_margin.width(), 0.01) << name;
  EXPECT_LT(depletion.width(), 0.01) << name;
  EXPECT_LT(std::max(std::abs(modes.lo), std::abs(modes.hi)), 0.01) << name;
  // The hybrid method is at least as good as the direct one (the vacuum law is optimal in vacuum).
  EXPECT_GE(depletion.lo, d.direct.payload) << name;
}

TEST(HybridSeeds, Vls1ReachesTheSameOptimumFromEverySeed) {
  expect_same_optimum_from_every_seed<test::vls1_case>("VLS-1", vls1::make(), 3, 270.5, 347.71);
}

TEST(HybridSeeds, VlsAlfaReachesTheSameOptimumFromEverySeed) {
  expect_same_optimum_from_every_seed<test::vls_alfa_case>("VLS-Alfa", alfa::make(alfa::reading::from_text),
                                                           alfa::coast_phase, 200.0, 300.0);
}

}  // namespace
