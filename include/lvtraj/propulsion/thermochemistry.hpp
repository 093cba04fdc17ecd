#pragma once
/// \file Rocket thermochemistry from NASA CEA: tables generated with rocketcea (scripts/cea/generate_tables.py, one
/// header cea/cea_<pair>.hpp per propellant pair) and interpolated smoothly.
///
/// The interpolant is the tensor product, per axis, of uniform cubic Hermite splines with central-difference
/// slopes (Catmull-Rom; Fritsch & Carlson's "cubic Hermite" with the three-point derivative), in ln Pc, MR and
/// ln eps. It passes through the data, has continuous first derivatives (for the gradient optimiser) and is exact
/// for quadratics, so its error falls as h^3. At an axis end the missing neighbour is the quadratic extrapolation
/// p[-1] = 3 p[0] - 3 p[1] + p[2], which keeps the h^3 order up to the edge. Everything is templated on the scalar
/// (dual numbers give exact derivatives); the cell index is taken from value(u).
#include <array>
#include <cmath>
#include <sstream>
#include <string>

#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"

namespace lvtraj::propulsion {

/// The composition through the nozzle: in chemical equilibrium at every station (shifting) or frozen at the
/// chamber's (frozen). Shifting is the upper bound of the real performance, frozen the lower one.
enum class expansion { shifting = 0, frozen = 1 };

[[nodiscard]] constexpr const char* to_string(expansion e) noexcept {
  return e == expansion::shifting ? "shifting" : "frozen";
}

/// One axis of a CEA table: `count` points from `first` to `last`, uniform in ln x (`logarithmic`) or in x.
struct grid_axis {
  const char* name;  ///< the input it tabulates ("chamber_pressure", "mixture_ratio", "area_ratio")
  double first;      ///< smallest tabulated value (SI)
  double last;       ///< largest tabulated value
  int count;         ///< number of points (>= 4: the spline needs four)
  bool logarithmic;  ///< uniform in ln x

  /// The grid coordinate u in [0, count - 1] of x (inside the data).
  template <class Scalar>
  [[nodiscard]] Scalar coordinate(const Scalar& x) const {
    using std::log;
    if (logarithmic) return (log(x) - std::log(first)) * ((count - 1) / (std::log(last) - std::log(first)));
    return (x - first) * ((count - 1) / (last - first));
  }
  /// The k-th grid point (k = 0: first, k = count - 1: last, exactly).
  [[nodiscard]] double node(int k) const {
    if (k <= 0) return first;
    if (k >= count - 1) return last;
    const double s = double(k) / (count - 1);
    return logarithmic ? std::exp(std::log(first) + (std::log(last) - std::log(first)) * s) : first + (last - first) * s;
  }
  /// Throws invalid_input naming `who`, x and this axis's data range unless first <= x <= last.
  void check(const label& who, double x, const char* table, const char* unit) const {
    check::finite(who, x);
    if (x >= first && x <= last) return;
    std::ostringstream req;
    req.precision(6);
    req << "in [" << first << ", " << last << "]" << unit << ", the " << table << " CEA data";
    throw invalid_input(who.str(), x, req.str());
  }
};

/// A propellant pair's CEA data (generated: see cea/cea_<pair>.hpp). 2-D arrays are [Pc][MR], 3-D ones
/// [Pc][MR][eps]; per-expansion arrays are indexed by expansion, nullptr where CEA has no data (frozen with
/// condensed Al2O3).
struct cea_table {
  const char* name;                 ///< "LOX/LH2"
  grid_axis chamber_pressure;       ///< Pc [Pa]
  grid_axis mixture_ratio;          ///< MR = oxidiser / fuel mass flow
  grid_axis area_ratio;             ///< eps = A_e / A_t
  const double* chamber_temperature;  ///< [K] (2-D)
  const double* molecular_weight;     ///< chamber products [kg/kmol] (2-D)
  const double* gamma;                ///< chamber isentropic exponent (2-D)
  std::array<const double*, 2> cstar;              ///< characteristic velocity c* [m/s] (2-D)
  std::array<const double*, 2> isp_vacuum;         ///< vacuum specific impulse [s] (3-D)
  std::array<const double*, 2> ln_pressure_ratio;  ///< ln(Pc / Pe) at the exit (3-D)

  [[nodiscard]] bool has(expansion e) const noexcept {
    const auto k = static_cast<int>(e);
    return cstar[k] != nullptr && isp_vacuum[k] != nullptr && ln_pressure_ratio[k] != nullptr;
  }
};

/// The chamber's state: what the combustion gives before the nozzle.
template <class Scalar = double>
struct chamber_properties {
  Scalar temperature;       ///< T_c [K]
  Scalar molecular_weight;  ///< [kg/kmol]
  Scalar gamma;             ///< isentropic exponent
  Scalar cstar;             ///< c* = Pc A_t / mdot [m/s]
};

/// The ideal nozzle's performance at one area ratio.
template <class Scalar = double>
struct nozzle_properties {
  Scalar isp_vacuum;                 ///< [s]
  Scalar thrust_coefficient_vacuum;  ///< C_F,vac = g0 Isp_vac / c* (CEA's definition)
  Scalar pressure_ratio;             ///< Pc / Pe at the exit
};

namespace detail {
/// eps >= 1: an exit smaller than the throat is no nozzle.
inline void check_area_ratio(const label& who, double eps) {
  check::finite(who, eps);
  if (!(eps >= 1.0)) throw invalid_input(who.str(), eps, ">= 1 (the exit is at least the throat)");
}
/// An efficiency lies in (0, 1].
inline void check_efficiency(const label& who, double eta) {
  check::finite(who, eta);
  if (!(eta > 0.0 && eta <= 1.0)) throw invalid_input(who.str(), eta, "in (0, 1]");
}

/// Standard gravity [m/s^2] as CEA uses it to turn impulse into seconds.
inline constexpr double cea_g0 = 9.80665;

/// Four consecutive data indices from `first` and their spline weights at coordinate u.
template <class Scalar>
struct stencil {
  int first;
  std::array<Scalar, 4> weight;
};

template <class Scalar>
[[nodiscard]] stencil<Scalar> catmull_rom(const grid_axis& axis, const Scalar& x) {
  const Scalar u = axis.coordinate(x);
  const int n = axis.count;
  int i = static_cast<int>(std::floor(value(u)));
  i = i < 0 ? 0 : (i > n - 2 ? n - 2 : i);
  const Scalar t = u - double(i);
  const Scalar t2 = t * t, t3 = t2 * t;
  // Weights of p[i-1], p[i], p[i+1], p[i+2]: uniform Catmull-Rom (cubic Hermite, slopes (p[k+1] - p[k-1]) / 2).
  const Scalar wm = 0.5 * (-t3 + 2.0 * t2 - t);
  const Scalar w0 = 0.5 * (3.0 * t3 - 5.0 * t2 + 2.0);
  const Scalar w1 = 0.5 * (-3.0 * t3 + 4.0 * t2 + t);
  const Scalar w2 = 0.5 * (t3 - t2);
  // First cell: ghost p[-1] = 3 p[0] - 3 p[1] + p[2]; last cell: ghost p[n] = 3 p[n-1] - 3 p[n-2] + p[n-3].
  if (i == 0) return {0, {w0 + 3.0 * wm, w1 - 3.0 * wm, w2 + wm, Scalar(0.0)}};
  if (i == n - 2) return {n - 4, {Scalar(0.0), wm + w2, w0 - 3.0 * w2, w1 + 3.0 * w2}};
  return {i - 1, {wm, w0, w1, w2}};
}

template <class Scalar>
[[nodiscard]] Scalar interpolate(const double* data, const stencil<Scalar>& p, const stencil<Scalar>& m, int n_mr) {
  Scalar sum(0.0);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) sum += p.weight[a] * m.weight[b] * data[(p.first + a) * n_mr + m.first + b];
  return sum;
}

template <class Scalar>
[[nodiscard]] Scalar interpolate(const double* data, const stencil<Scalar>& p, const stencil<Scalar>& m,
                                 const stencil<Scalar>& e, int n_mr, int n_eps) {
  Scalar sum(0.0);
  for (int a = 0; a < 4; ++a)
    for (int b = 0; b < 4; ++b) {
      const double* row = data + ((p.first + a) * n_mr + m.first + b) * n_eps + e.first;
      const Scalar pm = p.weight[a] * m.weight[b];
      for (int c = 0; c < 4; ++c) sum += pm * e.weight[c] * row[c];
    }
  return sum;
}
}  // namespace detail

/// A propellant pair's thermochemistry in one expansion mode: the CEA data and its smooth interpolant.
class thermochemistry {
 public:
  /// \param table the pair's generated CEA data (propulsion::cea::lox_lh2, ..., or find_cea_table(name))
  /// \param mode shifting or frozen expansion; throws invalid_input if the table has no data for it
  explicit thermochemistry(const cea_table& table, expansion mode = expansion::shifting)
      : table_(&table), mode_(mode) {
    validate("thermochemistry");
  }

  [[nodiscard]] const cea_table& table() const noexcept { return *table_; }
  [[nodiscard]] expansion mode() const noexcept { return mode_; }

  /// Chamber state at chamber pressure pc [Pa] and mixture ratio mr (both inside the data, else invalid_input).
  template <class Scalar>
  [[nodiscard]] chamber_properties<Scalar> chamber(const Scalar& pc, const Scalar& mr) const {
    check_chamber(value(pc), value(mr));
    const auto& t = *table_;
    const auto p = detail::catmull_rom(t.chamber_pressure, pc);
    const auto m = detail::catmull_rom(t.mixture_ratio, mr);
    const int n = t.mixture_ratio.count;
    return {detail::interpolate(t.chamber_temperature, p, m, n), detail::interpolate(t.molecular_weight, p, m, n),
            detail::interpolate(t.gamma, p, m, n), detail::interpolate(t.cstar[index()], p, m, n)};
  }

  /// Ideal nozzle at pc [Pa], mr and area ratio eps (eps >= 1 and inside the data, else invalid_input).
  template <class Scalar>
  [[nodiscard]] nozzle_properties<Scalar> nozzle(const Scalar& pc, const Scalar& mr, const Scalar& eps) const {
    using std::exp;
    check_chamber(value(pc), value(mr));
    detail::check_area_ratio("area_ratio", value(eps));
    const auto& t = *table_;
    t.area_ratio.check("area_ratio", value(eps), t.name, "");
    const auto p = detail::catmull_rom(t.chamber_pressure, pc);
    const auto m = detail::catmull_rom(t.mixture_ratio, mr);
    const auto e = detail::catmull_rom(t.area_ratio, eps);
    const int nm = t.mixture_ratio.count, ne = t.area_ratio.count, k = index();
    const Scalar isp = detail::interpolate(t.isp_vacuum[k], p, m, e, nm, ne);
    const Scalar cstar = detail::interpolate(t.cstar[k], p, m, nm);
    return {isp, isp * detail::cea_g0 / cstar,  // C_F,vac = g0 Isp_vac / c*
            exp(detail::interpolate(t.ln_pressure_ratio[k], p, m, e, nm, ne))};
  }

  /// Throws invalid_input unless the table is usable (four points per axis, increasing) and has the mode's data.
  void validate(const label& who) const {
    const auto& t = *table_;
    for (const grid_axis* a : {&t.chamber_pressure, &t.mixture_ratio, &t.area_ratio}) {
      if (a->count < 4) throw invalid_input((who / a->name / "count").str(), a->count, ">= 4 (a cubic needs four points)");
      check::positive(who / a->name / "first", a->first);
      if (!(a->last > a->first)) throw invalid_input((who / a->name / "last").str(), a->last, "> first");
    }
    if (!t.has(mode_))
      throw invalid_input((who / "expansion").str(), to_string(mode_),
                          std::string("an expansion the ") + t.name + " CEA data has (shifting)");
  }

 private:
  [[nodiscard]] int index() const noexcept { return static_cast<int>(mode_); }
  void check_chamber(double pc, double mr) const {
    table_->chamber_pressure.check("chamber_pressure", pc, table_->name, " Pa");
    table_->mixture_ratio.check("mixture_ratio", mr, table_->name, "");
  }

  const cea_table* table_;
  expansion mode_;
};

}  // namespace lvtraj::propulsion
