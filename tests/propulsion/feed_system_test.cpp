// Feed systems (propulsion/feed_system.hpp: pump, gas generator, staged combustion, pressure feed), tanks and
// liquid stages built from their components: power balances, masses and named errors for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "l75_design.hpp"
#include "lvtraj/propulsion/cea/cea_lox_lh2.hpp"
#include "../simulate/expect_rejected.hpp"

namespace {

using namespace lvtraj;
using namespace lvtraj::propulsion;

const thermochemistry& ethanol() {
  static const thermochemistry th(cea::lox_ethanol);
  return th;
}

TEST(Pump, PowerIsMassFlowTimesPressureRiseOverDensityAndEfficiency) {
  const pump p{1141.0, 0.65};
  // 100 kg/s of LOX raised 70 bar: 100 * 7e6 / (1141 * 0.65) W, by hand 943.84 kW
  EXPECT_NEAR(p.power(100.0, 7e6), 943'841.4, 0.1);
}

TEST(GasGenerator, PowerBalanceIsClosedAndTheGeneratorFlowLowersTheIsp) {
  const auto d = lvtraj_test::l75_stage();
  const auto chamber = design_thrust_chamber(ethanol(), d.chamber);
  const auto e = d.cycle.close(chamber);
  // The requirement is 1e-8; the balance is linear in mdot_gg and solved in closed form, so only rounding is left.
  EXPECT_LT(std::abs(e.residual()), 1e-12);
  const double dp = 1.3 * 60e5 - 3e5;
  const double by_hand = e.oxidiser_mass_flow * dp / (1141.0 * 0.65) + e.fuel_mass_flow * dp / (789.0 * 0.60);
  EXPECT_NEAR(e.pump_power / by_hand, 1.0, 1e-14);  // the pumps move the chamber's and the generator's flow
  EXPECT_NEAR(e.turbine_power / (e.generator_mass_flow * d.cycle.drive.specific_work(20.0)), 1.0, 1e-14);
  // flows add up: tanks = chamber + generator, and the generator burns fuel-rich, so the engine MR is lower
  EXPECT_NEAR((e.oxidiser_mass_flow + e.fuel_mass_flow) / e.mass_flow(), 1.0, 1e-14);
  EXPECT_LT(e.mixture_ratio(), chamber.design.mixture_ratio);
  // the generator takes a few percent of the flow (open cycles: 1-5 %, RPE ch. 11)
  const double fraction = e.generator_mass_flow / e.mass_flow();
  EXPECT_GT(fraction, 0.005);
  EXPECT_LT(fraction, 0.05);
  // ... and its exhaust leaves slower than the chamber's, so the engine Isp is below the chamber's: the mass-flow
  // weighted mean of the two
  EXPECT_LT(e.exhaust_velocity, chamber.vacuum_isp() * earth::standard_gravity);
  EXPECT_LT(e.vacuum_isp(), chamber.vacuum_isp());
  const double mean = (chamber.mass_flow * chamber.vacuum_isp() + e.generator_mass_flow * e.exhaust_velocity / earth::standard_gravity) / e.mass_flow();
  EXPECT_NEAR(e.vacuum_isp() / mean, 1.0, 1e-14);
  std::printf("L75-class cycle: chamber Isp_vac %.2f s, engine %.2f s, generator flow %.2f %% (%.3f kg/s), pump power %.1f kW, "
              "engine MR %.3f\n", chamber.vacuum_isp(), e.vacuum_isp(), 100 * fraction, e.generator_mass_flow,
              e.pump_power / 1e3, e.mixture_ratio());
  // the kernel's engine at any ambient pressure: F_vac - p A_e over the total flow
  const auto k = e.kernel_engine<liquid_engine>();
  EXPECT_NEAR(k.vacuum_thrust() / e.vacuum_thrust(), 1.0, 1e-14);
  EXPECT_EQ(k.exit_area, chamber.exit_area);
}

// An RS-25-like staged-combustion engine (Pc 206 bar, MR 6.03; turbomachinery values assumed, typical of RPE
// chs. 10-11: hydrogen-rich preburner gas at 1000 K, cp 8 kJ/(kg K), gamma 1.37).
staged_combustion rs25_like_cycle(double preburner_temperature) {
  staged_combustion sc;
  sc.oxidiser_pump = {1141.0, 0.70};
  sc.fuel_pump = {70.8, 0.75};  // LH2 at 20 K
  sc.drive = {preburner_temperature, 8000.0, 1.37, 0.75};
  sc.preburner_mixture_ratio = 0.9;
  sc.oxidiser_tank_pressure = 3e5;
  sc.fuel_tank_pressure = 2e5;
  return sc;
}

TEST(StagedCombustion, DischargePressureClosesTheBalanceAndNothingIsDumped) {
  thrust_chamber_design d;
  d.chamber_pressure = 206.4e5;
  d.mixture_ratio = 6.03;
  d.area_ratio = 69.0;
  d.vacuum_thrust = 2.28e6;
  d.cstar_efficiency = 0.99;
  d.thrust_coefficient_efficiency = 0.98;
  const auto chamber = design_thrust_chamber(thermochemistry(cea::lox_lh2), d);
  const auto e = rs25_like_cycle(1000.0).close(chamber);
  // The required bound is 1e-8; the bisection stops at 1e-12 of the pump power.
  EXPECT_LT(std::abs(e.residual()), 1e-12);
  EXPECT_GT(e.pump_discharge_pressure, 1.2 * 1.2 * 206.4e5);  // above the preburner and the injector
  EXPECT_NEAR(e.turbine_pressure_ratio, e.pump_discharge_pressure / (1.2 * 1.2 * 206.4e5), 1e-12);
  // closed cycle: the preburner gas ends in the chamber, so the engine is the chamber
  EXPECT_EQ(e.generator_mass_flow, 0.0);
  EXPECT_NEAR(e.vacuum_isp() / chamber.vacuum_isp(), 1.0, 1e-15);
  EXPECT_NEAR(e.mixture_ratio() / 6.03, 1.0, 1e-14);
  // a hotter preburner gives more work per kg, so the balance needs less pump pressure
  const auto hot = rs25_like_cycle(1100.0).close(chamber);
  EXPECT_LT(hot.pump_discharge_pressure, e.pump_discharge_pressure);
  std::printf("RS-25-like staged combustion: pump discharge %.0f bar, turbine PR %.2f, turbine flow %.1f kg/s, "
              "pump power %.1f MW\n", e.pump_discharge_pressure / 1e5, e.turbine_pressure_ratio, e.turbine_mass_flow,
              e.pump_power / 1e6);
  // too cold a preburner cannot drive the pumps at any pressure: a named error, not a hang
  expect_rejected([&] { (void)rs25_like_cycle(150.0).close(chamber); }, "staged_combustion.turbine.inlet_temperature");
  auto rich = rs25_like_cycle(1000.0);
  rich.preburner_mixture_ratio = 7.0;
  expect_rejected([&] { (void)rich.close(chamber); }, "staged_combustion.preburner_mixture_ratio");
}

TEST(PressureFed, TanksHoldTheFeedPressureAndTheEngineIsTheChamber) {
  auto d = lvtraj_test::l75_stage();
  const auto chamber = design_thrust_chamber(ethanol(), d.chamber);
  const auto e = pressure_fed{1.3}.close(chamber);
  EXPECT_EQ(e.generator_mass_flow, 0.0);
  EXPECT_NEAR(e.vacuum_isp() / chamber.vacuum_isp(), 1.0, 1e-15);  // the same product, rounded differently
  EXPECT_EQ(e.oxidiser_tank_pressure, 1.3 * 60e5);
  EXPECT_EQ(e.residual(), 0.0);
}

TEST(Tanks, VolumesHoldThePropellantAndWallsFollowThePressure) {
  const auto d = lvtraj_test::l75_stage().tanks;
  const auto t = d.tanks(1.5, 3e5, 3e5);
  // V rho / (1 + ullage) summed over both tanks is the load; the split is MR : 1
  EXPECT_NEAR(t[0].volume * 1141.0 / 1.03 + t[1].volume * 789.0 / 1.03, 6900.0, 1e-9);
  EXPECT_NEAR((t[0].volume * 1141.0) / (t[1].volume * 789.0), 1.5, 1e-13);
  // Geometry: domes + cylinder hold the volume exactly
  for (const auto& k : t) {
    const double r = k.radius();
    EXPECT_NEAR(4.0 / 3.0 * std::numbers::pi * r * r * r + std::numbers::pi * r * r * k.cylinder_length(), k.volume, 1e-12);
  }
  // Membrane thickness t = SF p r / sigma: linear in pressure once above the minimum gauge
  const auto hi = d.tanks(1.5, 40e5, 40e5), higher = d.tanks(1.5, 80e5, 80e5);
  EXPECT_NEAR(higher[0].cylinder_thickness() / hi[0].cylinder_thickness(), 2.0, 1e-13);
  EXPECT_NEAR(hi[0].cylinder_thickness(), 1.5 * 40e5 * 0.5 / 455e6, 1e-15);
  EXPECT_EQ(t[0].cylinder_thickness(), 1e-3);  // 3 bar in a 1 m tank is below the minimum gauge
}

TEST(LiquidStage, DryMassIsTheSumOfItsComponents) {
  const auto s = vehicle::design_liquid_stage(ethanol(), lvtraj_test::l75_stage());
  EXPECT_NEAR(s.dry_mass(), s.engine_mass + s.thrust_structure_mass + s.tank_mass + 150.0, 1e-9);
  EXPECT_EQ(s.stage.propellant_mass(), 6900.0);
  EXPECT_EQ(s.stage.engine.isp_vacuum, s.engine.vacuum_isp());
  EXPECT_NEAR(s.engine_mass, 7.81e-4 * s.engine.vacuum_thrust() + 3.37e-5 * s.engine.vacuum_thrust() * 10.0 + 59.0, 1e-9);
  std::printf("L75-class stage: Isp_vac %.1f s, thrust %.1f kN, dry mass %.1f kg (engine %.1f, thrust structure %.1f, "
              "tanks %.1f, other %.1f), burn %.1f s\n", s.stage.engine.isp_vacuum, s.engine.vacuum_thrust() / 1e3,
              s.dry_mass(), s.engine_mass, s.thrust_structure_mass, s.tank_mass, s.other_dry_mass, s.stage.burn_time());
}

// Calibration on a known stage: the factor makes the L75 from components weigh the paper's 1022.5 kg (to rounding:
// the dry mass is linear in the factor, so the only error is the sum's, ~1e-13 kg); the designed masses scale with
// it and other_dry_mass does not.
TEST(LiquidStage, MassFactorCalibratesOnAKnownStage) {
  auto d = lvtraj_test::l75_stage();
  const auto raw = vehicle::design_liquid_stage(ethanol(), d);
  d.mass_factor = vehicle::calibrated_mass_factor(ethanol(), d, 1022.53);
  const auto s = vehicle::design_liquid_stage(ethanol(), d);
  EXPECT_NEAR(s.dry_mass(), 1022.53, 1e-9);
  EXPECT_NEAR(s.tank_mass / raw.tank_mass, d.mass_factor, 1e-12);
  EXPECT_NEAR(s.engine_mass / raw.engine_mass, d.mass_factor, 1e-12);
  EXPECT_EQ(s.other_dry_mass, raw.other_dry_mass);
  std::printf("L75 calibrated to 1022.53 kg: designed masses x %.3f (%.1f kg from the relations, %.1f kg other)\n",
              d.mass_factor, raw.dry_mass() - raw.other_dry_mass, raw.other_dry_mass);
  expect_rejected([&] { (void)vehicle::calibrated_mass_factor(ethanol(), d, 100.0); }, "calibration.known_dry_mass");
}

TEST(LiquidStage, BadInputGetsANamedError) {
  const auto with = [](auto change) {
    auto d = lvtraj_test::l75_stage();
    change(d);
    return [=] { (void)vehicle::design_liquid_stage(ethanol(), d); };
  };
  expect_rejected(with([](auto& d) { d.cycle.oxidiser_pump.efficiency = 1.2; }), "gas_generator.oxidiser_pump.efficiency");
  expect_rejected(with([](auto& d) { d.cycle.drive.efficiency = -0.5; }), "gas_generator.turbine.efficiency");
  expect_rejected(with([](auto& d) { d.cycle.turbine_pressure_ratio = 1.01; }), "gas_generator.turbine.specific_work");
  expect_rejected(with([](auto& d) { d.cycle.turbine_pressure_ratio = 0.5; }), "gas_generator.turbine_pressure_ratio");
  expect_rejected(with([](auto& d) { d.cycle.fuel_tank_pressure = 100e5; }), "gas_generator.fuel_tank_pressure");
  expect_rejected(with([](auto& d) { d.tanks.ullage = -0.1; }), "tanks.ullage");
  expect_rejected(with([](auto& d) { d.tanks.material.safety_factor = 0.8; }), "tanks.material.safety_factor");
  expect_rejected(with([](auto& d) { d.chamber.mixture_ratio = 3.0; }), "mixture_ratio");  // outside LOX/ethanol data
  expect_rejected(with([](auto& d) { d.mass_factor = 0.0; }), "stage.mass_factor");
}

}  // namespace
