#pragma once
/// \file A demonstration two-stage vehicle with strap-on boosters, some lit at lift-off and some air-lit, launched
/// from Kourou (its transfer-orbit mission, a benchmark, is missions/gto_demo.hpp). Not a real vehicle: plausible
/// numbers in the class of a Delta II 7925 scaled up (a kerosene core with solid strap-ons, a high-energy upper
/// stage).
///
///  - core stage (liquid): 120 t of propellant, 9 t dry, Isp 265 s at sea level / 310 s in vacuum, 260 s burn;
///  - four ground-lit strap-ons together: 68 t, 10 t dry, Isp 245 / 274 s, 65 s, lit at lift-off;
///  - two air-lit strap-ons together: 34 t, 5 t dry, Isp 250 / 280 s (longer nozzles), 65 s, lit 66 s after
///    lift-off (just after the ground-lit ones burn out and are jettisoned);
///  - upper stage (cryogenic): 20 t, 2.5 t dry, Isp 450 s in vacuum, 500 s burn (178 kN);
///  - payload 3 t.
/// Lift-off mass 271.5 t, lift-off thrust 3.7 MN (thrust-to-weight 1.39). The strap-ons are modelled with the
/// liquid_stage type, as Ariane 5's (vehicles/ariane5.hpp): a parallel group's members share one aero model, and a
/// solid motor differs only in not being restartable, which a parallel member never is.
/// Drag areas C_D S [m^2]: 14 with the ground-lit strap-ons, 11 with the air-lit pair, 5 for the core alone.
#include <cstddef>

#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::vehicles::gto_demo {

/// Rows: propellant [kg], dry [kg], vacuum Isp [s], burn time [s], C_D S [m^2], sea-level Isp [s].
inline constexpr vehicle::table_row core{120000, 9000, 310.0, 260.0, 5.0, 265.0};
inline constexpr vehicle::table_row ground_lit{68000, 10000, 274.0, 65.0, 14.0, 245.0};
inline constexpr vehicle::table_row air_lit{34000, 5000, 280.0, 65.0, 11.0, 250.0};
inline constexpr vehicle::table_row upper{20000, 2500, 450.0, 500.0, 0.0};
inline constexpr double air_lit_ignition = 66.0;  ///< [s] after lift-off
inline constexpr double payload = 3000.0;         ///< [kg]

using group = vehicle::parallel<vehicle::liquid_stage, vehicle::liquid_stage, vehicle::liquid_stage>;
using type = vehicle::launch_vehicle<group, vehicle::burn<vehicle::liquid_stage>>;
inline constexpr std::size_t upper_index = 1;  ///< the upper stage's element

/// The vehicle with the given payload [kg].
[[nodiscard]] inline type make(double payload_kg = payload) {
  using vehicle::make_stage;
  return vehicle::make_vehicle(payload_kg,
                               group{{make_stage<propulsion::liquid_engine>(core, "gto_demo.core"),
                                      make_stage<propulsion::liquid_engine>(ground_lit, "gto_demo.ground_lit"),
                                      make_stage<propulsion::liquid_engine>(air_lit, "gto_demo.air_lit")},
                                     {0.0, 0.0, air_lit_ignition}},
                               vehicle::burn<vehicle::liquid_stage>{make_stage<propulsion::liquid_engine>(upper, "gto_demo.upper")});
}

/// Launch from Kourou into the US76 atmosphere, on the WGS-84 sphere.
[[nodiscard]] inline dynamics::environment<atmosphere::us76> environment() {
  return {earth::spherical(), atmosphere::us76{}, earth::kourou()};
}

}  // namespace lvtraj::vehicles::gto_demo
