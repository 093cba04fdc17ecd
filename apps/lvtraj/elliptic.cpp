// `lvtraj optimise DECK` to an elliptic target on the direct method's shape (polynomial_pitch): maximum payload
// injected at the perigee of the deck's orbit (mission::elliptic_orbit<injection_point::at_perigee>: radius, radial
// speed and the vis-viva speed there, the circular target's three residuals), with or without the free coast. Its
// own translation unit: two more problem types, ~25 CPU-s of compile each.
#include <string>

#include "direct.hpp"
#include "optimise.hpp"

namespace lvtraj_command {

outcome solve_direct_elliptic(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem) {
  using lvtraj::mission::no_path_constraints;
  return d.mission.coast.given ? direct_outcome<0, no_path_constraints, perigee_injection>(d, out, stem)
                               : direct_outcome<lvtraj::mission::no_coast, no_path_constraints, perigee_injection>(d, out, stem);
}

}  // namespace lvtraj_command
