#pragma once
// A deck's path constraints (mission.path_constraints) as a mission problem's inequalities, and their lines in the
// summary (direct.hpp with path.cpp, table.hpp).
#include <cstddef>
#include <limits>
#include <string>

#include <lvtraj/deck/description.hpp>
#include <lvtraj/mission/path_constraints.hpp>

#include "summary.hpp"

namespace lvtraj_command {

/// A deck's path constraints: slot k limits path quantity k (simulate::path_quantity); a quantity the deck does not
/// limit has +inf, an inequality that is never active. One problem type serves every set of limits.
using deck_path_limits = lvtraj::mission::path_constraints<static_cast<int>(lvtraj::simulate::path_quantity_count)>;

/// The deck's path limits in their slots.
inline deck_path_limits path_limits_of(const lvtraj::deck::description& d) {
  deck_path_limits p;
  for (std::size_t k = 0; k < p.limits.size(); ++k)
    p.limits[k] = {static_cast<lvtraj::simulate::path_quantity>(k), std::numeric_limits<double>::infinity()};
  for (const auto& [quantity, limit] : d.mission.path_limits) p.limits[static_cast<std::size_t>(quantity)].limit = limit;
  return p;
}

/// Appends the deck's path limits (mission.path_constraints, SI as keyed there) to o.table and o.summary
/// ["path_constraints"]: each limit, the optimum's peak and its multiplier nu (> 0: the limit is active; the
/// optimiser's units, d objective / d g with g = peak / limit - 1).
template <class Multipliers>
void summarise_path_limits(outcome& o, const lvtraj::deck::description& d, const lvtraj::simulate::path_peaks& peaks,
                           const Multipliers& nu) {
  if (d.mission.path_limits.empty()) return;
  o.summary["path_constraints"] = nlohmann::json::object();
  for (const auto& [quantity, limit] : d.mission.path_limits) {
    const auto k = static_cast<std::size_t>(quantity);
    const char* key = lvtraj::deck::path_limit_key(quantity);
    const double peak = peaks[quantity].value, multiplier = nu[static_cast<Eigen::Index>(k)] + 0.0;  // + 0: no "-0"
    appendf(o.table, "%-48s %.6g: peak %.6g at t = %.1f s (%s, multiplier %.3g)\n", ("path limit " + std::string(key)).c_str(),
            limit, peak, peaks[quantity].t, multiplier > 0.0 ? "active" : "inactive", multiplier);
    o.summary["path_constraints"][key] = {{"limit", limit}, {"peak", peak}, {"t_s", peaks[quantity].t}, {"multiplier", multiplier}};
  }
}

}  // namespace lvtraj_command
