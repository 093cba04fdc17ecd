#pragma once
/// \file The atmosphere concept.
///
/// An atmosphere model A is an immutable policy object. Associated constant:
///   - `A::has_kinks` : bool, whether its derivatives jump at some altitudes (US76's layer bases).
/// Valid expressions, for `const A& a` and a geometric altitude `h` [m] of any `Scalar` type (double, or a dual
/// number for exact derivatives):
///   - `a.template at<Scalar>(h)` returns an `atmosphere::state<Scalar>` {temperature [K], pressure [Pa],
///     density [kg/m^3], speed_of_sound [m/s]};
///   - when A::has_kinks, `a.kinks()`: a std::span<const double> of the geometric altitudes [m], ascending, where
///     the model's derivatives jump: the flight lands steps on them (simulate/fly.hpp).
/// Laws: density and pressure are continuous, positive below the model's top and non-increasing in h; below
/// h = 0 the sea-level layer is extrapolated (a vehicle never flies there, but an integrator may probe it).
#include <concepts>
#include <span>

namespace lvtraj::atmosphere {

template <class Scalar>
struct state {
  Scalar temperature;     ///< [K]
  Scalar pressure;        ///< [Pa]
  Scalar density;         ///< [kg/m^3]
  Scalar speed_of_sound;  ///< [m/s]
};

template <class A>
concept model = requires(const A& a, double h) {
  { A::has_kinks } -> std::convertible_to<bool>;
  { a.template at<double>(h) } -> std::same_as<state<double>>;
} && (!A::has_kinks || requires(const A& a) {
  { a.kinks() } -> std::convertible_to<std::span<const double>>;
});

}  // namespace lvtraj::atmosphere
