#pragma once
/// \file Speed baseline (c): VLS-1 in a run-time polymorphic, object-oriented design, the way the paper's UML
/// draws it (Mota et al. 2018, Figs. 2-3): abstract Atmosphere, Engine, Aerodynamics, Stage, Steering and Formulation
/// classes with virtual methods, owned through std::unique_ptr; the vehicle a std::vector<std::unique_ptr<Stage>>
/// (a coast is a Stage without an engine); the formulation chosen at run time by name; the state a
/// std::vector<double>, integrated by odeint's controlled Dormand-Prince 5(4) with its default range_algebra.
///
/// Same physics as lvtraj (and as flat_vls1.hpp), and the same flight semantics as lvtraj/simulate/fly.hpp: start on
/// the pad in the Cartesian chart, switch to the requested formulation once its `regular()` holds, phase ends landed
/// exactly, jettison applied when the next phase starts, the same failure checks.
///
/// Nothing here is deliberately slow; it is what such a design costs: a virtual call per model query, no inlining
/// across them, heap-allocated state vectors (sized once per flight) and iterator-based algebra in the stepper.
#include <cmath>
#include <cstddef>
#include <memory>
#include <numbers>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <boost/numeric/odeint.hpp>

namespace oo {

using State = std::vector<double>;
using Vec3 = Eigen::Vector3d;

// ---------------------------------------------------------------- planet
class Planet {
 public:
  Planet(double mu = 3.986004418e14, double radius = 6378137.0, double rotation_rate = 7.292115e-5)
      : mu_(mu), radius_(radius), rotation_rate_(rotation_rate) {}
  virtual ~Planet() = default;
  double mu() const { return mu_; }
  double radius() const { return radius_; }
  double rotation_rate() const { return rotation_rate_; }
  virtual double gravity(double r) const { return mu_ / (r * r); }

 private:
  double mu_, radius_, rotation_rate_;
};

struct LaunchSite {
  double latitude, longitude, altitude;  // [rad, rad, m]
};

// ---------------------------------------------------------------- atmosphere
struct AtmosphericProperties {
  double temperature, pressure, density, speed_of_sound;
};

class Atmosphere {
 public:
  virtual ~Atmosphere() = default;
  virtual AtmosphericProperties properties(double altitude) const = 0;
};

/// US Standard Atmosphere 1976 (the constants and formulas of lvtraj/atmosphere/us76.hpp).
class US76Atmosphere : public Atmosphere {
 public:
  US76Atmosphere() {
    layers_ = {{0.0, 288.15, -0.0065, 101325.0},    {11000.0, 216.65, 0.0, 22632.06},
               {20000.0, 216.65, 0.001, 5474.889},  {32000.0, 228.65, 0.0028, 868.0187},
               {47000.0, 270.65, 0.0, 110.9063},    {51000.0, 270.65, -0.0028, 66.93887},
               {71000.0, 214.65, -0.002, 3.956420}};
    nodes_ = {{86e3, 186.87, 3.7338e-1, 6.958e-6},   {90e3, 186.87, 1.8359e-1, 3.416e-6},
              {95e3, 188.42, 7.5966e-2, 1.393e-6},   {100e3, 195.08, 3.2011e-2, 5.604e-7},
              {110e3, 240.00, 7.1042e-3, 9.708e-8},  {120e3, 360.00, 2.5382e-3, 2.222e-8},
              {130e3, 469.27, 1.2505e-3, 8.152e-9},  {140e3, 559.63, 7.2028e-4, 3.831e-9},
              {150e3, 634.39, 4.5422e-4, 2.076e-9},  {160e3, 696.29, 3.0395e-4, 1.233e-9},
              {180e3, 790.07, 1.5271e-4, 5.194e-10}, {200e3, 854.56, 8.4736e-5, 2.541e-10},
              {250e3, 941.33, 2.4767e-5, 6.073e-11}, {300e3, 976.01, 8.7704e-6, 1.916e-11},
              {350e3, 990.06, 3.4498e-6, 7.014e-12}, {400e3, 995.83, 1.4518e-6, 2.803e-12},
              {450e3, 998.22, 6.4468e-7, 1.184e-12}, {500e3, 999.24, 3.0236e-7, 5.215e-13},
              {600e3, 999.85, 8.2130e-8, 1.137e-13}, {700e3, 999.97, 3.1908e-8, 3.070e-14},
              {800e3, 999.99, 1.7036e-8, 1.136e-14}, {900e3, 1000.0, 1.0873e-8, 5.759e-15},
              {1000e3, 1000.0, 7.5138e-9, 3.561e-15}};
    const AtmosphericProperties s = layered(geopotential(top_));
    nodes_[0] = {top_, s.temperature, s.pressure, s.density};
  }
  AtmosphericProperties properties(double h) const override {
    if (h < top_) return layered(geopotential(h));
    return upper(h);
  }

 private:
  struct Layer {
    double base_height, base_temperature, lapse_rate, base_pressure;
  };
  struct Node {
    double h, temperature, pressure, density;
  };
  static constexpr double g0_ = 9.80665, r_star_ = 8.31432, molar_mass_ = 0.0289644, r0_ = 6356766.0, gamma_ = 1.40;
  static constexpr double gas_constant_ = r_star_ / molar_mass_, top_ = 86000.0;

  static double geopotential(double h) { return r0_ * h / (r0_ + h); }
  AtmosphericProperties layered(double H) const {
    std::size_t b = 0;
    while (b + 1 < layers_.size() && H >= layers_[b + 1].base_height) ++b;
    const Layer& L = layers_[b];
    const double dH = H - L.base_height;
    const double T = L.base_temperature + L.lapse_rate * dH;
    const double p =
        L.lapse_rate != 0.0
            ? L.base_pressure * std::pow(L.base_temperature / T, g0_ * molar_mass_ / (r_star_ * L.lapse_rate))
            : L.base_pressure * std::exp(-g0_ * molar_mass_ * dH / (r_star_ * L.base_temperature));
    return {T, p, p / (gas_constant_ * T), std::sqrt(gamma_ * gas_constant_ * T)};
  }
  AtmosphericProperties upper(double h) const {
    std::size_t k = 0;
    while (k + 2 < nodes_.size() && h >= nodes_[k + 1].h) ++k;
    const Node& a = nodes_[k];
    const Node& b = nodes_[k + 1];
    const double s = (h - a.h) / (b.h - a.h);
    const double rho = a.density * std::exp(s * std::log(b.density / a.density));
    const double p = a.pressure * std::exp(s * std::log(b.pressure / a.pressure));
    const double T = s > 1.0 ? b.temperature : a.temperature + s * (b.temperature - a.temperature);
    return {T, p, rho, std::sqrt(gamma_ * gas_constant_ * T)};
  }
  std::vector<Layer> layers_;
  std::vector<Node> nodes_;
};

/// An isothermal exponential atmosphere (a second model, as an OO design offers).
class ExponentialAtmosphere : public Atmosphere {
 public:
  ExponentialAtmosphere(double rho0 = 1.225, double scale_height = 7200.0) : rho0_(rho0), h_(scale_height) {}
  AtmosphericProperties properties(double h) const override {
    const double e = std::exp(-h / h_);
    return {288.15, 101325.0 * e, rho0_ * e, 340.3};
  }

 private:
  double rho0_, h_;
};

// ---------------------------------------------------------------- propulsion and aerodynamics
class Engine {
 public:
  virtual ~Engine() = default;
  virtual double thrust(double ambient_pressure) const = 0;
  virtual double mass_flow() const = 0;
  virtual bool restartable() const = 0;
};

/// F(p) = F_vac - p A_e (>= 0), F_vac = mdot g0 Isp_vac.
class SolidRocketMotor : public Engine {
 public:
  SolidRocketMotor(double isp_vacuum, double mass_flow, double exit_area)
      : isp_(isp_vacuum), mdot_(mass_flow), exit_area_(exit_area), vacuum_thrust_(mass_flow * 9.80665 * isp_vacuum) {}
  double thrust(double p) const override {
    const double f = vacuum_thrust_ - p * exit_area_;
    return f > 0.0 ? f : 0.0;
  }
  double mass_flow() const override { return mdot_; }
  bool restartable() const override { return false; }

 private:
  double isp_, mdot_, exit_area_, vacuum_thrust_;
};

class LiquidRocketEngine : public SolidRocketMotor {
 public:
  using SolidRocketMotor::SolidRocketMotor;
  bool restartable() const override { return true; }
};

class Aerodynamics {
 public:
  virtual ~Aerodynamics() = default;
  virtual double drag_area(double mach) const = 0;
};

class ConstantDragArea : public Aerodynamics {
 public:
  explicit ConstantDragArea(double cds) : cds_(cds) {}
  double drag_area(double) const override { return cds_; }

 private:
  double cds_;
};

// ---------------------------------------------------------------- stages and vehicle
class Stage {
 public:
  virtual ~Stage() = default;
  virtual double duration() const = 0;         ///< [s] of this element's flight
  virtual double dry_mass() const = 0;         ///< [kg] jettisoned at its end
  virtual double propellant_mass() const = 0;  ///< [kg]
  virtual const Engine* engine() const = 0;    ///< nullptr: not burning
  virtual const Aerodynamics& aerodynamics() const = 0;
  double mass() const { return dry_mass() + propellant_mass(); }
};

class SolidStage : public Stage {
 public:
  /// One row of the paper's Table 5: propellant [kg], dry [kg], vacuum Isp [s], burn time [s], C_D S [m^2].
  SolidStage(double propellant, double dry, double isp, double burn_time, double cds, double exit_area = 0.0)
      : propellant_(propellant), dry_(dry),
        engine_(std::make_unique<SolidRocketMotor>(isp, propellant / burn_time, exit_area)),
        aero_(std::make_unique<ConstantDragArea>(cds)) {}
  double duration() const override { return propellant_ / engine_->mass_flow(); }
  double dry_mass() const override { return dry_; }
  double propellant_mass() const override { return propellant_; }
  const Engine* engine() const override { return engine_.get(); }
  const Aerodynamics& aerodynamics() const override { return *aero_; }

 private:
  double propellant_, dry_;
  std::unique_ptr<Engine> engine_;
  std::unique_ptr<Aerodynamics> aero_;
};

class CoastArc : public Stage {
 public:
  explicit CoastArc(double duration) : duration_(duration), aero_(std::make_unique<ConstantDragArea>(0.0)) {}
  double duration() const override { return duration_; }
  double dry_mass() const override { return 0.0; }
  double propellant_mass() const override { return 0.0; }
  const Engine* engine() const override { return nullptr; }
  const Aerodynamics& aerodynamics() const override { return *aero_; }

 private:
  double duration_;
  std::unique_ptr<Aerodynamics> aero_;
};

class LaunchVehicle {
 public:
  LaunchVehicle(double payload, std::vector<std::unique_ptr<Stage>> stages)
      : payload_(payload), stages_(std::move(stages)) {}
  double payload() const { return payload_; }
  double liftoff_mass() const {
    double m = 0.0;
    for (const auto& s : stages_) m += s->mass();
    return payload_ + m;
  }
  const std::vector<std::unique_ptr<Stage>>& stages() const { return stages_; }

 private:
  double payload_;
  std::vector<std::unique_ptr<Stage>> stages_;
};

// ---------------------------------------------------------------- steering
class Steering {
 public:
  virtual ~Steering() = default;
  virtual double pitch(double t) const = 0;           ///< [rad] above the local horizontal
  virtual double yaw(double /*t*/) const { return 0.0; }  ///< [rad] out of the orbit plane
};

/// Eq. 24, continuous form (lvtraj/control/polynomial_pitch.hpp).
class PolynomialPitch : public Steering {
 public:
  PolynomialPitch(double t_v, double t_b1, double t_bf, double beta1, double beta2, double beta3)
      : t_v_(t_v), t_b1_(t_b1), t_bf_(t_bf), beta1_(beta1), beta2_(beta2), beta3_(beta3) {}
  double pitch(double t) const override {
    constexpr double b0 = std::numbers::pi / 2;
    if (t <= t_v_) return b0;
    if (t <= t_b1_) {
      const double T1 = t_b1_ - t_v_;
      const double b1 = beta1_ / T1, b2 = -(b0 - beta2_ - b1 * T1) / (T1 * T1);
      const double tau = t - t_v_;
      return b0 - b1 * tau + b2 * tau * tau;
    }
    const double T2 = t_bf_ - t_b1_;
    const double b3 = beta2_, b4 = beta3_ / T2, b5 = -(b3 - b4 * T2) / (T2 * T2);
    const double tau = t < t_bf_ ? t - t_b1_ : T2;
    return b3 - b4 * tau + b5 * tau * tau;
  }

 private:
  double t_v_, t_b1_, t_bf_, beta1_, beta2_, beta3_;
};

class ConstantPitch : public Steering {
 public:
  explicit ConstantPitch(double beta) : beta_(beta) {}
  double pitch(double) const override { return beta_; }

 private:
  double beta_;
};

// ---------------------------------------------------------------- formulations
struct Kinematics {
  double r;
  Vec3 up, e_theta, e_h, v_inertial, v_relative;
  double u, v;
};

struct CartesianState {
  Vec3 position, velocity;
  double mass;
};

class Formulation {
 public:
  virtual ~Formulation() = default;
  virtual std::string name() const = 0;
  virtual std::size_t size() const { return 7; }
  virtual std::size_t mass_index() const { return 6; }
  virtual Kinematics kinematics(const State& x, double t, const Planet& e) const = 0;
  virtual void derivative(const State& x, const Kinematics& k, const Vec3& f, double mdot, const Planet& e,
                          State& dx) const = 0;
  virtual CartesianState to_cartesian(const State& x, double t, const Planet& e) const = 0;
  virtual void from_cartesian(const CartesianState& c, double t, const Planet& e, State& x) const = 0;
  /// True where this formulation's coordinates are regular (the simulator starts in the Cartesian chart otherwise).
  virtual bool regular(const CartesianState&, const Planet&, double /*min_horizontal_speed*/) const { return true; }
};

class CartesianFormulation : public Formulation {
 public:
  std::string name() const override { return "cartesian"; }
  Kinematics kinematics(const State& s, double, const Planet& e) const override {
    Kinematics k;
    const Vec3 R(s[0], s[1], s[2]);
    k.v_inertial = Vec3(s[3], s[4], s[5]);
    k.r = R.norm();
    k.up = R / k.r;
    const double w = e.rotation_rate();
    k.v_relative = k.v_inertial - Vec3(-w * R[1], w * R[0], 0.0);
    k.u = k.v_inertial.dot(k.up);
    const Vec3 horizontal = k.v_inertial - k.u * k.up;
    k.v = horizontal.norm();
    k.e_theta = horizontal / k.v;
    k.e_h = k.up.cross(k.e_theta);
    return k;
  }
  void derivative(const State& s, const Kinematics& k, const Vec3& f, double mdot, const Planet& e,
                  State& ds) const override {
    const double g_over_r = e.gravity(k.r) / k.r;
    for (int i = 0; i < 3; ++i) {
      ds[i] = s[3 + i];
      ds[3 + i] = -g_over_r * s[i] + f[i];
    }
    ds[6] = -mdot;
  }
  CartesianState to_cartesian(const State& s, double, const Planet&) const override {
    return {Vec3(s[0], s[1], s[2]), Vec3(s[3], s[4], s[5]), s[6]};
  }
  void from_cartesian(const CartesianState& c, double, const Planet&, State& s) const override {
    for (int i = 0; i < 3; ++i) {
      s[i] = c.position[i];
      s[3 + i] = c.velocity[i];
    }
    s[6] = c.mass;
  }
};

/// The paper's 2nd formulation (lvtraj/dynamics/planet_fixed.hpp): r, xi, phi, V, gamma, zeta, m.
class PlanetFixedFormulation : public Formulation {
 public:
  std::string name() const override { return "planet_fixed"; }
  Kinematics kinematics(const State& s, double, const Planet& e) const override {
    Kinematics k;
    const double cg = std::cos(s[4]), sg = std::sin(s[4]), cz = std::cos(s[5]), sz = std::sin(s[5]);
    k.r = s[0];
    k.up = Vec3(1, 0, 0);
    k.v_relative = Vec3(s[3] * sg, s[3] * cg * cz, s[3] * cg * sz);
    k.v_inertial = k.v_relative;
    k.v_inertial[1] += e.rotation_rate() * s[0] * std::cos(s[2]);
    k.u = k.v_inertial[0];
    k.v = std::sqrt(k.v_inertial[1] * k.v_inertial[1] + k.v_inertial[2] * k.v_inertial[2]);
    k.e_theta = Vec3(0, k.v_inertial[1] / k.v, k.v_inertial[2] / k.v);
    k.e_h = Vec3(0, -k.e_theta[2], k.e_theta[1]);
    return k;
  }
  void derivative(const State& s, const Kinematics&, const Vec3& f, double mdot, const Planet& e,
                  State& ds) const override {
    const double rr = s[0], VV = s[3];
    const double cg = std::cos(s[4]), sg = std::sin(s[4]), cz = std::cos(s[5]), sz = std::sin(s[5]);
    const double cp = std::cos(s[2]), sp = std::sin(s[2]);
    const double g = e.gravity(rr);
    const double W = e.rotation_rate();
    const double a_v = f[0] * sg + f[1] * cg * cz + f[2] * cg * sz;
    const double a_gamma = f[0] * cg - f[1] * sg * cz - f[2] * sg * sz;
    const double a_left = -f[1] * sz + f[2] * cz;
    ds[0] = VV * sg;
    ds[1] = VV * cg * cz / (rr * cp);
    ds[2] = VV * cg * sz / rr;
    ds[3] = a_v - g * sg + W * W * rr * cp * (sg * cp - cg * sp * sz);
    ds[4] = a_gamma / VV + (VV / rr - g / VV) * cg + 2 * W * cp * cz +
            W * W * (rr / VV) * cp * (cg * cp + sg * sp * sz);
    ds[5] = a_left / (VV * cg) - (VV / rr) * cg * cz * std::tan(s[2]) + 2 * W * (std::tan(s[4]) * cp * sz - sp) -
            W * W * rr * sp * cp * cz / (VV * cg);
    ds[6] = -mdot;
  }
  CartesianState to_cartesian(const State& s, double t, const Planet& e) const override {
    const double lam = s[1] + e.rotation_rate() * t;
    const double cl = std::cos(lam), sl = std::sin(lam), cp = std::cos(s[2]), sp = std::sin(s[2]);
    const Vec3 U(cp * cl, cp * sl, sp), E(-sl, cl, 0.0), N(-sp * cl, -sp * sl, cp);
    const double cg = std::cos(s[4]), sg = std::sin(s[4]), cz = std::cos(s[5]), sz = std::sin(s[5]);
    const Vec3 R = s[0] * U;
    const Vec3 v_rel = s[3] * (sg * U + cg * cz * E + cg * sz * N);
    return {R, v_rel + Vec3(-e.rotation_rate() * R[1], e.rotation_rate() * R[0], 0.0), s[6]};
  }
  void from_cartesian(const CartesianState& c, double t, const Planet& e, State& s) const override {
    const Vec3& R = c.position;
    const double rr = R.norm();
    const double lam = std::atan2(R[1], R[0]), phi = std::asin(R[2] / rr);
    const double cl = std::cos(lam), sl = std::sin(lam), cp = std::cos(phi), sp = std::sin(phi);
    const Vec3 U(cp * cl, cp * sl, sp), E(-sl, cl, 0.0), N(-sp * cl, -sp * sl, cp);
    const Vec3 v_rel = c.velocity - Vec3(-e.rotation_rate() * R[1], e.rotation_rate() * R[0], 0.0);
    const double VV = v_rel.norm();
    s[0] = rr;
    s[1] = std::remainder(lam - e.rotation_rate() * t, 2 * std::numbers::pi);
    s[2] = phi;
    s[3] = VV;
    s[4] = VV > 0.0 ? std::asin(v_rel.dot(U) / VV) : std::numbers::pi / 2;
    s[5] = std::atan2(v_rel.dot(N), v_rel.dot(E));
    s[6] = c.mass;
  }
  bool regular(const CartesianState& c, const Planet& e, double min_horizontal_speed) const override {
    const Vec3& R = c.position;
    const Vec3 v_rel = c.velocity - Vec3(-e.rotation_rate() * R[1], e.rotation_rate() * R[0], 0.0);
    const Vec3 up = R.normalized();
    return (v_rel - v_rel.dot(up) * up).norm() >= min_horizontal_speed;
  }
};

/// The formulation chosen at run time.
inline std::unique_ptr<Formulation> make_formulation(const std::string& name) {
  if (name == "cartesian") return std::make_unique<CartesianFormulation>();
  if (name == "planet_fixed") return std::make_unique<PlanetFixedFormulation>();
  throw std::invalid_argument("unknown formulation " + name);
}

// ---------------------------------------------------------------- forces, equations of motion, simulator
class ForceModel {
 public:
  ForceModel(const Planet& planet, const Atmosphere& atmosphere, const Steering& steering)
      : planet_(planet), atmosphere_(atmosphere), steering_(steering) {}
  /// (thrust + drag) / m [m/s^2] in the frame of k.
  Vec3 specific_force(const Kinematics& k, double t, double mass, const Stage& stage) const {
    const AtmosphericProperties air = atmosphere_.properties(k.r - planet_.radius());
    const double v_rel = k.v_relative.norm();
    const double q = 0.5 * air.density * v_rel * v_rel;
    const double mach = v_rel / air.speed_of_sound;
    const double beta = steering_.pitch(t), delta = steering_.yaw(t);
    const Vec3 d = (std::sin(beta) * std::cos(delta)) * k.up + (std::cos(beta) * std::cos(delta)) * k.e_theta +
                   std::sin(delta) * k.e_h;
    const Engine* engine = stage.engine();
    const double thrust = engine != nullptr ? engine->thrust(air.pressure) : 0.0;
    const double drag = q * stage.aerodynamics().drag_area(mach);
    Vec3 force = thrust * d;
    if (v_rel > 0.0) force -= drag * (k.v_relative / v_rel);
    return force / mass;
  }

 private:
  const Planet& planet_;
  const Atmosphere& atmosphere_;
  const Steering& steering_;
};

/// The odeint system of one stage: dx/dt = f(x, t) in the given formulation.
class EquationsOfMotion {
 public:
  EquationsOfMotion(const Formulation& f, const ForceModel& forces, const Planet& planet, const Stage& stage,
                    std::size_t* evaluations)
      : f_(&f), forces_(&forces), planet_(&planet), stage_(&stage), evaluations_(evaluations) {}
  void operator()(const State& x, State& dx, double t) const {
    if (evaluations_ != nullptr) ++*evaluations_;
    const Kinematics k = f_->kinematics(x, t, *planet_);
    const Vec3 a = forces_->specific_force(k, t, x[f_->mass_index()], *stage_);
    const Engine* engine = stage_->engine();
    f_->derivative(x, k, a, engine != nullptr ? engine->mass_flow() : 0.0, *planet_, dx);
  }

 private:
  const Formulation* f_;
  const ForceModel* forces_;
  const Planet* planet_;
  const Stage* stage_;
  std::size_t* evaluations_;
};

enum class FlightStatus { ok, ground_impact, step_limit, integration_failure };

struct FlightResult {
  FlightStatus status = FlightStatus::ok;
  double final_time = 0.0;
  State final_state;  ///< in the simulator's formulation
  std::size_t steps = 0, rejected_steps = 0, rhs_evaluations = 0;
};

struct SimulationOptions {
  double relative_tolerance = 1e-9, absolute_tolerance = 1e-9, initial_step = 0.05;
  double min_horizontal_speed = 5.0;
  std::size_t max_steps = 1'000'000;
};

class TrajectorySimulator {
 public:
  TrajectorySimulator(std::unique_ptr<Formulation> formulation, std::shared_ptr<const Planet> planet,
                      std::shared_ptr<const Atmosphere> atmosphere, LaunchSite site, SimulationOptions options = {})
      : formulation_(std::move(formulation)), startup_(std::make_unique<CartesianFormulation>()),
        planet_(std::move(planet)), atmosphere_(std::move(atmosphere)), site_(site), options_(options) {}

  const Formulation& formulation() const { return *formulation_; }
  const Planet& planet() const { return *planet_; }
  const Atmosphere& atmosphere() const { return *atmosphere_; }

  /// Flies from the pad at t = 0, or from `start` (position, velocity; mass = the vehicle's) at t0.
  FlightResult fly(const LaunchVehicle& vehicle, const Steering& steering, double t0 = 0.0,
                   const CartesianState* start = nullptr) const {
    namespace odeint = boost::numeric::odeint;
    using error_stepper = odeint::runge_kutta_dopri5<State>;
    using checker = odeint::default_error_checker<double, odeint::range_algebra, odeint::default_operations>;
    odeint::controlled_runge_kutta<error_stepper> stepper(
        checker(options_.absolute_tolerance, options_.relative_tolerance));
    const Planet& e = *planet_;
    const ForceModel forces(e, *atmosphere_, steering);
    FlightResult res;
    // on the pad at t = 0
    const double r = e.radius() + site_.altitude;
    const Vec3 R(r * std::cos(site_.latitude) * std::cos(site_.longitude),
                 r * std::cos(site_.latitude) * std::sin(site_.longitude), r * std::sin(site_.latitude));
    CartesianState pad{R, Vec3(-e.rotation_rate() * R[1], e.rotation_rate() * R[0], 0.0), vehicle.liftoff_mass()};
    if (start != nullptr) pad = {start->position, start->velocity, vehicle.liftoff_mass()};
    State x(formulation_->size()), dxdt(formulation_->size());
    const Formulation* chart = formulation_->regular(pad, e, options_.min_horizontal_speed) ? formulation_.get()
                                                                                           : startup_.get();
    chart->from_cartesian(pad, t0, e, x);
    double t = t0, dt_next = options_.initial_step, pending_drop = 0.0;
    for (const auto& stage : vehicle.stages()) {
      if (stage->duration() <= 0.0) continue;
      x[chart->mass_index()] -= pending_drop;
      const double m_start = x[chart->mass_index()], t_end = t + stage->duration();
      EquationsOfMotion eom(*chart, forces, e, *stage, &res.rhs_evaluations);
      eom(x, dxdt, t);
      while (t < t_end) {
        if (res.steps + res.rejected_steps >= options_.max_steps) {
          res.status = FlightStatus::step_limit;
          break;
        }
        double dt = dt_next;
        const bool last = t + dt >= t_end;
        if (last) dt = t_end - t;
        if (stepper.try_step(eom, x, dxdt, t, dt) != odeint::success) {
          ++res.rejected_steps;
          dt_next = dt;
          if (!(dt_next > 1e-12 * (1.0 + std::abs(t)))) {
            res.status = FlightStatus::integration_failure;
            break;
          }
          continue;
        }
        ++res.steps;
        if (last) t = t_end;
        else dt_next = dt;
        bool finite = true;
        for (double v : x) finite = finite && std::isfinite(v);
        if (!finite) {
          res.status = FlightStatus::integration_failure;
          break;
        }
        const CartesianState c = chart->to_cartesian(x, t, e);
        if (c.position.norm() < e.radius()) {
          res.status = FlightStatus::ground_impact;
          break;
        }
        if (chart != formulation_.get() && formulation_->regular(c, e, options_.min_horizontal_speed)) {
          chart = formulation_.get();
          chart->from_cartesian(c, t, e, x);
          eom = EquationsOfMotion(*chart, forces, e, *stage, &res.rhs_evaluations);
          eom(x, dxdt, t);
        }
      }
      if (res.status != FlightStatus::ok) break;
      // lvtraj's exact stage-end mass (simulate/fly.hpp): the data's, not the integrator's sum of steps
      x[chart->mass_index()] = m_start - (stage->engine() != nullptr ? stage->engine()->mass_flow() : 0.0) * stage->duration();
      pending_drop = stage->dry_mass();
    }
    res.final_time = t;
    if (chart != formulation_.get()) formulation_->from_cartesian(chart->to_cartesian(x, t, e), t, e, x);
    res.final_state = x;
    return res;
  }

 private:
  std::unique_ptr<Formulation> formulation_;
  std::unique_ptr<Formulation> startup_;
  std::shared_ptr<const Planet> planet_;
  std::shared_ptr<const Atmosphere> atmosphere_;
  LaunchSite site_;
  SimulationOptions options_;
};

// ---------------------------------------------------------------- VLS-1
inline constexpr double deg = std::numbers::pi / 180.0;

/// The paper's Table 5 (reading (b): 1st-stage exit area 1.8 m^2), with a coast before the 4th stage. With
/// burned > 0: the vehicle `burned` seconds into the 1st burn (propellant prop - burned mdot, same mass flow).
inline LaunchVehicle make_vls1(double payload = 270.5, double coast = 347.71, double exit_area = 1.8,
                               double burned = 0.0) {
  std::vector<std::unique_ptr<Stage>> stages;
  if (burned > 0.0) {
    stages.push_back(std::make_unique<SolidStage>(28900 - burned * (28900 / 62.826), 6200, 257.90, 62.826 - burned, 3.0,
                                                  exit_area));
  } else {
    stages.push_back(std::make_unique<SolidStage>(28900, 6200, 257.90, 62.826, 3.0, exit_area));
  }
  stages.push_back(std::make_unique<SolidStage>(7140, 1680, 279.10, 62.087, 1.3));
  stages.push_back(std::make_unique<SolidStage>(4370, 1330, 270.74, 58.267, 0.0));
  stages.push_back(std::make_unique<CoastArc>(coast));
  stages.push_back(std::make_unique<SolidStage>(820, 170, 281.85, 74.546, 0.0));
  return LaunchVehicle(payload, std::move(stages));
}

inline std::unique_ptr<Steering> make_vls1_pitch(double coast = 347.71, double beta1_deg = 72.57,
                                                 double beta2_deg = 31.47, double beta3_deg = -0.08) {
  const double t_b1 = 62.826, t_bf = 62.826 + 62.087 + 58.267 + coast + 74.546;
  return std::make_unique<PolynomialPitch>(6.0, t_b1, t_bf, beta1_deg * deg, beta2_deg * deg, beta3_deg * deg);
}

inline LaunchSite alcantara() {
  return {-(2 + 22 / 60.0 + 39.52 / 3600.0) * deg, -(44 + 23 / 60.0 + 57.71 / 3600.0) * deg, 0.0};
}

inline TrajectorySimulator make_vls1_simulator(const std::string& formulation, SimulationOptions o = {}) {
  return TrajectorySimulator(make_formulation(formulation), std::make_shared<Planet>(),
                             std::make_shared<US76Atmosphere>(), alcantara(), o);
}

}  // namespace oo
