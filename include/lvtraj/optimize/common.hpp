#pragma once
/// \file What every optimiser in lvtraj::optimize shares: the status enumeration and its spelling, the no-op
/// progress callback and the checks of options and bounds, naming "<solver>::options::<field>" or
/// "lower_bounds()[i]".
#include <cmath>
#include <limits>
#include <sstream>
#include <string>
#include <string_view>

#include <Eigen/Core>

#include "lvtraj/core/error.hpp"

namespace lvtraj::optimize {

/// Why a solve stopped: one enumeration for every optimiser (each uses the values that apply to it).
enum class status {
  converged,             ///< gradient_projection: the KKT conditions hold to the tolerances; particle_swarm: the
                         ///< bests stagnated and the best is feasible
  iteration_limit,       ///< max_iterations reached (particle_swarm: with a feasible best)
  infeasible,            ///< the constraints cannot be met: gradient_projection's restoration failed, or
                         ///< particle_swarm found no feasible point in max_iterations
  stalled,               ///< gradient_projection: (nearly) feasible, but the line search cannot decrease the merit
  stagnated_infeasible,  ///< particle_swarm: the swarm settled without finding a feasible point
  evaluation_failed      ///< the problem could not be evaluated (at x0, or at every point tried)
};

/// The status's name, spelled as its enumerator ("iteration_limit"), as JSON outputs print it.
[[nodiscard]] constexpr std::string_view to_string(status s) noexcept {
  switch (s) {
    case status::converged: return "converged";
    case status::iteration_limit: return "iteration_limit";
    case status::infeasible: return "infeasible";
    case status::stalled: return "stalled";
    case status::stagnated_infeasible: return "stagnated_infeasible";
    case status::evaluation_failed: return "evaluation_failed";
  }
  return "unknown";
}

/// Default progress callback of every solve(): `progress(iteration, f, violation)` does nothing.
struct no_progress {
  constexpr void operator()(int /*iteration*/, double /*f*/, double /*violation*/) const noexcept {}
};

namespace detail {

/// "name[i]", for error messages.
inline std::string indexed_name(std::string_view name, int i) {
  std::ostringstream os;
  os << name << '[' << i << ']';
  return os.str();
}

/// Every component of a scale vector finite and > 0, else invalid_input naming "<name>[i]".
template <class Vector>
void check_scales(std::string_view name, const Vector& s) {
  for (int i = 0; i < static_cast<int>(s.size()); ++i)
    if (!(std::isfinite(s[i]) && s[i] > 0.0)) throw invalid_input(indexed_name(name, i), s[i], "finite, > 0");
}

/// A problem's box: no NaN, lower < +inf, upper > -inf, lower <= upper, and with `finite` (a sampling optimiser)
/// both ends finite with a finite width. invalid_input names "lower_bounds()[i]" or "upper_bounds()[i]".
template <class Vector>
void check_bounds(const Vector& lo, const Vector& hi, bool finite) {
  constexpr double inf = std::numeric_limits<double>::infinity();
  for (int i = 0; i < static_cast<int>(lo.size()); ++i) {
    // the names are made only for an error: a check of valid bounds allocates nothing
    const auto lower = [i] { return indexed_name("lower_bounds()", i); };
    const auto upper = [i] { return indexed_name("upper_bounds()", i); };
    if (finite) {
      constexpr const char* sampled = "finite (a sampling optimiser draws from the box)";
      if (!std::isfinite(lo[i])) throw invalid_input(lower(), lo[i], sampled);
      if (!std::isfinite(hi[i])) throw invalid_input(upper(), hi[i], sampled);
    }
    if (std::isnan(lo[i]) || lo[i] == inf) throw invalid_input(lower(), lo[i], "< +inf");
    if (std::isnan(hi[i]) || hi[i] == -inf) throw invalid_input(upper(), hi[i], "> -inf");
    if (lo[i] > hi[i]) {
      std::ostringstream req;
      req.precision(17);
      req << "<= " << upper() << " = " << hi[i];
      throw invalid_input(lower(), lo[i], req.str());
    }
    if (finite && !std::isfinite(hi[i] - lo[i]))
      throw invalid_input(upper(), hi[i], "such that upper - lower is finite");
  }
}

}  // namespace detail
}  // namespace lvtraj::optimize
