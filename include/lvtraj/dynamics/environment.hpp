#pragma once
/// \file The flight environment: planet, atmosphere model (a template policy), launch site and the sidereal angle
/// at lift-off.
#include "lvtraj/atmosphere/concepts.hpp"
#include "lvtraj/earth/site.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::dynamics {

template <atmosphere::model Atmosphere>
struct environment {
  using atmosphere_type = Atmosphere;
  earth::spherical planet{};
  Atmosphere atmosphere{};
  earth::site site{};
  /// [rad] Greenwich's sidereal angle at lift-off (earth/sidereal.hpp, from the launch epoch): the turn about the
  /// pole from lvtraj's inertial frame (X through Greenwich at lift-off) to the true-equator frame of a RAAN.
  /// The flight does not depend on it (spherical, uniformly rotating Earth); targets and reports do.
  double greenwich_sidereal_angle = 0.0;

  void validate() const {
    site.validate();
    check::finite("environment.greenwich_sidereal_angle", greenwich_sidereal_angle);
  }
};

}  // namespace lvtraj::dynamics
