#pragma once
/// \file Speed baseline (b): VLS-1 flown with a hand-written, flat right-hand side -- the lower bound for what
/// lvtraj's fully inlined `simulate::phase_rhs<dynamics::planet_fixed, ...>` can cost.
///
/// Same physics as lvtraj, written the way a careful C programmer would: plain functions on `const double*`, the
/// vehicle's numbers as plain data, every sine and cosine taken once (tan = sin / cos), the pitch polynomial's
/// coefficients computed once per flight, the speed of sound skipped (VLS-1's drag areas do not depend on Mach), the
/// upper atmosphere's log-ratios computed once, and the altitude of the planet-fixed state read off its radius.
///
///   - US Standard Atmosphere 1976, layered to 86 km, US76 Table I log-linearly interpolated above (the constants
///     and formulas of lvtraj/atmosphere/us76.hpp, non-template, C style);
///   - drag D = 0.5 rho V^2 C_D S on the air-relative velocity; thrust F = F_vac - p A_e (>= 0);
///   - thrust direction: pitch beta above the local horizontal in the plane of r and the INERTIAL velocity, no yaw
///     (lvtraj/dynamics/forces.hpp `thrust_direction`);
///   - the polynomial pitch program (lvtraj/control/polynomial_pitch.hpp, Eq. 24, continuous form);
///   - point-mass gravity, the spherical rotating WGS-84 Earth;
///   - the planet-fixed equations (state r, xi, phi, V, gamma, zeta, m) exactly as in lvtraj/dynamics/planet_fixed.hpp.
///
/// The flight driver `fly()` mirrors lvtraj/simulate/fly.hpp's stepping loop: odeint's controlled Dormand-Prince 5(4)
/// on Eigen::Matrix<double, 7, 1> with vector_space_algebra and the same error checker / step adjuster, the FSAL
/// in-place `try_step(sys, x, dxdt, t, dt)`, initial step 0.05 s, phase ends landed exactly (the last step of a
/// phase shortened to end on it, the previous step proposal kept), a jettison applied when the next phase starts,
/// the same failure checks (step limit, collapsed step, non-finite state, ground impact) -- and, like lvtraj, it
/// starts on the pad in the inertial Cartesian chart and switches exactly to the planet-fixed one once the
/// horizontal speed relative to the Earth reaches 5 m/s (the planet-fixed chart is singular at V = 0).
#include <cmath>
#include <cstddef>
#include <numbers>
#include <Eigen/Core>
#include <boost/numeric/odeint.hpp>
#include <boost/numeric/odeint/external/eigen/eigen.hpp>

namespace flat {

// ---- constants (WGS-84 sphere, standard gravity, US76) ----
inline constexpr double mu = 3.986004418e14;     // [m^3/s^2]
inline constexpr double earth_radius = 6378137.0;// [m]
inline constexpr double omega = 7.292115e-5;     // [rad/s]
inline constexpr double g0 = 9.80665;            // [m/s^2]
inline constexpr double pi = std::numbers::pi;
inline constexpr double deg = pi / 180.0;

namespace us76 {
inline constexpr double g0 = 9.80665, r_star = 8.31432, molar_mass = 0.0289644, r0 = 6356766.0;
inline constexpr double gas_constant = r_star / molar_mass;
inline constexpr double top = 86000.0;
// The seven geopotential layers: base height [m], molecular-scale temperature [K], lapse rate [K/m], pressure [Pa].
inline constexpr double Hb[7] = {0.0, 11000.0, 20000.0, 32000.0, 47000.0, 51000.0, 71000.0};
inline constexpr double Tb[7] = {288.15, 216.65, 216.65, 228.65, 270.65, 270.65, 214.65};
inline constexpr double Lb[7] = {-0.0065, 0.0, 0.001, 0.0028, 0.0, -0.0028, -0.002};
inline constexpr double Pb[7] = {101325.0, 22632.06, 5474.889, 868.0187, 110.9063, 66.93887, 3.956420};
// US76 Eq. 33a exponent g0' M0 / (R* L_b) per gradient layer, Eq. 33b factor g0' M0 / (R* T_b) per isothermal one.
inline constexpr double exponent[7] = {
    g0 * molar_mass / (r_star * Lb[0]), 0.0, g0 * molar_mass / (r_star * Lb[2]), g0 * molar_mass / (r_star * Lb[3]),
    0.0, g0 * molar_mass / (r_star * Lb[5]), g0 * molar_mass / (r_star * Lb[6])};
inline constexpr double iso_factor[7] = {0.0, g0 * molar_mass / (r_star * Tb[1]), 0.0, 0.0,
                                         g0 * molar_mass / (r_star * Tb[4]), 0.0, 0.0};
// US76 Table I above 86 km: geometric altitude [m], pressure [Pa], density [kg/m^3].
inline constexpr int n_nodes = 23;
inline constexpr double node_h[n_nodes] = {86e3,  90e3,  95e3,  100e3, 110e3, 120e3, 130e3, 140e3,
                                           150e3, 160e3, 180e3, 200e3, 250e3, 300e3, 350e3, 400e3,
                                           450e3, 500e3, 600e3, 700e3, 800e3, 900e3, 1000e3};
inline constexpr double node_p[n_nodes] = {3.7338e-1, 1.8359e-1, 7.5966e-2, 3.2011e-2, 7.1042e-3, 2.5382e-3,
                                           1.2505e-3, 7.2028e-4, 4.5422e-4, 3.0395e-4, 1.5271e-4, 8.4736e-5,
                                           2.4767e-5, 8.7704e-6, 3.4498e-6, 1.4518e-6, 6.4468e-7, 3.0236e-7,
                                           8.2130e-8, 3.1908e-8, 1.7036e-8, 1.0873e-8, 7.5138e-9};
inline constexpr double node_rho[n_nodes] = {6.958e-6,  3.416e-6,  1.393e-6,  5.604e-7,  9.708e-8,  2.222e-8,
                                             8.152e-9,  3.831e-9,  2.076e-9,  1.233e-9,  5.194e-10, 2.541e-10,
                                             6.073e-11, 1.916e-11, 7.014e-12, 2.803e-12, 1.184e-12, 5.215e-13,
                                             1.137e-13, 3.070e-14, 1.136e-14, 5.759e-15, 3.561e-15};

/// Layered model (0 to 86 km geometric): pressure and density at geometric altitude h [m].
inline void layered(double h, double* p, double* rho) {
  const double H = r0 * h / (r0 + h);  // US76 Eq. 18
  int b = 0;
  while (b < 6 && H >= Hb[b + 1]) ++b;
  const double dH = H - Hb[b];
  const double T = Tb[b] + Lb[b] * dH;
  const double pp = Lb[b] != 0.0 ? Pb[b] * std::pow(Tb[b] / T, exponent[b]) : Pb[b] * std::exp(-iso_factor[b] * dH);
  *p = pp;
  *rho = pp / (gas_constant * T);
}

/// The upper table with node 0 replaced by the layered model at 86 km (continuity) and its log-ratios, computed once.
struct upper_table {
  double p[n_nodes], rho[n_nodes], log_p[n_nodes - 1], log_rho[n_nodes - 1];
};
inline upper_table make_upper_table() {
  upper_table u{};
  for (int k = 0; k < n_nodes; ++k) {
    u.p[k] = node_p[k];
    u.rho[k] = node_rho[k];
  }
  layered(top, &u.p[0], &u.rho[0]);
  for (int k = 0; k + 1 < n_nodes; ++k) {
    u.log_p[k] = std::log(u.p[k + 1] / u.p[k]);
    u.log_rho[k] = std::log(u.rho[k + 1] / u.rho[k]);
  }
  return u;
}
inline const upper_table upper = make_upper_table();

/// Pressure [Pa] and density [kg/m^3] at geometric altitude h [m].
inline void air(double h, double* p, double* rho) {
  if (h < top) {
    layered(h, p, rho);
    return;
  }
  int k = 0;
  while (k + 2 < n_nodes && h >= node_h[k + 1]) ++k;
  const double s = (h - node_h[k]) / (node_h[k + 1] - node_h[k]);  // > 1 above 1000 km: last scale height goes on
  *rho = upper.rho[k] * std::exp(s * upper.log_rho[k]);
  *p = upper.p[k] * std::exp(s * upper.log_p[k]);
}
}  // namespace us76

/// Everything one flight phase's right-hand side needs, as plain numbers.
struct flat_phase {
  // propulsion of the phase (all zero in a coast) and the configuration's drag area
  double vacuum_thrust;  // [N]
  double exit_area;      // [m^2]
  double mass_flow;      // [kg/s]
  double cds;            // [m^2]
  // pitch program (Eq. 24, continuous form), coefficients precomputed
  double t_v, t_b1, t_bf;
  double b1, b2, b3, b4, b5;
  // what the driver needs
  double duration;  // [s]
  double drop;      // [kg] jettisoned at the phase's end
};

/// Pitch above the local horizontal [rad].
inline double pitch(double t, const flat_phase& p) {
  if (t <= p.t_v) return pi / 2;
  if (t <= p.t_b1) {
    const double tau = t - p.t_v;
    return pi / 2 - p.b1 * tau + p.b2 * tau * tau;
  }
  const double tau = t < p.t_bf ? t - p.t_b1 : p.t_bf - p.t_b1;
  return p.b3 - p.b4 * tau + p.b5 * tau * tau;
}

/// dx/dt of the planet-fixed state x = [r, xi, phi, V, gamma, zeta, m] at t.
inline void flat_rhs(const double* x, double* dx, double t, const flat_phase& p) {
  const double r = x[0], phi = x[2], V = x[3], gam = x[4], zeta = x[5], m = x[6];
  const double sg = std::sin(gam), cg = std::cos(gam);
  const double sz = std::sin(zeta), cz = std::cos(zeta);
  const double sp = std::sin(phi), cp = std::cos(phi);
  // inertial velocity in (up, east, north): relative velocity + omega_E r cos(phi) towards east
  const double ve = V * cg * cz + omega * r * cp, vn = V * cg * sz;
  const double vh = std::sqrt(ve * ve + vn * vn);
  // thrust direction: pitch beta above the horizontal, along the horizontal inertial velocity
  const double beta = pitch(t, p);
  const double sb = std::sin(beta), cb = std::cos(beta);
  double pa, rho;
  us76::air(r - earth_radius, &pa, &rho);
  double F = p.vacuum_thrust - pa * p.exit_area;
  if (!(F > 0.0)) F = 0.0;
  const double D = 0.5 * rho * V * V * p.cds;
  // specific force in (up, east, north): (F d - D v_rel / V) / m
  const double Fh = F * cb / vh;
  double f0 = F * sb, f1 = Fh * ve, f2 = Fh * vn;
  if (V > 0.0) {
    f0 -= D * sg;
    f1 -= D * cg * cz;
    f2 -= D * cg * sz;
  }
  f0 /= m;
  f1 /= m;
  f2 /= m;
  // notes' equations 15-21 in heading form (lvtraj/dynamics/planet_fixed.hpp)
  const double g = mu / (r * r);
  const double a_v = f0 * sg + f1 * cg * cz + f2 * cg * sz;
  const double a_g = f0 * cg - f1 * sg * cz - f2 * sg * sz;
  const double a_l = -f1 * sz + f2 * cz;
  const double W = omega, tp = sp / cp, Vcg = V * cg;
  dx[0] = V * sg;
  dx[1] = Vcg * cz / (r * cp);
  dx[2] = Vcg * sz / r;
  dx[3] = a_v - g * sg + W * W * r * cp * (sg * cp - cg * sp * sz);
  dx[4] = a_g / V + (V / r - g / V) * cg + 2 * W * cp * cz + W * W * (r / V) * cp * (cg * cp + sg * sp * sz);
  dx[5] = a_l / Vcg - (V / r) * cg * cz * tp + 2 * W * (sg / cg * cp * sz - sp) - W * W * r * sp * cp * cz / Vcg;
  dx[6] = -p.mass_flow;
}

/// dx/dt of the inertial Cartesian state x = [X, Y, Z, VX, VY, VZ, m] at t (the start-up chart).
inline void flat_rhs_cartesian(const double* x, double* dx, double t, const flat_phase& p) {
  const double X = x[0], Y = x[1], Z = x[2], VX = x[3], VY = x[4], VZ = x[5], m = x[6];
  const double r = std::sqrt(X * X + Y * Y + Z * Z);
  const double ux = X / r, uy = Y / r, uz = Z / r;
  const double u = VX * ux + VY * uy + VZ * uz;
  const double hx = VX - u * ux, hy = VY - u * uy, hz = VZ - u * uz;
  const double vh = std::sqrt(hx * hx + hy * hy + hz * hz);
  const double wx = VX + omega * Y, wy = VY - omega * X, wz = VZ;  // v - omega_E z x r
  const double vr = std::sqrt(wx * wx + wy * wy + wz * wz);
  const double beta = pitch(t, p);
  const double sb = std::sin(beta), cb = std::cos(beta);
  double pa, rho;
  us76::air(r - earth_radius, &pa, &rho);
  double F = p.vacuum_thrust - pa * p.exit_area;
  if (!(F > 0.0)) F = 0.0;
  const double Fu = F * sb, Fh = F * cb / vh;
  double fx = Fu * ux + Fh * hx, fy = Fu * uy + Fh * hy, fz = Fu * uz + Fh * hz;
  if (vr > 0.0) {
    const double Dv = 0.5 * rho * vr * p.cds;  // D / |v_rel|
    fx -= Dv * wx;
    fy -= Dv * wy;
    fz -= Dv * wz;
  }
  const double gr = mu / (r * r * r);
  dx[0] = VX;
  dx[1] = VY;
  dx[2] = VZ;
  dx[3] = -gr * X + fx / m;
  dx[4] = -gr * Y + fy / m;
  dx[5] = -gr * Z + fz / m;
  dx[6] = -p.mass_flow;
}

/// Inertial Cartesian -> planet-fixed at t (lvtraj planet_fixed::from_cartesian).
inline void cartesian_to_planet_fixed(const double* c, double t, double* s) {
  const double X = c[0], Y = c[1], Z = c[2];
  const double r = std::sqrt(X * X + Y * Y + Z * Z);
  const double lam = std::atan2(Y, X), phi = std::asin(Z / r);
  const double cl = std::cos(lam), sl = std::sin(lam), cp = std::cos(phi), sp = std::sin(phi);
  const double wx = c[3] + omega * Y, wy = c[4] - omega * X, wz = c[5];
  const double up = wx * cp * cl + wy * cp * sl + wz * sp;
  const double east = -wx * sl + wy * cl;
  const double north = -wx * sp * cl - wy * sp * sl + wz * cp;
  const double V = std::sqrt(wx * wx + wy * wy + wz * wz);
  s[0] = r;
  s[1] = std::remainder(lam - omega * t, 2 * pi);
  s[2] = phi;
  s[3] = V;
  s[4] = V > 0.0 ? std::asin(up / V) : pi / 2;
  s[5] = std::atan2(north, east);
  s[6] = c[6];
}

/// Horizontal speed relative to the Earth of a Cartesian state [m/s].
inline double horizontal_relative_speed(const double* c) {
  const double X = c[0], Y = c[1], Z = c[2];
  const double r = std::sqrt(X * X + Y * Y + Z * Z);
  const double ux = X / r, uy = Y / r, uz = Z / r;
  const double wx = c[3] + omega * Y, wy = c[4] - omega * X, wz = c[5];
  const double w_up = wx * ux + wy * uy + wz * uz;
  const double hx = wx - w_up * ux, hy = wy - w_up * uy, hz = wz - w_up * uz;
  return std::sqrt(hx * hx + hy * hy + hz * hz);
}

// ---- VLS-1 (the paper's Table 5, reading (b): 1st-stage F = F_vac - p A_e) as plain data ----

inline constexpr int n_phases = 5;

struct vls1_vehicle {
  flat_phase phase[n_phases];
  double liftoff_mass;
  double t0;        // [s] where the flight starts (0: lift-off)
  double start[7];  // inertial Cartesian state at t0 (on the pad at lift-off), mass = liftoff_mass
};

/// Table 5 rows: propellant [kg], dry [kg], vacuum Isp [s], burn time [s], C_D S [m^2]; 1st-stage exit area 1.8 m^2;
/// Alcantara (2 deg 22' 39.52" S, 44 deg 23' 57.71" W); vertical rise 6 s; Table 3 pitch parameters by default.
inline vls1_vehicle make_vls1(double payload = 270.5, double coast = 347.71, double beta1_deg = 72.57,
                              double beta2_deg = 31.47, double beta3_deg = -0.08, double exit_area = 1.8) {
  double prop[4] = {28900, 7140, 4370, 820}, tb[4] = {62.826, 62.087, 58.267, 74.546};
  const double dry[4] = {6200, 1680, 1330, 170}, isp[4] = {257.90, 279.10, 270.74, 281.85};
  const double cds[4] = {3.0, 1.3, 0.0, 0.0};
  vls1_vehicle v{};
  // pitch program: t_b1 = 1st-stage burn time, t_bf = end of the 4th burn (table values)
  const double t_v = 6.0, t_b1 = tb[0], t_bf = tb[0] + tb[1] + tb[2] + coast + tb[3];
  const double beta1 = beta1_deg * deg, beta2 = beta2_deg * deg, beta3 = beta3_deg * deg;
  const double T1 = t_b1 - t_v, T2 = t_bf - t_b1;
  const double b1 = beta1 / T1, b2 = -(pi / 2 - beta2 - b1 * T1) / (T1 * T1);
  const double b3 = beta2, b4 = beta3 / T2, b5 = -(b3 - b4 * T2) / (T2 * T2);
  int k = 0;
  for (int s = 0; s < 4; ++s) {
    if (s == 3) {  // the coast before the 4th stage
      v.phase[k++] = {0, 0, 0, 0, t_v, t_b1, t_bf, b1, b2, b3, b4, b5, coast, 0.0};
    }
    const double mdot = prop[s] / tb[s];
    v.phase[k++] = {mdot * g0 * isp[s], s == 0 ? exit_area : 0.0, mdot, cds[s], t_v, t_b1, t_bf, b1, b2, b3, b4, b5,
                    prop[s] / mdot, dry[s]};
  }
  double m = 0.0;
  for (int s = 0; s < 4; ++s) m += dry[s] + prop[s];
  v.liftoff_mass = payload + m;
  const double lat = -(2 + 22 / 60.0 + 39.52 / 3600.0) * deg, lon = -(44 + 23 / 60.0 + 57.71 / 3600.0) * deg;
  const double r = earth_radius;
  v.t0 = 0.0;
  v.start[0] = r * std::cos(lat) * std::cos(lon);
  v.start[1] = r * std::cos(lat) * std::sin(lon);
  v.start[2] = r * std::sin(lat);
  v.start[3] = -omega * v.start[1];
  v.start[4] = omega * v.start[0];
  v.start[5] = 0.0;
  v.start[6] = v.liftoff_mass;
  return v;
}

/// The same flight resumed at t0 (inside the 1st burn) from the inertial Cartesian state `cartesian` [X..VZ]: the 1st
/// stage keeps its mass flow and carries the propellant not yet burnt, prop - t0 * mdot, for tb - t0 seconds (the
/// benchmarks' common regular start, so that all contestants fly the same interval without the lift-off chart).
inline vls1_vehicle resume_vls1(double t0, const double* cartesian, double payload = 270.5, double coast = 347.71,
                                double beta1_deg = 72.57, double beta2_deg = 31.47, double beta3_deg = -0.08,
                                double exit_area = 1.8) {
  vls1_vehicle v = make_vls1(payload, coast, beta1_deg, beta2_deg, beta3_deg, exit_area);
  const double prop1 = 28900 - t0 * (28900 / 62.826), tb1 = 62.826 - t0;
  const double mdot = prop1 / tb1;
  flat_phase& p = v.phase[0];
  p.mass_flow = mdot;
  p.vacuum_thrust = mdot * g0 * 257.90;
  p.duration = prop1 / mdot;
  double m = 6200 + prop1;
  m += 1680 + 7140;
  m += 1330 + 4370;
  m += 170 + 820;
  v.liftoff_mass = payload + m;
  v.t0 = t0;
  for (int i = 0; i < 6; ++i) v.start[i] = cartesian[i];
  v.start[6] = v.liftoff_mass;
  return v;
}

// ---- the flight driver ----

enum class status { ok, ground_impact, step_limit, integration_failure };

struct flight_result {
  status st = status::ok;
  double t = 0.0;
  double x[7] = {};  // planet-fixed state at the end (the last stage still attached)
  std::size_t steps = 0, rejected_steps = 0, rhs_evaluations = 0;
};

struct flight_options {
  double rtol = 1e-9, atol = 1e-9;
  double initial_step = 0.05;
  double min_horizontal_speed = 5.0;
  std::size_t max_steps = 1'000'000;
};

namespace detail {
using state = Eigen::Matrix<double, 7, 1>;
using error_stepper = boost::numeric::odeint::runge_kutta_dopri5<state, double, state, double,
                                                                  boost::numeric::odeint::vector_space_algebra>;
using stepper = boost::numeric::odeint::controlled_runge_kutta<error_stepper>;

inline stepper make_stepper(double atol, double rtol) {
  namespace odeint = boost::numeric::odeint;
  using checker = odeint::default_error_checker<double, odeint::vector_space_algebra, odeint::default_operations>;
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wuninitialized"
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
  return stepper(checker(atol, rtol), odeint::default_step_adjuster<double, double>(), error_stepper());
#pragma GCC diagnostic pop
}

struct planet_fixed_system {
  const flat_phase* p;
  std::size_t* n;
  void operator()(const state& x, state& dx, double t) const {
    ++*n;
    flat_rhs(x.data(), dx.data(), t, *p);
  }
};
struct cartesian_system {
  const flat_phase* p;
  std::size_t* n;
  void operator()(const state& x, state& dx, double t) const {
    ++*n;
    flat_rhs_cartesian(x.data(), dx.data(), t, *p);
  }
};
}  // namespace detail

/// Flies VLS-1 from v.start at v.t0 (the pad at lift-off) to the end of the 4th burn.
inline flight_result fly(const vls1_vehicle& v, const flight_options& o = {}) {
  namespace odeint = boost::numeric::odeint;
  flight_result res;
  detail::stepper stepper = detail::make_stepper(o.atol, o.rtol);
  detail::state x, dxdt;
  for (int i = 0; i < 7; ++i) x[i] = v.start[i];
  bool startup = horizontal_relative_speed(x.data()) < o.min_horizontal_speed;
  if (!startup) {
    detail::state c = x;
    cartesian_to_planet_fixed(c.data(), v.t0, x.data());
  }
  double t = v.t0, dt_next = o.initial_step, pending_drop = 0.0;
  for (int k = 0; k < n_phases && res.st == status::ok; ++k) {
    const flat_phase& ph = v.phase[k];
    x[6] -= pending_drop;
    const double t_end = t + ph.duration;
    const detail::planet_fixed_system main{&ph, &res.rhs_evaluations};
    const detail::cartesian_system start{&ph, &res.rhs_evaluations};
    if (startup) start(x, dxdt, t);
    else main(x, dxdt, t);
    while (t < t_end) {
      if (res.steps + res.rejected_steps >= o.max_steps) {
        res.st = status::step_limit;
        break;
      }
      double dt = dt_next;
      const bool last = t + dt >= t_end;
      if (last) dt = t_end - t;
      const auto outcome = startup ? stepper.try_step(start, x, dxdt, t, dt) : stepper.try_step(main, x, dxdt, t, dt);
      if (outcome != odeint::success) {
        ++res.rejected_steps;
        dt_next = dt;
        if (!(dt_next > 1e-12 * (1.0 + std::abs(t)))) {
          res.st = status::integration_failure;
          break;
        }
        continue;
      }
      ++res.steps;
      if (last) t = t_end;
      else dt_next = dt;
      if (!x.allFinite()) {
        res.st = status::integration_failure;
        break;
      }
      if (startup) {
        if (std::sqrt(x[0] * x[0] + x[1] * x[1] + x[2] * x[2]) < earth_radius) {
          res.st = status::ground_impact;
          break;
        }
        if (horizontal_relative_speed(x.data()) >= o.min_horizontal_speed) {
          const detail::state c = x;
          cartesian_to_planet_fixed(c.data(), t, x.data());
          startup = false;
          main(x, dxdt, t);
        }
      } else if (x[0] < earth_radius) {
        res.st = status::ground_impact;
        break;
      }
    }
    pending_drop = ph.drop;
  }
  res.t = t;
  if (startup) {
    const detail::state c = x;
    cartesian_to_planet_fixed(c.data(), t, x.data());
  }
  for (int i = 0; i < 7; ++i) res.x[i] = x[i];
  return res;
}

}  // namespace flat
