#pragma once
/// \file The control-part concept: a slice of a mission problem's decision vector x and what it does with it (the
/// models are in mission/controls.hpp and mission/steering_parts.hpp; mission::controls<Parts...> lays them out).
///
/// A control part C is an immutable value that declares its kind; the members it needs follow from the kind, so a
/// member missing or misspelt is an error rather than a part silently left out. Associated constants:
///   - `C::kind` : control_kind (below);
///   - `C::size` : int constant >= 1, its number of variables.
/// Valid expressions, for `const C& c`, the variable index `int k`, a pointer `const double* x` to its slice of x
/// and a model vehicle `const Vehicle& v` (checked by control_part_for<C, Vehicle>; control_part<C> checks what
/// needs no vehicle):
///   - `c.name(k)` : a std::string or std::string_view, variable k's name with its unit ("payload_kg", "beta1_rad");
///   - `c.lower(v)`, `c.upper(v)`, `c.scale(v)` : `std::array<double, C::size>`, the bounds (SI) and a typical
///     magnitude of each variable (the optimiser's scale), from the model vehicle;
///   - kind vehicle: `c.apply(x, w)` writes its variables into `Vehicle& w`, a copy of the model;
///   - kind steering (exactly one part of a parameterisation): `C::steering_type`, a control::steering_law, and
///     `c.law(x, v, start)` : C::steering_type, the law for the vehicle as configured and the flight's start
///     (`const std::optional<simulate::initial_condition>&`, nullopt: from the pad); and two traits:
///       - `C::differentiable` : bool; when true, `c.law_of(xs, v, duration, start_s)` gives the law in any
///         scalar S of `const S* xs` (a dual number: mission/sensitivity.hpp), with `duration(phase, k)` the
///         duration of sub-phase k as an S and `start_s` a `std::optional<simulate::basic_initial_condition<S>>`;
///       - `C::spans_phases` : bool; when true, `c.phases` (std::size_t, assignable) is how many sub-phases it
///         flies, which a phased_program sets to where the next law takes over;
///   - kind launch_delay: `c.delay(x)` : double [s], the launch delay after the nominal epoch.
/// Laws: lower <= upper, scale > 0; apply, law and delay are pure functions of x and the model; apply writes
/// only what the part owns; law(x, ...) and law_of in double give the same law.
#include <array>
#include <concepts>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <type_traits>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/simulate/initial_condition.hpp"

namespace lvtraj::mission {

/// What a control part does with its variables.
enum class control_kind {
  vehicle,      ///< changes the vehicle flown (payload, a coast, a cut-off): `apply(x, vehicle)`
  steering,     ///< turns its slice into the steering law: `steering_type`, `law(x, vehicle, start)`
  launch_delay  ///< moves the launch epoch: `delay(x)`
};

namespace detail {
/// Stands for the duration callable a law_of() receives (declared only: the concepts check declarations).
struct phase_duration {
  template <class Phase>
  double operator()(const Phase&, std::size_t) const;
};
}  // namespace detail

/// What every part has.
template <class C>
concept control_part_common = requires(const C& c, int k) {
  { C::kind } -> std::convertible_to<control_kind>;
  { C::size } -> std::convertible_to<int>;
  { c.name(k) } -> std::convertible_to<std::string_view>;
} && (C::size >= 1);

/// A steering part's members that need no vehicle: its law's type and its two traits.
template <class C>
concept steering_part_traits = requires {
  typename C::steering_type;
  { C::differentiable } -> std::convertible_to<bool>;
  { C::spans_phases } -> std::convertible_to<bool>;
} && control::steering_law<typename C::steering_type> &&
                               (!C::spans_phases || requires(C& c, std::size_t n) { c.phases = n; });

/// A launch-delay part's delay.
template <class C>
concept launch_delay_members = requires(const C& c, const double* x) {
  { c.delay(x) } -> std::convertible_to<double>;
};

template <class C>
concept control_part = control_part_common<C> &&
                       (C::kind != control_kind::steering || steering_part_traits<C>) &&
                       (C::kind != control_kind::launch_delay || launch_delay_members<C>);

/// A control part of kind steering.
template <class C>
concept steering_part = control_part<C> && C::kind == control_kind::steering;

/// The bounds and scales of C from a Vehicle.
template <class C, class Vehicle>
concept bounded_for = requires(const C& c, const Vehicle& v) {
  { c.lower(v) } -> std::same_as<std::array<double, C::size>>;
  { c.upper(v) } -> std::same_as<std::array<double, C::size>>;
  { c.scale(v) } -> std::same_as<std::array<double, C::size>>;
};

/// A vehicle part's apply().
template <class C, class Vehicle>
concept vehicle_part_members = requires(const C& c, const double* x, Vehicle& v) { c.apply(x, v); };

/// A steering part's law_of() in the scalar S.
template <class C, class Vehicle, class S>
concept steering_law_of_in = requires(const C& c, const S* x, const Vehicle& v, const detail::phase_duration& d,
                                      const std::optional<simulate::basic_initial_condition<S>>& start) {
  c.law_of(x, v, d, start);
};

/// A steering part's law() (and law_of(), when it is differentiable) for a Vehicle.
template <class C, class Vehicle>
concept steering_part_members = requires(const C& c, const double* x, const Vehicle& v,
                                         const std::optional<simulate::initial_condition>& start) {
  { c.law(x, v, start) } -> std::same_as<typename C::steering_type>;
} && (!C::differentiable || (steering_law_of_in<C, Vehicle, double> && steering_law_of_in<C, Vehicle, long double>));

template <class C, class Vehicle>
concept control_part_for = control_part<C> && bounded_for<C, Vehicle> &&
                           (C::kind != control_kind::vehicle || vehicle_part_members<C, Vehicle>) &&
                           (C::kind != control_kind::steering || steering_part_members<C, Vehicle>);

namespace detail {
/// A part that fits every vehicle (first_unfit's answer when no part is unfit).
struct fits_every_vehicle {
  static constexpr control_kind kind = control_kind::launch_delay;
  static constexpr int size = 1;
  static std::string name(int);
  template <class V> std::array<double, 1> lower(const V&) const;
  template <class V> std::array<double, 1> upper(const V&) const;
  template <class V> std::array<double, 1> scale(const V&) const;
  static double delay(const double*);
};
/// The first of Parts (a std::tuple) that is not a control_part_for<Part, Vehicle>, else fits_every_vehicle: so
/// that a parameterisation's diagnostic names the part that does not fit.
template <class Parts, class Vehicle>
struct first_unfit {
  using type = fits_every_vehicle;
};
template <class Part, class... Rest, class Vehicle>
struct first_unfit<std::tuple<Part, Rest...>, Vehicle> {
  using type = std::conditional_t<control_part_for<Part, Vehicle>,
                                  typename first_unfit<std::tuple<Rest...>, Vehicle>::type, Part>;
};
}  // namespace detail

/// A control parameterisation for Vehicle (a mission::controls<Parts...>): its sizes, its steering law's type and
/// parts that are each a control_part_for<Part, Vehicle>.
template <class C, class Vehicle>
concept parameterisation_for = requires {
  { C::num_variables } -> std::convertible_to<int>;
  typename C::steering_type;
  typename C::part_types;
} && control_part_for<typename detail::first_unfit<typename C::part_types, Vehicle>::type, Vehicle>;

}  // namespace lvtraj::mission
