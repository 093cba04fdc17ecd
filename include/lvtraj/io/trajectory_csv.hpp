#pragma once
/// \file Writes dense trajectory samples as CSV with a header row of named columns carrying their units.
/// Distances are written in km and angles in degrees (the edge of the library: for people and plotting tools).
#include <ostream>
#include <span>
#include <string_view>

#include "lvtraj/core/units.hpp"
#include "lvtraj/simulate/result.hpp"

namespace lvtraj::io {

/// The columns, in order. Documented in docs/paper.md ("Outputs of the examples"); tests check them.
inline constexpr std::string_view trajectory_csv_header =
    "t_s,altitude_km,relative_speed_mps,inertial_speed_mps,flight_path_deg,inertial_flight_path_deg,"
    "dynamic_pressure_kpa,mach,mass_kg,axial_acceleration_mps2,semi_major_axis_km,eccentricity,inclination_deg,"
    "perigee_altitude_km,apogee_altitude_km,powered,phase";

inline void write_trajectory_csv(std::ostream& os, std::span<const simulate::sample> samples) {
  using units::m_to_km;
  using units::rad_to_deg;
  os << trajectory_csv_header << '\n';
  os.precision(10);
  for (const auto& s : samples) {
    os << s.t << ',' << m_to_km(s.altitude) << ',' << s.relative_speed << ',' << s.inertial_speed << ','
       << rad_to_deg(s.flight_path_angle) << ',' << rad_to_deg(s.inertial_flight_path_angle) << ','
       << s.dynamic_pressure / 1000.0 << ',' << s.mach << ',' << s.mass << ',' << s.axial_acceleration << ','
       << m_to_km(s.semi_major_axis) << ',' << s.eccentricity << ',' << rad_to_deg(s.inclination) << ','
       << m_to_km(s.perigee_altitude) << ',' << m_to_km(s.apogee_altitude) << ',' << (s.burning ? 1 : 0) << ','
       << s.phase << '\n';
  }
}

}  // namespace lvtraj::io
