#pragma once
/// \file One mission problem composed of parts (models optimize::constrained_problem):
///
///     minimise objective(plan(x), flight)  subject to  target residuals(injection state) = 0,
///                                                      path peaks / limits - 1 <= 0,  bounds of x,
///
/// where the control parameterisation (mission/controls.hpp) turns x into a flight plan (the model vehicle with
/// the vehicle parts' changes, and the steering law), the start policy (mission/start.hpp) says where the flight
/// begins, `simulate::fly<Formulation>` flies it, the target (mission/targets.hpp) gives the residuals and the
/// objective (mission/objectives.hpp) the f. The model (vehicle, environment, parts) is immutable; every x
/// derives its own configuration in plan_at(), so evaluate() is pure and thread safe (Pinocchio's model vs data).
#include <array>
#include <optional>
#include <sstream>
#include <string>
#include <utility>

#include "lvtraj/dynamics/cartesian.hpp"  // the formulations a problem flies in, for its users
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/orbital_elements.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/mission/concepts.hpp"
#include "lvtraj/mission/controls.hpp"
#include "lvtraj/mission/objectives.hpp"
#include "lvtraj/mission/path_constraints.hpp"
#include "lvtraj/mission/start.hpp"
#include "lvtraj/mission/targets.hpp"
#include "lvtraj/simulate/fly.hpp"

namespace lvtraj::mission {

/// What x makes of a problem's model: the vehicle as configured, its steering law, where the flight starts and
/// Greenwich's sidereal angle at its lift-off (the environment's, turned by a launch delay). An objective's
/// value() reads it (mission/concepts/objective.hpp).
template <class Vehicle, class Steering>
struct flight_plan {
  Vehicle vehicle;
  Steering steering;
  std::optional<simulate::initial_condition> start;
  double greenwich_sidereal_angle = 0.0;  ///< [rad]
};

/// The parts' concepts (mission/concepts.hpp) constrain the parameters:
/// \tparam Formulation a dynamics::formulation (dynamics::inertial_orbit_plane, planet_fixed or cartesian)
/// \tparam Vehicle     a vehicle::launch_vehicle type (the model)
/// \tparam Atmosphere  an atmosphere::model
/// \tparam Controls    a mission::controls<Parts...> whose parts fit the Vehicle (mission::parameterisation_for)
/// \tparam Target      a mission::target
/// \tparam Objective   a mission::objective_for the problem's flight plan and flight: maximum_payload, ...
/// \tparam Start       a mission::start_policy: from_pad, from_state or after_lower_flight<Law>
/// \tparam Path        mission::path_constraints<N> (N limits on path peaks: inequalities), or none
template <dynamics::formulation Formulation, class Vehicle, atmosphere::model Atmosphere, class Controls, target Target,
          class Objective, class Start = from_pad, class Path = no_path_constraints>
  requires parameterisation_for<Controls, Vehicle> &&
           objective_for<Objective, flight_plan<Vehicle, typename Controls::steering_type>,
                         simulate::flight_result_of<Formulation, Vehicle, typename Controls::steering_type>> &&
           start_policy<Start, Formulation, Vehicle, dynamics::environment<Atmosphere>>
class trajectory_problem {
 public:
  static constexpr int num_variables = Controls::num_variables;
  static constexpr int num_constraints = Target::num_residuals;
  static constexpr int num_inequalities = Path::count;
  using inequalities = optimize::vector<num_inequalities>;
  using formulation = Formulation;
  using vehicle_type = Vehicle;
  using controls_type = Controls;
  using target_type = Target;
  using variables = optimize::vector<num_variables>;
  using start_type = Start;
  using objective_type = Objective;
  using constraints = optimize::vector<num_constraints>;
  using steering_type = typename Controls::steering_type;
  using environment_type = dynamics::environment<Atmosphere>;

  /// What x makes of the model (flight_plan).
  using plan = flight_plan<Vehicle, steering_type>;

  /// \param model the vehicle (its payload, coasts and burns are overwritten by the vehicle parts)
  /// \param flight the flights' integration settings
  /// Throws lvtraj::invalid_input for a meaningless model, environment, target or option, before any flight.
  trajectory_problem(Vehicle model, environment_type env, Controls controls, Target target, Objective objective = {},
                     simulate::options flight = {}, Start start = {}, Path path = {})
      : model_(std::move(model)), env_(std::move(env)), controls_(std::move(controls)), target_(std::move(target)),
        objective_(std::move(objective)), flight_(flight), start_(std::move(start)), path_(std::move(path)) {
    target_.validate(env_.planet);
    path_.validate();
    // the peaks are the inequalities (none to track when every slot is unlimited: each g is then -1)
    if constexpr (num_inequalities > 0) flight_.track_path_peaks = flight_.track_path_peaks || path_.limits_any();
    flight_.validate();
    model_.validate();
    env_.validate();
  }

  [[nodiscard]] variables lower_bounds() const { return controls_.lower(model_); }
  [[nodiscard]] variables upper_bounds() const { return controls_.upper(model_); }
  /// Typical magnitudes of x, the residuals and f (the optimisers' scales).
  [[nodiscard]] variables variable_scales() const { return controls_.scale(model_); }
  [[nodiscard]] constraints residual_scales() const {
    const auto s = target_.scales();
    return Eigen::Map<const constraints>(s.data());
  }
  [[nodiscard]] double objective_scale() const { return objective_.scale(); }

  /// The model with x's vehicle changes.
  [[nodiscard]] Vehicle vehicle_at(const variables& x) const {
    Vehicle v = model_;
    controls_.apply(x, v);
    return v;
  }
  /// The flight plan at x; nullopt when its start cannot be reached (a lower flight failed).
  [[nodiscard]] std::optional<plan> plan_at(const variables& x) const { return plan_at(x, flight_); }
  /// The same with a lower flight (after_lower_flight) flown with `start_flight`, e.g. logging its steps.
  [[nodiscard]] std::optional<plan> plan_at(const variables& x, const simulate::options& start_flight) const {
    Vehicle v = vehicle_at(x);
    const flight_start s = start_.template start<Formulation>(v, env_, start_flight);
    if (!s.ok) return std::nullopt;
    steering_type law = controls_.law(x, v, s.at);
    const double theta = env_.greenwich_sidereal_angle + env_.planet.rotation_rate() * controls_.launch_delay(x);
    return plan{std::move(v), std::move(law), s.at, theta};
  }
  [[nodiscard]] auto fly(const plan& p, const simulate::options& o) const {
    return simulate::fly<Formulation>(p.vehicle, env_, p.steering, o, p.start);
  }
  [[nodiscard]] auto fly(const plan& p) const { return fly(p, flight_); }

  /// Target residuals of a plan's flight.
  template <class Flight>
  [[nodiscard]] std::array<double, num_constraints> residuals(const plan& p, const Flight& f) const {
    return target_.residuals(f.final_inertial, p.greenwich_sidereal_angle, env_.planet);
  }
  /// Classical elements of a plan's injected orbit, RAAN in the true-equator frame (see mission/targets.hpp).
  template <class Flight>
  [[nodiscard]] dynamics::orbital_elements injected_orbit(const plan& p, const Flight& f) const {
    const auto o = orbit_vectors::of(f.final_inertial, p.greenwich_sidereal_angle, env_.planet);
    return dynamics::elements_of({o.position, o.velocity, f.final_inertial.mass}, env_.planet);
  }

  /// Why x cannot be evaluated, in words ("ground impact at t = 3.1 s; thrust/weight at lift-off 0.43"), or "" if
  /// it can. For the message of an optimisation that ends `evaluation failed`.
  [[nodiscard]] std::string diagnose(const variables& x) const {
    std::ostringstream why;
    const auto p = plan_at(x);
    if (!p) return "the flight up to the start of the optimised part does not reach its end";
    const auto flight = fly(*p);
    if (flight.ok() && flight.final_inertial.position.allFinite()) return "";
    why << simulate::to_string(flight.status) << " at t = " << flight.final_time << " s";
    if (!p->start) {  // from the pad: the lift-off thrust-to-weight ratio, the usual culprit
      double thrust = -1.0;
      boost::hana::for_each(p->vehicle.elements, [&](const auto& el) {
        el.for_each_phase([&](const auto& ph) {
          if (thrust < 0.0) thrust = ph.propulsion.thrust(env_.atmosphere.template at<double>(env_.site.altitude).pressure);
        });
      });
      const double weight = p->vehicle.liftoff_mass() * env_.planet.gravity(env_.planet.radius() + env_.site.altitude);
      why << "; thrust/weight at lift-off " << thrust / weight;
    }
    return why.str();
  }

  /// The inequalities' scales (0.1 % of each limit).
  [[nodiscard]] inequalities inequality_scales() const {
    const auto s = Path::scales();
    return Eigen::Map<const inequalities>(s.data());
  }

  /// f, the residuals and (with path constraints) the inequalities at x; false when the flight (or its lower
  /// part) does not reach its end.
  bool evaluate(const variables& x, double& f, constraints& c) const
    requires(num_inequalities == 0)
  {
    inequalities none;
    return evaluate_all(x, f, c, none);
  }
  bool evaluate(const variables& x, double& f, constraints& c, inequalities& g) const
    requires(num_inequalities > 0)
  {
    return evaluate_all(x, f, c, g);
  }

  /// evaluate()'s work with the flights' options given: `lower` for a lower flight (after_lower_flight), `flight` for
  /// the flight (e.g. logging their accepted steps: mission/sensitivity.hpp). The plan at x, or nullopt when the
  /// flight (or its lower part) does not reach its end; `steps` (if given) receives the flight's accepted steps.
  [[nodiscard]] std::optional<plan> evaluate_with(const variables& x, double& f, constraints& c, inequalities& g,
                                                  const simulate::options& lower, const simulate::options& flight,
                                                  std::size_t* steps = nullptr) const {
    auto p = plan_at(x, lower);
    if (!p) return std::nullopt;
    const auto flown = fly(*p, flight);
    if (!flown.ok()) return std::nullopt;
    if (steps != nullptr) *steps = flown.steps;
    const auto r = residuals(*p, flown);
    for (int k = 0; k < num_constraints; ++k) c[k] = r[static_cast<std::size_t>(k)];
    if constexpr (num_inequalities > 0) {
      // no peaks tracked: every slot is unlimited, and values() gives -1 whatever the peak
      const auto v = path_.values(flown.peaks.value_or(simulate::path_peaks{}));
      for (int k = 0; k < num_inequalities; ++k) g[k] = v[static_cast<std::size_t>(k)];
    }
    f = objective_.value(*p, flown);
    return p;
  }

  /// The same problem on another model vehicle (trade studies, trade factors).
  [[nodiscard]] trajectory_problem with_model(Vehicle model) const {
    trajectory_problem q = *this;
    model.validate();
    q.model_ = std::move(model);
    return q;
  }

  [[nodiscard]] const Vehicle& model() const noexcept { return model_; }
  [[nodiscard]] const environment_type& environment() const noexcept { return env_; }
  [[nodiscard]] const Controls& controls() const noexcept { return controls_; }
  [[nodiscard]] const Target& target() const noexcept { return target_; }
  [[nodiscard]] const Objective& objective() const noexcept { return objective_; }
  [[nodiscard]] const simulate::options& flight_options() const noexcept { return flight_; }
  [[nodiscard]] const Start& start_policy() const noexcept { return start_; }
  [[nodiscard]] const Path& path() const noexcept { return path_; }

 private:
  bool evaluate_all(const variables& x, double& f, constraints& c, inequalities& g) const {
    return evaluate_with(x, f, c, g, flight_, flight_).has_value();
  }

  Vehicle model_;
  environment_type env_;
  Controls controls_;
  Target target_;
  Objective objective_;
  simulate::options flight_;
  Start start_;
  Path path_;
};

}  // namespace lvtraj::mission
