#pragma once
/// \file What a mission deck describes, parsed and validated (deck/parse.hpp), in SI units (metres, radians,
/// seconds, kilograms): plain structs, from which deck/build.hpp makes the sequence vehicle, the environment and
/// the steering. The deck's schema (key names with their units) is in docs/deck.md.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lvtraj/core/units.hpp"
#include "lvtraj/dispersion/random.hpp"
#include "lvtraj/earth/site.hpp"
#include "lvtraj/simulate/result.hpp"
#include "lvtraj/vehicle/sequence.hpp"

namespace lvtraj::deck {

struct environment_description {
  double mu = earth::wgs84::mu;                        ///< [m^3/s^2]
  double radius = earth::wgs84::equatorial_radius;     ///< [m]
  double rotation_rate = earth::wgs84::rotation_rate;  ///< [rad/s]
  std::string atmosphere = "us76";                     ///< us76, exponential or vacuum
  double sea_level_density = 1.225;                    ///< [kg/m^3] exponential only
  double scale_height = 7200.0;                        ///< [m] exponential only
  double temperature = 288.15;                         ///< [K] exponential only
  earth::site site{};
  double greenwich_sidereal_angle = 0.0;               ///< [rad] at the launch epoch (0 without one)
};

/// A constant C_D S, or a C_D(Mach) table times a reference area.
struct aero_description {
  double cd_s = 0.0;                   ///< [m^2] without a table
  std::vector<double> mach, cd;        ///< the table (empty: the constant)
  double reference_area = 0.0;         ///< [m^2] with a table
  double cl_alpha_s = 0.0;             ///< [m^2/rad]
};

struct restart_description {
  double first_burn_propellant = 0.0;  ///< [kg]
  double first_burn_time = 0.0;        ///< [s]
  double coast = 0.0;                  ///< [s]
  double second_burn_time = 0.0;       ///< [s]
};

/// A serial stage, or one booster of a group: the numbers of a table row (vehicle::table_row, whatever engine form
/// the deck used), its aerodynamics and, for a serial stage, the coast after it and a restart.
struct stage_description {
  std::string name;
  vehicle::engine_type engine = vehicle::engine_type::liquid;
  vehicle::table_row row{};  ///< propellant, dry mass, vacuum Isp, burn time, C_D S, sea-level Isp, exit area
  aero_description aero{};
  std::optional<double> coast_after;           ///< [s]
  std::optional<restart_description> restart;  ///< a restartable stage's two burns
};

struct booster_group_description {
  stage_description booster;   ///< one of the identical boosters
  int count = 1;
  double ignition_time = 0.0;  ///< [s] after lift-off
};

struct vehicle_description {
  double payload = 0.0;  ///< [kg]
  vehicle::fairing fairing{};
  std::vector<stage_description> stages;
  std::vector<booster_group_description> booster_groups;
  int free_coast_stage = -1;
};

struct target_description {
  std::string type = "circular";      ///< circular, elliptic or keplerian
  double altitude = 0.0;              ///< [m] circular
  double perigee_altitude = 0.0;      ///< [m] elliptic, keplerian
  double apogee_altitude = 0.0;       ///< [m] elliptic, keplerian
  std::string injection = "at_perigee";  ///< elliptic: at_perigee or free
  std::optional<double> inclination;  ///< [rad]
  double raan = 0.0;                  ///< [rad] keplerian
  double argument_of_perigee = 0.0;   ///< [rad] keplerian
};

/// Decision variables given as start values with their bounds (SI; the tables' angles in degrees, their laws' unit).
struct bounded {
  std::vector<double> start, min, max;
};

struct variable_description {
  bool given = false;
  double start = 0.0, min = 0.0, max = 0.0;
};

/// The steering family of `mission.steering.phases` (a per-phase steering; docs/deck.md).
inline constexpr const char* phased_family = "phases";

struct steering_description {
  std::string family;                 ///< polynomial_pitch, angle_table, inertial_plane_table, or phased_family
  double vertical_rise = 0.0;         ///< [s]
  std::string knot = "first_burnout"; ///< polynomial_pitch: first_burnout or first_stage_end (phases: first_burnout)
  bounded beta;                       ///< polynomial_pitch (phases: the first phase's): beta1..3 [rad]
  std::string last_knot = "segment_end";  ///< phases: the pitch's t_bf at its segment's end or at the final burnout
  int linear_tangent_stage = -1;      ///< phases: the stage at whose ignition the linear tangent takes over (>= 1)
  variable_description pitch0;        ///< phases: the linear tangent's pitch at its start [deg] (its law's layout)
  variable_description tan_pitch_rate;  ///< phases: the rate c at which tan(pitch) decreases [1/s]
  std::vector<double> node_times;     ///< the tables' node times [s]
  bounded pitch, yaw;                 ///< the tables' node angles [deg] (inertial_plane_table without yaw_deg: 0, fixed)
  variable_description azimuth;       ///< inertial_plane_table: the plane's heading at the pad [deg], from north to east
};

/// The deck's key of a path limit (mission.path_constraints), its unit in the name.
[[nodiscard]] constexpr const char* path_limit_key(simulate::path_quantity q) noexcept {
  switch (q) {
    case simulate::path_quantity::dynamic_pressure: return "dynamic_pressure_Pa";
    case simulate::path_quantity::axial_acceleration: return "axial_acceleration_m_s2";
    case simulate::path_quantity::q_alpha: return "q_alpha_Pa_rad";
    case simulate::path_quantity::heat_flux: return "heat_flux_W_m2";
  }
  return "";
}

struct mission_description {
  target_description target{};
  std::string objective = "maximum_payload";  ///< maximum_payload, maximum_final_mass or minimum_time
  variable_description payload, coast, launch_delay;
  std::optional<double> final_burn_min_fraction;  ///< the last burn's cut-off is free, from this fraction
  steering_description steering{};
  std::vector<std::pair<simulate::path_quantity, double>> path_limits;  ///< SI limits
  std::string method = "direct";   ///< direct, hybrid or direct_then_polish
  double relative_tolerance = 1e-10;
  int max_iterations = 200;
};

/// One stage's dispersions (relative deviations; none where the deck gives none).
struct stage_dispersion_description {
  dispersion::distribution mass_flow{}, isp{}, propellant{}, dry_mass{};
};

/// The most nodes a dispersions.density_profile has (the campaign's precompiled dispersion::density_profile size).
inline constexpr std::size_t max_profile_nodes = 8;

/// A Monte Carlo campaign's dispersions and settings (`lvtraj dispersions`; the `dispersions` section).
struct dispersion_description {
  double reserve = 0.0;                                    ///< [kg] campaign payload = maximum payload - this
  std::vector<double> probabilities{0.9, 0.99, 0.9973};    ///< of the flight performance reserve (0.9973 always)
  std::vector<stage_dispersion_description> stages;        ///< one per vehicle stage, in flight order
  dispersion::distribution drag{}, density_scale{};        ///< relative
  std::vector<double> profile_altitude, profile_three_sigma;  ///< [m], relative: the density profile's nodes
  double correlation_length = 10e3;                        ///< [m]
  dispersion::distribution liftoff_delay{}, pitch_over_time{};  ///< [s]
  dispersion::distribution pitch_over_rate{};              ///< relative, on beta1
  /// The re-targeting's search bounds, by default mission::hybrid_bounds's: beta_0 [rad] and zhat_0.
  double beta0_min = -10.0 * units::deg, beta0_max = 40.0 * units::deg, zhat0_min = -3.0, zhat0_max = 0.0;
};

struct description {
  environment_description environment{};
  vehicle_description vehicle{};
  mission_description mission{};
  std::optional<dispersion_description> dispersions;  ///< the `dispersions` section, if given
};

}  // namespace lvtraj::deck
