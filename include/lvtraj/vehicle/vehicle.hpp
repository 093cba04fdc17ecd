#pragma once
/// \file A launch vehicle: a compile-time list of flight elements (Boost.Hana tuple), plus payload and fairing.
///
/// The structure (which elements, in which order, which engine kinds and aero models) is the type; every number
/// (masses, Isp, burn and coast times) is a run-time value, so a trade study varies it without recompiling.
/// A vehicle is an immutable description (Pinocchio's "model"); per-flight scratch lives in the simulator.
#include <cstddef>
#include <string>
#include <boost/hana.hpp>

#include "lvtraj/vehicle/elements.hpp"

namespace lvtraj::vehicle {

/// A payload fairing of `mass` [kg] (0: none), jettisoned by one of two rules:
///  - at a fixed time (`heat_flux_limit` = 0): at `jettison_time` [s] after lift-off;
///  - on the free-molecular heat flux (`heat_flux_limit` > 0): when q V_rel falls through `heat_flux_limit` [W/m^2]
///    (1135 W/m^2 is the common value), i.e. at the first time, not before `jettison_time` (an earliest time,
///    0 by default), at which the flux is at or below the limit after it has been above it (so after the flux
///    peak, never on the pad). The simulator locates the crossing inside the step that brackets it and lands a
///    step exactly on it (simulate/fairing_rule.hpp). A flight whose flux never exceeds the limit keeps its
///    fairing: its events show no fairing jettison. A resumed flight (initial_condition::first_phase > 0) counts
///    the peak as passed.
struct fairing {
  double mass = 0.0;             ///< [kg]
  double jettison_time = 0.0;    ///< [s] the jettison time, or the earliest one under the heat-flux rule
  double heat_flux_limit = 0.0;  ///< [W/m^2] > 0: the heat-flux rule; 0: the fixed time

  [[nodiscard]] bool on_heat_flux() const noexcept { return heat_flux_limit > 0.0; }
  /// Throws lvtraj::invalid_input on a negative or non-finite mass, time or heat-flux limit.
  void validate() const {
    check::non_negative("vehicle.fairing.mass", mass);
    check::non_negative("vehicle.fairing.jettison_time", jettison_time);
    check::non_negative("vehicle.fairing.heat_flux_limit", heat_flux_limit);
  }
};

template <class... Elements>
struct launch_vehicle {
  static_assert(sizeof...(Elements) >= 1, "a vehicle needs at least one flight element");
  static constexpr auto element_types = hana::tuple_t<Elements...>;  ///< the compile-time type list
  static constexpr std::size_t num_elements = sizeof...(Elements);
  /// Events a flight can record: lift-off, each sub-phase end, a fairing jettison and the final/terminal event.
  static constexpr std::size_t max_events = 3 + (Elements::max_phases + ... + 0);

  hana::tuple<Elements...> elements;
  double payload_mass = 0.0;  ///< [kg]
  fairing payload_fairing{};

  template <std::size_t I>
  [[nodiscard]] auto& element() noexcept { return hana::at_c<I>(elements); }
  template <std::size_t I>
  [[nodiscard]] const auto& element() const noexcept { return hana::at_c<I>(elements); }

  /// Gross lift-off mass: payload + fairing + every element [kg].
  [[nodiscard]] double liftoff_mass() const {
    return payload_mass + payload_fairing.mass +
           hana::fold_left(elements, 0.0, [](double acc, const auto& e) { return acc + e.mass(); });
  }

  /// Throws lvtraj::invalid_input naming the first meaningless parameter.
  void validate() const {
    check::non_negative("vehicle.payload_mass", payload_mass);
    payload_fairing.validate();
    int k = 0;
    hana::for_each(elements, [&](const auto& e) { e.validate(label("element", k++)); });
    check::positive("vehicle.liftoff_mass", liftoff_mass());
  }
};

/// Builds a vehicle from its elements, deducing the type list.
template <class... Elements>
[[nodiscard]] launch_vehicle<Elements...> make_vehicle(double payload_mass, Elements... elements) {
  launch_vehicle<Elements...> v{hana::make_tuple(std::move(elements)...), payload_mass, {}};
  return v;
}

}  // namespace lvtraj::vehicle
