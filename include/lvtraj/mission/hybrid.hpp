#pragma once
/// \file The hybrid method (paper, "Second approach"): the direct method's pitch program flies the vehicle through
/// the atmosphere up to the start of the coast; from there the costate-free optimal law (control/costate_free.hpp)
/// steers the coast and the final burn, and a particle swarm finds its free parameters, followed by a
/// deterministic polish with the gradient-projection optimiser that meets the injection constraints.
///
/// Two objective modes, which must agree:
///  (i)  the paper's form: payload fixed, X = [beta_0, zhat_0, t_coast, T] minimises the upper stage's propellant
///       use (T = final burn time); the margin is the propellant left unburnt;
///  (ii) payload maximised with the final burn to depletion: X = [payload, beta_0, zhat_0, t_coast]. The payload
///       changes the atmospheric flight, which is flown again (with the direct method's pitch program, fixed) in
///       every evaluation.
/// Mode (i)'s payload is the one at which its margin is zero (found by the secant method, each step a polish);
/// it must equal mode (ii)'s.
///
/// The atmospheric part is flown once per payload and the vacuum part is resumed from its state at the coast
/// (simulate::initial_condition::first_phase), so a PSO evaluation costs only the vacuum flight. zhat_0 is the
/// notes' scaled z_0 at that state.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <limits>
#include <numbers>
#include <optional>
#include <utility>
#include <vector>

#include "lvtraj/control/costate_free.hpp"
#include "lvtraj/control/polynomial_pitch.hpp"
#include "lvtraj/mission/problem.hpp"
#include "lvtraj/mission/sensitivity.hpp"
#include "lvtraj/mission/solve.hpp"  // noise_based_options
#include "lvtraj/optimize/feasibility.hpp"
#include "lvtraj/optimize/gradient_projection.hpp"
#include "lvtraj/optimize/pso.hpp"
#include "lvtraj/simulate/fly.hpp"

namespace lvtraj::mission {

/// What the hybrid method starts from: the vehicle at the direct method's optimum (payload, coast), its pitch
/// program, and where the vacuum part begins.
template <class Vehicle, class Atmosphere>
struct hybrid_setup {
  Vehicle vehicle;
  dynamics::environment<Atmosphere> env;
  circular_orbit target;
  control::polynomial_pitch direct_pitch;  ///< flown up to the coast, unchanged by the hybrid method
  std::size_t coast_phase = 0;             ///< sub-phase index of the coast (flight.phase_limit for the lower part)
  simulate::options flight{};
};

/// The hybrid setup at a direct-method optimum x of `direct` (a max_payload_problem): its vehicle and pitch program.
template <class DirectProblem>
[[nodiscard]] auto make_hybrid_setup(const DirectProblem& direct, const typename DirectProblem::variables& x,
                                     std::size_t coast_phase) {
  auto plan = *direct.plan_at(x);  // from the pad: always exists
  return hybrid_setup<typename DirectProblem::vehicle_type, typename DirectProblem::environment_type::atmosphere_type>{
      std::move(plan.vehicle), direct.environment(), direct.target(), plan.steering, coast_phase, direct.flight_options()};
}

/// Bounds of the vacuum part's parameters (SI).
struct hybrid_bounds {
  double beta0_min = -10.0 * units::deg, beta0_max = 40.0 * units::deg;
  double zhat0_min = -3.0, zhat0_max = 0.0;  ///< -1 holds beta horizontal, -2 fixes the thrust direction inertially
  double coast_window = 150.0;               ///< [s] the coast is searched within the direct coast +- this
  double burn_fraction_min = 0.7;  ///< T >= this * the full final burn
  double payload_min = 0.0, payload_max = 1e5;
};

/// Mode (i): payload fixed; x = [beta_0, zhat_0, t_coast, T]; minimise the propellant used after the coast start
/// (maximum final mass), flown from the coast start of that payload (computed once).
template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex>
using min_propellant_base =
    trajectory_problem<Formulation, Vehicle, Atmosphere,
                       controls<costate_free_program, coast_variable<CoastIndex>, final_burn_variable<Vehicle::num_elements - 1>>,
                       circular_orbit, maximum_final_mass, from_state>;

template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex>
class min_propellant_problem : public min_propellant_base<Formulation, Vehicle, Atmosphere, CoastIndex> {
  using base = min_propellant_base<Formulation, Vehicle, Atmosphere, CoastIndex>;
  using final_burn = final_burn_variable<Vehicle::num_elements - 1>;

 public:
  using typename base::variables;
  min_propellant_problem(const hybrid_setup<Vehicle, Atmosphere>& setup, double payload, const hybrid_bounds& b = {})
      : base(with_payload(setup.vehicle, payload), setup.env, hybrid_controls(setup, b), setup.target, maximum_final_mass{},
             setup.flight, from_state{coast_start(setup, payload)}) {}

  /// Propellant left unburnt at T [kg].
  [[nodiscard]] double margin(const variables& x) const { return final_burn::margin(this->vehicle_at(x)); }
  [[nodiscard]] double full_burn() const { return vehicle::final_burn_time(this->model().template element<Vehicle::num_elements - 1>()); }
  [[nodiscard]] const simulate::initial_condition& coast_start() const noexcept { return this->start_policy().at; }
  [[nodiscard]] double payload() const noexcept { return this->model().payload_mass; }

 private:
  static Vehicle with_payload(Vehicle v, double payload) {
    v.payload_mass = payload;
    return v;
  }
  static simulate::initial_condition coast_start(const hybrid_setup<Vehicle, Atmosphere>& s, double payload) {
    const auto start = after_lower_flight<control::polynomial_pitch>{s.direct_pitch, s.coast_phase}.template start<Formulation>(
        with_payload(s.vehicle, payload), s.env, s.flight);
    if (!start.ok) throw invalid_input("hybrid.payload", payload, "a payload with which the atmospheric part flies");
    return *start.at;
  }
  static auto hybrid_controls(const hybrid_setup<Vehicle, Atmosphere>& s, const hybrid_bounds& b) {
    const double coast = vehicle::coast_duration(Vehicle(s.vehicle).template element<CoastIndex>());
    return typename base::controls_type(costate_free_program{{b.beta0_min, b.zhat0_min}, {b.beta0_max, b.zhat0_max}},
                                        coast_variable<CoastIndex>{std::max(0.0, coast - b.coast_window), coast + b.coast_window},
                                        final_burn{b.burn_fraction_min});
  }
};

/// Mode (ii): final burn to depletion; x = [payload, beta_0, zhat_0, t_coast]; maximise the payload. The payload
/// changes the atmospheric flight, which is flown again (with the direct pitch program) in every evaluation.
template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex>
using max_payload_depletion_base =
    trajectory_problem<Formulation, Vehicle, Atmosphere, controls<payload_variable, costate_free_program, coast_variable<CoastIndex>>,
                       circular_orbit, maximum_payload, after_lower_flight<control::polynomial_pitch>>;

template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex>
class max_payload_depletion_problem : public max_payload_depletion_base<Formulation, Vehicle, Atmosphere, CoastIndex> {
  using base = max_payload_depletion_base<Formulation, Vehicle, Atmosphere, CoastIndex>;

 public:
  explicit max_payload_depletion_problem(const hybrid_setup<Vehicle, Atmosphere>& setup, const hybrid_bounds& b = {})
      : base(setup.vehicle, setup.env, hybrid_controls(setup, b), setup.target, maximum_payload{}, setup.flight,
             after_lower_flight<control::polynomial_pitch>{setup.direct_pitch, setup.coast_phase}) {}

 private:
  static auto hybrid_controls(const hybrid_setup<Vehicle, Atmosphere>& s, const hybrid_bounds& b) {
    const double coast = vehicle::coast_duration(Vehicle(s.vehicle).template element<CoastIndex>());
    return typename base::controls_type(payload_variable{b.payload_min, b.payload_max},
                                        costate_free_program{{b.beta0_min, b.zhat0_min}, {b.beta0_max, b.zhat0_max}},
                                        coast_variable<CoastIndex>{std::max(0.0, coast - b.coast_window), coast + b.coast_window});
  }
};

/// The two flights of a hybrid trajectory (the atmospheric part with the direct pitch program, then the vacuum
/// part under the costate-free law), e.g. with dense samples for figures. Mode (ii)'s x: payload, beta_0,
/// zhat_0, t_coast, final burn to depletion.
template <class Formulation, std::size_t CoastIndex, class Vehicle, class Atmosphere>
[[nodiscard]] auto fly_hybrid(const hybrid_setup<Vehicle, Atmosphere>& setup, const optimize::vector<4>& x,
                              const simulate::options& o) {
  Vehicle v = setup.vehicle;
  v.payload_mass = x[0];
  vehicle::coast_duration(v.template element<CoastIndex>()) = x[3];
  simulate::options lower_options = o;
  lower_options.phase_limit = setup.coast_phase;
  auto lower = simulate::fly<Formulation>(v, setup.env, setup.direct_pitch, lower_options);
  const auto ic = resume_after(lower, setup.coast_phase);
  auto upper = simulate::fly<Formulation>(v, setup.env, costate_free_program::law_at(ic, x[1], x[2]), o, ic);
  return std::make_pair(std::move(lower), std::move(upper));
}

/// Settings of the hybrid method.
struct hybrid_options {
  int swarm_size = 50;
  int max_iterations = 150;
  int stagnation_iterations = 40;
  int threads = 1;
  std::uint64_t seed = 2018;
  hybrid_bounds bounds{};
  /// Mode (i) starts: Newton shooting and the polish from the swarm's best, then from its personal bests (best
  /// first) until one converges; at most this many (>= 1). 50: every particle of the default swarm may serve.
  int max_starts = 50;
  /// Restarts of a polish that stopped short (iteration limit or stalled) from where it stopped, with a fresh
  /// quasi-Newton metric (>= 0).
  int max_polish_restarts = 2;
  int max_secant_steps = 8;        ///< for mode (i)'s zero-margin payload
  double margin_tolerance = 1e-3;  ///< [kg] |margin| at which the secant stops
  /// Newton shooting and the polishes take the flights' exact derivatives (mission/sensitivity.hpp: one flight and
  /// one dual-number replay a gradient) instead of finite differences (2-4 flights a variable). Same optimum
  /// (docs/performance.md, "Exact derivatives in the hybrid method").
  bool exact_derivatives = true;
};

/// What the hybrid method returns.
template <class ProblemI, class ProblemII>
struct hybrid_result {
  using pso_summary = typename optimize::particle_swarm<ProblemI>::summary;
  using polish_i = typename optimize::gradient_projection<ProblemI>::summary;
  using polish_ii = typename optimize::gradient_projection<ProblemII>::summary;
  pso_summary swarm;                  ///< mode (i), at the direct method's payload
  polish_i mode_i;                    ///< mode (i) polish at the direct method's payload
  int starts = 0;                     ///< how many mode (i) starts were tried (1: the first, the swarm's best)
  double direct_payload = 0.0;        ///< [kg]
  double margin = 0.0;                ///< [kg] propellant left at the direct payload, mode (i)
  double propellant_used = 0.0;       ///< [kg] after the coast start, mode (i) at the direct payload
  polish_ii mode_ii;                  ///< mode (ii)
  double payload_depletion = 0.0;     ///< [kg] mode (ii)'s payload
  double payload_zero_margin = 0.0;   ///< [kg] mode (i)'s payload: where its margin is zero
  double zero_margin_residual = 0.0;  ///< [kg] |margin| at payload_zero_margin
  int secant_steps = 0;
  std::array<double, 3> residuals_i{}, residuals_ii{};  ///< [m, m/s, m/s]
  /// Every gradient-projection solve's work (shooting, polishes, restarts, secant steps, mode (ii)); the swarm's
  /// flights are swarm.evaluations.
  solver_work polish_work{};
  [[nodiscard]] bool converged() const noexcept { return mode_i.converged() && mode_ii.converged(); }
};

namespace detail {

/// Both modes as the hybrid method solves them: with their flights' derivatives (declined with
/// hybrid_options::exact_derivatives off, and the optimiser takes finite differences).
template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex>
using mode_i_problem = with_flight_derivatives<min_propellant_problem<Formulation, Vehicle, Atmosphere, CoastIndex>>;
template <class Formulation, class Vehicle, class Atmosphere, std::size_t CoastIndex>
using mode_ii_problem = with_flight_derivatives<max_payload_depletion_problem<Formulation, Vehicle, Atmosphere, CoastIndex>>;

/// The hybrid method from mode (i)'s starting points: `make_starts(p1, out)` gives them (a non-empty sequence, e.g.
/// from a swarm it runs and records in out.swarm); then steps 2-4 of hybrid_method: the shooting and polish of mode
/// (i) from each start in order until one converges, the secant on mode (i)'s payload, mode (ii).
template <class Formulation, std::size_t CoastIndex, class Vehicle, class Atmosphere, class MakeStarts>
[[nodiscard]] auto hybrid_from_starts(const hybrid_setup<Vehicle, Atmosphere>& setup, const hybrid_options& opt,
                                      MakeStarts&& make_starts) {
  using P1 = mode_i_problem<Formulation, Vehicle, Atmosphere, CoastIndex>;
  using P2 = mode_ii_problem<Formulation, Vehicle, Atmosphere, CoastIndex>;
  const auto mode_i_at = [&](double payload) {
    return P1(typename P1::base_problem(setup, payload, opt.bounds), opt.exact_derivatives);
  };
  if (opt.max_starts < 1) throw invalid_input("hybrid.max_starts", opt.max_starts, ">= 1");
  if (opt.max_polish_restarts < 0) throw invalid_input("hybrid.max_polish_restarts", opt.max_polish_restarts, ">= 0");
  hybrid_result<P1, P2> out;
  out.direct_payload = setup.vehicle.payload_mass;
  const P1 p1 = mode_i_at(out.direct_payload);
  const auto starts = make_starts(p1, out);
  const double rtol = setup.flight.relative_tolerance;
  const typename P1::variables scale1{0.1, 0.1, 100.0, 10.0};
  const auto o1 = noise_based_options<P1>(scale1, p1.residual_scales(), 10.0, rtol);
  // Onto the constraints first (Newton shooting), then minimise the propellant from there.
  using F1 = optimize::feasibility_problem<P1>;
  const F1 f1(p1);
  const auto of = noise_based_options<F1>(scale1, p1.residual_scales(), 1.0, rtol);
  const int n_starts = std::min(opt.max_starts, static_cast<int>(starts.size()));
  bool polished = false;
  for (int k = 0; k < n_starts && !out.mode_i.converged(); ++k) {
    const auto& x0 = starts[static_cast<std::size_t>(k)];
    out.starts = k + 1;
    const auto onto = optimize::gradient_projection<F1>(f1, of).solve(x0);
    out.polish_work.add(onto);
    if (!onto.converged()) continue;
    out.mode_i = polish(p1, o1, onto.x, opt.max_polish_restarts, &out.polish_work);
    polished = true;
  }
  // No start reached the constraints: the polish's own restoration from the first start; its status says why.
  if (!polished) out.mode_i = polish(p1, o1, starts.front(), opt.max_polish_restarts, &out.polish_work);
  out.margin = p1.margin(out.mode_i.x);
  out.propellant_used = out.mode_i.f;
  for (int k = 0; k < 3; ++k) out.residuals_i[k] = out.mode_i.c[k];

  // Mode (i)'s payload: the zero of margin(payload), by the secant method from below (above the zero the
  // problem is infeasible: the margin cannot go negative). Each step is a polish from the last solution; the
  // estimate is the secant's extrapolation through the last two feasible points (the margin is nearly linear).
  // The first trial is the direct payload plus half its margin (the margin falls 0.8-1 kg per kg of payload).
  double pa = out.direct_payload, ma = out.margin;
  double pb = pa + 0.5 * ma, estimate = pa, last_margin = ma;
  typename P1::variables x = out.mode_i.x, x_prev = x;  // the last two feasible solutions, at p_last, p_prev
  double p_last = pa, p_prev = pa;
  for (out.secant_steps = 0; out.mode_i.converged() && out.secant_steps < opt.max_secant_steps; ++out.secant_steps) {
    const P1 pk = mode_i_at(pb);
    typename P1::variables xk = x;
    xk[3] = std::min(xk[3], pk.full_burn());
    const auto sk = polish(pk, o1, xk, opt.max_polish_restarts, &out.polish_work);
    if (!sk.converged()) break;  // beyond the zero: keep the last estimate
    x_prev = x;
    p_prev = p_last;
    x = sk.x;
    p_last = pb;
    const double mb = pk.margin(x);
    last_margin = mb;
    if (std::abs(mb) <= opt.margin_tolerance || !(std::abs(mb - ma) > 0.0)) {
      estimate = pb;
      break;
    }
    estimate = pb - mb * (pb - pa) / (mb - ma);  // secant step on margin(payload) = 0
    pa = pb;
    ma = mb;
    pb = estimate;
  }
  out.payload_zero_margin = estimate;
  out.zero_margin_residual = std::abs(last_margin);

  // Mode (ii), polished from mode (i) at its zero-margin payload.
  const P2 p2(typename P2::base_problem(setup, opt.bounds), opt.exact_derivatives);
  // Its start: mode (i)'s solution path extrapolated to the zero like the payload, x(p) linear through the last
  // two feasible solutions.
  const double w = p_last != p_prev ? (estimate - p_last) / (p_last - p_prev) : 0.0;
  const typename P1::variables x_zero = x + w * (x - x_prev);
  typename P2::variables x2{estimate, x_zero[0], x_zero[1], x_zero[2]};
  auto o2 = noise_based_options<P2>(typename P2::variables{100.0, 0.1, 0.1, 100.0}, p2.residual_scales(), 100.0, rtol);
  // Its evaluations include the atmospheric flight (the payload changes it), whose step-sequence noise puts a
  // floor under ||P g|| near 1e-3 (measured on VLS-Alfa: the polish stalls at 7e-4 to 8e-4 otherwise); started
  // at mode (i)'s extrapolated zero-margin solution it stops within 0.004 kg of it (measured, seeds 1-20).
  o2.optimality_tolerance *= 20.0;
  out.mode_ii = polish(p2, o2, x2, opt.max_polish_restarts, &out.polish_work);
  out.payload_depletion = out.mode_ii.x[0];
  for (int k = 0; k < 3; ++k) out.residuals_ii[k] = out.mode_ii.c[k];
  return out;
}

}  // namespace detail

/// Runs both modes.
///
/// The solve sequence, and why (measured over seeds 1-20 on VLS-1 and both VLS-Alfa readings: 60 of 60 solves
/// converge to the same optimum; 49 of 60 did when only the swarm's best was shot from and polished once):
///  1. PSO on mode (i) at the direct payload: the basin (it ends 0.005-0.3 from the constraints, scaled).
///  2. Newton shooting (optimize::feasibility_problem) onto the constraints, then the polish, from the swarm's
///     best; if either fails, from its next personal bests (5 of 60 needed 3-9 more starts; 3 of those swarm
///     bests lie where the shooting ends infeasible: beta_0 ~ 0.45 rad with T at the full burn, a local minimum
///     of ||c||).
///     A polish that stops short is restarted (detail::polish): 8 of 60 reached the iteration limit otherwise.
///  3. Mode (i)'s payload: the secant on margin(payload) = 0 from the direct payload, each step a polish; a step
///     past the zero (infeasible: the margin cannot go negative) ends it with the last extrapolation.
///  4. Mode (ii) polished from mode (i)'s solution path extrapolated to the zero margin, which is mode (ii)'s
///     optimum to first order (the same vehicle with the last burn to depletion). Started from mode (i) at the
///     direct payload instead, it stopped at the noise floor of its gradient 0.005-0.014 kg short, at a payload
///     that depended on the seed.
/// Across seeds the results agree to 2e-4 kg (payloads) and 1e-4 kg (margin); modes (i) and (ii) to 0.004 kg.
/// \param setup  the direct method's solution and where the vacuum part starts
/// \param opt  swarm, restarts and secant settings
/// \param progress  called as progress(iteration, best_f, violation) after each PSO iteration
/// \returns both modes' solutions, the margin at the direct payload and mode (i)'s zero-margin payload
/// \throws lvtraj::invalid_input for max_starts < 1 or max_polish_restarts < 0
template <class Formulation, std::size_t CoastIndex, class Vehicle, class Atmosphere, class Progress = optimize::no_progress>
[[nodiscard]] auto hybrid_method(const hybrid_setup<Vehicle, Atmosphere>& setup, const hybrid_options& opt = {},
                                 Progress&& progress = {}) {
  using P1 = detail::mode_i_problem<Formulation, Vehicle, Atmosphere, CoastIndex>;
  // Mode (i) at the direct payload: PSO (global), then the polish.
  return detail::hybrid_from_starts<Formulation, CoastIndex>(setup, opt, [&](const P1& p1, auto& out) {
    // Constriction PSO with a ring topology: on VLS-1 it gets 3-10x closer to the thin feasible set than SPSO-2011
    // within the same budget (measured over seeds 1-3: violation 0.02-0.09 against 0.7-1.0).
    auto so = optimize::particle_swarm<P1>::options::constriction();
    so.swarm_size = opt.swarm_size;
    so.max_iterations = opt.max_iterations;
    so.stagnation_iterations = opt.stagnation_iterations;
    so.threads = opt.threads;
    so.seed = opt.seed;
    so.c_scale << 1000.0, 10.0, 10.0;
    so.constraint_tolerance = 1e-3;  // 1 m, 0.01 m/s: PSO's job is the basin, the polish meets the constraints
    out.swarm = optimize::particle_swarm<P1>(so).solve(p1, progress);
    // Starting points: the swarm's best (the best point it evaluated), then its personal bests, best first (the
    // swarm's best is often also a personal best: taken once).
    std::vector<typename P1::variables> starts{out.swarm.x};
    for (const auto& b : out.swarm.personal_bests)
      if (b != out.swarm.x) starts.push_back(b);
    return starts;
  });
}

/// Mode (i)'s start that continues the direct method's steering into the costate-free law: the law that, at the
/// final burn's ignition, points and turns as the direct pitch program does there (beta_b its pitch, beta_dot_b its
/// rate, so z_b = (r^2 beta_dot_b - r v) / cos^2 beta_b, Eq. 41), carried back over the coast to its start by the
/// law's own equations (42-43) on the coast's radius and horizontal speed (sampled every second, RK4 backwards;
/// the attitude on the coast has no effect, so only the ignition matters); with the direct coast and the final
/// burn to depletion (the direct optimum's margin is zero); clamped into the bounds. Continuing the pitch program
/// at the coast's start instead (its value and rate there) extrapolates a rate that means nothing on the coast:
/// on VLS-Alfa the shooting from it ended infeasible (measured).
template <class Formulation, std::size_t CoastIndex, class Vehicle, class Atmosphere>
[[nodiscard]] typename min_propellant_problem<Formulation, Vehicle, Atmosphere, CoastIndex>::variables continued_direct_start(
    const hybrid_setup<Vehicle, Atmosphere>& setup, const min_propellant_problem<Formulation, Vehicle, Atmosphere, CoastIndex>& p1) {
  simulate::options o = setup.flight;
  o.phase_limit = setup.coast_phase + 1;  // through the coast
  o.sample_interval = 1.0;
  const auto lower = simulate::fly<Formulation>(setup.vehicle, setup.env, setup.direct_pitch, o);
  if (!lower.ok()) throw invalid_input("direct_then_polish.coast", setup.coast_phase, "a coast the direct optimum flies through");
  struct point {
    double t, r, v;
  };
  std::vector<point> coast;
  for (const auto& s : lower.samples)
    if (s.phase == static_cast<int>(setup.coast_phase))
      coast.push_back({s.t, setup.env.planet.radius() + s.altitude, s.inertial_speed * std::cos(s.inertial_flight_path_angle)});
  if (coast.size() < 2) throw invalid_input("direct_then_polish.coast samples", static_cast<double>(coast.size()), ">= 2");
  const double mu = setup.env.planet.mu();
  const auto rate = [&](double r, double v, const std::array<double, 2>& y) {  // Eqs. 42-43 (control/costate_free.hpp)
    control::steering_context<double> c{};
    c.r = r;
    c.v = v;
    c.mu = mu;
    std::array<double, 2> dy{};
    control::costate_free{}.derivative(c, y.data(), dy.data());
    return dy;
  };
  const point& b = coast.back();
  const double beta_b = setup.direct_pitch.pitch_at(b.t), cb = std::cos(beta_b);
  std::array<double, 2> y{beta_b, (b.r * b.r * setup.direct_pitch.pitch_rate_at(b.t) - b.r * b.v) / (cb * cb)};  // Eq. 41
  for (std::size_t k = coast.size() - 1; k > 0; --k) {  // RK4 from sample k back to k - 1, (r, v) linear in between
    const point &p = coast[k], &q = coast[k - 1];
    const double h = q.t - p.t;
    const auto axpy = [](const std::array<double, 2>& a, double w, const std::array<double, 2>& d) {
      return std::array<double, 2>{a[0] + w * d[0], a[1] + w * d[1]};
    };
    const double rm = (p.r + q.r) / 2, vm = (p.v + q.v) / 2;
    const auto k1 = rate(p.r, p.v, y), k2 = rate(rm, vm, axpy(y, h / 2, k1)), k3 = rate(rm, vm, axpy(y, h / 2, k2)),
               k4 = rate(q.r, q.v, axpy(y, h, k3));
    for (int i = 0; i < 2; ++i) y[i] += h / 6 * (k1[i] + 2 * k2[i] + 2 * k3[i] + k4[i]);
  }
  const double beta0 = std::clamp(y[0], -1.5, 1.5);  // the law's domain, |beta| < 86 deg
  const double zhat0 = control::costate_free{beta0, y[1]}.zhat0(coast.front().r, coast.front().v);
  const double coast_length = vehicle::coast_duration(Vehicle(setup.vehicle).template element<CoastIndex>());
  typename min_propellant_problem<Formulation, Vehicle, Atmosphere, CoastIndex>::variables x{beta0, zhat0, coast_length,
                                                                                            p1.full_burn()};
  return x.cwiseMax(p1.lower_bounds()).cwiseMin(p1.upper_bounds());
}

/// The hybrid method without its global search ("direct then polish"): mode (i)'s shooting and polish start from
/// the direct optimum continued into the costate-free law (continued_direct_start), then the secant and mode (ii)
/// as in hybrid_method. No swarm: a fraction of its cost (the swarm is ~7,500 vacuum flights); where the direct
/// pitch is a poor start for the costate-free law the polish does not converge and its status says so (the
/// hybrid method is then the one to run). `swarm` in the result is empty (no iterations, no evaluations).
/// \throws lvtraj::invalid_input for max_starts < 1 or max_polish_restarts < 0, or when the direct optimum does not
/// fly through its coast (continued_direct_start)
template <class Formulation, std::size_t CoastIndex, class Vehicle, class Atmosphere>
[[nodiscard]] auto direct_then_polish(const hybrid_setup<Vehicle, Atmosphere>& setup, const hybrid_options& opt = {}) {
  using P1 = min_propellant_problem<Formulation, Vehicle, Atmosphere, CoastIndex>;
  return detail::hybrid_from_starts<Formulation, CoastIndex>(setup, opt, [&](const P1& p1, auto&) {
    return std::array<typename P1::variables, 1>{continued_direct_start<Formulation, CoastIndex>(setup, p1)};
  });
}

}  // namespace lvtraj::mission
