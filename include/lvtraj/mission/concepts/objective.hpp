#pragma once
/// \file The objective concept: the f a mission problem minimises (the models are in mission/objectives.hpp).
///
/// An objective O is an immutable value. Associated constant:
///   - `O::name` : convertible to std::string_view, what it is ("maximum payload").
/// Valid expressions, for `const O& o`:
///   - `o.scale()` : double > 0, f's typical magnitude (the optimiser's scale);
///   - `o.value(plan, flight)` : double, the f to minimise, from the flight plan (mission::flight_plan: the vehicle
///     as configured, the steering law, where the flight started and Greenwich's sidereal angle at lift-off) and
///     the flight it gave (simulate::flight_result). `objective_for<O, Plan, Flight>` checks it for a problem's
///     plan and flight types; `objective<O>` checks what needs neither.
/// Laws: value is a pure function of the plan and the flight, smooth in the decision variables; a larger payload
/// or injected mass, a shorter time is a smaller f (the problem minimises).
#include <concepts>
#include <string_view>

namespace lvtraj::mission {

template <class O>
concept objective = requires(const O& o) {
  { O::name } -> std::convertible_to<std::string_view>;
  { o.scale() } -> std::convertible_to<double>;
};

template <class O, class Plan, class Flight>
concept objective_for = objective<O> && requires(const O& o, const Plan& plan, const Flight& flight) {
  { o.value(plan, flight) } -> std::convertible_to<double>;
};

}  // namespace lvtraj::mission
