#pragma once
/// \file A deck's `dispersions` section (deck/read_dispersions.hpp, docs/deck.md) as the campaign's dispersion set
/// for the deck's sequence vehicle (dispersion/vehicle.hpp): its stages are run-time data held in the sequence's
/// capacity.
#include <algorithm>
#include <cstddef>

#include "lvtraj/deck/build.hpp"
#include "lvtraj/deck/description.hpp"
#include "lvtraj/dispersion/vehicle.hpp"

namespace lvtraj::deck {

using deck_dispersion_set = dispersion::dispersion_set<vehicle::sequence<>::max_stages, max_profile_nodes>;

/// The dispersion set of a parsed `dispersions` section.
[[nodiscard]] inline deck_dispersion_set make_dispersions(const dispersion_description& d) {
  deck_dispersion_set s;
  s.stages = d.stages.size();
  for (std::size_t k = 0; k < d.stages.size(); ++k) {
    const auto& in = d.stages[k];
    s.stage[k] = {in.mass_flow, in.isp, in.propellant, in.dry_mass};
  }
  s.drag = d.drag;
  s.density = d.density_scale;
  s.profile.nodes = d.profile_altitude.size();
  std::copy(d.profile_altitude.begin(), d.profile_altitude.end(), s.profile.altitude.begin());
  std::copy(d.profile_three_sigma.begin(), d.profile_three_sigma.end(), s.profile.three_sigma.begin());
  s.profile.correlation_length = d.correlation_length;
  s.liftoff_clock = d.liftoff_delay;
  s.pitch_over_time = d.pitch_over_time;
  s.pitch_over_rate = d.pitch_over_rate;
  s.validate();
  return s;
}

/// The sub-phase where the last stage ignites (its first sub-phase): where a campaign's re-targeted guidance takes
/// over from the open-loop ascent.
[[nodiscard]] inline std::size_t last_stage_ignition_phase(const deck_vehicle& v) {
  const auto& s = v.element<0>();
  const int last = static_cast<int>(s.num_stages) - 1;
  std::size_t phase = 0, at = vehicle::sequence<>::max_phases;
  s.for_each_phase([&](const auto& ph) {
    if (at == vehicle::sequence<>::max_phases && ph.member == last) at = phase;
    ++phase;
  });
  return at;
}

}  // namespace lvtraj::deck
