// A compile-fail test: a problem made with a vehicle part whose apply() is misspelt must not compile (CTest
// static_misspelt_part_rejected expects the compiler's diagnostic; with LVTRAJ_SPELT_RIGHT it compiles).
#include "lvtraj/mission/problem.hpp"
#include "lvtraj/vehicles/vls1.hpp"

#include "payload_part.hpp"

namespace {

using namespace lvtraj;

using problem = mission::trajectory_problem<dynamics::inertial_orbit_plane, vehicles::vls1::type, atmosphere::us76,
                                            mission::controls<misspelt::aply_payload, mission::polynomial_pitch_program>,
                                            mission::circular_orbit, mission::maximum_payload>;

}  // namespace

int variables_of_the_problem() { return problem::num_variables; }
