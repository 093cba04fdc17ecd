#pragma once
/// \file Where a mission problem's flight starts (models mission::start_policy, see
/// mission/concepts/start_policy.hpp): on the pad, at a fixed resumed state, or at the end of a lower flight under
/// a fixed steering law that is flown again for every x (the hybrid method's atmospheric part, whose state depends
/// on the payload). `start<F>(vehicle, env, options)` returns a flight_start.
#include <cstddef>
#include <optional>

#include "lvtraj/mission/concepts/start_policy.hpp"
#include "lvtraj/simulate/fly.hpp"

namespace lvtraj::mission {

/// The state at the end of the last sub-phase a flight with a phase limit flew, after that sub-phase's jettison:
/// where the next sub-phase resumes (the terminal event is the last; the sub-phase end is the one before it).
template <class Result>
[[nodiscard]] simulate::initial_condition resume_after(const Result& lower, std::size_t next_phase) {
  const auto& end = lower.events()[lower.events().size() - 2];
  simulate::initial_condition ic{end.t, end.inertial, next_phase};
  ic.state.mass = end.mass_after;
  return ic;
}

/// From the pad.
struct from_pad {
  template <class F, class V, class Env>
  [[nodiscard]] flight_start start(const V&, const Env&, const simulate::options&) const { return {}; }
};

/// From a fixed state (computed once, e.g. the coast start of a given payload).
struct from_state {
  simulate::initial_condition at;
  template <class F, class V, class Env>
  [[nodiscard]] flight_start start(const V&, const Env&, const simulate::options&) const { return {true, at}; }
};

/// From the end of a lower flight under `law` up to sub-phase `phase` (flown with the configured vehicle).
template <class Law>
struct after_lower_flight {
  Law law;
  std::size_t phase = 0;
  template <class F, class V, class Env>
  [[nodiscard]] flight_start start(const V& v, const Env& env, const simulate::options& o) const {
    simulate::options lower = o;
    lower.phase_limit = phase;
    const auto f = simulate::fly<F>(v, env, law, lower);
    if (!f.ok()) return {false, std::nullopt};
    return {true, resume_after(f, phase)};
  }
};

}  // namespace lvtraj::mission
