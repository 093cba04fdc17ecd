#pragma once
/// \file The steering-law concept.
///
/// A steering law S is an immutable policy that gives the thrust direction from time and state. It declares what
/// it has beyond the common members in `S::traits` (a control::law_traits), and the concept requires the members
/// that follow, so a member missing or misspelt is an error rather than a feature the simulator skips:
///   - `S::extra_states` : int constant >= 0, states the law integrates itself (the costate-free law's beta and z,
///     the primer vector). They are appended to the formulation's state at compile time and ride through the same
///     stepper;
///   - `S::traits` : control::law_traits (below);
///   - `s.angles(ctx, extra)` : `dynamics::thrust_angles<Scalar>` (pitch above the local horizontal, yaw out of
///     the instantaneous orbit plane of r and the inertial velocity) from a `steering_context<Scalar>` and a
///     pointer to its extra states. The angles are the one output of every law; a law that naturally gives a
///     direction (a primer vector) projects it on the context's local basis with `angles_along(ctx, d)`, which
///     `dynamics::thrust_direction` inverts exactly;
///   - `s.validate()` : throws lvtraj::invalid_input for a meaningless law, before any flight;
///   - when extra_states > 0: `s.derivative(ctx, extra, dextra)` writes their rates, and traits.start says where
///     they start: extra_start::fixed, `s.initial_extra()` returns their values at lift-off (or at the start of a
///     resumed flight); extra_start::from_state, `s.initial_extra_at(ctx)` computes them from the state where the
///     flight starts (the primer law scales its parameters by the local frame there). extra_states == 0 is
///     extra_start::none;
///   - traits.inertial: inertial_vectors::always, the context's inertial vectors (position, velocity and the local
///     basis in inertial coordinates) are filled; never (the default), they are left uninitialised and cost
///     nothing (the 1st formulation works in its local frame and never forms them); per_phase, a law that reads
///     them in some sub-phases only says where with `s.needs_inertial_state_in(phase)` : bool;
///   - traits.phase_hook: `s.on_phase_start(ctx, extra)` is called by the simulator at the start of every
///     sub-phase it flies (the first included, after the initial values), with a double context at that instant,
///     so that a law can (re)initialise its extra states when its phase begins (`control::by_phase`);
///   - traits.breakpoints: `s.breakpoints()` is a fixed-size std::array of times where the law has kinks; the
///     simulator ends steps there as it does at phase boundaries.
/// Laws: angles and derivative are pure functions of the context and the extra states, smooth between
/// breakpoints and sub-phase starts, written once against the scalar.
///
/// Parameter layout (for a control parameterisation that maps a decision vector x to a law): each family with free
/// parameters has `S::parameter_count`, `S::parameter_name(i)` (the unit in the name: "pitch_node[3]_deg",
/// "tan_pitch_rate_per_s"; dimensionless names have none), `s.parameters()` (x of this law, a std::array) and
/// `S::from_parameters(settings..., x)` (x a std::span of parameter_count values, validated; settings are the
/// non-decision data, e.g. a table's node times). Modelled by `control::parameterised`:
///   angle_table<N>      2 N  pitch_node[k]_deg (k < N), then yaw_node[k]_deg
///   inertial_plane_table<N, Yaw>  N (+ N) + 1  pitch_node[k]_deg, (yaw_node[k]_deg,) azimuth_deg
///   linear_tangent      4    pitch0_deg, tan_pitch_rate_per_s, yaw0_deg, yaw_rate_deg_per_s
///   primer_vector       5    pitch0_deg, yaw0_deg, rate_up, rate_theta, rate_h (units of sqrt(mu / r0^3))
///   costate_free_scaled 2    beta0_deg, zhat0
/// control::by_phase concatenates nothing itself: the mission layer maps slices of x to each segment's law.
#include <array>
#include <cmath>
#include <concepts>
#include <cstddef>
#include <string>
#include <tuple>
#include <type_traits>
#include <utility>

#include "lvtraj/core/scalar.hpp"
#include "lvtraj/dynamics/forces.hpp"
#include "lvtraj/dynamics/kinematics.hpp"

namespace lvtraj::control {

template <class Scalar>
struct steering_context {
  Scalar t;             ///< [s] since lift-off
  Scalar r;             ///< [m] geocentric distance
  Scalar u;             ///< [m/s] radial inertial speed
  Scalar v;             ///< [m/s] horizontal inertial speed
  Scalar altitude;      ///< [m]
  double mu;            ///< [m^3/s^2]
  bool burning;         ///< an engine burns in this phase
  std::size_t phase;    ///< running sub-phase index, counted over all elements from 0 (as initial_condition::first_phase)
  double phase_start;   ///< [s] since lift-off, when the law's phase started: the current sub-phase for a law flown
                        ///< alone, the first sub-phase of its segment under control::by_phase
  /// Inertial frame (X at longitude 0 at t = 0, Z north), filled only for laws with `needs_inertial_state`.
  dynamics::vec3<Scalar> position;  ///< [m]
  dynamics::vec3<Scalar> velocity;  ///< [m/s], inertial
  dynamics::vec3<Scalar> up;        ///< local vertical, position / r
  dynamics::vec3<Scalar> e_theta;   ///< local horizontal along the inertial velocity, in the orbit plane
  dynamics::vec3<Scalar> e_h;       ///< orbit normal, up x e_theta (positive yaw points here)

  /// [s] since the law's phase started.
  [[nodiscard]] Scalar time_in_phase() const { return t - phase_start; }
};

/// Where a law's own states start (law_traits::start).
enum class extra_start {
  none,       ///< it has none (extra_states == 0)
  fixed,      ///< `s.initial_extra()`: their values at lift-off or at a resumed start, known before the flight
  from_state  ///< `s.initial_extra_at(ctx)`: from the state where the flight (or the law's segment) starts
};

/// In which sub-phases a law reads the context's inertial vectors (law_traits::inertial).
enum class inertial_vectors {
  never,     ///< in none: they are left uninitialised
  always,    ///< in every sub-phase
  per_phase  ///< where `s.needs_inertial_state_in(phase)` says so (control::by_phase)
};

/// What a steering law has beyond the members every law has (`static constexpr law_traits traits{...}`).
struct law_traits {
  extra_start start = extra_start::none;
  inertial_vectors inertial = inertial_vectors::never;
  bool breakpoints = false;  ///< `s.breakpoints()`: the times of its kinks
  bool phase_hook = false;   ///< `s.on_phase_start(ctx, extra)` at every sub-phase start
};

/// True when the law reads the context's inertial vectors in some sub-phase.
template <class S>
inline constexpr bool needs_inertial_state = S::traits.inertial != inertial_vectors::never;

/// Whether the law reads the inertial vectors in sub-phase `phase` (control::by_phase: only while a law that needs
/// them is active).
template <class S>
[[nodiscard]] bool needs_inertial_state_in(const S& s, std::size_t phase) {
  if constexpr (S::traits.inertial == inertial_vectors::per_phase) return s.needs_inertial_state_in(phase);
  else return S::traits.inertial == inertial_vectors::always;
}

/// Pitch and yaw of the unit direction d (inertial coordinates) in the context's local basis: the inverse of
/// dynamics::thrust_direction, d = sin(beta) cos(delta) up + cos(beta) cos(delta) e_theta + sin(delta) e_h.
/// Needs a context with inertial vectors. The yaw lies in [-90, 90] deg.
template <class Scalar>
[[nodiscard]] dynamics::thrust_angles<Scalar> angles_along(const steering_context<Scalar>& c,
                                                          const dynamics::vec3<Scalar>& d) {
  using std::asin;
  using std::atan2;
  const Scalar along_h = d.dot(c.e_h);  // clamped against round-off: |d| = 1
  return {atan2(d.dot(c.up), d.dot(c.e_theta)), asin(value(along_h) > 1 ? Scalar(1) : (value(along_h) < -1 ? Scalar(-1) : along_h))};
}

/// The members every law has.
template <class S>
concept steering_law_common = requires {
  { S::extra_states } -> std::convertible_to<int>;
  { S::traits } -> std::convertible_to<law_traits>;
} && (S::extra_states >= 0) && requires(const S& s, const steering_context<double>& c, const double* extra) {
  { s.angles(c, extra) } -> std::same_as<dynamics::thrust_angles<double>>;
  s.validate();
};

/// A law's own states: their rates and where they start, as traits.start says.
template <class S>
concept extra_state_members =
    ((S::extra_states == 0) == (S::traits.start == extra_start::none)) &&
    (S::extra_states == 0 || requires(const S& s, const steering_context<double>& c, const double* x, double* dx) {
      s.derivative(c, x, dx);
    }) &&
    (S::traits.start != extra_start::fixed || requires(const S& s) {
      { s.initial_extra() } -> std::convertible_to<std::array<double, S::extra_states>>;
    }) &&
    (S::traits.start != extra_start::from_state || requires(const S& s, const steering_context<double>& c) {
      { s.initial_extra_at(c) } -> std::convertible_to<std::array<double, S::extra_states>>;
    });

/// The members traits.inertial, traits.phase_hook and traits.breakpoints call for.
template <class S>
concept declared_members =
    (S::traits.inertial != inertial_vectors::per_phase || requires(const S& s, std::size_t phase) {
      { s.needs_inertial_state_in(phase) } -> std::convertible_to<bool>;
    }) &&
    (!S::traits.phase_hook || requires(const S& s, const steering_context<double>& c, double* extra) {
      s.on_phase_start(c, extra);
    }) &&
    (!S::traits.breakpoints || requires(const S& s) {
      std::tuple_size<std::remove_cvref_t<decltype(s.breakpoints())>>::value;
    });

template <class S>
concept steering_law = steering_law_common<S> && extra_state_members<S> && declared_members<S>;

/// A law with the parameter layout above.
template <class S>
concept parameterised = requires(const S& s, std::size_t i) {
  { S::parameter_count } -> std::convertible_to<std::size_t>;
  { S::parameter_name(i) } -> std::convertible_to<std::string>;
  { s.parameters() } -> std::convertible_to<std::array<double, S::parameter_count>>;
};

/// The law's extra states where a flight (or its segment) starts in context c: initial_extra_at(c) or
/// initial_extra(), as traits.start says.
template <class S>
[[nodiscard]] std::array<double, S::extra_states> start_extra(const S& s, const steering_context<double>& c) {
  if constexpr (S::traits.start == extra_start::from_state) return s.initial_extra_at(c);
  else return s.initial_extra();
}

/// The number of the law's breakpoints (0 without traits.breakpoints).
template <class S>
inline constexpr std::size_t breakpoint_count = [] {
  if constexpr (S::traits.breakpoints)
    return std::tuple_size_v<std::remove_cvref_t<decltype(std::declval<const S&>().breakpoints())>>;
  else
    return std::size_t{0};
}();

}  // namespace lvtraj::control
