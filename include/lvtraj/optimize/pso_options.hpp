#pragma once
/// \file particle_swarm's settings: the update rule (SPSO-2011, Clerc 2012; constriction, Clerc & Kennedy 2002), the
/// topology, the constraint handling (Deb 2000 with the epsilon schedule of Takahama & Sakai 2006, or the exact
/// penalty of N&W §17.2), the budgets and stopping rules, with their validation. Reached as
/// particle_swarm<P>::options (and ::update_rule, ::neighbourhood, ::constraint_handling); include
/// optimize/pso.hpp to use the solver.
#include <lvtraj/core/error.hpp>
#include <lvtraj/optimize/common.hpp>
#include <lvtraj/optimize/concepts.hpp>

#include <cstdint>
#include <numbers>
#include <string>

namespace lvtraj::optimize {

/// Velocity / position update rule of particle_swarm (its `update_rule`).
enum class swarm_update_rule {
  spso2011,     ///< Clerc 2012, SPSO-2011 descriptor (default).
  constriction  ///< Clerc & Kennedy 2002, constriction coefficients.
};

/// Who informs whom (the "l" in the update): particle_swarm's `neighbourhood`.
enum class swarm_neighbourhood {
  adaptive_random,  ///< Clerc 2012: each particle informs itself and K random particles; the links are redrawn
                    ///< after every iteration in which the global best did not improve (default).
  ring,             ///< lbest ring: informants i-1, i, i+1 (Bratton & Kennedy 2007).
  global            ///< gbest: every particle informs every particle (Kennedy & Eberhart 1995).
};

/// How equality constraints rank particles (see pso.hpp): particle_swarm's `constraint_handling`.
enum class swarm_constraint_handling {
  feasibility_rules,  ///< Deb 2000 rules with the Takahama–Sakai 2006 epsilon schedule (default).
  exact_penalty       ///< rank by f + penalty_weight * viol.
};

/// Settings of particle_swarm for a problem with M equality constraints. Defaults: SPSO-2011 (Clerc 2012).
template <int M>
struct particle_swarm_options {
  using vector_c = vector<M>;
  using update_rule = swarm_update_rule;
  using neighbourhood = swarm_neighbourhood;
  using constraint_handling = swarm_constraint_handling;

  update_rule rule = update_rule::spso2011;
  neighbourhood topology = neighbourhood::adaptive_random;
  int swarm_size = 40;  ///< SPSO-2011 default (Clerc 2012); >= 1.
  int informants = 3;   ///< K of the adaptive random topology (Clerc 2012); >= 1.
  /// Inertia weight. SPSO-2011: w = 1/(2 ln 2) (Clerc 2012).
  double w = 1.0 / (2.0 * std::numbers::ln2);
  /// Cognitive / social coefficients. SPSO-2011: c1 = c2 = 1/2 + ln 2 (Clerc 2012).
  double c1 = 0.5 + std::numbers::ln2;
  double c2 = 0.5 + std::numbers::ln2;
  /// |v_d| <= velocity_clamp * (u_d - l_d); > 0, +inf disables (Eberhart & Shi 2000: V_max = X_max).
  double velocity_clamp = 1.0;

  int max_iterations = 1000;       ///< >= 1; one iteration moves and evaluates the whole swarm.
  /// Stop (converged, or stagnated_infeasible) after this many consecutive iterations in which neither the
  /// reported best nor the swarm's best improved; 0 = off (then only max_iterations ends the run). Counted once
  /// the epsilon schedule is over, i.e. after at most epsilon_max_iterations iterations.
  int stagnation_iterations = 100;
  /// An iteration improves a best if f decreases by more than function_tolerance * (1 + |f|) (or viol does, or
  /// it becomes feasible). >= 0.
  double function_tolerance = 1e-12;
  int max_failed_iterations = 10;  ///< stop (evaluation_failed) if nothing succeeded after init + this; >= 0.

  constraint_handling constraints = constraint_handling::feasibility_rules;
  double constraint_tolerance = 1e-6;          ///< feasible iff max_i |c_i| / c_scale_i <= this; >= 0.
  /// Residual normalisation, each > 0; run-time sizes: empty (the default) means ones.
  vector_c c_scale = detail::constant_or_empty<vector_c>(1.0);
  double epsilon_fraction = 0.2;               ///< T_c / max_iterations, in [0, 1] (Takahama & Sakai 2006).
  /// T_c is at most this, >= 0: Takahama & Sakai 2006 use T_c = 1000 whatever the budget. Without a cap, a huge
  /// max_iterations (1e9) made a schedule of 2e8 iterations that eps crawled through, stagnation uncounted.
  int epsilon_max_iterations = 1000;
  double epsilon_exponent = 5.0;               ///< cp, >= 0 (Takahama & Sakai 2006).
  double penalty_weight = 10.0;                ///< exact_penalty only; > 0 (see the file comment).

  int threads = 1;                       ///< >= 1; capped at swarm_size. Never changes the result.
  std::uint64_t seed = 0x5EED5EED5EEDULL;

  /// Clerc & Kennedy 2002 constriction PSO (w = chi = 0.7298, c1 = c2 = 1.49618) with the ring topology and 50
  /// particles of Bratton & Kennedy 2007.
  static particle_swarm_options constriction() {
    particle_swarm_options o;
    o.rule = update_rule::constriction;
    o.topology = neighbourhood::ring;
    o.swarm_size = 50;
    o.w = 0.7298;
    o.c1 = o.c2 = 1.49618;
    return o;
  }
};

namespace detail {

/// Every option in its range, else invalid_input naming "particle_swarm::options::<field>".
template <int M>
void validate_options(const particle_swarm_options<M>& o) {
#define LVTRAJ_PSO_OPTION(field) "particle_swarm::options::" #field, o.field
  const auto at_least_one = [](const char* field, int v) {
    if (v < 1) throw invalid_input(std::string("particle_swarm::options::") + field, v, ">= 1");
  };
  at_least_one("swarm_size", o.swarm_size);
  at_least_one("threads", o.threads);
  at_least_one("max_iterations", o.max_iterations);
  at_least_one("informants", o.informants);
  check::non_negative(LVTRAJ_PSO_OPTION(stagnation_iterations));
  check::non_negative(LVTRAJ_PSO_OPTION(max_failed_iterations));
  check::non_negative(LVTRAJ_PSO_OPTION(epsilon_max_iterations));
  check::non_negative(LVTRAJ_PSO_OPTION(w));
  check::non_negative(LVTRAJ_PSO_OPTION(c1));
  check::non_negative(LVTRAJ_PSO_OPTION(c2));
  if (!(o.velocity_clamp > 0.0))
    throw invalid_input("particle_swarm::options::velocity_clamp", o.velocity_clamp, "> 0 (or +inf)");
  check::non_negative(LVTRAJ_PSO_OPTION(function_tolerance));
  check::non_negative(LVTRAJ_PSO_OPTION(constraint_tolerance));
  check::in_range(LVTRAJ_PSO_OPTION(epsilon_fraction), 0.0, 1.0);
  check::non_negative(LVTRAJ_PSO_OPTION(epsilon_exponent));
  check::positive(LVTRAJ_PSO_OPTION(penalty_weight));
#undef LVTRAJ_PSO_OPTION
  check_scales("particle_swarm::options::c_scale", o.c_scale);
}

}  // namespace detail
}  // namespace lvtraj::optimize
