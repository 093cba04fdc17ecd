#pragma once
/// \file The base design of VLS-Alfa's upper stage, light to include (no trajectory).
#include "lvtraj/propulsion/cea/cea_lox_ethanol.hpp"
#include "lvtraj/vehicle/stage_design.hpp"

namespace lvtraj::design {

/// An L75-class LOX/ethanol gas-generator upper stage (VLS-Alfa's). Chamber values of the published class
/// (75 kN, ~60 bar); turbomachinery values typical assumptions (Sutton & Biblarz, RPE chs. 10-11), not data.
[[nodiscard]] inline vehicle::liquid_stage_design<propulsion::gas_generator> l75_stage() {
  vehicle::liquid_stage_design<propulsion::gas_generator> d;
  d.chamber.chamber_pressure = 60e5;
  d.chamber.mixture_ratio = 1.5;
  d.chamber.area_ratio = 100.0;
  d.chamber.vacuum_thrust = 75e3;
  d.chamber.cstar_efficiency = 0.98;
  d.chamber.thrust_coefficient_efficiency = 0.98;
  d.cycle.oxidiser_pump = {1141.0, 0.65};       // LOX at 90 K
  d.cycle.fuel_pump = {789.0, 0.60};            // ethanol at 293 K
  d.cycle.drive = {900.0, 2300.0, 1.15, 0.55};  // fuel-rich generator gas, blade-limited 900 K
  d.cycle.turbine_pressure_ratio = 20.0;
  d.cycle.generator_mixture_ratio = 0.4;
  d.cycle.discharge_pressure_ratio = 1.3;
  d.cycle.oxidiser_tank_pressure = 3e5;
  d.cycle.fuel_tank_pressure = 3e5;
  d.tanks.propellant_mass = 6900.0;  // the paper's estimate
  d.tanks.oxidiser_density = 1141.0;
  d.tanks.fuel_density = 789.0;
  d.tanks.ullage = 0.03;
  d.tanks.diameter = 1.0;  // VLS's
  d.other_dry_mass = 150.0;
  d.cd_s = 0.0;
  return d;
}

}  // namespace lvtraj::design
