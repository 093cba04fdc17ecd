#pragma once
/// \file U.S. Standard Atmosphere 1976 (NOAA/NASA/USAF, NOAA-S/T 76-1562), with a continuous extension to 1000 km.
///
/// - 0 to 86 km geometric (0 to 84.852 km geopotential): the seven geopotential layers with linear molecular-scale
///   temperature, hydrostatic pressure (US76 Eqs. 33a/33b) and the ideal-gas density (Eq. 42). The kinetic and
///   molecular-scale temperatures differ above 80 km by at most 0.04 % (US76 Table 8); this model uses the
///   molecular-scale temperature throughout, as most trajectory codes do.
/// - 86 to 1000 km: the US76 tabulated density, pressure and kinetic temperature (US76 Table I, geometric
///   altitude), interpolated log-linearly in density and pressure (piecewise exponential, i.e. a constant scale
///   height in each interval) and linearly in temperature. The first node is the lower model's value at 86 km, so
///   the two parts join continuously. Above 1000 km the last interval's scale height is continued, so density and
///   pressure keep decaying smoothly towards zero. Above 86 km the speed of sound sqrt(gamma R T) is a formal value
///   only (the continuum assumption fails there); it is used for Mach numbers where the dynamic pressure is < 1 Pa.
#include <array>
#include <cmath>
#include <cstddef>
#include <span>

#include "lvtraj/atmosphere/concepts.hpp"
#include "lvtraj/core/scalar.hpp"

namespace lvtraj::atmosphere {

class us76 {
 public:
  static constexpr bool has_kinks = true;  ///< the layer bases: kinks()
  static constexpr double g0 = 9.80665;          ///< [m/s^2] US76 Eq. 2 constant g0'
  static constexpr double r_star = 8.31432;      ///< [J/(mol K)] US76 universal gas constant
  static constexpr double molar_mass = 0.0289644;///< [kg/mol] US76 sea-level mean molecular weight M0
  static constexpr double r0 = 6356766.0;        ///< [m] US76 effective Earth radius for geopotential altitude
  static constexpr double gamma = 1.40;          ///< ratio of specific heats
  static constexpr double gas_constant = r_star / molar_mass;  ///< [J/(kg K)] specific gas constant of air
  static constexpr double top_of_layers = 86000.0;             ///< [m] geometric top of the layered model

  /// Geopotential altitude from geometric altitude, US76 Eq. 18: H = r0 h / (r0 + h).
  template <class Scalar>
  [[nodiscard]] static Scalar geopotential(const Scalar& h) {
    return r0 * h / (r0 + h);
  }

  /// [m] geometric altitudes, ascending, where density and temperature have a kink (their derivative jumps): the
  /// bases of the layers 2-7 (lapse-rate changes) and the join to the upper table at 86 km. A step of the flight
  /// that straddles one has a larger error (simulate/fly.hpp lands steps on them). The upper table's nodes are
  /// kinks too, but above 86 km the density is below 7e-6 kg/m^3: a flight's drag is too small there for them to
  /// matter to the step size (docs/performance.md, "Step control").
  [[nodiscard]] std::span<const double> kinks() const noexcept { return kink_altitudes; }

  /// Atmospheric state at geometric altitude h [m].
  template <class Scalar>
  [[nodiscard]] state<Scalar> at(const Scalar& h) const {
    if (value(h) < top_of_layers) return layered(geopotential(h));
    return upper(h);
  }

  /// The layered model evaluated at geopotential altitude H [m] (0 to 84.852 km; extrapolates its end layers).
  template <class Scalar>
  [[nodiscard]] static state<Scalar> layered(const Scalar& H) {
    using std::exp;
    using std::pow;
    using std::sqrt;
    std::size_t b = 0;
    while (b + 1 < layers.size() && value(H) >= layers[b + 1].base_height) ++b;
    const layer& L = layers[b];
    const Scalar dH = H - L.base_height;
    const Scalar T = L.base_temperature + L.lapse_rate * dH;  // US76 Eq. 23: T_M = T_Mb + L_Mb (H - H_b)
    Scalar p;
    if (L.lapse_rate != 0.0) {
      // US76 Eq. 33a: P = P_b [T_Mb / (T_Mb + L_Mb (H - H_b))]^(g0' M0 / (R* L_Mb))
      p = L.base_pressure * pow(L.base_temperature / T, g0 * molar_mass / (r_star * L.lapse_rate));
    } else {
      // US76 Eq. 33b: P = P_b exp(-g0' M0 (H - H_b) / (R* T_Mb))
      p = L.base_pressure * exp(-g0 * molar_mass * dH / (r_star * L.base_temperature));
    }
    return {T, p, p / (gas_constant * T), sqrt(gamma * gas_constant * T)};  // US76 Eqs. 42 and 50
  }

 private:
  struct layer {
    double base_height;       // [m] geopotential
    double base_temperature;  // [K] molecular-scale
    double lapse_rate;        // [K/m]
    double base_pressure;     // [Pa] US76 Table 4
  };
  static constexpr std::array<layer, 7> layers{{{0.0, 288.15, -0.0065, 101325.0},
                                                {11000.0, 216.65, 0.0, 22632.06},
                                                {20000.0, 216.65, 0.001, 5474.889},
                                                {32000.0, 228.65, 0.0028, 868.0187},
                                                {47000.0, 270.65, 0.0, 110.9063},
                                                {51000.0, 270.65, -0.0028, 66.93887},
                                                {71000.0, 214.65, -0.002, 3.956420}}};

  static constexpr std::array<double, 7> kink_altitudes = [] {
    std::array<double, 7> h{};
    for (std::size_t b = 1; b < layers.size(); ++b)
      h[b - 1] = r0 * layers[b].base_height / (r0 - layers[b].base_height);  // geometric: Eq. 18 inverted
    h.back() = top_of_layers;
    return h;
  }();

  struct node {
    double h, temperature, pressure, density;  // geometric [m], [K], [Pa], [kg/m^3]
  };
  // US76 Table I (geometric altitude) above 86 km. Node 0 is replaced by the layered model's value at 86 km.
  static constexpr std::array<node, 23> nodes{{{86e3, 186.87, 3.7338e-1, 6.958e-6},  {90e3, 186.87, 1.8359e-1, 3.416e-6},
                                               {95e3, 188.42, 7.5966e-2, 1.393e-6},  {100e3, 195.08, 3.2011e-2, 5.604e-7},
                                               {110e3, 240.00, 7.1042e-3, 9.708e-8}, {120e3, 360.00, 2.5382e-3, 2.222e-8},
                                               {130e3, 469.27, 1.2505e-3, 8.152e-9}, {140e3, 559.63, 7.2028e-4, 3.831e-9},
                                               {150e3, 634.39, 4.5422e-4, 2.076e-9}, {160e3, 696.29, 3.0395e-4, 1.233e-9},
                                               {180e3, 790.07, 1.5271e-4, 5.194e-10},{200e3, 854.56, 8.4736e-5, 2.541e-10},
                                               {250e3, 941.33, 2.4767e-5, 6.073e-11},{300e3, 976.01, 8.7704e-6, 1.916e-11},
                                               {350e3, 990.06, 3.4498e-6, 7.014e-12},{400e3, 995.83, 1.4518e-6, 2.803e-12},
                                               {450e3, 998.22, 6.4468e-7, 1.184e-12},{500e3, 999.24, 3.0236e-7, 5.215e-13},
                                               {600e3, 999.85, 8.2130e-8, 1.137e-13},{700e3, 999.97, 3.1908e-8, 3.070e-14},
                                               {800e3, 999.99, 1.7036e-8, 1.136e-14},{900e3, 1000.0, 1.0873e-8, 5.759e-15},
                                               {1000e3, 1000.0, 7.5138e-9, 3.561e-15}}};

  /// The upper table's first node (the layered model at 86 km) and each interval's log ratios, computed once.
  struct upper_intervals {
    node first;
    std::array<double, nodes.size() - 1> log_density_ratio, log_pressure_ratio;
  };
  [[nodiscard]] static const upper_intervals& upper_table() {
    static const upper_intervals t = [] {
      upper_intervals u{};
      const auto s = layered(geopotential(top_of_layers));
      u.first = node{top_of_layers, s.temperature, s.pressure, s.density};
      for (std::size_t k = 0; k + 1 < nodes.size(); ++k) {
        const node& a = k == 0 ? u.first : nodes[k];
        u.log_density_ratio[k] = std::log(nodes[k + 1].density / a.density);
        u.log_pressure_ratio[k] = std::log(nodes[k + 1].pressure / a.pressure);
      }
      return u;
    }();
    return t;
  }

  template <class Scalar>
  [[nodiscard]] static state<Scalar> upper(const Scalar& h) {
    using std::exp;
    using std::sqrt;
    const auto& table = upper_table();
    std::size_t k = 0;
    while (k + 2 < nodes.size() && value(h) >= nodes[k + 1].h) ++k;
    const node& a = (k == 0) ? table.first : nodes[k];
    const node& b = nodes[k + 1];
    const double span = b.h - a.h;
    const Scalar s = (h - a.h) / span;  // > 1 above 1000 km: the last scale height continues
    // Piecewise exponential: ln(rho) and ln(p) linear in h between tabulated nodes.
    const Scalar rho = a.density * exp(s * table.log_density_ratio[k]);
    const Scalar p = a.pressure * exp(s * table.log_pressure_ratio[k]);
    Scalar T = a.temperature + s * (b.temperature - a.temperature);
    if (value(s) > 1.0) T = Scalar(b.temperature);  // isothermal exosphere above the last node
    return {T, p, rho, sqrt(gamma * gas_constant * T)};
  }
};

static_assert(model<us76>);

}  // namespace lvtraj::atmosphere
