#pragma once
/// \file Reads a mission deck's `dispersions` section (reserve, per-stage and vehicle-wide distributions,
/// density profile, guidance ranges) into a deck::dispersion_description.
#include <algorithm>
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "lvtraj/core/units.hpp"
#include "lvtraj/deck/description.hpp"
#include "lvtraj/deck/read_vehicle.hpp"
#include "lvtraj/deck/reader.hpp"
#include "lvtraj/dispersion/random.hpp"

namespace lvtraj::deck {

namespace detail {

/// A dispersed quantity: {"distribution": "normal", "three_sigma": s, "mean": m (0)} or {"distribution":
/// "uniform", "min": a, "max": b}; `value` bounds the mean and the ends, `spread` the 3-sigma value.
inline dispersion::distribution parse_distribution(object_reader o, const bound& value, const bound& spread) {
  const std::string kind = o.choice("distribution", {"normal", "uniform"});
  if (kind == "normal") {
    const double mean = o.number_or("mean", 0.0, value);
    const double three_sigma = o.number("three_sigma", spread);
    o.finish({"distribution", "mean", "three_sigma"});
    return dispersion::distribution::normal_3sigma(mean, three_sigma);
  }
  const double lo = o.number("min", value), hi = o.number("max", value);
  if (!(hi >= lo)) fail(o.path_of("max"), hi, ">= min = " + shortest(lo));
  o.finish({"distribution", "min", "max"});
  return dispersion::distribution::uniform(lo, hi);
}

/// The values of a relative deviation (0.02 = +2 %): a mean or end in (-1, 1), a 3-sigma value in [0, 1).
inline const bound relative_value{-1.0, 1.0, true, true}, relative_spread{0.0, 1.0, false, true};
/// A time error [s]: within a minute.
inline const bound time_value = bound::closed(-60.0, 60.0), time_spread = bound::closed(0.0, 60.0);

inline dispersion_description parse_dispersions(object_reader o, const vehicle_description& v) {
  dispersion_description d;
  d.reserve = o.number("reserve_kg", bound::positive());
  if (o.has("reserve_probabilities")) {
    d.probabilities = o.numbers("reserve_probabilities", 1, 10, {0.0, 1.0, true, true});
    if (std::find(d.probabilities.begin(), d.probabilities.end(), 0.9973) == d.probabilities.end()) d.probabilities.push_back(0.9973);
  }
  d.stages.resize(v.stages.size());
  if (o.has("stages")) {
    auto st = o.object("stages");
    const json& stages = o.get("stages", "");
    std::vector<bool> seen(v.stages.size(), false);
    for (const auto& [key, value] : stages.items()) {
      const std::size_t k = stage_named(key, v, st.path_of(key));
      if (seen[k]) fail(st.path_of(key), value, "absent: stage " + std::to_string(k) + " is given twice (by its name and its index)");
      seen[k] = true;
      auto s = st.object(key);
      auto& out = d.stages[k];
      const std::pair<const char*, dispersion::distribution*> keys[] = {{"mass_flow_relative", &out.mass_flow}, {"isp_relative", &out.isp},
                                                                       {"propellant_relative", &out.propellant}, {"dry_mass_relative", &out.dry_mass}};
      for (const auto& [name, target] : keys)
        if (s.has(name)) *target = parse_distribution(s.object(name), relative_value, relative_spread);
      s.finish({"mass_flow_relative", "isp_relative", "propellant_relative", "dry_mass_relative"});
    }
    st.finish({});
  }
  const std::pair<const char*, dispersion::distribution*> relative[] = {{"drag_relative", &d.drag}, {"density_scale_relative", &d.density_scale},
                                                                        {"pitch_over_rate_relative", &d.pitch_over_rate}};
  for (const auto& [name, target] : relative)
    if (o.has(name)) *target = parse_distribution(o.object(name), relative_value, relative_spread);
  const std::pair<const char*, dispersion::distribution*> times[] = {{"liftoff_delay_s", &d.liftoff_delay}, {"pitch_over_time_s", &d.pitch_over_time}};
  for (const auto& [name, target] : times)
    if (o.has(name)) *target = parse_distribution(o.object(name), time_value, time_spread);
  {
    auto p = o.object("density_profile");
    const auto h = p.numbers("altitude_km", 2, max_profile_nodes, bound::closed(0.0, 1000.0));
    for (std::size_t k = 1; k < h.size(); ++k)
      if (!(h[k] > h[k - 1])) fail(p.path_of("altitude_km") + "[" + std::to_string(k) + "]", h[k], "> the previous altitude (strictly increasing)");
    d.profile_three_sigma = p.numbers("three_sigma_relative", h.size(), h.size(), relative_spread);
    for (const double x : h) d.profile_altitude.push_back(units::km_to_m(x));
    d.correlation_length = units::km_to_m(p.number("correlation_length_km", bound::positive()));
    p.finish({"altitude_km", "three_sigma_relative", "correlation_length_km"});
  }
  if (o.has("guidance")) {
    auto g = o.object("guidance");
    const auto range = [&](const char* key, const bound& b, double scale, double& lo, double& hi) {
      if (!g.has(key)) return;
      auto r = g.object(key);
      const double a = r.number("min", b), z = r.number("max", b);
      if (!(z > a)) fail(r.path_of("max"), z, "> min = " + shortest(a));
      r.finish({"min", "max"});
      lo = a * scale;
      hi = z * scale;
    };
    range("beta0_deg", bound::closed(-90.0, 90.0), units::deg, d.beta0_min, d.beta0_max);
    range("zhat0", bound::closed(-100.0, 100.0), 1.0, d.zhat0_min, d.zhat0_max);
    g.finish({"beta0_deg", "zhat0"});
  }
  o.finish({"reserve_kg", "reserve_probabilities", "stages", "drag_relative", "density_scale_relative", "density_profile",
            "liftoff_delay_s", "pitch_over_time_s", "pitch_over_rate_relative", "guidance"});
  return d;
}

}  // namespace detail

}  // namespace lvtraj::deck
