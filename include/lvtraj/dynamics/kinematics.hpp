#pragma once
/// \file What the forces need to know about the vehicle's motion, in whichever orthonormal frame a formulation
/// finds cheapest (its own local frame, or the inertial frame). Vectors are 3-vectors in that frame.
#include <array>
#include <type_traits>
#include <utility>
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace lvtraj::dynamics {

template <class Scalar>
using vec3 = Eigen::Matrix<Scalar, 3, 1>;

template <class Scalar>
struct kinematics {
  Scalar r;               ///< geocentric distance [m]
  vec3<Scalar> up;        ///< local vertical (radial) unit vector
  vec3<Scalar> e_theta;   ///< local horizontal unit vector along the inertial velocity (in the orbit plane)
  vec3<Scalar> e_h;       ///< orbit normal unit vector, up x e_theta
  vec3<Scalar> v_inertial;///< inertial velocity [m/s]
  vec3<Scalar> v_relative;///< velocity relative to the rotating atmosphere, v_I - omega_E x r [m/s]
  Scalar u;               ///< radial inertial speed [m/s]
  Scalar v;               ///< horizontal inertial speed [m/s]
  /// The formulation's own scratch: the sines and cosines its kinematics_of computed, which its derivative reuses
  /// instead of calling libm again (sincos is most of a right-hand side's cost: docs/performance.md).
  std::array<Scalar, 6> trig{};
};

/// Inertial Cartesian position, velocity and mass: the common currency between formulations (Eqs. 22-23).
/// Scalar is double, or a dual number for the flight's sensitivities (simulate/sensitivity.hpp).
template <class Scalar>
struct basic_cartesian_state {
  vec3<Scalar> position = vec3<Scalar>::Zero();  ///< [m], inertial frame, X at longitude 0 at t = 0
  vec3<Scalar> velocity = vec3<Scalar>::Zero();  ///< [m/s], inertial
  Scalar mass = 0.0;                             ///< [kg]
};
using cartesian_state = basic_cartesian_state<double>;

/// The scalar of a state vector (double, or a dual number).
template <class V>
using scalar_of = std::decay_t<decltype(std::declval<const V&>()[0])>;

}  // namespace lvtraj::dynamics
