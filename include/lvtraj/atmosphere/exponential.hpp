#pragma once
/// \file Isothermal exponential atmosphere: rho = rho0 exp(-h / H), p = p0 exp(-h / H), constant temperature.
#include <cmath>

#include "lvtraj/atmosphere/concepts.hpp"
#include "lvtraj/core/error.hpp"

namespace lvtraj::atmosphere {

class exponential {
 public:
  static constexpr bool has_kinks = false;  ///< smooth
  /// \param rho0 sea-level density [kg/m^3]; \param scale_height H [m]; \param temperature isothermal T [K].
  explicit exponential(double rho0 = 1.225, double scale_height = 7200.0, double temperature = 288.15)
      : rho0_(rho0), scale_height_(scale_height), temperature_(temperature) {
    check::positive("exponential.rho0", rho0);
    check::positive("exponential.scale_height", scale_height);
    check::positive("exponential.temperature", temperature);
  }

  template <class Scalar>
  [[nodiscard]] state<Scalar> at(const Scalar& h) const {
    using std::exp;
    const Scalar decay = exp(-h / scale_height_);                // rho = rho0 exp(-h/H)
    const double p0 = rho0_ * gas_constant * temperature_;       // ideal gas at sea level
    return {Scalar(temperature_), p0 * decay, rho0_ * decay, Scalar(std::sqrt(gamma * gas_constant * temperature_))};
  }

  [[nodiscard]] double rho0() const noexcept { return rho0_; }
  [[nodiscard]] double scale_height() const noexcept { return scale_height_; }

 private:
  static constexpr double gas_constant = 287.0531;  ///< [J/(kg K)] dry air, as US76 R*/M0
  static constexpr double gamma = 1.40;
  double rho0_, scale_height_, temperature_;
};

static_assert(model<exponential>);

}  // namespace lvtraj::atmosphere
