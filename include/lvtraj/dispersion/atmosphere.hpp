#pragma once
/// \file A dispersed atmosphere: any atmosphere model with its density scaled by a factor and by an
/// altitude-correlated relative profile,
///
///     rho(h) = rho_model(h) (1 + scale) (1 + delta(h)),
///
/// delta(h) linear between nodes at fixed altitudes (held beyond the ends). Temperature, pressure and the speed of
/// sound stay the model's (the thrust's ambient pressure is not dispersed). The node values of a profile come from
/// density_profile: a first-order Gauss-Markov sequence in altitude, so that two nodes dh apart correlate as
/// exp(-dh / L) (the exponential covariance of GRAM-type density perturbation models, Justus & Leslie, NASA
/// TM-2008-215581, Sec. 2.4).
#include <array>
#include <cmath>
#include <cstddef>
#include <string>

#include "lvtraj/atmosphere/concepts.hpp"
#include "lvtraj/core/error.hpp"
#include "lvtraj/core/scalar.hpp"
#include "lvtraj/dispersion/random.hpp"

namespace lvtraj::dispersion {

/// The altitude-correlated density profile's statistics: node altitudes, the 3-sigma relative deviation at
/// each node and the correlation length; the first `nodes` of the Nodes entries are used (2 to Nodes).
template <std::size_t Nodes>
struct density_profile {
  static_assert(Nodes >= 2, "a density profile needs at least two nodes");
  std::array<double, Nodes> altitude{};     ///< [m] strictly increasing
  std::array<double, Nodes> three_sigma{};  ///< relative 3-sigma deviation at each node (0: none)
  double correlation_length = 10e3;         ///< [m] L
  std::size_t nodes = Nodes;                ///< in use

  void validate() const {
    check::positive("density_profile.correlation_length", correlation_length);
    if (nodes < 2 || nodes > Nodes)
      throw invalid_input("density_profile.nodes", static_cast<double>(nodes), "2 to " + std::to_string(Nodes) + " nodes");
    for (std::size_t j = 0; j < nodes; ++j) {
      check::non_negative(label("density_profile.three_sigma", static_cast<int>(j)), three_sigma[j]);
      check::finite(label("density_profile.altitude", static_cast<int>(j)), altitude[j]);
      if (j > 0 && !(altitude[j] > altitude[j - 1]))
        throw invalid_input(label("density_profile.altitude", static_cast<int>(j)).str(), altitude[j], "strictly increasing");
    }
  }
  /// The node deviations from standard normal deviates z: e_0 = z_0, e_j = rho_j e_(j-1) + sqrt(1 - rho_j^2) z_j
  /// with rho_j = exp(-(h_j - h_(j-1)) / L) (AR(1) with unit variance), delta_j = sigma_j e_j (j < nodes; 0 beyond).
  [[nodiscard]] std::array<double, Nodes> deviations(const std::array<double, Nodes>& z) const {
    std::array<double, Nodes> d{};
    double e = z[0];
    for (std::size_t j = 0; j < nodes; ++j) {
      if (j > 0) {
        const double rho = std::exp(-(altitude[j] - altitude[j - 1]) / correlation_length);
        e = rho * e + std::sqrt(1.0 - rho * rho) * z[j];
      }
      d[j] = three_sigma[j] / 3.0 * e;
    }
    return d;
  }
};

/// Atmosphere model A with its density dispersed (see the file comment); the identity by default.
template <atmosphere::model A, std::size_t Nodes>
class scaled_density {
 public:
  /// Its base's kinks are not listed (steps are not landed on them), and the nodes' slope changes are not either.
  static constexpr bool has_kinks = false;
  scaled_density() = default;
  explicit scaled_density(A base) : base_(std::move(base)) {}
  /// \param scale relative deviation of the whole profile (> -1)
  /// \param altitude node altitudes [m], strictly increasing
  /// \param deviation relative deviation at each node (> -1)
  /// \param nodes how many of the nodes are used (2 to Nodes)
  scaled_density(A base, double scale, const std::array<double, Nodes>& altitude, const std::array<double, Nodes>& deviation,
                 std::size_t nodes = Nodes)
      : base_(std::move(base)), factor_(1.0 + scale), altitude_(altitude), deviation_(deviation), nodes_(nodes) {
    if (!(factor_ > 0.0)) throw invalid_input("scaled_density.scale", scale, "> -1 (a positive density)");
    if (nodes < 2 || nodes > Nodes)
      throw invalid_input("scaled_density.nodes", static_cast<double>(nodes), "2 to " + std::to_string(Nodes) + " nodes");
    for (std::size_t j = 0; j < nodes; ++j) {
      if (!(1.0 + deviation[j] > 0.0))
        throw invalid_input(label("scaled_density.deviation", static_cast<int>(j)).str(), deviation[j], "> -1 (a positive density)");
      if (j > 0 && !(altitude[j] > altitude[j - 1]))
        throw invalid_input(label("scaled_density.altitude", static_cast<int>(j)).str(), altitude[j], "strictly increasing");
    }
  }

  template <class Scalar>
  [[nodiscard]] atmosphere::state<Scalar> at(const Scalar& h) const {
    auto s = base_.template at<Scalar>(h);
    s.density = s.density * (factor_ * (1.0 + deviation_at(value(h))));
    return s;
  }
  /// delta(h): linear between the nodes, held beyond the ends.
  [[nodiscard]] double deviation_at(double h) const noexcept {
    if (h <= altitude_[0]) return deviation_[0];
    if (h >= altitude_[nodes_ - 1]) return deviation_[nodes_ - 1];
    std::size_t k = 0;
    while (h >= altitude_[k + 1]) ++k;
    const double s = (h - altitude_[k]) / (altitude_[k + 1] - altitude_[k]);
    return deviation_[k] + s * (deviation_[k + 1] - deviation_[k]);
  }
  [[nodiscard]] const A& base() const noexcept { return base_; }
  [[nodiscard]] double factor() const noexcept { return factor_; }

 private:
  A base_{};
  double factor_ = 1.0;
  std::array<double, Nodes> altitude_ = [] {
    std::array<double, Nodes> h{};
    for (std::size_t j = 0; j < Nodes; ++j) h[j] = static_cast<double>(j);  // any increasing nodes: delta is 0
    return h;
  }();
  std::array<double, Nodes> deviation_{};
  std::size_t nodes_ = Nodes;
};

}  // namespace lvtraj::dispersion
