#pragma once
/// \file Reads a mission deck's `environment` section (planet, atmosphere, launch site, launch epoch) into a
/// deck::environment_description.
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "lvtraj/core/units.hpp"
#include "lvtraj/deck/description.hpp"
#include "lvtraj/deck/reader.hpp"
#include "lvtraj/earth/sidereal.hpp"
#include "lvtraj/earth/spherical.hpp"

namespace lvtraj::deck {

namespace detail {

/// "2026-03-20T12:00:00" (UTC) to a Julian date.
inline double julian_date_of(const std::string& text, const std::string& path) {
  int y = 0, mo = 0, d = 0, h = 0, mi = 0;
  double s = 0.0;
  char tail = 0;
  const json shown = text;
  if (std::sscanf(text.c_str(), "%4d-%2d-%2dT%2d:%2d:%lf%c", &y, &mo, &d, &h, &mi, &s, &tail) != 6 || mo < 1 || mo > 12 ||
      d < 1 || d > 31 || h < 0 || h > 23 || mi < 0 || mi > 59 || !(s >= 0.0 && s < 61.0) || y < 1900 || y > 2199)
    fail(path, shown, "a UTC date and time \"YYYY-MM-DDTHH:MM:SS\" (years 1900-2199)");
  return earth::julian_date(y, mo, d, h, mi, s);
}

/// An angle given as `<key>_deg` (decimal degrees) or `<key>_dms` ([degrees, minutes, seconds], the sign on the
/// degrees), in radians.
inline double angle(object_reader& o, const std::string& key, double lo_deg, double hi_deg) {
  const bool deg = o.has(key + "_deg"), dms = o.has(key + "_dms");
  if (deg == dms)
    throw deck_error(o.path_of(key + "_deg"), o.path_of(key + "_deg") + ": " + (deg ? "given together with " + key + "_dms" : "missing") +
                                                   " (must be exactly one of " + key + "_deg or " + key + "_dms)");
  if (deg) return units::deg_to_rad(o.number(key + "_deg", bound::closed(lo_deg, hi_deg)));
  const auto v = o.numbers(key + "_dms", 3, 3);
  const std::string p = o.path_of(key + "_dms");
  if (!(std::abs(v[0]) <= std::max(std::abs(lo_deg), hi_deg)) || v[1] < 0 || v[1] >= 60 || v[2] < 0 || v[2] >= 60)
    fail(p, json(v), "[degrees, minutes in [0, 60), seconds in [0, 60)]");
  const double r = units::dms_to_rad(v[0], v[1], v[2]);
  if (!(r >= units::deg_to_rad(lo_deg) && r <= units::deg_to_rad(hi_deg)))
    fail(p, json(v), "an angle in [" + shortest(lo_deg) + ", " + shortest(hi_deg) + "] deg");
  return r;
}

inline environment_description parse_environment(object_reader o) {
  environment_description e;
  if (o.has("planet")) {
    auto p = o.object("planet");
    e.mu = p.number_or("mu_m3_s2", e.mu, bound::positive());
    e.radius = p.number_or("radius_m", e.radius, bound::positive());
    e.rotation_rate = p.number_or("rotation_rate_rad_s", e.rotation_rate, bound::any());
    if (p.has("g0_m_s2")) {
      const double g0 = p.number("g0_m_s2", bound::positive());
      if (g0 != earth::standard_gravity)
        fail(p.path_of("g0_m_s2"), g0, shortest(earth::standard_gravity) + " (the standard gravity of Isp in seconds; no other is supported)");
    }
    p.finish({"mu_m3_s2", "radius_m", "rotation_rate_rad_s", "g0_m_s2"});
  }
  {
    auto a = o.object("atmosphere");
    e.atmosphere = a.choice("model", {"us76", "exponential", "vacuum"});
    if (e.atmosphere == "exponential") {
      e.sea_level_density = a.number("sea_level_density_kg_m3", bound::positive());
      e.scale_height = a.number("scale_height_m", bound::positive());
      e.temperature = a.number_or("temperature_K", e.temperature, bound::positive());
      a.finish({"model", "sea_level_density_kg_m3", "scale_height_m", "temperature_K"});
    } else {
      a.finish({"model"});
    }
  }
  {
    auto s = o.object("site");
    e.site.latitude = angle(s, "latitude", -90.0, 90.0);
    e.site.longitude = angle(s, "longitude", -360.0, 360.0);
    e.site.altitude = s.number_or("altitude_m", 0.0, bound::closed(0.0, 9000.0));
    if (!(std::abs(e.site.latitude) <= std::numbers::pi / 2 - earth::site::pole_margin))
      fail(s.path_of(s.has("latitude_deg") ? "latitude_deg" : "latitude_dms"), units::rad_to_deg(e.site.latitude),
           "at least 1e-6 rad (5.7e-5 deg) from a pole: due east is undefined there");
    s.finish({"latitude_deg", "latitude_dms", "longitude_deg", "longitude_dms", "altitude_m"});
  }
  if (o.has("launch_epoch_utc"))
    e.greenwich_sidereal_angle = earth::greenwich_sidereal_angle(julian_date_of(o.string("launch_epoch_utc"), o.path_of("launch_epoch_utc")));
  o.finish({"planet", "atmosphere", "site", "launch_epoch_utc"});
  return e;
}

}  // namespace detail

}  // namespace lvtraj::deck
