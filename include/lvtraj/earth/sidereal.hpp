#pragma once
/// \file The launch epoch and Greenwich's sidereal angle: what ties lvtraj's inertial frame (X axis through
/// Greenwich at lift-off) to the true-equator inertial frame in which a RAAN is given (X towards the equinox).
/// On a spherical, uniformly rotating Earth nothing in the flight depends on the epoch; it only turns the frame.
#include <cmath>
#include <numbers>

#include "lvtraj/core/error.hpp"

namespace lvtraj::earth {

/// Julian date of a UT1 calendar date (Vallado, Fundamentals of Astrodynamics, 4th ed., Algorithm 14; valid
/// 1900-2100).
[[nodiscard]] inline double julian_date(int year, int month, int day, int hour = 0, int minute = 0, double second = 0.0) {
  check::in_range("epoch.year", year, 1900, 2100);
  check::in_range("epoch.month", month, 1, 12);
  check::in_range("epoch.day", day, 1, 31);
  check::in_range("epoch.hour", hour, 0, 23);
  check::in_range("epoch.minute", minute, 0, 59);
  check::in_range("epoch.second", second, 0.0, 61.0);  // 60.x in a leap second
  return 367.0 * year - std::floor(7.0 * (year + std::floor((month + 9) / 12.0)) / 4.0) + std::floor(275.0 * month / 9.0) +
         day + 1721013.5 + ((second / 60.0 + minute) / 60.0 + hour) / 24.0;
}

/// Greenwich mean sidereal angle [rad] in [0, 2 pi) at a UT1 Julian date (IAU-82 GMST, Vallado Eq. 3-47).
[[nodiscard]] inline double greenwich_sidereal_angle(double julian_date_ut1) {
  check::finite("epoch.julian_date", julian_date_ut1);
  const double T = (julian_date_ut1 - 2451545.0) / 36525.0;  // Julian centuries since J2000 (Vallado Eq. 3-42)
  const double seconds = 67310.54841 + (876600.0 * 3600.0 + 8640184.812866) * T + 0.093104 * T * T - 6.2e-6 * T * T * T;
  const double turn = std::fmod(seconds / 86400.0, 1.0);  // a sidereal day is 86400 s of this "time"
  return 2 * std::numbers::pi * (turn < 0 ? turn + 1.0 : turn);
}

}  // namespace lvtraj::earth
