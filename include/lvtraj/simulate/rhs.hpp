#pragma once
/// \file The right-hand side of one sub-phase: one monomorphic functor per (formulation, aero model, atmosphere,
/// steering law), with every callee visible to the compiler, so odeint integrates a fully inlined function.
/// No virtual call, no std::function, no allocation.
#include <cstddef>
#include <Eigen/Core>

#include "lvtraj/control/steering.hpp"
#include "lvtraj/core/config.hpp"
#include "lvtraj/dynamics/environment.hpp"
#include "lvtraj/dynamics/forces.hpp"
#include "lvtraj/vehicle/elements.hpp"

namespace lvtraj::simulate {

/// The augmented state: the formulation's states followed by the steering law's own states.
template <class Formulation, class Steering>
inline constexpr int state_size = Formulation::size + Steering::extra_states;

template <class Formulation, class Steering, class Scalar = double>
using state_vector = Eigen::Matrix<Scalar, state_size<Formulation, Steering>, 1>;

template <class Formulation, class Atmosphere, class Aero, class Steering>
struct phase_rhs {
  static constexpr int n = state_size<Formulation, Steering>;
  using state_type = state_vector<Formulation, Steering>;

  const dynamics::environment<Atmosphere>* env;
  const vehicle::thrust_state* propulsion;
  const Aero* aero;
  const Steering* steering;
  std::size_t* evaluations = nullptr;  ///< incremented per call when set
  std::size_t phase = 0;               ///< running sub-phase index (the steering context's)
  double phase_start = 0.0;            ///< [s] when this sub-phase started (the steering context's)

  /// The steering law's view of the state x (in this formulation's chart) with kinematics k at time t. The inertial
  /// vectors are formed only for a law that needs them (control::needs_inertial_state, and in this sub-phase:
  /// control::needs_inertial_state_in), from the formulation's local frame.
  template <class Scalar, class X>
  [[nodiscard]] control::steering_context<Scalar> context(const X& x, const dynamics::kinematics<Scalar>& k,
                                                         const Scalar& t) const {
    control::steering_context<Scalar> c;
    c.t = t;
    c.r = k.r;
    c.u = k.u;
    c.v = k.v;
    c.altitude = k.r - env->planet.radius();
    c.mu = env->planet.mu();
    c.burning = propulsion->burning();
    c.phase = phase;
    c.phase_start = phase_start;
    if constexpr (control::needs_inertial_state<Steering>) {
      if (control::needs_inertial_state_in(*steering, phase)) {
        const Eigen::Matrix<Scalar, 3, 3> frame = Formulation::local_frame(x, t, env->planet);
        c.up = frame * k.up;
        c.e_theta = frame * k.e_theta;
        c.e_h = frame * k.e_h;
        c.position = k.r * c.up;
        c.velocity = frame * k.v_inertial;
      } else {  // not read in this phase (control::by_phase with an in-plane law active): zero, not formed
        c.up = c.e_theta = c.e_h = c.position = c.velocity = dynamics::vec3<Scalar>::Zero();
      }
    }
    return c;
  }
  /// The steering context at (x, t).
  template <class Scalar, class X>
  [[nodiscard]] control::steering_context<Scalar> context_at(const X& x, const Scalar& t) const {
    return context(x, Formulation::kinematics_of(x, t, env->planet), t);
  }

  /// dx/dt at (x, t), written once against Scalar (double, or a dual number).
  template <class Scalar>
  void eval(const Eigen::Matrix<Scalar, n, 1>& x, Eigen::Matrix<Scalar, n, 1>& dxdt, const Scalar& t,
            dynamics::force_sample<Scalar>* forces = nullptr) const {
    const auto k = Formulation::kinematics_of(x, t, env->planet);
    const auto ctx = context(x, k, t);
    const Scalar* extra = x.data() + Formulation::size;
    const auto angles = steering->angles(ctx, extra);
    const Scalar mass = x[Formulation::size - 1];
    const auto f = dynamics::specific_force(*env, *propulsion, *aero, k, mass, angles);
    Formulation::derivative(x, k, f.specific_force, Scalar(propulsion->mass_flow), env->planet, dxdt);
    if constexpr (Steering::extra_states > 0) steering->derivative(ctx, extra, dxdt.data() + Formulation::size);
    if (forces != nullptr) *forces = f;
  }

  LVTRAJ_FLATTEN void operator()(const state_type& x, state_type& dxdt, double t) const {
    if (evaluations != nullptr) ++*evaluations;
    eval<double>(x, dxdt, t);
  }
};

}  // namespace lvtraj::simulate
