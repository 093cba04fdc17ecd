// The steering families in flight: the primer-vector law against the costate-free law in the plane, a
// yawed table changing the orbit plane alike in all three formulations, by_phase switching and starting laws at
// sub-phase boundaries, and the existing laws flying bit-identically to the kernel before the steering context
// carried the phase and the inertial state.
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "lvtraj/atmosphere/vacuum.hpp"
#include "lvtraj/control/angle_table.hpp"
#include "lvtraj/control/by_phase.hpp"
#include "lvtraj/control/costate_free.hpp"
#include "lvtraj/control/linear_tangent.hpp"
#include "lvtraj/control/primer_vector.hpp"
#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
using units::deg;
namespace vls1 = vehicles::vls1;

// --- the primer law in the plane is the costate-free law -------------------------------------------------------

// The costate test's arc (costate_free_test.cpp): a restartable liquid upper stage in vacuum, 120 s burn, 400 s
// coast, 60 s burn, from a state inclined 0.3 rad with a radial speed.
struct upper_stage_arc {
  static constexpr double isp = 315.0, mdot = 23.8;
  decltype(vehicle::make_vehicle(300.0, vehicle::restart<vehicle::liquid_stage>{})) veh = vehicle::make_vehicle(
      300.0, vehicle::restart<vehicle::liquid_stage>{vehicle::make_stage<propulsion::liquid_engine>({mdot * 180.0, 500.0, isp, 180.0, 0.0}),
                                                     mdot * 120.0, 120.0, 400.0, 60.0});
  dynamics::environment<atmosphere::vacuum> env{earth::spherical(), {}, {}};
  double r0 = env.planet.radius() + 180e3, u0 = 600.0, v0 = 5200.0, inc = 0.3;
  simulate::initial_condition ic{0.0, {{r0, 0, 0}, {u0, v0 * std::cos(inc), v0 * std::sin(inc)}, 0.0}, 0};
};

// The primer law's parameters that reproduce costate_free {beta_0, z_0} at (r0, u0, v0): p(0) along beta_0 (unit),
// its turning rate psi_dot = v/r - beta_dot_0 (beta is measured from the rotating horizontal) with beta_dot_0 from
// Eq. 42, and |p|' from the zero range-angle costate, lambda_theta = u p_theta - v p_up - r p'_theta = 0 (the
// costate-free law's reduction, Eqs. 36-38 without lambda_theta).
control::primer_vector primer_equivalent(const control::costate_free& law, double r0, double u0, double v0) {
  const double c = std::cos(law.beta0), s = std::sin(law.beta0);
  const double beta_dot0 = v0 / r0 + law.z0 * c * c / (r0 * r0);              // Eq. 42
  const double psi_dot = v0 / r0 - beta_dot0;                                  // inertial turning rate of p
  const double rho_dot = ((u0 * c - v0 * s) / r0 - psi_dot * s) / c;            // from lambda_theta = 0
  const double n0 = std::sqrt(earth::wgs84::mu / (r0 * r0 * r0));
  // p' = rho_dot p_hat + psi_dot (h_hat x p_hat), p_hat = (sin beta, cos beta), h_hat x p_hat = (-cos beta, sin beta)
  return {law.beta0, 0.0, {(rho_dot * s - psi_dot * c) / n0, (rho_dot * c + psi_dot * s) / n0, 0.0}};
}

TEST(PrimerVectorFlight, InThePlaneItFliesTheCostateFreeLaw) {
  const upper_stage_arc arc;
  const auto cf = control::costate_free::from_scaled(12.0 * deg, -1.3, arc.r0, arc.v0);
  const auto primer = primer_equivalent(cf, arc.r0, arc.u0, arc.v0);
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-13;
  const auto a = simulate::fly<dynamics::inertial_orbit_plane>(arc.veh, arc.env, cf, o, arc.ic);
  const auto b = simulate::fly<dynamics::inertial_orbit_plane>(arc.veh, arc.env, primer, o, arc.ic);
  ASSERT_TRUE(a.ok() && b.ok());
  ASSERT_EQ(a.events().size(), b.events().size());
  constexpr int n = dynamics::inertial_orbit_plane::size;
  for (std::size_t k = 1; k < a.events().size(); ++k) {
    const auto& ea = a.events()[k];
    const auto& eb = b.events()[k];
    const Eigen::Vector3d up = eb.inertial.position.normalized();
    const Eigen::Vector3d h = eb.inertial.position.cross(eb.inertial.velocity).normalized();
    const Eigen::Vector3d e_theta = h.cross(up);
    const Eigen::Vector3d p(eb.state[n], eb.state[n + 1], eb.state[n + 2]);
    // Two integrations at rtol 1e-13 of one extremal over 580 s: they may differ by ~1e-13 relative per step
    // (observed 4e-13 deg, 3e-8 m, 5e-11 m/s). A law that is not the same extremal is off by degrees.
    EXPECT_NEAR(std::atan2(p.dot(up), p.dot(e_theta)) / deg, ea.state[n] / deg, 1e-9) << "event " << k;
    EXPECT_NEAR(std::asin(p.normalized().dot(h)) / deg, 0.0, 1e-12) << "event " << k;  // in the plane, to round-off
    EXPECT_LT((eb.inertial.position - ea.inertial.position).norm(), 1e-6) << "event " << k;
    EXPECT_LT((eb.inertial.velocity - ea.inertial.velocity).norm(), 1e-9) << "event " << k;
  }
}

// --- a yawed table changes the orbit plane, alike in every formulation ------------------------------------------

// VLS-1 steered by a pitch-and-yaw table through the paper's pitch program (sampled at six nodes, with its 6 s
// vertical rise), with a constant yaw from the first node on.
control::angle_table<6> vls1_table(double yaw) {
  const auto paper = vls1::paper_pitch();
  control::angle_table<6> t{{20.0, 40.0, 62.826, 150.0, 300.0, 605.436}, {}, {}, vls1::vertical_rise};
  for (std::size_t k = 0; k < 6; ++k) {
    t.pitch[k] = paper.pitch_at(t.time[k]);
    t.yaw[k] = yaw;
  }
  return t;
}

template <class F>
auto fly_table(double yaw) {
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-10;
  return simulate::fly<F>(vls1::make(), vls1::environment(), vls1_table(yaw), o);
}

TEST(YawSteering, ChangesTheInclinationAlikeInEveryFormulation) {
  const auto env = vls1::environment();
  const auto in_plane = fly_table<dynamics::cartesian>(0.0);
  const auto ref = fly_table<dynamics::cartesian>(5 * deg);
  const auto first = fly_table<dynamics::inertial_orbit_plane>(5 * deg);
  const auto second = fly_table<dynamics::planet_fixed>(5 * deg);
  ASSERT_TRUE(in_plane.ok() && ref.ok() && first.ok() && second.ok());
  const double i0 = dynamics::elements_of(in_plane.final_inertial, env.planet).inclination;
  const double i_yawed = dynamics::elements_of(ref.final_inertial, env.planet).inclination;
  // Due east from 2.3 deg S the orbit's inclination is the latitude's; 5 deg of yaw for the whole ascent turns the
  // plane by a few degrees (a plane change of ~ sin 5 deg times the ~8 km/s gained).
  EXPECT_NEAR(i0 / deg, 2.3, 0.2);
  EXPECT_GT(i_yawed / deg - i0 / deg, 1.0);
  for (const auto* other : {&first, &second}) {
    // At injection, the equivalence test's bounds (tests/dynamics/equivalence_test.cpp): 1 m and 1 mm/s at rtol
    // 1e-10; 1 mm/s in 8 km/s turns the plane by < 1e-5 deg.
    EXPECT_LT((other->final_inertial.position - ref.final_inertial.position).norm(), 1.0) << other->final_time;
    EXPECT_LT((other->final_inertial.velocity - ref.final_inertial.velocity).norm(), 1e-3) << other->final_time;
    EXPECT_NEAR(dynamics::elements_of(other->final_inertial, env.planet).inclination / deg, i_yawed / deg, 1e-5);
  }
}

// --- by_phase in flight ----------------------------------------------------------------------------------------

simulate::options tight() {
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-12;
  return o;
}

// The paper's program for the 1st stage (sub-phase 0), a linear tangent law from the 2nd stage's ignition on. It
// starts at 40 deg where the program ends at 31.47 deg: a switch a step late would add metres per second.
const control::linear_tangent upper_lt{40 * deg, 0.0015, 0.0, 0.0};

TEST(ByPhaseFlight, SwitchesLawsExactlyAtTheSubPhaseBoundary) {
  const auto chained = control::make_by_phase({0, 1}, vls1::paper_pitch(), upper_lt);
  const auto whole = simulate::fly<dynamics::cartesian>(vls1::make(), vls1::environment(), chained, tight());
  ASSERT_TRUE(whole.ok());
  // The same flight in two pieces: the paper's program alone up to the 1st-stage burnout, then the linear tangent
  // law alone, resumed there (its phase starts at the resume point).
  auto o1 = tight();
  o1.phase_limit = 1;
  const auto lower = simulate::fly<dynamics::cartesian>(vls1::make(), vls1::environment(), vls1::paper_pitch(), o1);
  ASSERT_TRUE(lower.ok());
  const auto& burnout = lower.events()[1];
  simulate::initial_condition ic{burnout.t, burnout.inertial, 1};
  ic.state.mass = burnout.mass_after;  // the 1st stage jettisoned
  auto o2 = tight();
  o2.phase_limit = 2;  // alone, the linear tangent law's clock restarts at every sub-phase: compare over one
  const auto upper = simulate::fly<dynamics::cartesian>(vls1::make(), vls1::environment(), upper_lt, o2, ic);
  ASSERT_TRUE(upper.ok());
  // The segment clock started at the burnout, exactly (a sum of durations), and runs on to injection.
  EXPECT_EQ(whole.final_state[dynamics::cartesian::size + decltype(chained)::clock], burnout.t);
  EXPECT_EQ(whole.events()[1].inertial.position, burnout.inertial.position);  // identical up to the switch
  // After it, only the step sequence differs (the resumed flight restarts with the initial step): two integrations
  // at 1e-12 of the 62 s of the 2nd burn in the atmosphere (observed 2e-5 m, 7e-7 m/s). A switch one step (~1 s)
  // early or late turns ~20 m/s^2 of thrust by 8.5 deg for that step: ~3 m/s.
  const auto& a = whole.events()[2].inertial;
  const auto& b = upper.events()[1].inertial;
  EXPECT_LT((a.position - b.position).norm(), 1e-3);
  EXPECT_LT((a.velocity - b.velocity).norm(), 1e-5);
}

TEST(ByPhaseFlight, StartsThePrimerLawWhereItsSegmentStarts) {
  // The paper's program up to the coast, the primer law for the coast and the 4th burn (sub-phases 3 and 4).
  const control::primer_vector primer{10 * deg, 0.0, {0.0, -1.0, 0.0}};
  const auto chained = control::make_by_phase({0, vls1::coast_index}, vls1::paper_pitch(), primer);
  const auto whole = simulate::fly<dynamics::inertial_orbit_plane>(vls1::make(), vls1::environment(), chained, tight());
  ASSERT_TRUE(whole.ok());
  const auto& coast_start = whole.events()[vls1::coast_index];  // the end of sub-phase 2
  simulate::initial_condition ic{coast_start.t, coast_start.inertial, vls1::coast_index};
  ic.state.mass = coast_start.mass_after;  // the 3rd stage jettisoned
  const auto resumed = simulate::fly<dynamics::inertial_orbit_plane>(vls1::make(), vls1::environment(), primer, tight(), ic);
  ASSERT_TRUE(resumed.ok());
  // Started from the same state with the same parameters, the two agree at injection to the integration error of
  // two flights at 1e-12 in vacuum (observed 7e-16 on the unit p, 2e-8 m, 3e-11 m/s). A primer started from another
  // state (a sub-phase late, or from its lift-off values) would point elsewhere by degrees.
  constexpr int n = dynamics::inertial_orbit_plane::size;
  for (int j = 0; j < 3; ++j) EXPECT_NEAR(whole.final_state[n + j], resumed.final_state[n + j], 1e-12) << j;
  EXPECT_LT((whole.final_inertial.position - resumed.final_inertial.position).norm(), 1e-5);
  EXPECT_LT((whole.final_inertial.velocity - resumed.final_inertial.velocity).norm(), 1e-8);
}

TEST(ByPhaseFlight, FliesTheHybridMethodsTwoLawsInOneFlight) {
  // The hybrid method's steering (mission/hybrid.hpp) as one law: the paper's program up to the coast, then the
  // costate-free law with scaled parameters, its z_0 taken from the state at the coast start.
  const control::costate_free_scaled vacuum{5 * deg, -1.2};
  const auto chained = control::make_by_phase({0, vls1::coast_index}, vls1::paper_pitch(), vacuum);
  const auto whole = simulate::fly<dynamics::inertial_orbit_plane>(vls1::make(), vls1::environment(), chained, tight());
  ASSERT_TRUE(whole.ok());
  const auto& coast_start = whole.events()[vls1::coast_index];
  simulate::initial_condition ic{coast_start.t, coast_start.inertial, vls1::coast_index};
  ic.state.mass = coast_start.mass_after;
  // The hybrid method's way: costate_free::from_scaled at (r_0, horizontal inertial speed v_0) of the resume state.
  const Eigen::Vector3d& R = ic.state.position;
  const double r0 = R.norm(), u0 = ic.state.velocity.dot(R) / r0;
  const double v0 = std::sqrt(ic.state.velocity.squaredNorm() - u0 * u0);
  const auto law = control::costate_free::from_scaled(vacuum.beta0, vacuum.zhat0, r0, v0);
  const auto resumed = simulate::fly<dynamics::inertial_orbit_plane>(vls1::make(), vls1::environment(), law, tight(), ic);
  ASSERT_TRUE(resumed.ok());
  constexpr int n = dynamics::inertial_orbit_plane::size;
  // As for the primer law above: two vacuum integrations at 1e-12 from one state (beta is O(1) rad).
  EXPECT_NEAR(whole.final_state[n], resumed.final_state[n], 1e-12);
  EXPECT_LT((whole.final_inertial.position - resumed.final_inertial.position).norm(), 1e-5);
  EXPECT_LT((whole.final_inertial.velocity - resumed.final_inertial.velocity).norm(), 1e-8);
}

// --- existing laws fly bit-identically -----------------------------------------------------------------------

// VLS-1 under the paper's pitch program, default options, and the costate-free arc above: the final states printed
// (%a) by the kernel on this toolchain (GCC 12, x86-64 SSE2, no FMA): first recorded at main 942735a, before the
// steering context grew, and checked bit-identical then; recorded again after the kernel's fixes (exact event
// masses: the final masses are now exactly 440 and 800 kg; the charts at singularities), which move the last bits;
// the Cartesian flight's again after the Cartesian kinematics changed (the horizontal velocity from r^2: roundoff
// that moves its end by 1e-9 relative, 5 mm, its integration error at this tolerance; the others kept every bit).
// A law that does not read the richer context must not change a bit. Flown with the step control they were recorded
// under (odeint's, steps across the atmosphere's kinks, the start-up chart left at 5 m/s): the default step
// control takes other steps.
simulate::options recorded_step_control() {
  simulate::options o;
  o.controller = simulate::step_control::odeint;
  o.land_on_atmosphere_kinks = false;
  o.planet_fixed_min_horizontal_speed = 5.0;
  return o;
}

template <class F>
void expect_bits(const dynamics::cartesian_state& c, const std::array<double, 7>& bits) {
  const std::array<double, 7> got{c.position[0], c.position[1], c.position[2], c.velocity[0], c.velocity[1], c.velocity[2], c.mass};
  for (std::size_t j = 0; j < 7; ++j) EXPECT_EQ(got[j], bits[j]) << F::name << " component " << j;
}

TEST(ExistingLaws, FlyBitIdenticallyToTheKernelBefore) {
  const auto fly_paper = [](auto formulation) {
    return simulate::fly<decltype(formulation)>(vls1::make(), vls1::environment(), vls1::paper_pitch(),
                                                 recorded_step_control())
        .final_inertial;
  };
  expect_bits<dynamics::inertial_orbit_plane>(
      fly_paper(dynamics::inertial_orbit_plane{}),
      {0x1.81876cac1f9dap+22, -0x1.4a42eaf2b878cp+21, -0x1.03d6df39fdf26p+18, 0x1.770d3c45d8d19p+11, 0x1.b4ccefec13f4ap+12,
       0x1.c706d67109a97p+6, 0x1.b88p+8});
  expect_bits<dynamics::planet_fixed>(
      fly_paper(dynamics::planet_fixed{}),
      {0x1.81876ca881c9fp+22, -0x1.4a42eaf572c79p+21, -0x1.03d6df38e9567p+18, 0x1.770d3c37c67b4p+11, 0x1.b4ccefe9a5d15p+12,
       0x1.c706d679d7f14p+6, 0x1.b88p+8});
  expect_bits<dynamics::cartesian>(
      fly_paper(dynamics::cartesian{}),
      {0x1.81876cabb318dp+22, -0x1.4a42eaf234ea3p+21, -0x1.03d6df39ac258p+18, 0x1.770d3c44baec3p+11, 0x1.b4ccefecd5eb5p+12,
       0x1.c706d67380836p+6, 0x1.b88p+8});
  const upper_stage_arc arc;
  const auto cf = control::costate_free::from_scaled(12.0 * deg, -1.3, arc.r0, arc.v0);
  const auto res = simulate::fly<dynamics::inertial_orbit_plane>(arc.veh, arc.env, cf, recorded_step_control(), arc.ic);
  expect_bits<dynamics::inertial_orbit_plane>(
      res.final_inertial, {0x1.5632e776560adp+22, 0x1.dd648e3a3c765p+21, 0x1.27598c14ec0bfp+20, -0x1.318264d00d59p+12,
                           0x1.137bfd934a658p+13, 0x1.54de81c784716p+11, 0x1.9p+9});
  EXPECT_EQ(res.final_state[dynamics::inertial_orbit_plane::size], 0x1.0e161f0177272p-2);  // beta at the end
}

}  // namespace
