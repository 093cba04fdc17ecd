#pragma once
/// \file A launch site on the spherical Earth.
#include <cmath>
#include <numbers>

#include "lvtraj/core/error.hpp"
#include "lvtraj/core/units.hpp"

namespace lvtraj::earth {

/// Geocentric latitude and longitude of the pad [rad], altitude of the pad [m]. At t = 0 the Earth-fixed and the
/// inertial frames coincide (the inertial X axis points at longitude 0 at lift-off).
struct site {
  double latitude = 0.0;
  double longitude = 0.0;
  double altitude = 0.0;

  /// [rad] Smallest distance of a site from a pole. At a pole "due east" (the direction of the pad's motion,
  /// omega_E x r, along which the flight's plane is laid) is undefined; a pole typed as +-90 deg lands 6e-17 rad
  /// off it in double, and its "east" is an artifact of that rounding. 1e-6 rad keeps the pad 6.4 m (a vehicle's
  /// size) off the rotation axis, so east is a physical direction. The margin is physical, not numerical: the
  /// three formulations agree to 1 cm down to 1e-10 deg from the pole (measured on VLS-1).
  static constexpr double pole_margin = 1e-6;

  void validate() const {
    check::finite("site.latitude", latitude);
    if (!(std::abs(latitude) <= std::numbers::pi / 2 - pole_margin))
      throw invalid_input("site.latitude", latitude,
                          "a latitude [rad] with |latitude| <= pi/2 - 1e-6 (90 deg less 5.7e-5 deg): due east is undefined at a pole");
    check::in_range("site.longitude", longitude, -2 * std::numbers::pi, 2 * std::numbers::pi);
    check::non_negative("site.altitude", altitude);
  }
  [[nodiscard]] static site from_degrees(double latitude_deg, double longitude_deg, double altitude_m = 0.0) {
    return {units::deg_to_rad(latitude_deg), units::deg_to_rad(longitude_deg), altitude_m};
  }
};

/// Alcantara Launch Center (paper, section VLS-1: 2 deg 22' 39.52" S, 44 deg 23' 57.71" W).
[[nodiscard]] inline site alcantara() {
  return {units::dms_to_rad(-2, 22, 39.52), units::dms_to_rad(-44, 23, 57.71), 0.0};
}
/// Guiana Space Centre, Kourou (ELA-3: 5.236 deg N, 52.768 deg W).
[[nodiscard]] inline site kourou() { return site::from_degrees(5.236, -52.768); }

}  // namespace lvtraj::earth
