#pragma once
/// \file Design optimisation coupled to the trajectory, on VLS-Alfa's upper stage:
///
///     design p = (Pc, MR, eps, F_vac, m_prop) -> components -> stage (vehicle::design_liquid_stage)
///              -> VLS-Alfa with that restartable upper stage -> the inner optimal trajectory (the direct method,
///                 warm-started from the nominal design's optimum) -> payload*(p),
///
/// with the design constraints g(p) <= 0 as named values (nozzle exit diameter within the stage's, thrust-to-weight
/// at ignition above a minimum, the upper stage's peak acceleration below a maximum) and the peak dynamic pressure
/// of the whole ascent below a maximum: a path inequality of the inner problem, so the trajectory adapts to it.
///
/// Restart split: the paper's rule (its text's 5800 kg before the coast, 1100 kg after) is kept as a fraction of the
/// propellant load; both burns run at the designed engine's mass flow.
///
/// Sensitivities (envelope theorem, as mission/trade_factors.hpp): d payload*/d p_i = -(df/dp_i - lambda' dc/dp_i)
/// at the fixed inner optimum x*, two flights per design variable instead of a re-optimisation per difference.
#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include <Eigen/QR>

#include "lvtraj/design/l75.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/mission/trade_factors.hpp"
#include "lvtraj/vehicles/vls_alfa.hpp"

namespace lvtraj::design {

namespace alfa = vehicles::vls_alfa;

/// The design variables, in this order in a design vector (SI: Pa, -, -, N, kg).
enum design_variable : int { chamber_pressure, mixture_ratio, area_ratio, vacuum_thrust, propellant_mass };
inline constexpr int num_design_variables = 5;
using design_vector = optimize::vector<num_design_variables>;
inline constexpr std::array<const char*, num_design_variables> design_variable_names{
    "chamber_pressure", "mixture_ratio", "area_ratio", "vacuum_thrust", "propellant_mass"};

/// The paper's split between the burns (text: 5800 kg before the coast, 1100 kg after).
inline constexpr double first_burn_fraction = 5800.0 / 6900.0;

/// The design constraints' limits.
struct design_limits {
  double max_exit_diameter = 1.0;                              ///< [m] the stage's (VLS: 1 m)
  double min_thrust_to_weight = 0.5;                           ///< F_vac / (m g0) at the upper stage's ignition
  double max_acceleration = 8.0 * earth::standard_gravity;     ///< [m/s^2] the upper stage's peak (at burnout)
  /// [Pa] the ascent's peak (the inner problem's path inequality). 80 kPa: above VLS-Alfa's unconstrained optimum
  /// (69.3 kPa, in the first stage's flight) by 15 %, i.e. inactive at the paper's design.
  double max_dynamic_pressure = 80e3;

  void validate() const {
    check::positive("design_limits.max_dynamic_pressure", max_dynamic_pressure);
    check::positive("design_limits.max_exit_diameter", max_exit_diameter);
    check::positive("design_limits.min_thrust_to_weight", min_thrust_to_weight);
    check::positive("design_limits.max_acceleration", max_acceleration);
  }
};

/// The design constraints g <= 0, each relative to its limit.
enum design_constraint : int { exit_diameter, thrust_to_weight, acceleration };
inline constexpr int num_design_constraints = 3;
inline constexpr std::array<const char*, num_design_constraints> design_constraint_names{
    "exit_diameter", "thrust_to_weight", "acceleration"};

/// A design constraint is met with g <= this: 8e-5 g of acceleration; the payload-dependent g move by ~1e-6 per
/// 1e-3 kg of the inner payload's noise, which a step cannot restore (no flight in the restoration).
inline constexpr double constraint_tolerance = 1e-5;

/// The inner problem: the direct method on VLS-Alfa with the peak dynamic pressure limited (one problem type for
/// every design).
using inner_problem = mission::max_payload_problem<dynamics::inertial_orbit_plane, alfa::type, atmosphere::us76,
                                                   alfa::coast_index, mission::path_constraints<1>>;

/// One design evaluated: its stage, the inner optimum and the design constraints.
struct design_evaluation {
  vehicle::designed_liquid_stage stage;
  mission::payload_result<inner_problem> inner;  ///< the inner optimum (inner.payload [kg])
  std::array<double, num_design_constraints> g{};  ///< g_k <= 0 when met
  double exit_diameter = 0.0;     ///< [m]
  double thrust_to_weight = 0.0;  ///< at the upper stage's ignition
  double peak_acceleration = 0.0; ///< [m/s^2] the upper stage's, at its burnout (vacuum: constant thrust)
  double peak_dynamic_pressure = 0.0;  ///< [Pa] the ascent's, at the inner optimum
  int flights = 0;                ///< of the inner solve (its differences included)

  [[nodiscard]] bool ok() const noexcept { return inner.at_optimum(); }
  [[nodiscard]] bool feasible() const noexcept {
    return std::ranges::all_of(g, [](double v) { return v <= constraint_tolerance; });
  }
};

/// \returns the diameter of a circle of area a [m]
[[nodiscard]] inline double diameter_of_area(double a) noexcept { return std::sqrt(4.0 * a / std::numbers::pi); }

/// The design problem. As an optimize::constrained_problem (for the particle swarm): x = p, f = -payload*(p),
/// c_k = max(0, g_k) (the swarm handles equalities only; an inequality met is a zero residual).
class upper_stage_design_problem {
 public:
  static constexpr int num_variables = num_design_variables;
  static constexpr int num_constraints = num_design_constraints;
  using variables = design_vector;
  using constraints = optimize::vector<num_constraints>;

  /// \param base the stage design the design variables overwrite (its other inputs stay)
  /// \param lower \param upper bounds of the design variables (inside the CEA data)
  /// \param limits the design constraints' limits
  /// \param nominal the design whose inner optimum warm-starts every other (solved here, from the paper's start)
  /// Throws invalid_input for a bad base design, bound or limit, before any flight.
  upper_stage_design_problem(vehicle::liquid_stage_design<propulsion::gas_generator> base, const variables& lower,
                             const variables& upper, design_limits limits = {})
      : thermo_(propulsion::cea::lox_ethanol), base_(std::move(base)), lower_(lower), upper_(upper), limits_(limits) {
    limits_.validate();
    for (int i = 0; i < num_variables; ++i) {
      check::finite(design_variable_names[static_cast<std::size_t>(i)], lower_[i]);
      check::finite(design_variable_names[static_cast<std::size_t>(i)], upper_[i]);
      if (!(lower_[i] < upper_[i]))
        throw invalid_input(std::string("design bounds.") + design_variable_names[static_cast<std::size_t>(i)], upper_[i],
                            "above the lower bound " + std::to_string(lower_[i]));
    }
    (void)stage_at(lower_);  // both corners inside the component models' data (named error otherwise)
    (void)stage_at(upper_);
    warm_start_ << 200.0, 300.0, 72.57 * units::deg, 31.47 * units::deg, -0.08 * units::deg;  // examples/vls_alfa's
    nominal_ = evaluate_design(parameters_of(base_));
    if (!nominal_.ok())
      throw invalid_input("upper_stage_design.base", 0.0, "a design whose inner problem solves (" +
                                                              std::string(to_string(nominal_.inner.summary.status)) + ")");
    warm_start_ = nominal_.inner.x;
  }

  [[nodiscard]] variables lower_bounds() const { return lower_; }
  [[nodiscard]] variables upper_bounds() const { return upper_; }
  [[nodiscard]] const design_limits& limits() const noexcept { return limits_; }
  [[nodiscard]] const design_evaluation& nominal() const noexcept { return nominal_; }
  [[nodiscard]] const inner_problem::variables& warm_start() const noexcept { return warm_start_; }

  /// \returns the design variables of a stage design
  [[nodiscard]] static variables parameters_of(const vehicle::liquid_stage_design<propulsion::gas_generator>& d) {
    variables p;
    p << d.chamber.chamber_pressure, d.chamber.mixture_ratio, d.chamber.area_ratio, d.chamber.vacuum_thrust,
        d.tanks.propellant_mass;
    return p;
  }
  /// \returns the base design with the design variables p
  [[nodiscard]] vehicle::liquid_stage_design<propulsion::gas_generator> design_at(const variables& p) const {
    auto d = base_;
    d.chamber.chamber_pressure = p[chamber_pressure];
    d.chamber.mixture_ratio = p[mixture_ratio];
    d.chamber.area_ratio = p[area_ratio];
    d.chamber.vacuum_thrust = p[vacuum_thrust];
    d.tanks.propellant_mass = p[propellant_mass];
    return d;
  }
  /// The designed stage at p; throws invalid_input naming the bad component input (no flight).
  [[nodiscard]] vehicle::designed_liquid_stage stage_at(const variables& p) const {
    return vehicle::design_liquid_stage(thermo_, design_at(p));
  }
  /// VLS-Alfa with the designed upper stage (burn split by first_burn_fraction, both at the engine's mass flow).
  [[nodiscard]] static alfa::type vehicle_with(const vehicle::liquid_stage& upper) {
    auto v = alfa::make();
    const double mdot = upper.engine.mass_flow, m = upper.propellant_mass(), m1 = first_burn_fraction * m;
    auto& e = v.template element<alfa::coast_index>();
    e = alfa::upper_stage{upper, m1, m1 / mdot, e.coast_duration, (m - m1) / mdot};
    v.validate();
    return v;
  }
  [[nodiscard]] inner_problem inner_problem_for(const alfa::type& v) const {
    const mission::path_constraints<1> q_limit{{mission::path_limit{simulate::path_quantity::dynamic_pressure,
                                                                    limits_.max_dynamic_pressure}}};
    return {v, vehicles::vls1::environment(), {500e3}, vehicles::vls1::vertical_rise, {}, {},
            mission::pitch_knot::first_burnout, q_limit};
  }

  /// The design at p: its stage (validated before any flight), the inner optimum warm-started from the nominal
  /// one, and the design constraints.
  [[nodiscard]] design_evaluation evaluate_design(const variables& p) const { return evaluate_design(p, warm_start_); }
  /// The same, the inner solve started from x0 (a neighbouring design's inner optimum), its finite differences on
  /// `threads` threads (0: every core, as mission::default_options).
  [[nodiscard]] design_evaluation evaluate_design(const variables& p, const inner_problem::variables& x0,
                                                  int threads = 0) const {
    design_evaluation e{stage_at(p), {}, {}};
    const auto problem = inner_problem_for(vehicle_with(e.stage.stage));
    auto opts = mission::default_options(problem);
    if (threads > 0) opts.threads = threads;
    e.inner = mission::maximise_payload(problem, x0, opts);
    e.flights = e.inner.summary.function_evaluations + 1;  // + solve()'s flight for the injected orbit
    const double payload = e.inner.payload, thrust = e.stage.engine.vacuum_thrust();
    e.exit_diameter = diameter_of_area(e.stage.engine.chamber.exit_area);
    e.thrust_to_weight = thrust / ((e.stage.stage.mass() + payload) * earth::standard_gravity);
    e.peak_acceleration = thrust / (e.stage.dry_mass() + payload);
    e.peak_dynamic_pressure = (1.0 + e.inner.summary.g[0]) * limits_.max_dynamic_pressure;  // g = q_peak / q_max - 1
    e.g = constraints_of(e.stage, payload);
    return e;
  }

  /// The design constraints of a stage carrying `payload` [kg] (no flight): g_k <= 0 when met.
  [[nodiscard]] std::array<double, num_design_constraints> constraints_of(const vehicle::designed_liquid_stage& s,
                                                                          double payload) const {
    const double thrust = s.engine.vacuum_thrust();
    const double tw = thrust / ((s.stage.mass() + payload) * earth::standard_gravity);  // F / (m g0) at ignition
    const double acc = thrust / (s.dry_mass() + payload);                              // F / m at burnout
    return {diameter_of_area(s.engine.chamber.exit_area) / limits_.max_exit_diameter - 1.0,
            1.0 - tw / limits_.min_thrust_to_weight, acc / limits_.max_acceleration - 1.0};
  }

  /// The particle swarm's view: f = -payload*, c = max(0, g); false when the inner solve does not reach an optimum.
  /// One thread per inner solve: the swarm already evaluates a particle on every core (nesting the inner finite
  /// differences' threads inside it measured no faster on 2 cores: 2.09 s against 2.04 s, docs/performance.md).
  bool evaluate(const variables& p, double& f, constraints& c) const {
    const auto e = evaluate_design(p, warm_start_, 1);
    if (!e.ok()) return false;
    f = -e.inner.payload;
    for (int k = 0; k < num_constraints; ++k) c[k] = std::max(0.0, e.g[static_cast<std::size_t>(k)]);
    return true;
  }

  /// d payload* / d p at a design's inner optimum by the envelope theorem (mission::objective_sensitivity: central
  /// differences at fixed x*, relative step `step`), 2 flights per design variable. NaN where a flight fails.
  [[nodiscard]] variables payload_gradient(const variables& p, const design_evaluation& e, double step = 1e-3) const {
    const auto problem = inner_problem_for(vehicle_with(e.stage.stage));
    variables grad = variables::Zero();
    for (int i = 0; i < num_variables; ++i) {
      auto perturb = [&](alfa::type& v, double rel) {
        variables q = p;
        q[i] *= 1.0 + rel;
        v = vehicle_with(stage_at(q).stage);
      };
      grad[i] = -mission::objective_sensitivity(problem, e.inner, perturb, p[i], step);
    }
    return grad;
  }

 private:
  propulsion::thermochemistry thermo_;
  vehicle::liquid_stage_design<propulsion::gas_generator> base_;
  variables lower_, upper_;
  design_limits limits_;
  inner_problem::variables warm_start_ = inner_problem::variables::Zero();
  design_evaluation nominal_;
};

/// Settings of the outer gradient method (scaled variables u = p / p_nominal).
struct gradient_options {
  int max_iterations = 200;  ///< measured: 66-96 from the nominal design or the swarm's best
  double initial_step = 0.02;       ///< first trust radius, max |du|
  double max_step = 0.1;
  double min_step = 1e-5;           ///< below it the method stops (the inner payload's noise, ~1e-4 kg, is reached)
  double gradient_tolerance = 0.05; ///< on ||projected d payload*/du||_inf [kg]: a 1 % change gains < 5e-4 kg
  double active_tolerance = 1e-3;   ///< a constraint with g > -this is in the working set
};

enum class gradient_status { converged, step_limit, iteration_limit, evaluation_failed };
[[nodiscard]] constexpr const char* to_string(gradient_status s) noexcept {
  switch (s) {
    case gradient_status::converged: return "converged";
    case gradient_status::step_limit: return "step limit";
    case gradient_status::iteration_limit: return "iteration limit";
    case gradient_status::evaluation_failed: return "evaluation failed";
  }
  return "?";
}

/// What the outer gradient method returns.
struct gradient_result {
  design_vector p;
  design_evaluation at;
  design_vector gradient;           ///< d payload*/d p there (envelope theorem) [kg per unit of each variable]
  gradient_status status = gradient_status::evaluation_failed;
  int iterations = 0, inner_solves = 0;
  /// Converged, or stopped at the step limit: no step of 1e-5 (relative) raises the inner payload any more, which
  /// is its noise floor (measured: from the nominal design and from the swarm's best, the same payload to 1e-4 kg).
  [[nodiscard]] bool at_optimum() const noexcept {
    return status == gradient_status::converged || status == gradient_status::step_limit;
  }
  long long flights = 0;            ///< inner solves' flights + the envelope gradients' (2 per variable)
  double projected_gradient = 0.0;  ///< the last ||d||_inf [kg]
};

/// Maximises payload*(p) s.t. g(p) <= 0 and the bounds by a projected quasi-Newton ascent on the envelope gradient:
/// the gradient (scaled by the nominal design) is projected on the tangent space of the working set (constraints
/// with g > -active_tolerance whose multiplier is positive, bounds the gradient pushes against); the step is the
/// BFGS metric's along it (steepest ascent at the start and after a working-set change), cut to the trust radius,
/// and pulled back onto the working set by Newton steps on g (no flight: g is the components' and the payload's,
/// moved by its gradient); one inner solve accepts it (payload up, feasible; radius up to twice the step) or
/// rejects it (radius a quarter of the step). One inner solve and 10 flights of gradient per iteration.
[[nodiscard]] inline gradient_result maximise_design(const upper_stage_design_problem& problem, const design_vector& p0,
                                                     const gradient_options& o = {}) {
  using vec = design_vector;
  constexpr int n = num_design_variables, m = num_design_constraints;
  const vec scale = upper_stage_design_problem::parameters_of(l75_stage());
  const vec lo = problem.lower_bounds(), hi = problem.upper_bounds();
  gradient_result r;
  r.p = p0.cwiseMax(lo).cwiseMin(hi);
  r.at = problem.evaluate_design(r.p);
  r.inner_solves = 1;
  r.flights = r.at.flights;
  if (!r.at.ok()) return r;
  // Jacobian of g in u at p, the payload moving along its gradient (central differences, components only).
  auto jacobian = [&](const vec& p, double payload, const vec& grad_u) {
    Eigen::Matrix<double, m, n> a;
    for (int i = 0; i < n; ++i) {
      const double h = 1e-6;  // relative: the components are smooth to ~1e-12 (C1 tables), truncation ~1e-12
      vec q = p;
      q[i] = p[i] + h * scale[i];
      const auto up = problem.constraints_of(problem.stage_at(q), payload + h * grad_u[i]);
      q[i] = p[i] - h * scale[i];
      const auto dn = problem.constraints_of(problem.stage_at(q), payload - h * grad_u[i]);
      for (int k = 0; k < m; ++k) a(k, i) = (up[static_cast<std::size_t>(k)] - dn[static_cast<std::size_t>(k)]) / (2 * h);
    }
    return a;
  };
  using matrix = Eigen::Matrix<double, n, n>;
  double radius = o.initial_step;
  matrix metric = matrix::Identity();  // BFGS inverse of minus the reduced Hessian of the Lagrangian
  bool have_metric = false;
  vec u_prev = vec::Zero(), lagrangian_prev = vec::Zero(), free_prev = vec::Zero();
  std::array<bool, m> work_prev{};
  r.status = gradient_status::iteration_limit;
  for (r.iterations = 0; r.iterations < o.max_iterations; ++r.iterations) {
    r.gradient = problem.payload_gradient(r.p, r.at);
    r.flights += 2 * n;
    if (!r.gradient.allFinite()) { r.status = gradient_status::evaluation_failed; return r; }
    const vec gu = r.gradient.cwiseProduct(scale);
    const auto a = jacobian(r.p, r.at.inner.payload, gu);
    // Free variables: not held at a bound the gradient pushes against.
    vec free = vec::Ones();
    for (int i = 0; i < n; ++i)
      if ((r.p[i] <= lo[i] && gu[i] < 0) || (r.p[i] >= hi[i] && gu[i] > 0)) free[i] = 0;
    // Working set: near-active constraints; drop those whose multiplier (gu = A' mu) is not positive.
    std::array<bool, m> work{};
    for (int k = 0; k < m; ++k) work[static_cast<std::size_t>(k)] = r.at.g[static_cast<std::size_t>(k)] > -o.active_tolerance;
    vec d = vec::Zero();
    Eigen::Matrix<double, m, n> aw = Eigen::Matrix<double, m, n>::Zero();
    for (int pass = 0; pass <= m; ++pass) {
      aw.setZero();
      for (int k = 0; k < m; ++k) if (work[static_cast<std::size_t>(k)]) aw.row(k) = a.row(k).cwiseProduct(free.transpose());
      const Eigen::Matrix<double, m, 1> mu = aw.transpose().completeOrthogonalDecomposition().solve(gu.cwiseProduct(free));
      d = gu.cwiseProduct(free) - aw.transpose() * mu;  // the Lagrangian's gradient: tangent to the working set
      int drop = -1;
      for (int k = 0; k < m; ++k) if (work[static_cast<std::size_t>(k)] && mu[k] < 0 && (drop < 0 || mu[k] < mu[drop])) drop = k;
      if (drop < 0) break;
      work[static_cast<std::size_t>(drop)] = false;
    }
    r.projected_gradient = d.cwiseAbs().maxCoeff();
    if (r.projected_gradient < o.gradient_tolerance) { r.status = gradient_status::converged; return r; }
    // Quasi-Newton step on the working set (Nocedal & Wright Eqs. 6.17, 6.20 with the Lagrangian's gradient, as in
    // SQP's reduced-Hessian methods, section 18.7); the metric restarts when the working set or free set changes.
    const vec u_now = r.p.cwiseQuotient(scale);
    if (r.iterations > 0 && work == work_prev && free == free_prev) {
      const vec sk = u_now - u_prev, yk = lagrangian_prev - d;  // payload* is maximised: y = -(change of its gradient)
      const double sy = sk.dot(yk);
      if (sy > 1e-10 * sk.norm() * yk.norm()) {
        if (!have_metric) metric = sy / yk.squaredNorm() * matrix::Identity();
        have_metric = true;
        const matrix v = matrix::Identity() - yk * sk.transpose() / sy;
        metric = v.transpose() * metric * v + sk * sk.transpose() / sy;
      }
    } else {
      have_metric = false;
    }
    u_prev = u_now;
    lagrangian_prev = d;
    work_prev = work;
    free_prev = free;
    vec step = d * (radius / r.projected_gradient);
    if (have_metric) {
      vec q = (metric * d).cwiseProduct(free);
      q -= aw.transpose() * aw.transpose().completeOrthogonalDecomposition().solve(q);  // onto the tangent space
      if (q.dot(d) > 0) step = q;
    }
    bool accepted = false;
    while (!accepted) {
      if (radius < o.min_step) { r.status = gradient_status::step_limit; return r; }
      const double length = step.cwiseAbs().maxCoeff();
      if (length > radius) step *= radius / length;
      vec u = u_now + step;
      vec p = u.cwiseProduct(scale).cwiseMax(lo).cwiseMin(hi);
      // Newton steps back onto the working set and onto any constraint the step violates.
      for (int it = 0; it < 4; ++it) {
        const double payload = r.at.inner.payload + gu.dot(p.cwiseQuotient(scale) - r.p.cwiseQuotient(scale));
        const auto g = problem.constraints_of(problem.stage_at(p), payload);
        Eigen::Matrix<double, m, n> aw = Eigen::Matrix<double, m, n>::Zero();
        Eigen::Matrix<double, m, 1> gw = Eigen::Matrix<double, m, 1>::Zero();
        for (int k = 0; k < m; ++k)
          if (work[static_cast<std::size_t>(k)] || g[static_cast<std::size_t>(k)] > 0) {
            aw.row(k) = a.row(k).cwiseProduct(free.transpose());
            gw[k] = g[static_cast<std::size_t>(k)];
          }
        if (gw.cwiseAbs().maxCoeff() < 1e-12) break;
        const vec du = aw.completeOrthogonalDecomposition().solve(gw);
        p = (p.cwiseQuotient(scale) - du).cwiseProduct(scale).cwiseMax(lo).cwiseMin(hi);
      }
      auto e = problem.evaluate_design(p);
      ++r.inner_solves;
      r.flights += e.flights;
      if (e.ok() && e.feasible() && e.inner.payload > r.at.inner.payload) {
        r.p = p;
        r.at = std::move(e);
        radius = std::min(o.max_step, std::max(radius, 2 * step.cwiseAbs().maxCoeff()));
        accepted = true;
      } else {
        radius = step.cwiseAbs().maxCoeff() / 4;
      }
    }
  }
  return r;
}

}  // namespace lvtraj::design
