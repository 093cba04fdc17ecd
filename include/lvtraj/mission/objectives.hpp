#pragma once
/// \file Objectives (models mission::objective, see mission/concepts/objective.hpp): the f a mission problem
/// minimises, from its flight plan and flight.
#include <string_view>

#include "lvtraj/mission/concepts/objective.hpp"

namespace lvtraj::mission {

/// Maximum payload: f = -payload (the payload is a decision variable; every stage burns to depletion).
struct maximum_payload {
  static constexpr std::string_view name = "maximum payload";
  double typical_kg = 100.0;  ///< the objective's scale [kg]
  template <class Plan, class Flight>
  [[nodiscard]] double value(const Plan& plan, const Flight&) const { return -plan.vehicle.payload_mass; }
  [[nodiscard]] double scale() const noexcept { return typical_kg; }
};

/// Fixed payload, maximum final mass: f = m(start) - m(injection), the mass spent, whose minimum is the maximum
/// injected mass (the final burn's cut-off is a decision variable; what it leaves unburnt is the margin).
struct maximum_final_mass {
  static constexpr std::string_view name = "maximum final mass";
  double typical_kg = 10.0;  ///< the objective's scale [kg]
  template <class Plan, class Flight>
  [[nodiscard]] double value(const Plan& plan, const Flight& flight) const {
    const double m0 = plan.start ? plan.start->state.mass : plan.vehicle.liftoff_mass();
    return m0 - flight.final_inertial.mass;
  }
  [[nodiscard]] double scale() const noexcept { return typical_kg; }
};

/// Minimum time to the target: f = the injection time [s].
struct minimum_time {
  static constexpr std::string_view name = "minimum time";
  double typical_s = 10.0;  ///< the objective's scale [s]
  template <class Plan, class Flight>
  [[nodiscard]] double value(const Plan&, const Flight& flight) const { return flight.final_time; }
  [[nodiscard]] double scale() const noexcept { return typical_s; }
};

static_assert(objective<maximum_payload> && objective<maximum_final_mass> && objective<minimum_time>);

}  // namespace lvtraj::mission
