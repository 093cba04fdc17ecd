#pragma once
/// \file The target concept: what a mission's injection state must satisfy (the models are in mission/targets.hpp).
///
/// A target T is an immutable value. Associated constants:
///   - `T::num_residuals` : int constant > 0;
///   - `T::differentiable` : bool, whether `residuals` is also a template on the state's scalar (below), so that
///     the flight's dual-number replay differentiates it (mission/sensitivity.hpp); false: the problem's
///     derivatives are finite differences.
/// Valid expressions, for `const T& t`, an inertial injection state `c` (dynamics::cartesian_state in lvtraj's
/// frame, whose X axis is Greenwich at lift-off), Greenwich's sidereal angle at lift-off `theta_g` [rad] (double)
/// and a planet `e` (earth::spherical):
///   - `t.residuals(c, theta_g, e)` : `std::array<double, T::num_residuals>`, zero on the target; theta_g turns
///     lvtraj's frame into the true-equator inertial frame in which a RAAN is given (mission/targets.hpp);
///   - when T::differentiable, the same with `c` a `basic_cartesian_state<S>` and `theta_g` an S, for any scalar S
///     (a dual number): `std::array<S, T::num_residuals>`;
///   - `t.scales()` : `std::array<double, T::num_residuals>`, what a small error of each residual is (the
///     optimiser's constraint scales);
///   - `t.validate(e)` : throws lvtraj::invalid_input for a meaningless target, before any flight.
/// Laws: the residuals are smooth functions of the state, free of angle wrap (built from the angular-momentum and
/// eccentricity vectors, never from acos/atan2 of them) and continuously differentiable near the target; the
/// scales are positive; in every scalar the residuals' values are the double ones.
#include <array>
#include <concepts>

#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::mission {

/// The residuals of a differentiable target in the scalar S.
template <class T, class S>
concept target_residuals_in = requires(const T& t, const dynamics::basic_cartesian_state<S>& c, const S& theta,
                                       const earth::spherical& e) {
  { t.residuals(c, theta, e) } -> std::same_as<std::array<S, T::num_residuals>>;
};

template <class T>
concept target = requires {
  { T::num_residuals } -> std::convertible_to<int>;
  { T::differentiable } -> std::convertible_to<bool>;
} && (T::num_residuals > 0) && requires(const T& t, const earth::spherical& e) {
  { t.scales() } -> std::same_as<std::array<double, T::num_residuals>>;
  t.validate(e);
} && target_residuals_in<T, double> && (!T::differentiable || target_residuals_in<T, long double>);

}  // namespace lvtraj::mission
