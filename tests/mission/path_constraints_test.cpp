// Path constraints on VLS-1 (reading b), direct method to the 500 km circle, maximum payload: a maximum-q
// limit at 80 % of the unconstrained optimum's peak holds within 0.5 % and costs
// payload; a q alpha limit likewise.
//
// VLS-1's solid motors cannot be throttled: the only way to lower its peak q is the steering. The paper's
// polynomial pitch (Eq. 24) falls monotonically from the vertical during the first stage, so its lowest peak q is
// the vertical first stage's, ~87 % of the optimum's: an 80 % limit is infeasible for it, and the optimiser says
// so. A piecewise-linear pitch table can pitch over sharply after a vertical climb (at a large angle of attack,
// wasting thrust while the vehicle is slow and low) and holds the limit.
#include <gtest/gtest.h>

#include <array>
#include <chrono>
#include <cstdio>
#include <numbers>
#include <limits>
#include <span>
#include <string>

#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;
using first = dynamics::inertial_orbit_plane;
using simulate::path_quantity;
using one_limit = mission::path_constraints<1>;

template <class Controls, class Path = mission::no_path_constraints>
using problem = mission::trajectory_problem<first, vls1::type, atmosphere::us76, Controls, mission::circular_orbit,
                                            mission::maximum_payload, mission::from_pad, Path>;

// The paper's family: [payload, coast, beta1..beta3].
using polynomial = mission::direct_controls<vls1::coast_index>;
polynomial polynomial_controls() { return polynomial({}, {}, {vls1::vertical_rise}); }

// A pitch table in the flight plane (yaw nodes held at 0 by their bounds): [payload, coast, pitch nodes, yaw nodes].
constexpr std::size_t nodes = 8;
using table_law = control::angle_table<nodes>;
using node_times = std::array<double, nodes>;
auto table_program(const node_times& times) {
  std::array<double, 2 * nodes> min{}, max{}, typical{};
  for (std::size_t k = 0; k < nodes; ++k) {
    min[k] = -10.0, max[k] = 90.0, typical[k] = 5.0;  // pitch [deg]: 5 deg is a typical change
    typical[nodes + k] = 1.0;                         // yaw [deg]: fixed at 0
  }
  return mission::make_law_program<table_law>(
      [times](std::span<const double> x) { return table_law::from_parameters(times, x, vls1::vertical_rise); }, min, max,
      typical);
}
using table = mission::controls<mission::payload_variable, mission::coast_variable<vls1::coast_index>,
                                decltype(table_program(node_times{}))>;
table table_controls(const node_times& times) { return table({}, {}, table_program(times)); }

template <class Problem>
simulate::path_peaks peaks_of(const Problem& p, const typename Problem::variables& x, simulate::options o) {
  o.track_path_peaks = true;
  return *p.fly(*p.plan_at(x), o).peaks;
}

one_limit limit_on(path_quantity q, double value) { return one_limit{{mission::path_limit{q, value}}}; }

template <class S>
void print(const char* what, const S& s, const simulate::path_peaks& pk, double wall_s) {
  const auto& q = pk.dynamic_pressure;
  const auto& qa = pk.q_alpha;
  std::printf("%s: payload %.3f kg, peak q %.1f Pa at %.2f s, %.0f m; peak q alpha %.1f Pa rad at %.2f s; %d iterations, %d flights, %.2f s\n",
              what, -s.f, q.value, q.t, q.altitude, qa.value, qa.t, s.summary.iterations, s.summary.function_evaluations, wall_s);
}

template <class Problem>
auto timed_solve(const Problem& p, const typename Problem::variables& x0, double& wall_s) {
  const auto t0 = std::chrono::steady_clock::now();
  auto s = mission::solve(p, x0);
  wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return s;
}

// Nodes every 15 s through the first stage (its burnout at 62.8 s), then through stages 2 and 3 (to 183.2 s), and
// one at 186 s that sets the fourth stage's pitch (held after the last node; the coast has no thrust).
const node_times table_nodes{15.0, 30.0, 45.0, 63.0, 100.0, 140.0, 185.0, 186.0};

const problem<polynomial>& polynomial_problem() {
  static const problem<polynomial> p(vls1::make(), vls1::environment(), polynomial_controls(), {500e3});
  return p;
}
double polynomial_wall_s = 0.0;  // the solve's wall time, for the printout
/// The direct method's optimum (the README's 271.55 kg), from the paper's parameters.
const auto& polynomial_optimum() {
  static const auto s = [] {
    problem<polynomial>::variables x0;
    x0 << 270.5, 347.71, 72.57 * deg, 31.47 * deg, -0.08 * deg;
    return timed_solve(polynomial_problem(), x0, polynomial_wall_s);
  }();
  return s;
}

TEST(MaximumQ, ThePolynomialPitchCannotHoldEightyPercent) {
  const auto& p = polynomial_problem();
  const auto& s0 = polynomial_optimum();
  ASSERT_TRUE(s0.converged()) << s0.summary.message();
  EXPECT_NEAR(-s0.f, 271.55, 0.005);  // the README's figure, to its printed digits
  const auto pk = peaks_of(p, s0.x, p.flight_options());
  print("polynomial, no limit", s0, pk, polynomial_wall_s);
  // Measured 71 775 Pa at 44.3 s, 11.0 km. The optimum's x is converged to ~1e-4 of its scales, which moves the
  // peak by far less than 0.1 %.
  EXPECT_NEAR(pk.dynamic_pressure.value, 71775.0, 72.0);
  const double limit = 0.8 * pk.dynamic_pressure.value;
  // The family's lowest peak q: beta1 = 0, beta2 = 90 deg keep the first stage vertical (Eq. 24: beta falls
  // monotonically from 90 deg to beta2 over the first stage; measured: q rises with beta1 and falls with beta2).
  auto vertical = s0.x;
  vertical[2] = 0.0, vertical[3] = std::numbers::pi / 2;
  const double floor_q = peaks_of(p, vertical, p.flight_options()).dynamic_pressure.value;
  std::printf("polynomial: lowest peak q (vertical first stage) %.1f Pa = %.4f of the optimum's\n", floor_q,
              floor_q / pk.dynamic_pressure.value);
  EXPECT_GT(floor_q, 1.05 * limit);  // measured 62 300 Pa, 8.5 % above the limit
  const problem<polynomial, one_limit> limited(vls1::make(), vls1::environment(), polynomial_controls(), {500e3}, {}, {},
                                               {}, limit_on(path_quantity::dynamic_pressure, limit));
  const auto s = mission::solve(limited, s0.x);
  std::printf("polynomial, q <= %.1f Pa: %s\n", limit, s.summary.message().c_str());
  EXPECT_EQ(s.summary.status, decltype(s.summary.status)::infeasible);  // a named status, never a wrong optimum
}

TEST(MaximumQ, APitchTableHoldsEightyPercentAndReportsThePayloadItCosts) {
  // Both optima in the same family, the free one started from the polynomial optimum's pitch at the nodes.
  const problem<table> free(vls1::make(), vls1::environment(), table_controls(table_nodes), {500e3});
  const auto& s0 = polynomial_optimum();
  const auto poly = polynomial_problem().plan_at(s0.x)->steering;
  problem<table>::variables x0 = problem<table>::variables::Zero();
  x0[0] = s0.x[0], x0[1] = s0.x[1];
  for (std::size_t k = 0; k < nodes; ++k) x0[2 + static_cast<int>(k)] = poly.pitch_at(table_nodes[k]) / deg;
  double wall_free = 0.0, wall = 0.0;
  const auto sf = timed_solve(free, x0, wall_free);
  ASSERT_TRUE(sf.converged()) << sf.summary.message();
  const auto pf = peaks_of(free, sf.x, free.flight_options());
  print("table, no limit", sf, pf, wall_free);
  // Measured 271.912 kg: the table is at least as good as the polynomial (it can hold the 4th stage's pitch).
  EXPECT_GT(-sf.f, -s0.f);

  const double limit = 0.8 * pf.dynamic_pressure.value;
  const problem<table, one_limit> limited(vls1::make(), vls1::environment(), table_controls(table_nodes), {500e3}, {}, {},
                                          {}, limit_on(path_quantity::dynamic_pressure, limit));
  const auto s = timed_solve(limited, sf.x, wall);
  ASSERT_TRUE(s.converged()) << s.summary.message();
  const auto pk = peaks_of(limited, s.x, limited.flight_options());
  print("table, q <= 80 %", s, pk, wall);
  const double q = pk.dynamic_pressure.value;
  EXPECT_LE(q, 1.005 * limit);  // the required 0.5 %
  // The limit is active: without it the optimum flies 25 % above it, so the constrained optimum sits on it (to the
  // inequality tolerance, 1e-8 of the limit).
  EXPECT_GE(q, 0.995 * limit);
  // Not an artefact of the peak search between steps: flown again with steps of at most 0.05 s (a q peak is
  // ~10 s wide), the peak is the same.
  auto dense = limited.flight_options();
  dense.max_step = 0.05;
  EXPECT_NEAR(peaks_of(limited, s.x, dense).dynamic_pressure.value / q, 1.0, 1e-6);  // the flights' rtol is 1e-10
  // nu = d payload / d (limit / limit) > 0: a higher limit would carry more payload.
  EXPECT_GT(s.summary.inequality_multipliers[0], 0.0);
  const double cost = s.f - sf.f;
  std::printf("payload cost of q <= 80 %% of %.1f Pa: %.3f kg (%.2f %%), multiplier %.1f kg per unit relative limit\n",
              pf.dynamic_pressure.value, cost, 100.0 * cost / -sf.f, s.summary.inequality_multipliers[0]);
  // Measured 28.276 kg. 0.3 kg: the limit is 80 % of the free optimum's peak, which is determined only to ~2e-4
  // (two starts gave 72 419 and 72 429 Pa for the same 271.91 kg: the payload is flat along directions that move
  // the peak), and the constrained payload moves by nu ~ 800 kg per unit relative limit, i.e. ~0.16 kg.
  EXPECT_NEAR(cost, 28.276, 0.3);
}

TEST(QAlpha, ThePolynomialPitchHoldsEightyPercentOfItsPeak) {
  const auto& p = polynomial_problem();
  const auto& s0 = polynomial_optimum();
  ASSERT_TRUE(s0.converged()) << s0.summary.message();
  const double free_peak = peaks_of(p, s0.x, p.flight_options()).q_alpha.value;  // measured 6 704 Pa rad at 44.3 s
  const double limit = 0.8 * free_peak;
  const problem<polynomial, one_limit> limited(vls1::make(), vls1::environment(), polynomial_controls(), {500e3}, {}, {},
                                               {}, limit_on(path_quantity::q_alpha, limit));
  double wall = 0.0;
  const auto s = timed_solve(limited, s0.x, wall);
  ASSERT_TRUE(s.converged()) << s.summary.message();
  const auto pk = peaks_of(limited, s.x, limited.flight_options());
  print("polynomial, q alpha <= 80 %", s, pk, wall);
  EXPECT_LE(pk.q_alpha.value, 1.005 * limit);  // the required 0.5 %
  EXPECT_GE(pk.q_alpha.value, 0.995 * limit);  // active: the free optimum is 25 % above it
  EXPECT_GT(s.summary.inequality_multipliers[0], 0.0);
  const double cost = s.f - s0.f;
  std::printf("payload cost of q alpha <= 80 %% of %.1f Pa rad: %.3f kg, multiplier %.2f kg per unit relative limit\n",
              free_peak, cost, s.summary.inequality_multipliers[0]);
  // Measured 1.228 kg. 0.05 kg: with nu ~ 14 kg per unit relative limit that is a 3.5e-3 shift of the limit, far
  // above the uncertainty of the free optimum's peak (~2e-4) and the optimality tolerance's effect (< 1e-3 kg).
  EXPECT_NEAR(cost, 1.228, 0.05);
}

}  // namespace

TEST(PathLimits, BadLimitsAreNamedErrorsAndInfinityIsNoLimit) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (const double bad : {0.0, -1.0, nan, -std::numeric_limits<double>::infinity()}) {
    try {
      limit_on(path_quantity::q_alpha, bad).validate();
      ADD_FAILURE() << "accepted a limit of " << bad;
    } catch (const invalid_input& e) {
      EXPECT_NE(std::string(e.what()).find("path_limit"), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find("> 0 (+inf: no limit)"), std::string::npos) << e.what();
    }
  }
  // +inf is an unused slot: valid, and g = -1 whatever the peak (even a peak never raised, -inf)
  mission::path_constraints<2> p{{mission::path_limit{path_quantity::dynamic_pressure, 50e3},
                                  mission::path_limit{path_quantity::heat_flux, std::numeric_limits<double>::infinity()}}};
  EXPECT_NO_THROW(p.validate());
  EXPECT_TRUE(p.limits_any());
  simulate::path_peaks peaks;
  peaks.dynamic_pressure.value = 60e3;
  const auto g = p.values(peaks);
  EXPECT_DOUBLE_EQ(g[0], 0.2);  // 60 / 50 - 1
  EXPECT_EQ(g[1], -1.0);        // heat flux unlimited, its peak -inf
  p.limits[0].limit = std::numeric_limits<double>::infinity();
  EXPECT_FALSE(p.limits_any());  // nothing to track
}
