// `lvtraj optimise DECK` with mission.path_constraints on the direct method's shape (polynomial_pitch): the same
// problem with four path-limit slots, one per path quantity, the deck's limits in theirs and +inf (never active) in
// the others, so one instantiation per coast variant serves every set of limits. Its own translation unit: the path
// peaks' tracking in the flights and two more problem types are ~1 min of compile.
#include <string>

#include "direct.hpp"
#include "optimise.hpp"

namespace lvtraj_command {

outcome solve_direct_with_path(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem) {
  return d.mission.coast.given ? direct_outcome<0, deck_path_limits>(d, out, stem)
                               : direct_outcome<lvtraj::mission::no_coast, deck_path_limits>(d, out, stem);
}

}  // namespace lvtraj_command
