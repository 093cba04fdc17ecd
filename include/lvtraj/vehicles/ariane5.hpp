#pragma once
/// \file Ariane 5, the paper's Table 4 (Schlingloff 1987), to a 200 km circular orbit from Kourou, no coast.
///
/// Reading of the table's columns:
///  - "1st stage": the cryogenic core, 155 t of propellant, 15 t dry, Isp 342 s at sea level / 439 s in vacuum,
///    burning 651.756 s, C_D S 18.32 m^2;
///  - "2nd stage": the two solid boosters together, 450 t, 80 t dry, Isp 245 / 279 s, burning 146.84 s,
///    C_D S 30.396 m^2 (the configuration's drag area while they are attached);
///  - both ignite at lift-off; the boosters are jettisoned at 146.84 s while the core burns on;
///  - "3rd stage": 2.4 t, 0.7 t dry, Isp 320 s, 384 s, C_D S 0.
/// Each pair of Isp values is sea level / vacuum, so thrust follows ambient pressure through the exit area.
#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::vehicles::ariane5 {

inline constexpr vehicle::table_row core{155000, 15000, 439.0, 651.756, 18.32, 342.0};
inline constexpr vehicle::table_row boosters{450000, 80000, 279.0, 146.84, 30.396, 245.0};
inline constexpr vehicle::table_row upper{2400, 700, 320.0, 384.0, 0.0};
inline constexpr double target_altitude = 200e3;  ///< [m]
inline constexpr double vertical_rise = 6.0;      ///< [s] not given by the paper; as for VLS-1

using group = vehicle::parallel<vehicle::liquid_stage, vehicle::liquid_stage>;
using type = vehicle::launch_vehicle<group, vehicle::burn<vehicle::liquid_stage>>;

/// The booster pair is modelled with the liquid_stage type (same aero model as the core, which a parallel group
/// requires); a solid motor differs only in not being restartable, which a parallel member never is.
[[nodiscard]] inline type make(double payload_kg = 5000.0, const vehicle::table_row& core_row = core,
                               const vehicle::table_row& booster_row = boosters, const vehicle::table_row& upper_row = upper) {
  using vehicle::make_stage;
  return vehicle::make_vehicle(payload_kg,
                               group{{make_stage<propulsion::liquid_engine>(core_row, "ariane5.core"),
                                      make_stage<propulsion::liquid_engine>(booster_row, "ariane5.boosters")},
                                     {0.0, 0.0}},
                               vehicle::burn<vehicle::liquid_stage>{make_stage<propulsion::liquid_engine>(upper_row, "ariane5.upper")});
}

[[nodiscard]] inline dynamics::environment<atmosphere::us76> environment() {
  return {earth::spherical(), atmosphere::us76{}, earth::kourou()};
}

}  // namespace lvtraj::vehicles::ariane5
