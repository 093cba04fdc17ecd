// Path constraints, the kernel side: the peaks of the path quantities found between steps, and a fairing jettisoned
// on the free-molecular heat flux (simulate/path.hpp, vehicle/vehicle.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <string>

#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using simulate::path_quantity;
using vehicle::event_kind;

constexpr double fairing_mass = 150.0;      // [kg] a fairing for VLS-1 (the paper's has none)
constexpr double common_flux_limit = 1135;  // [W/m^2] the usual fairing-jettison heat flux

template <class Formulation = dynamics::inertial_orbit_plane>
auto fly(const vls1::type& v, const simulate::options& o) {
  return simulate::fly<Formulation>(v, vls1::environment(), vls1::paper_pitch(), o);
}

simulate::options tracking(double sample_interval = 0.0) {
  simulate::options o;
  o.track_path_peaks = true;
  o.sample_interval = sample_interval;
  return o;
}

/// q V_rel [W/m^2] of an inertial state, computed here from the US76 density (independent of the simulator).
double heat_flux_of(const dynamics::cartesian_state& c) {
  const auto env = vls1::environment();
  const double w = env.planet.rotation_rate();
  const Eigen::Vector3d v_rel = c.velocity - Eigen::Vector3d(-w * c.position.y(), w * c.position.x(), 0.0);
  const double rho = env.atmosphere.at<double>(c.position.norm() - env.planet.radius()).density;
  return 0.5 * rho * std::pow(v_rel.norm(), 3);  // q V = 0.5 rho V^3
}

const simulate::event_record<7>* find_event(std::span<const simulate::event_record<7>> events, event_kind kind) {
  for (const auto& e : events)
    if (e.kind == kind) return &e;
  return nullptr;
}

TEST(PathPeaks, OptInAndWithoutEffectOnTheFlight) {
  auto v = vls1::make();
  v.payload_fairing = {300.0, 100.0};  // a fixed-time fairing, as before the heat-flux rule
  const auto plain = fly(v, {});
  const auto tracked = fly(v, tracking());
  ASSERT_TRUE(plain.ok());
  ASSERT_TRUE(tracked.ok());
  EXPECT_FALSE(plain.peaks.has_value());
  ASSERT_TRUE(tracked.peaks.has_value());
  // Tracking only observes: the same steps, the same right-hand sides, bit for bit the same states and events.
  EXPECT_EQ(plain.steps, tracked.steps);
  EXPECT_EQ(plain.rhs_evaluations, tracked.rhs_evaluations);
  EXPECT_EQ(plain.final_state, tracked.final_state);
  ASSERT_EQ(plain.events().size(), tracked.events().size());
  for (std::size_t k = 0; k < plain.events().size(); ++k) {
    EXPECT_EQ(plain.events()[k].t, tracked.events()[k].t);
    EXPECT_EQ(plain.events()[k].mass_after, tracked.events()[k].mass_after);
  }
  EXPECT_EQ(find_event(tracked.events(), event_kind::fairing_jettison)->t, 100.0);
}

// The brute force: the largest dense sample 0.01 s apart. Its shortfall from the true maximum is at most the change
// of the quantity over one sample interval beside it: on each side of a peak the quantity is concave or linear
// here (smooth tops, and the kink of max q), so its slope towards the peak is at most the secant slope of the
// neighbouring interval. Both are measured on the same flight (samples do not change the steps), on the same
// interpolant; the refined peak may exceed that bound only by round-off between the two charts (1e-12 relative).
TEST(PathPeaks, RefinedPeaksBoundTheDenseSampledMaxima) {
  constexpr double dt_dense = 0.01;
  const auto res = fly(vls1::make(), tracking(dt_dense));
  ASSERT_TRUE(res.ok());
  const auto& peaks = *res.peaks;
  const auto law = vls1::paper_pitch();
  struct check {
    path_quantity q;
    double (*of)(const simulate::sample&, const control::polynomial_pitch&);
  };
  const check checks[] = {
      {path_quantity::dynamic_pressure, [](const simulate::sample& s, const control::polynomial_pitch&) { return s.dynamic_pressure; }},
      {path_quantity::heat_flux, [](const simulate::sample& s, const control::polynomial_pitch&) { return s.dynamic_pressure * s.relative_speed; }},
      {path_quantity::axial_acceleration, [](const simulate::sample& s, const control::polynomial_pitch&) { return s.axial_acceleration; }},
      // in-plane steering, due east: alpha = |beta - gamma_rel| up to the out-of-plane part of V_rel (~1e-4 rad,
      // from the Earth's rotation over ~10 km of down-range; allowed for below)
      {path_quantity::q_alpha, [](const simulate::sample& s, const control::polynomial_pitch& p) {
         return s.dynamic_pressure * std::abs(p.pitch_at(s.t) - s.flight_path_angle);
       }},
  };
  for (const auto& c : checks) {
    const auto& samples = res.samples;
    std::size_t k = 0;
    for (std::size_t i = 1; i < samples.size(); ++i)
      if (c.of(samples[i], law) > c.of(samples[k], law)) k = i;
    const double g = c.of(samples[k], law);
    const double left = k > 0 ? g - c.of(samples[k - 1], law) : 0.0;
    const double right = k + 1 < samples.size() ? g - c.of(samples[k + 1], law) : 0.0;
    double slack = 1e-12 * g;  // round-off between the formulation's chart and the samples' Cartesian one
    if (c.q == path_quantity::q_alpha) slack += 1e-4 * peaks.dynamic_pressure.value;  // the in-plane alpha above
    const auto& p = peaks[c.q];
    EXPECT_GE(p.value, g - slack) << to_string(c.q);
    if (c.q == path_quantity::axial_acceleration)  // at a burnout: a phase end, which the samples hold too
      EXPECT_NEAR(p.value, g, slack);
    else
      EXPECT_LE(p.value, g + std::max(left, right) + slack) << to_string(c.q);
    EXPECT_NEAR(p.t, samples[k].t, dt_dense) << to_string(c.q);
  }
  // Max q sits on the tropopause (US76: 11 km geopotential, 11 019.07 m geometric), where the density's
  // slope changes with the lapse rate: q rises below it and falls above it. 0.01 m: Brent's time tolerance
  // (2^-25 x 44 s) times the climb rate (~450 m/s) is ~1 mm.
  constexpr double r0 = 6356766.0, H = 11000.0;  // US76 Eq. 18: h = r0 H / (r0 - H)
  EXPECT_NEAR(peaks.dynamic_pressure.altitude, r0 * H / (r0 - H), 0.01);
  EXPECT_GT(peaks.dynamic_pressure.value, 70e3);  // 72 kPa at 44.4 s
  EXPECT_LT(peaks.dynamic_pressure.value, 75e3);
  EXPECT_NEAR(peaks.q_alpha.t, peaks.dynamic_pressure.t, 1e-3);  // alpha is smooth there: the kink of q dominates
}

// The peaks are found on the interpolant of the steps actually taken; they must not depend on which steps.
// Between the flights the states differ by the integration error (rtol 1e-10 per step, ~1 cm in position near max
// q after some 100 steps; dq/dh ~ q / 7 km, so ~1e-6 of q) and the interpolant by its h^4 error: 1e-6 relative.
// Times: the kink of max q is a sharp top (1 cm of altitude is 2e-5 s at 450 m/s): 1e-4 s; the smooth tops of the
// heat flux and the q alpha of later phases move by sqrt(2 x 1e-6 / (g''/g)) ~ 0.01 s for a 1e-6 change: 0.05 s.
TEST(PathPeaks, DoNotDependOnTheStepSize) {
  const auto reference = fly(vls1::make(), tracking());
  ASSERT_TRUE(reference.ok());
  const auto& ref = *reference.peaks;
  struct variant {
    double max_step, initial_step;
  };
  for (const auto [max_step, initial_step] : {variant{0.5, 0.05}, variant{1.0, 0.05}, variant{0.0, 1e-3}, variant{0.25, 1.0}}) {
    auto o = tracking();
    o.max_step = max_step;
    o.initial_step = initial_step;
    const auto res = fly(vls1::make(), o);
    ASSERT_TRUE(res.ok());
    for (std::size_t i = 0; i < simulate::path_quantity_count; ++i) {
      const auto q = static_cast<path_quantity>(i);
      EXPECT_NEAR((*res.peaks)[q].value, ref[q].value, 1e-6 * ref[q].value) << to_string(q) << " max_step " << max_step;
      EXPECT_NEAR((*res.peaks)[q].t, ref[q].t, q == path_quantity::dynamic_pressure ? 1e-4 : 0.05) << to_string(q);
    }
  }
  // The planet-fixed formulation starts in the Cartesian chart and switches: the same peaks (1e-6: as above).
  const auto pf = fly<dynamics::planet_fixed>(vls1::make(), tracking());
  ASSERT_TRUE(pf.ok());
  for (std::size_t i = 0; i < simulate::path_quantity_count; ++i) {
    const auto q = static_cast<path_quantity>(i);
    EXPECT_NEAR((*pf.peaks)[q].value, ref[q].value, 1e-6 * ref[q].value) << to_string(q);
  }
}

TEST(PathPeaks, AccelerationPeakIsTheThirdStageBurnoutExactly) {
  // T/m grows through every burn; the largest is the 3rd stage's at its burnout (77 m/s^2 against 36, 69 and the
  // 1st stage's). Stage 3 has no drag area and no nozzle exit area: the specific force is F_vac / m exactly.
  const auto v = vls1::make();
  const auto res = fly(v, tracking());
  ASSERT_TRUE(res.ok());
  const auto& a = res.peaks->axial_acceleration;
  const auto& burnout = res.events()[3];
  ASSERT_EQ(burnout.kind, event_kind::burnout);
  EXPECT_NEAR(burnout.t, vls1::stage1.burn_time + vls1::stage2.burn_time + vls1::stage3.burn_time, 1e-12);
  EXPECT_EQ(a.t, burnout.t);  // the phase end, landed on exactly
  const double m_burnout = v.payload_mass + v.element<4>().mass() + v.element<2>().stage.dry_mass();
  // 1e-13: the mass is integrated exactly by the 5th-order stepper (it is linear in t) up to the round-off of
  // ~200 steps
  EXPECT_NEAR(a.value, v.element<2>().stage.engine.vacuum_thrust() / m_burnout, 1e-13 * a.value);
}

TEST(PathPeaks, FirstStageBurnoutAccelerationIsThrustMinusDragOverMass) {
  // Up to the 1st-stage burnout only (phase_limit 1): the peak is at the burnout, in the atmosphere, so it is
  // (F_vac - p A_e - D cos alpha) / m, computed here from the burnout state by hand.
  const auto v = vls1::make();
  auto o = tracking();
  o.phase_limit = 1;
  const auto res = fly(v, o);
  ASSERT_TRUE(res.ok());
  const auto& bo = res.events()[1];
  ASSERT_EQ(bo.kind, event_kind::burnout);
  const auto env = vls1::environment();
  const auto& c = bo.inertial;
  const double w = env.planet.rotation_rate();
  const Eigen::Vector3d up = c.position.normalized();
  const Eigen::Vector3d horizontal = c.velocity - c.velocity.dot(up) * up;
  const double beta = vls1::paper_pitch().pitch_at(bo.t);
  const Eigen::Vector3d d = std::sin(beta) * up + std::cos(beta) * horizontal.normalized();  // no yaw
  const Eigen::Vector3d v_rel = c.velocity - Eigen::Vector3d(-w * c.position.y(), w * c.position.x(), 0.0);
  const auto air = env.atmosphere.at<double>(c.position.norm() - env.planet.radius());
  const auto& stage = v.element<0>().stage;
  const double thrust = stage.engine.vacuum_thrust() - air.pressure * stage.engine.exit_area;
  const double drag = 0.5 * air.density * v_rel.squaredNorm() * vls1::stage1.cd_s;  // Eq. 1
  const double expected = (thrust - drag * d.dot(v_rel.normalized())) / bo.mass_before;
  const auto& a = res.peaks->axial_acceleration;
  // the phase end: the peak is the last step end of the first stage, which the kernel lands on exactly; the pitch
  // knot t_b1 = 62.826 and the burnout 28900 / (28900 / 62.826) = 62.826000000000008 are one ulp apart, so the peak
  // may be recorded at either end of that sliver: one ulp of t.
  EXPECT_NEAR(a.t, bo.t, 2 * std::numeric_limits<double>::epsilon() * bo.t);
  EXPECT_NEAR(a.value, expected, 1e-12 * expected);  // the same model evaluated twice: round-off only
  EXPECT_LT(a.value, stage.engine.vacuum_thrust() / bo.mass_before);  // ambient pressure and drag both cost
}

TEST(HeatFluxFairing, JettisonedWhereTheFluxFallsThroughTheLimit) {
  auto v = vls1::make();
  v.payload_fairing = {fairing_mass, 0.0, common_flux_limit};
  const auto res = fly(v, tracking(0.01));
  ASSERT_TRUE(res.ok());
  const auto* e = find_event(res.events(), event_kind::fairing_jettison);
  ASSERT_NE(e, nullptr);
  // The located crossing, landed on by a re-taken step: the integrated state there has q V at the limit. 1e-6
  // relative: the crossing is found on the step's cubic Hermite interpolant, whose error in altitude (~1e-3 m
  // over a 2-3 s step at 115 km) moves q V by ~1e-7 of itself (scale height ~6 km).
  EXPECT_NEAR(heat_flux_of(e->inertial), common_flux_limit, 1e-6 * common_flux_limit);
  EXPECT_GT(e->t, res.peaks->heat_flux.t);  // after the flux peak (52 MW/m^2 at 56 s), not on the pad
  EXPECT_GT(e->t, 150.0);                   // ~160 s, 114 km
  EXPECT_LT(e->t, 170.0);
  EXPECT_DOUBLE_EQ(e->mass_before - e->mass_after, fairing_mass);  // dropped exactly there
  // The dense samples straddle it: above the limit just before, below just after (and the mass drops between).
  for (std::size_t k = 1; k < res.samples.size(); ++k) {
    const auto& s0 = res.samples[k - 1];
    const auto& s1 = res.samples[k];
    if (!(s0.t < e->t && s1.t > e->t)) continue;
    EXPECT_GT(s0.dynamic_pressure * s0.relative_speed, common_flux_limit);
    EXPECT_LT(s1.dynamic_pressure * s1.relative_speed, common_flux_limit);
    EXPECT_NEAR(s0.mass - s1.mass, fairing_mass + (s1.t - s0.t) * v.element<2>().stage.engine.mass_flow, 1e-9);  // round-off of 4.4 t
  }
  // Burnouts stay at the sums of the burn times, and the fairing is not carried to orbit.
  EXPECT_NEAR(res.events()[e - res.events().data() + 1].t,
              vls1::stage1.burn_time + vls1::stage2.burn_time + vls1::stage3.burn_time, 1e-12);  // sums of durations
  EXPECT_NEAR(res.final_inertial.mass, v.payload_mass + vls1::stage4.dry_mass, 1e-9);
}

TEST(HeatFluxFairing, NotBeforeItsEarliestTime) {
  auto v = vls1::make();
  v.payload_fairing = {fairing_mass, 170.0, common_flux_limit};  // the flux is below the limit by then
  const auto res = fly(v, {});
  ASSERT_TRUE(res.ok());
  const auto* e = find_event(res.events(), event_kind::fairing_jettison);
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->t, 170.0);
  EXPECT_LT(heat_flux_of(e->inertial), common_flux_limit);
  EXPECT_DOUBLE_EQ(e->mass_before - e->mass_after, fairing_mass);
}

TEST(HeatFluxFairing, KeptWhenTheFluxNeverExceedsTheLimit) {
  auto v = vls1::make();
  v.payload_fairing = {fairing_mass, 0.0, 1e9};  // above the 52 MW/m^2 peak: the rule never holds
  const auto res = fly(v, {});
  ASSERT_TRUE(res.ok());
  EXPECT_EQ(find_event(res.events(), event_kind::fairing_jettison), nullptr);
  EXPECT_NEAR(res.final_inertial.mass, v.payload_mass + fairing_mass + vls1::stage4.dry_mass, 1e-9);
}

TEST(HeatFluxFairing, MeaninglessLimitIsANamedError) {
  for (const double limit : {-1135.0, std::nan(""), std::numeric_limits<double>::infinity()}) {
    auto v = vls1::make();
    v.payload_fairing = {fairing_mass, 0.0, limit};
    try {
      (void)fly(v, {});
      ADD_FAILURE() << "no exception for heat_flux_limit = " << limit;
    } catch (const invalid_input& err) {
      EXPECT_EQ(err.parameter(), "vehicle.fairing.heat_flux_limit") << err.what();
    }
  }
}

}  // namespace
