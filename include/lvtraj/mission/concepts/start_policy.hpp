#pragma once
/// \file The start-policy concept: where a mission problem's flight begins (the models are in mission/start.hpp).
///
/// A start policy S is an immutable value. Associated type: `mission::flight_start` (below), what it returns.
/// Valid expressions, for `const S& s`, a formulation F (dynamics::formulation), the vehicle as configured
/// `const Vehicle& v`, the environment `const Env& env` (dynamics::environment) and the flights' options
/// `const simulate::options& o`:
///   - `s.template start<F>(v, env, o)` : flight_start, the start of the flight at this x: on the pad
///     (`at` empty), a resumed state (`at->first_phase > 0`, with its own mass), or not reachable (`ok` false: a
///     lower flight flown first, with the options o, did not reach its end).
/// Laws: start is a pure function of its arguments (the problem's evaluate() is); a policy that flies a lower
/// flight flies it in F, as the problem flies the rest.
#include <concepts>
#include <optional>

#include "lvtraj/simulate/initial_condition.hpp"
#include "lvtraj/simulate/options.hpp"

namespace lvtraj::mission {

/// Where a flight starts, as a start policy gives it.
struct flight_start {
  bool ok = true;                                   ///< false: the lower flight did not reach its end
  std::optional<simulate::initial_condition> at;    ///< nullopt: from the pad at t = 0
};

template <class S, class Formulation, class Vehicle, class Env>
concept start_policy = std::copy_constructible<S> &&
                       requires(const S& s, const Vehicle& v, const Env& env, const simulate::options& o) {
                         { s.template start<Formulation>(v, env, o) } -> std::same_as<flight_start>;
                       };

}  // namespace lvtraj::mission
