// The benchmark's three contestants compute the same thing, so that comparing their speed is honest:
//   (a) lvtraj's simulate::phase_rhs<dynamics::planet_fixed, us76, constant_drag_area, polynomial_pitch>,
//   (b) the flat hand-written flat::flat_rhs (benchmarks/baselines/flat_vls1.hpp),
//   (c) the run-time polymorphic oo::EquationsOfMotion (benchmarks/baselines/oo_vls1.hpp).
// Same derivative to 1e-12 relative at states along the flight in every phase (and in the Cartesian start-up chart),
// and the same final state to 1e-9 relative after a full flight from the pad, with the same step sequence.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <lvtraj/dynamics/cartesian.hpp>
#include <lvtraj/dynamics/planet_fixed.hpp>
#include <lvtraj/simulate/fly.hpp>
#include <lvtraj/vehicles/vls1.hpp>

#include "baselines/flat_vls1.hpp"
#include "baselines/oo_vls1.hpp"
#include "baselines/trajectory_points.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using pf = dynamics::planet_fixed;
using cart = dynamics::cartesian;
using pitch_type = control::polynomial_pitch;
template <class F>
using rhs_of = simulate::phase_rhs<F, atmosphere::us76, aero::constant_drag_area, pitch_type>;
template <class F>
using state_of = typename rhs_of<F>::state_type;

struct setup {
  vls1::type vehicle = vls1::make();
  dynamics::environment<atmosphere::us76> env = vls1::environment();
  pitch_type pitch = vls1::paper_pitch();
  std::vector<baselines::phase_type> phases = baselines::phases_of(vehicle);
  flat::vls1_vehicle flat_vehicle = flat::make_vls1();
  oo::LaunchVehicle oo_vehicle = oo::make_vls1();
  std::unique_ptr<oo::Steering> oo_pitch = oo::make_vls1_pitch();
  oo::Planet oo_planet;
  oo::US76Atmosphere oo_air;
};

/// |a - b| <= tol * max(|a|, |b|), per component.
template <class A, class B>
void expect_relative(const A& a, const B& b, int n, double tol, const char* what, double t) {
  for (int i = 0; i < n; ++i) {
    const double scale = std::max(std::abs(a[i]), std::abs(b[i]));
    EXPECT_LE(std::abs(a[i] - b[i]), tol * scale) << what << ", component " << i << " at t = " << t << ": " << a[i]
                                                  << " vs " << b[i];
  }
}

/// (a), (b) and (c) at one trajectory point of formulation F, each with that point's phase: equal to 1e-12 relative
/// (the three evaluate the same formulas; only the order of a few operations differs).
template <class F, class FlatRhs, class Point>
void expect_same_derivative(const setup& s, const Point& p, FlatRhs flat_rhs, const oo::Formulation& oo_formulation,
                            const oo::ForceModel& oo_forces, const std::string& chart) {
  const auto& ph = s.phases[static_cast<std::size_t>(p.phase)];
  state_of<F> x, dx_a;
  F::from_cartesian(p.state, p.t, s.env.planet, x);
  const rhs_of<F> a{&s.env, &ph.propulsion, ph.aero, &s.pitch, nullptr};
  a(x, dx_a, p.t);
  double dx_b[7];
  flat_rhs(x.data(), dx_b, p.t, s.flat_vehicle.phase[p.phase]);
  oo::State xo(x.data(), x.data() + 7), dx_c(7);
  const oo::EquationsOfMotion c(oo_formulation, oo_forces, s.oo_planet, *s.oo_vehicle.stages()[p.phase], nullptr);
  c(xo, dx_c, p.t);
  expect_relative(dx_b, dx_a, 7, 1e-12, ("flat vs lvtraj" + chart).c_str(), p.t);
  expect_relative(dx_c, dx_a, 7, 1e-12, ("OO vs lvtraj" + chart).c_str(), p.t);
}

TEST(Baselines, VehicleDataAreLvtrajs) {
  const setup s;
  ASSERT_EQ(s.phases.size(), static_cast<std::size_t>(flat::n_phases));
  ASSERT_EQ(s.oo_vehicle.stages().size(), s.phases.size());
  for (std::size_t k = 0; k < s.phases.size(); ++k) {
    const auto& a = s.phases[k];
    const auto& b = s.flat_vehicle.phase[k];
    const auto& c = *s.oo_vehicle.stages()[k];
    EXPECT_EQ(b.duration, a.duration) << "phase " << k;
    EXPECT_EQ(c.duration(), a.duration) << "phase " << k;
    EXPECT_EQ(b.vacuum_thrust, a.propulsion.vacuum_thrust) << "phase " << k;
    EXPECT_EQ(b.exit_area, a.propulsion.exit_area) << "phase " << k;
    EXPECT_EQ(b.mass_flow, a.propulsion.mass_flow) << "phase " << k;
    EXPECT_EQ(c.engine() != nullptr ? c.engine()->mass_flow() : 0.0, a.propulsion.mass_flow) << "phase " << k;
    EXPECT_EQ(c.engine() != nullptr ? c.engine()->thrust(0.0) : 0.0, a.propulsion.thrust(0.0)) << "phase " << k;
    EXPECT_EQ(c.engine() != nullptr ? c.engine()->thrust(5e4) : 0.0, a.propulsion.thrust(5e4)) << "phase " << k;
    EXPECT_EQ(b.cds, a.aero->cd_s) << "phase " << k;
    EXPECT_EQ(c.aerodynamics().drag_area(1.0), a.aero->cd_s) << "phase " << k;
    EXPECT_EQ(b.drop, a.drop_mass) << "phase " << k;
    EXPECT_EQ(c.dry_mass(), a.drop_mass) << "phase " << k;
  }
  EXPECT_EQ(s.flat_vehicle.liftoff_mass, s.vehicle.liftoff_mass());
  EXPECT_EQ(s.oo_vehicle.liftoff_mass(), s.vehicle.liftoff_mass());
  const auto pad = simulate::on_pad(s.env.planet, s.env.site, s.vehicle.liftoff_mass());
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(s.flat_vehicle.start[i], pad.position[i]);
    EXPECT_EQ(s.flat_vehicle.start[3 + i], pad.velocity[i]);
  }
  for (double t = 0.0; t < 700.0; t += 0.37) {
    EXPECT_EQ(flat::pitch(t, s.flat_vehicle.phase[0]), s.pitch.pitch_at(t)) << t;
    EXPECT_EQ(s.oo_pitch->pitch(t), s.pitch.pitch_at(t)) << t;
  }
  for (double h = -100.0; h < 1.2e6; h += 997.0) {
    const auto a = s.env.atmosphere.at(h);
    double p = 0, rho = 0;
    flat::us76::air(h, &p, &rho);
    const auto c = s.oo_air.properties(h);
    EXPECT_NEAR(p, a.pressure, 1e-14 * a.pressure) << h;
    EXPECT_NEAR(rho, a.density, 1e-14 * a.density) << h;
    EXPECT_EQ(c.pressure, a.pressure) << h;
    EXPECT_EQ(c.density, a.density) << h;
  }
}

TEST(Baselines, PlanetFixedDerivativesAgreeInEveryPhase) {
  const setup s;
  // every 7 s from 20 s (regular for the planet-fixed chart) and just before every phase end
  const auto pts = baselines::trajectory_points(s.vehicle, s.env, s.pitch, 20.0, 7.0, true);
  ASSERT_GT(pts.size(), 80u);
  std::vector<int> per_phase(s.phases.size(), 0);
  const auto oo_formulation = oo::make_formulation("planet_fixed");
  const oo::ForceModel oo_forces(s.oo_planet, s.oo_air, *s.oo_pitch);
  for (const auto& p : pts) {
    ++per_phase[static_cast<std::size_t>(p.phase)];
    expect_same_derivative<pf>(s, p, flat::flat_rhs, *oo_formulation, oo_forces, "");
  }
  for (std::size_t k = 0; k < per_phase.size(); ++k) EXPECT_GE(per_phase[k], 2) << "phase " << k;
}

TEST(Baselines, CartesianStartupDerivativesAgree) {
  const setup s;
  const auto pts = baselines::trajectory_points(s.vehicle, s.env, s.pitch, 0.25, 0.75, true);
  const auto oo_formulation = oo::make_formulation("cartesian");
  const oo::ForceModel oo_forces(s.oo_planet, s.oo_air, *s.oo_pitch);
  int n = 0;
  for (const auto& p : pts) {
    if (p.t > 30.0 && n > 0 && p.phase == 0) continue;  // the start-up chart is flown for the first seconds only
    expect_same_derivative<cart>(s, p, flat::flat_rhs_cartesian, *oo_formulation, oo_forces, " (Cartesian)");
    ++n;
  }
  EXPECT_GT(n, 30);
}

TEST(Baselines, ChartChangeAgrees) {
  const setup s;
  const auto pts = baselines::trajectory_points(s.vehicle, s.env, s.pitch, 8.0, 50.0, true);
  const auto oo_formulation = oo::make_formulation("planet_fixed");
  for (const auto& p : pts) {
    state_of<pf> a;
    pf::from_cartesian(p.state, p.t, s.env.planet, a);
    const double c[7] = {p.state.position[0], p.state.position[1], p.state.position[2], p.state.velocity[0],
                         p.state.velocity[1], p.state.velocity[2], p.state.mass};
    double b[7];
    flat::cartesian_to_planet_fixed(c, p.t, b);
    oo::State o(7);
    oo_formulation->from_cartesian({p.state.position, p.state.velocity, p.state.mass}, p.t, s.oo_planet, o);
    expect_relative(b, a, 7, 1e-12, "flat vs lvtraj (from Cartesian)", p.t);
    expect_relative(o, a, 7, 1e-12, "OO vs lvtraj (from Cartesian)", p.t);
    const bool lv = pf::regular(p.state, s.env.planet, 5.0);
    EXPECT_EQ(flat::horizontal_relative_speed(c) >= 5.0, lv) << p.t;
    EXPECT_EQ(oo_formulation->regular({p.state.position, p.state.velocity, p.state.mass}, s.oo_planet, 5.0), lv) << p.t;
  }
}

/// Final states agree to `tol` relative to max(|x|, 1): metres, radians (1e-9 rad), m/s and kg.
template <class A, class B>
void expect_same_final(const A& a, const B& b, double tol, const char* what) {
  for (int i = 0; i < 7; ++i) {
    const double scale = std::max({std::abs(a[i]), std::abs(b[i]), 1.0});
    EXPECT_LE(std::abs(a[i] - b[i]), tol * scale) << what << ", component " << i << ": " << a[i] << " vs " << b[i];
  }
}

/// The three flights of VLS-1 at tolerance `tol`, from the pad (t0 = 0) or from the benchmarks' common regular start.
struct three_flights {
  simulate::flight_result<7, vls1::type::max_events> a;
  flat::flight_result b;
  oo::FlightResult c;
};
/// `like_the_baselines`: lvtraj with the baselines' step control (odeint's own, steps across the atmosphere's kinks,
/// the start-up chart left at 5 m/s); otherwise lvtraj's defaults.
three_flights fly_all(double t0, double tol, bool like_the_baselines = false) {
  const auto env = vls1::environment();
  const auto pitch = vls1::paper_pitch();
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = tol;
  if (like_the_baselines) {
    o.controller = simulate::step_control::odeint;
    o.land_on_atmosphere_kinks = false;
    o.planet_fixed_min_horizontal_speed = 5.0;
  }
  flat::flight_options fo;
  fo.rtol = fo.atol = tol;
  oo::SimulationOptions oo_opt;
  oo_opt.relative_tolerance = oo_opt.absolute_tolerance = tol;
  const auto oo_sim = oo::make_vls1_simulator("planet_fixed", oo_opt);
  const auto oo_pitch = oo::make_vls1_pitch();
  if (t0 == 0.0) {
    return {simulate::fly<pf>(vls1::make(), env, pitch, o), flat::fly(flat::make_vls1(), fo),
            oo_sim.fly(oo::make_vls1(), *oo_pitch)};
  }
  const auto start = baselines::vls1_state_at(t0);
  const auto vehicle = baselines::vls1_resumed(t0);
  const double c0[6] = {start.position[0], start.position[1], start.position[2],
                        start.velocity[0], start.velocity[1], start.velocity[2]};
  const auto fv = flat::resume_vls1(t0, c0);
  const auto ov = oo::make_vls1(vls1::paper_payload, vls1::paper_coast, vls1::default_first_stage_exit_area, t0);
  // the resumed vehicles are the same numbers
  EXPECT_EQ(fv.liftoff_mass, vehicle.liftoff_mass());
  EXPECT_EQ(ov.liftoff_mass(), vehicle.liftoff_mass());
  EXPECT_EQ(fv.phase[0].duration, baselines::phases_of(vehicle)[0].duration);
  EXPECT_EQ(ov.stages()[0]->duration(), baselines::phases_of(vehicle)[0].duration);
  EXPECT_EQ(fv.phase[0].mass_flow, baselines::phases_of(vehicle)[0].propulsion.mass_flow);
  EXPECT_EQ(fv.phase[0].vacuum_thrust, baselines::phases_of(vehicle)[0].propulsion.vacuum_thrust);
  const oo::CartesianState oc{start.position, start.velocity, 0.0};
  return {simulate::fly<pf>(vehicle, env, pitch, o, simulate::initial_condition{t0, start}), flat::fly(fv, fo),
          oo_sim.fly(ov, *oo_pitch, t0, &oc)};
}

void expect_same_flight(const three_flights& f, double tol) {
  ASSERT_TRUE(f.a.ok());
  ASSERT_EQ(f.b.st, flat::status::ok);
  ASSERT_EQ(f.c.status, oo::FlightStatus::ok);
  EXPECT_EQ(f.b.t, f.a.final_time);
  EXPECT_EQ(f.c.final_time, f.a.final_time);
  expect_same_final(f.b.x, f.a.final_state, tol, "flat vs lvtraj");
  expect_same_final(f.c.final_state, f.a.final_state, tol, "OO vs lvtraj");
  // it is the VLS-1 flight docs/paper.md describes: about 500 km up at injection
  EXPECT_NEAR((f.a.final_state[pf::r] - earth::wgs84::equatorial_radius) / 1000.0, 498.5, 2.0);
}

// Integrated tightly (rtol = atol = 1e-12, integration error ~0.1 mm), the three give one trajectory: the same final
// state to 1e-9 relative, from the pad (each through its own Cartesian start-up chart) and from the common start.
TEST(Baselines, FullFlightsFromThePadAgree) { expect_same_flight(fly_all(0.0, 1e-12), 1e-9); }
TEST(Baselines, FullFlightsFromTheCommonStartAgree) {
  expect_same_flight(fly_all(baselines::common_start_time, 1e-12), 1e-9);
}

// At the benchmarks' tolerance (rtol = atol = 1e-9) from the common start, the OO baseline does lvtraj's arithmetic
// in lvtraj's order, so under the same step control (odeint's, which both baselines use) it takes exactly lvtraj's
// steps. The flat one rounds differently (sin/cos instead of tan,
// V instead of |v_rel|, ...); the step-size controller amplifies that at the kinks of the US76 layers (11, 20, 32,
// 47, 51 km), where most rejections happen, into a slightly different step sequence: the same trajectory to within
// the integration error, a few percent more or fewer right-hand sides. docs/performance.md compares per flight and per
// right-hand side. The integration error is measured against the flight at rtol 1e-13: a controller that keeps each
// accepted step's local error below rtol |x| has a global error of at most their sum, ~120 steps x 1e-9 = 1.2e-7
// relative (measured: lvtraj 2.7e-8, 18 cm, the flat baseline 8.4e-9; the two may agree far better than that by the
// chance of similar step sequences, but need not), so each lies within
// it of the reference and the two within twice it of each other.
TEST(Baselines, AtTheBenchmarkToleranceTheWorkIsComparable) {
  const auto f = fly_all(baselines::common_start_time, 1e-9, true);
  const auto reference = fly_all(baselines::common_start_time, 1e-13).a.final_state;
  constexpr double global_error = 120 * 1e-9;
  expect_same_flight(f, 2 * global_error);
  expect_same_final(f.a.final_state, reference, global_error, "lvtraj at 1e-9 vs at 1e-13");
  expect_same_final(f.b.x, reference, global_error, "flat at 1e-9 vs lvtraj at 1e-13");
  EXPECT_EQ(f.c.steps, f.a.steps);
  EXPECT_EQ(f.c.rejected_steps, f.a.rejected_steps);
  EXPECT_EQ(f.c.rhs_evaluations, f.a.rhs_evaluations);
  expect_same_final(f.c.final_state, f.a.final_state, 1e-12, "OO vs lvtraj at 1e-9");
  EXPECT_NEAR(static_cast<double>(f.b.rhs_evaluations) / static_cast<double>(f.a.rhs_evaluations), 1.0, 0.15);
}

}  // namespace
