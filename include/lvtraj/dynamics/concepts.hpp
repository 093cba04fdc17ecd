#pragma once
/// \file The formulation concept: what simulate::fly<F> and its dual-number replay need of a set of equations of
/// motion (dynamics::inertial_orbit_plane, planet_fixed, cartesian).
///
/// A formulation F is a stateless policy: every member is static. Associated constants:
///   - `F::size` : int constant >= 1, the number of its states; the mass is the last one, `s[F::size - 1]` (the
///     simulator appends the steering law's own states after it);
///   - `F::name` : convertible to std::string_view, what it is ("inertial Cartesian");
///   - `F::startup_chart` : bool, whether its coordinates are singular somewhere a flight may be (at lift-off, at
///     V = 0 or in an equatorial orbit plane): the simulator then starts it in the Cartesian chart, switches to
///     it where `regular()` holds and back where `singular()` does. A formulation regular everywhere a flight goes
///     says false and has neither.
/// Valid expressions, for a state `s` (an Eigen column vector of F::size or more entries, the extra ones ignored)
/// of scalar S (double, long double, a dual number), `const S& t` [s] since lift-off, an `earth::spherical e`, an
/// inertial `basic_cartesian_state<S> c`, a thrust-plus-aerodynamic specific force `vec3<S> f` and a mass flow
/// `const S& mdot`:
///   - `F::kinematics_of(s, t, e)` : `kinematics<S>`, the motion in the frame F finds cheapest;
///   - `F::derivative(s, k, f, mdot, e, ds)` : writes ds/dt into `ds` (k: kinematics_of's result at s);
///   - `F::radius(s)`, `F::radial_speed(s)` : S, [m] and [m/s] (the ground-impact test after every step);
///   - `F::local_frame(s, t, e)` : 3x3 matrix of S, kinematics_of's frame in inertial coordinates;
///   - `F::to_cartesian(s, t, e)` : `basic_cartesian_state<S>`; `F::from_cartesian(c, t, e, s)` writes s;
///   - when F::startup_chart: `F::regular(c, e, speed)` : bool on an inertial double state (may F take over from
///     the Cartesian chart here?) and `F::singular(s, speed)` : bool on its own state (must it hand back?), with
///     the minimum horizontal speed [m/s] (simulate::options::planet_fixed_min_horizontal_speed).
/// Laws: from_cartesian(to_cartesian(s)) is s and to_cartesian(from_cartesian(c)) is c, to roundoff, away from
/// the singularities; kinematics_of's up, e_theta, e_h are orthonormal and right-handed, v_inertial is the inertial
/// velocity, v_relative the velocity relative to the atmosphere turning with the planet; radius(s) and
/// radial_speed(s) are |r| and r.v/|r| of to_cartesian(s); derivative writes -mdot into the mass's rate and, with
/// f = 0, moves the state along a Kepler orbit; where regular(c, e, v) holds, singular(from_cartesian(c), v / 2)
/// does not (the factor 2 keeps the charts from alternating); every member is written once against the scalar.
#include <concepts>
#include <string_view>
#include <Eigen/Core>

#include "lvtraj/dynamics/kinematics.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::dynamics {

/// The members of a formulation F in the scalar S (double for the flight; another scalar checks that they are
/// templates, as the replay in dual numbers needs).
template <class F, class S>
concept formulation_in = requires(const Eigen::Matrix<S, F::size, 1>& s, Eigen::Matrix<S, F::size, 1>& ds,
                                  const kinematics<S>& k, const vec3<S>& f, const S& t, const S& mdot,
                                  const basic_cartesian_state<S>& c, const earth::spherical& e) {
  { F::kinematics_of(s, t, e) } -> std::same_as<kinematics<S>>;
  F::derivative(s, k, f, mdot, e, ds);
  { F::radius(s) } -> std::convertible_to<S>;
  { F::radial_speed(s) } -> std::convertible_to<S>;
  { F::local_frame(s, t, e) } -> std::convertible_to<Eigen::Matrix<S, 3, 3>>;
  { F::to_cartesian(s, t, e) } -> std::same_as<basic_cartesian_state<S>>;
  F::from_cartesian(c, t, e, ds);
};

/// The start-up chart's predicates of a formulation with F::startup_chart.
template <class F>
concept startup_chart_members = requires(const cartesian_state& c, const earth::spherical& e,
                                         const Eigen::Matrix<double, F::size, 1>& s, double speed) {
  { F::regular(c, e, speed) } -> std::same_as<bool>;
  { F::singular(s, speed) } -> std::same_as<bool>;
};

template <class F>
concept formulation = requires {
  { F::size } -> std::convertible_to<int>;
  { F::name } -> std::convertible_to<std::string_view>;
  { F::startup_chart } -> std::convertible_to<bool>;
} && (F::size >= 1) && formulation_in<F, double> && formulation_in<F, long double> &&
                      (!F::startup_chart || startup_chart_members<F>);

}  // namespace lvtraj::dynamics
