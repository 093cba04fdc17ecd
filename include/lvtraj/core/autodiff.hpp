#pragma once
/// \file The forward-mode scalar of the flight's sensitivities (simulate/sensitivity.hpp): Eigen's AutoDiffScalar with
/// a fixed-size derivative vector (no heap), chosen over a small dual type of our own because it is faster on the
/// replayed flight (docs/performance.md, "Exact derivatives"; the dual type is kept as benchmarks/baselines/dual.hpp).
/// Eigen defines its arithmetic, sqrt, sin, cos, exp, log, pow, asin, atan2; what the physics also calls is
/// defined here in namespace Eigen, where argument-dependent lookup finds it: lvtraj's value() (the real part,
/// core/scalar.hpp), hypot, and remainder by a constant period.
#include <cmath>
#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

namespace lvtraj {

/// A forward-mode scalar with N derivative directions.
template <int N>
using forward_scalar = Eigen::AutoDiffScalar<Eigen::Matrix<double, N, 1>>;

/// x seeded along direction k of N.
template <int N>
[[nodiscard]] forward_scalar<N> seeded(double x, int k) {
  return forward_scalar<N>(x, N, k);
}

}  // namespace lvtraj

namespace Eigen {

/// The real part (lvtraj::value for a dual number: branches follow the nominal values).
template <class Der>
[[nodiscard]] double value(const AutoDiffScalar<Der>& x) {
  return x.value();
}

/// sqrt(a^2 + b^2), d = (a da + b db) / hypot.
template <class DerA, class DerB>
[[nodiscard]] auto hypot(const AutoDiffScalar<DerA>& a, const AutoDiffScalar<DerB>& b) {
  using plain = typename internal::remove_all<DerA>::type::PlainObject;
  const double r = std::hypot(a.value(), b.value());
  return AutoDiffScalar<plain>(r, (a.value() / r) * a.derivatives() + (b.value() / r) * b.derivatives());
}

/// remainder(x, period) for a constant period: a shift by a multiple of the period, slope 1.
template <class Der>
[[nodiscard]] auto remainder(const AutoDiffScalar<Der>& x, double period) {
  using plain = typename internal::remove_all<Der>::type::PlainObject;
  return AutoDiffScalar<plain>(std::remainder(x.value(), period), x.derivatives());
}

}  // namespace Eigen
