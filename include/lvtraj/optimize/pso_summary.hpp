#pragma once
/// \file What particle_swarm::solve returns: the status, the best point under Deb's rules (or the penalty), its
/// violation and feasibility, the counts, and the final swarm's personal bests as starting points for a local
/// solver. Reached as particle_swarm<P>::summary.
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>

#include <limits>
#include <vector>

namespace lvtraj::optimize {

/// Result of particle_swarm::solve for N variables and M equality constraints. If no evaluation succeeded, x and c
/// are NaN, f and violation +inf.
template <int N, int M>
struct particle_swarm_summary {
  using vector_x = vector<N>;
  using vector_c = vector<M>;

  optimize::status status = optimize::status::evaluation_failed;
  vector_x x = detail::constant_or_empty<vector_x>(std::numeric_limits<double>::quiet_NaN());  ///< best point
  double f = std::numeric_limits<double>::infinity();                         ///< f(x)
  vector_c c = detail::constant_or_empty<vector_c>(std::numeric_limits<double>::quiet_NaN());  ///< c(x)
  double violation = std::numeric_limits<double>::infinity();  ///< max_i |c_i(x)| / c_scale_i
  bool feasible = false;                                       ///< violation <= constraint_tolerance
  int iterations = 0;                                          ///< swarm updates performed
  long long evaluations = 0;                                   ///< calls to evaluate
  long long failed_evaluations = 0;                            ///< of which failed
  /// The final swarm's personal bests, best first (Deb's rules at constraint_tolerance, or phi; ties to the
  /// lower particle index); failed particles last. Starting points for a multi-start local solver.
  std::vector<vector_x> personal_bests;
};

}  // namespace lvtraj::optimize
