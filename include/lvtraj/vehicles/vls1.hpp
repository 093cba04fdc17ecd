#pragma once
/// \file VLS-1, the paper's Table 5 (Schlingloff 1987), four solid stages with a coast before the fourth.
///
/// Two data readings:
///  - as_printed: the table as printed, thrust independent of ambient pressure;
///  - pressure_thrust: the first stage's 257.9 s is its vacuum Isp and its four boosters together have a nozzle
///    exit area of `first_stage_exit_area` (default 1.8 m^2, an assumption), so F = F_vac - p A_e.
#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

namespace lvtraj::vehicles::vls1 {

enum class reading { as_printed, pressure_thrust };

[[nodiscard]] constexpr const char* to_string(reading r) noexcept {
  return r == reading::as_printed ? "(a) as printed" : "(b) 1st-stage thrust reduced by ambient pressure";
}

inline constexpr double default_first_stage_exit_area = 1.8;  ///< [m^2] assumption of reading (b)
inline constexpr double paper_payload = 270.5;                ///< [kg] Table 3, 1st formulation
inline constexpr double paper_coast = 347.71;                 ///< [s] Table 3, 1st formulation
/// [s] end of the vertical rise. Not given by the paper; 6 s is the value for which the paper's own Table 3
/// parameters, flown forward under reading (b), reproduce Table 1's altitudes best (docs/paper.md, "Which data
/// reading matches the paper").
inline constexpr double vertical_rise = 6.0;

/// Table 5 rows: propellant [kg], dry [kg], Isp [s], burn time [s], C_D S [m^2].
inline constexpr vehicle::table_row stage1{28900, 6200, 257.90, 62.826, 3.0};
inline constexpr vehicle::table_row stage2{7140, 1680, 279.10, 62.087, 1.3};
inline constexpr vehicle::table_row stage3{4370, 1330, 270.74, 58.267, 0.0};
inline constexpr vehicle::table_row stage4{820, 170, 281.85, 74.546, 0.0};

using type = vehicle::launch_vehicle<vehicle::burn<vehicle::solid_stage>, vehicle::burn<vehicle::solid_stage>,
                                     vehicle::burn<vehicle::solid_stage>, vehicle::coast,
                                     vehicle::burn<vehicle::solid_stage>>;
inline constexpr std::size_t coast_index = 3;

/// Launch from Alcantara into the US76 atmosphere, on the WGS-84 sphere.
[[nodiscard]] inline dynamics::environment<atmosphere::us76> environment() {
  return {earth::spherical(), atmosphere::us76{}, earth::alcantara()};
}

/// The paper's Table 3 pitch program (1st formulation: beta = 72.57, 31.47, -0.08 deg) for a given coast.
[[nodiscard]] inline control::polynomial_pitch paper_pitch(double coast_s = paper_coast) {
  const double t_b1 = stage1.burn_time;
  const double t_bf = stage1.burn_time + stage2.burn_time + stage3.burn_time + coast_s + stage4.burn_time;
  return control::polynomial_pitch::from_degrees(vertical_rise, t_b1, t_bf, 72.57, 31.47, -0.08);
}

/// The vehicle with the given payload [kg] and coast [s].
[[nodiscard]] inline type make(reading r = reading::pressure_thrust, double payload_kg = paper_payload,
                               double coast_s = 347.71, double first_stage_exit_area = default_first_stage_exit_area) {
  vehicle::table_row s1 = stage1;
  if (r == reading::pressure_thrust) s1.exit_area = first_stage_exit_area;
  return vehicle::make_vehicle(payload_kg, vehicle::burn<vehicle::solid_stage>{make_stage<propulsion::solid_motor>(s1, "vls1.stage1")},
                               vehicle::burn<vehicle::solid_stage>{make_stage<propulsion::solid_motor>(stage2, "vls1.stage2")},
                               vehicle::burn<vehicle::solid_stage>{make_stage<propulsion::solid_motor>(stage3, "vls1.stage3")},
                               vehicle::coast{coast_s, {}},
                               vehicle::burn<vehicle::solid_stage>{make_stage<propulsion::solid_motor>(stage4, "vls1.stage4")});
}

}  // namespace lvtraj::vehicles::vls1
