#pragma once
/// \file Umbrella header: the whole of lvtraj.
#include "lvtraj/core/config.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"
#include "lvtraj/core/units.hpp"

#include "lvtraj/atmosphere/exponential.hpp"
#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/atmosphere/vacuum.hpp"
#include "lvtraj/earth/site.hpp"
#include "lvtraj/earth/spherical.hpp"
#include "lvtraj/aero/drag.hpp"
#include "lvtraj/propulsion/engine.hpp"
#include "lvtraj/propulsion/propellant.hpp"
#include "lvtraj/vehicle/elements.hpp"
#include "lvtraj/vehicle/stage.hpp"
#include "lvtraj/vehicle/vehicle.hpp"

#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/dynamics/forces.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"

#include "lvtraj/control/costate_free.hpp"
#include "lvtraj/control/pitch_table.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"
#include "lvtraj/control/steering.hpp"

#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/simulate/options.hpp"
#include "lvtraj/simulate/result.hpp"

#include "lvtraj/optimize/concepts.hpp"
#include "lvtraj/optimize/feasibility.hpp"
#include "lvtraj/optimize/gradient_projection.hpp"
#include "lvtraj/optimize/pso.hpp"

#include "lvtraj/mission/circular_orbit.hpp"
#include "lvtraj/mission/hybrid.hpp"
#include "lvtraj/mission/max_payload.hpp"

#include "lvtraj/io/output_files.hpp"
#include "lvtraj/io/trajectory_csv.hpp"

#include "lvtraj/vehicles/ariane5.hpp"
#include "lvtraj/vehicles/vls1.hpp"
#include "lvtraj/vehicles/vls_alfa.hpp"
