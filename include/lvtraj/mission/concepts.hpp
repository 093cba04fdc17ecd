#pragma once
/// \file The contracts of the mission layer's parts (mission/problem.hpp composes them into one optimisation
/// problem, in the spirit of Ceres' composed cost functors and odeint's policies).
///
/// A **target** T (mission/targets.hpp) says what the injection state must satisfy:
///   - `T::num_residuals` : int constant > 0;
///   - `t.residuals(c, theta_g, planet)` : `std::array<double, T::num_residuals>`, smooth functions of the inertial
///     injection state `c` (dynamics::cartesian_state in lvtraj's frame, whose X axis is Greenwich at lift-off),
///     zero on the target; `theta_g` [rad] is Greenwich's sidereal angle at lift-off, which rotates lvtraj's frame
///     into the true-equator inertial frame in which a RAAN is given (mission/launch.hpp);
///   - `t.scales()` : the same size, what a small error of each residual is (the optimiser's constraint scale);
///   - `t.validate(planet)` : throws lvtraj::invalid_input for a meaningless target, before any flight.
/// Laws: residuals are free of angle wrap (built from the angular-momentum and eccentricity vectors, never from
/// acos/atan2 of them) and continuously differentiable near the target.
///
/// A **control part** C (mission/controls.hpp) owns a slice of the decision vector:
///   - `C::size` : int constant >= 1;
///   - `c.lower(model)`, `c.upper(model)`, `c.scale(model)` : `std::array<double, C::size>` from the model vehicle
///     (bounds in SI; the scale is a typical magnitude for the optimiser);
///   - `c.name(k)` : convertible to `std::string`, the k-th variable's name with its unit ("payload_kg", "beta1_rad");
///   - a vehicle part: `c.apply(x, vehicle)` writes its variables (pointer to its slice) into a copy of the model;
///   - a steering part (exactly one per parameterisation): `C::steering_type` and `c.law(x, vehicle, start)`
///     returns the steering law for the vehicle as configured and the flight's start (nullopt: from the pad).
///
/// An **objective** O (mission/objectives.hpp): `o.value(plan, flight)` is the f to minimise from the flight plan
/// and its flight result; `o.scale()` its typical magnitude; `O::name` what it is.
#include <array>
#include <concepts>
#include <string>

#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::mission {

template <class T>
concept target = requires { { T::num_residuals } -> std::convertible_to<int>; } && (T::num_residuals > 0) &&
                 requires(const T& t, const dynamics::cartesian_state& c, double theta, const earth::spherical& e) {
                   { t.residuals(c, theta, e) } -> std::same_as<std::array<double, T::num_residuals>>;
                   { t.scales() } -> std::same_as<std::array<double, T::num_residuals>>;
                   t.validate(e);
                 };

template <class C, class Vehicle>
concept control_part = requires { { C::size } -> std::convertible_to<int>; } && (C::size >= 1) &&
                       requires(const C& c, const Vehicle& v, int k) {
                         { c.lower(v) } -> std::same_as<std::array<double, C::size>>;
                         { c.upper(v) } -> std::same_as<std::array<double, C::size>>;
                         { c.scale(v) } -> std::same_as<std::array<double, C::size>>;
                         { c.name(k) } -> std::convertible_to<std::string>;
                       };

/// A control part that steers (as opposed to one that changes the vehicle).
template <class C>
concept steering_part = requires { typename C::steering_type; };

}  // namespace lvtraj::mission
