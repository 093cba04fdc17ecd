// The mission layer's objectives and targets beyond the paper, on VLS-1: a fixed payload with maximum final mass
// (its zero-margin payload is the maximum payload), minimum time, and an elliptic target.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/mission/trade_factors.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;
using first = dynamics::inertial_orbit_plane;
constexpr std::size_t last = 4;  // VLS-1's 4th stage

using fixed_payload_controls =
    mission::controls<mission::coast_variable<vls1::coast_index>, mission::polynomial_pitch_program, mission::final_burn_variable<last>>;
template <class Objective>
using fixed_payload_problem =
    mission::trajectory_problem<first, vls1::type, atmosphere::us76, fixed_payload_controls, mission::circular_orbit, Objective>;

template <class Objective>
fixed_payload_problem<Objective> fixed_payload(double payload_kg) {
  auto v = vls1::make();
  v.payload_mass = payload_kg;
  return {v, vls1::environment(), fixed_payload_controls({}, {vls1::vertical_rise}, {0.7}), {500e3}, Objective{}};
}

using direct_problem = mission::max_payload_problem<first, vls1::type, atmosphere::us76, vls1::coast_index>;
direct_problem direct(const vls1::type& v = vls1::make()) { return {v, vls1::environment(), {500e3}, vls1::vertical_rise}; }

/// The direct method's optimum on VLS-1 (reading b) from the paper's parameters: 271.55 kg, the README's figure.
mission::payload_result<direct_problem> maximise(const direct_problem& p) {
  direct_problem::variables x0;
  x0 << 270.5, 347.71, 72.57 * deg, 31.47 * deg, -0.08 * deg;
  return mission::maximise_payload(p, x0);
}
const auto& direct_optimum() {
  static const auto r = maximise(direct());
  return r;
}

template <class Problem>
typename Problem::variables start_from_direct(const Problem& p) {
  const auto& d = direct_optimum();
  typename Problem::variables x;
  x << d.coast, d.beta[0], d.beta[1], d.beta[2], p.upper_bounds()[4];
  return x;
}

TEST(FixedPayload, ZeroMarginPayloadIsTheMaximumPayload) {
  const auto& d = direct_optimum();
  ASSERT_TRUE(d.converged()) << d.summary.message();
  EXPECT_NEAR(d.payload, 271.55, 0.005);  // the README's figure, to its printed digits
  // Margins at two payloads below the maximum; margin(payload) is nearly linear, so the secant through them finds
  // the payload at zero margin.
  double margin[2], payload[2] = {265.0, 270.0};
  for (int k = 0; k < 2; ++k) {
    const auto p = fixed_payload<mission::maximum_final_mass>(payload[k]);
    const auto s = mission::solve(p, start_from_direct(p));
    ASSERT_TRUE(s.converged()) << s.summary.message();
    const auto v = p.vehicle_at(s.x);
    margin[k] = mission::final_burn_variable<last>::margin(v);
    EXPECT_GT(margin[k], 0.0);
    // The dry mass stays the user's; the margin is propellant, and the cut-off event says so.
    EXPECT_EQ(v.element<last>().stage.dry_mass(), vls1::stage4.dry_mass);
    const auto f = p.fly(*p.plan_at(s.x));
    EXPECT_EQ(f.events()[f.events().size() - 2].kind, vehicle::event_kind::cutoff);
    EXPECT_NEAR(f.final_inertial.mass, payload[k] + vls1::stage4.dry_mass + margin[k], 1e-6);  // exact mass bookkeeping
  }
  const double zero_margin = payload[1] - margin[1] * (payload[1] - payload[0]) / (margin[1] - margin[0]);
  EXPECT_NEAR(zero_margin, d.payload, 0.1);  // the required 0.1 kg
}

TEST(MinimumTime, ReachesTheOrbitSoonerThanTheMaximumFinalMass) {
  const auto pm = fixed_payload<mission::maximum_final_mass>(250.0);
  const auto pt = fixed_payload<mission::minimum_time>(250.0);
  const auto sm = mission::solve(pm, start_from_direct(pm));
  const auto st = mission::solve(pt, start_from_direct(pt));
  ASSERT_TRUE(sm.converged()) << sm.summary.message();
  ASSERT_TRUE(st.converged()) << st.summary.message();
  const double t_mass = pm.fly(*pm.plan_at(sm.x)).final_time, t_min = pt.fly(*pt.plan_at(st.x)).final_time;
  EXPECT_LT(t_min, t_mass - 1.0);  // shorter by more than the 1 s the solver's tolerances could blur
  EXPECT_NEAR(st.f, t_min, 1e-9);
}

/// The direct method's controls to VLS-1's 300 x 800 km orbit, injected at perigee or anywhere, solved from the
/// circular optimum.
template <mission::injection_point Where>
auto solve_to_300_by_800_km() {
  using C = mission::direct_controls<vls1::coast_index>;
  using T = mission::elliptic_orbit<Where>;
  const mission::trajectory_problem<first, vls1::type, atmosphere::us76, C, T, mission::maximum_payload> p(
      vls1::make(), vls1::environment(), C({}, {}, {vls1::vertical_rise}), T{300e3, 800e3});
  return mission::solve(p, direct_optimum().x);
}

TEST(EllipticTarget, MaximumPayloadToA300By800KmOrbitInjectedAtPerigee) {
  const auto s = solve_to_300_by_800_km<mission::injection_point::at_perigee>();
  ASSERT_TRUE(s.converged()) << s.summary.message();
  // Residuals of 1 cm and 1e-4 m/s are ~0.2 m of semi-major axis: 10 m is far inside.
  EXPECT_NEAR(s.injected.perigee_altitude, 300e3, 10.0);
  EXPECT_NEAR(s.injected.apogee_altitude, 800e3, 10.0);
  const double nu = std::remainder(s.injected.true_anomaly, 2 * std::numbers::pi);
  EXPECT_NEAR(nu, 0.0, 1e-5);  // at perigee: u = 0 to 1e-4 m/s is 1e-5 rad of true anomaly here
  // Measured 307.15 kg (35.6 kg more than to the 500 km circle: the vehicle need not circularise). 0.01 kg is ten
  // times the optimum's spread between rtol 1e-8 and 1e-10.
  EXPECT_NEAR(-s.f, 307.15, 0.01);
}

TEST(EllipticTarget, AFreeInjectionPointGainsOverInjectingAtPerigee) {
  // The same orbit with the injection point free (energy and eccentricity, 2 residuals): a superset of the
  // at-perigee problem, so its optimum carries at least as much. The start, the circular optimum, is nearly circular:
  // with an |h| residual (flat at e = 0) this solve stalled at ||P g|| 0.17, 24 kg short.
  const auto s = solve_to_300_by_800_km<mission::injection_point::free>();
  ASSERT_TRUE(s.converged()) << s.summary.message();
  EXPECT_NEAR(s.injected.perigee_altitude, 300e3, 10.0);  // as above: residuals ~0.2 m of a, 10 m is far inside
  EXPECT_NEAR(s.injected.apogee_altitude, 800e3, 10.0);
  // Measured 307.20 kg, injected 2.61 deg past perigee: 0.05 kg above the at-perigee optimum, five times the
  // 0.01 kg band of either figure.
  EXPECT_NEAR(-s.f, 307.20, 0.01);
  const double nu = std::remainder(s.injected.true_anomaly, 2 * std::numbers::pi);
  // From this start and from the paper's parameters the optimum's true anomaly differs by 0.002 deg (2.6077, 2.6096):
  // the optimum is flat in it, so 0.05 deg, 25 times that spread.
  EXPECT_NEAR(nu / deg, 2.61, 0.05);
}

TEST(EvaluationFailure, NamesTheCauseAndReportsNoPayload) {
  // 60 t of payload: lift-off thrust/weight below 1, the vehicle sinks back onto the pad.
  auto x0 = direct_optimum().x;
  x0[0] = 60000.0;
  const auto r = mission::maximise_payload(direct(), x0);
  EXPECT_EQ(r.summary.status, decltype(r)::solver::status::evaluation_failed);
  EXPECT_NE(r.failure.find("ground impact"), std::string::npos) << r.failure;
  EXPECT_NE(r.failure.find("thrust/weight at lift-off 0."), std::string::npos) << r.failure;
}

TEST(TradeFactors, AgreeWithReoptimisationWithinTwoPercent) {
  const auto p = direct();
  const auto& d = direct_optimum();
  const auto table = mission::payload_trade_factors(p, d);
  ASSERT_EQ(table.size(), 4u);  // four stages (the coast has none)
  // The last stage's dry mass goes to orbit like the payload: exactly -1 kg/kg (2 %: the required bound).
  EXPECT_NEAR(table[3].per_dry_mass_kg, -1.0, 0.02);
  // Against re-optimising with the parameter changed by +-1 % (central difference of two optimisations; their
  // payloads are converged to ~1e-3 kg, ~1e-3 of the payload change).
  auto reoptimised = [&](auto&& change) {
    double payload[2];
    for (int k = 0; k < 2; ++k) {
      auto v = vls1::make();
      change(v, k == 0 ? 0.01 : -0.01);
      const auto r = maximise(direct(v));
      EXPECT_TRUE(r.converged()) << r.summary.message();
      payload[k] = r.payload;
    }
    return payload[0] - payload[1];
  };
  const double dry1 = vls1::stage1.dry_mass;
  const double by_dry1 = reoptimised([](auto& v, double r) { v.template element<0>().stage.structure_.dry_mass *= 1 + r; }) / (0.02 * dry1);
  EXPECT_NEAR(table[0].per_dry_mass_kg / by_dry1, 1.0, 0.02) << table[0].per_dry_mass_kg << " vs " << by_dry1;
  const double isp4 = vls1::stage4.isp_vacuum;
  const double by_isp4 = reoptimised([](auto& v, double r) { v.template element<4>().stage.engine.isp_vacuum *= 1 + r; }) / (0.02 * isp4);
  EXPECT_NEAR(table[3].per_isp_s / by_isp4, 1.0, 0.02) << table[3].per_isp_s << " vs " << by_isp4;
  const double f2 = p.model().element<1>().stage.engine.vacuum_thrust();
  const double by_thrust2 = reoptimised([](auto& v, double r) { v.template element<1>().stage.engine.mass_flow *= 1 + r; }) / (0.02 * f2);
  EXPECT_NEAR(table[1].per_thrust_n / by_thrust2, 1.0, 0.02) << table[1].per_thrust_n << " vs " << by_thrust2;
  for (const auto& t : table)
    std::printf("%s: %.4f kg/kg dry, %.4f kg/s Isp, %.5f kg/kg propellant, %.3e kg/N thrust\n", t.stage.c_str(), t.per_dry_mass_kg,
                t.per_isp_s, t.per_propellant_kg, t.per_thrust_n);
}

}  // namespace
