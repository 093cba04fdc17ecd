#pragma once
/// \file A forward-mode dual number with N fixed derivative directions: x = v + sum_j d_j eps_j, eps_i eps_j = 0
/// (Griewank & Walther, Evaluating Derivatives, 2nd ed., ch. 3). Fixed size: no heap, trivially copyable, so a
/// fixed-size Eigen vector of duals is a flat array. Only what the physics uses is defined; every function's
/// derivative is the chain rule on its real part (value()), which is computed exactly as in double.
/// The alternative to Eigen's AutoDiffScalar<Matrix<double, N, 1>> measured by benchmarks/bench_sensitivity.cpp
/// (docs/performance.md, "Exact derivatives"): slower there, so the library uses Eigen's (core/autodiff.hpp).
#include <array>
#include <cmath>
#include <limits>
#include <Eigen/Core>

#include <lvtraj/core/scalar.hpp>

namespace lvtraj {

// Straight-line code for the derivative loops (N is small and fixed): lets the compiler keep a dual in registers.
#define LVTRAJ_UNROLL _Pragma("GCC unroll 16")

template <int N>
struct dual {
  double v = 0.0;                 ///< the real part
  std::array<double, N> d{};      ///< the derivatives along the N seeded directions

  constexpr dual() = default;
  constexpr dual(double x) : v(x) {}  // NOLINT: a constant is a dual with zero derivatives
  /// The variable x seeded along direction k.
  [[nodiscard]] static constexpr dual variable(double x, int k) {
    dual r(x);
    r.d[static_cast<std::size_t>(k)] = 1.0;
    return r;
  }
  /// f(v) with f'(v) = slope applied to every derivative.
  [[nodiscard]] constexpr dual chain(double f, double slope) const {
    dual r(f);
    LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = slope * d[k];
    return r;
  }

  constexpr dual& operator+=(const dual& b) {
    v += b.v;
    LVTRAJ_UNROLL for (int k = 0; k < N; ++k) d[k] += b.d[k];
    return *this;
  }
  constexpr dual& operator-=(const dual& b) {
    v -= b.v;
    LVTRAJ_UNROLL for (int k = 0; k < N; ++k) d[k] -= b.d[k];
    return *this;
  }
  constexpr dual& operator*=(const dual& b) {  // (a b)' = a' b + a b'
    LVTRAJ_UNROLL for (int k = 0; k < N; ++k) d[k] = d[k] * b.v + v * b.d[k];
    v *= b.v;
    return *this;
  }
  constexpr dual& operator/=(const dual& b) {  // (a / b)' = (a' - (a / b) b') / b
    const double q = v / b.v, inv = 1.0 / b.v;
    LVTRAJ_UNROLL for (int k = 0; k < N; ++k) d[k] = (d[k] - q * b.d[k]) * inv;
    v = q;
    return *this;
  }
  constexpr dual& operator+=(double b) {
    v += b;
    return *this;
  }
  constexpr dual& operator-=(double b) {
    v -= b;
    return *this;
  }
  constexpr dual& operator*=(double b) {
    v *= b;
    LVTRAJ_UNROLL for (int k = 0; k < N; ++k) d[k] *= b;
    return *this;
  }
  constexpr dual& operator/=(double b) {
    const double inv = 1.0 / b;
    v /= b;
    LVTRAJ_UNROLL for (int k = 0; k < N; ++k) d[k] *= inv;
    return *this;
  }
};

template <int N> [[nodiscard]] constexpr double value(const dual<N>& x) noexcept { return x.v; }

// The binary operations build their result in place (no copy of an operand), each derivative in one pass.
template <int N> [[nodiscard]] constexpr dual<N> operator-(const dual<N>& a) {
  dual<N> r(-a.v);
  LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = -a.d[k];
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator+(const dual<N>& a) { return a; }
template <int N> [[nodiscard]] constexpr dual<N> operator+(const dual<N>& a, const dual<N>& b) {
  dual<N> r(a.v + b.v);
  LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = a.d[k] + b.d[k];
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator-(const dual<N>& a, const dual<N>& b) {
  dual<N> r(a.v - b.v);
  LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = a.d[k] - b.d[k];
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator*(const dual<N>& a, const dual<N>& b) {  // (a b)' = a' b + a b'
  dual<N> r(a.v * b.v);
  LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = a.d[k] * b.v + a.v * b.d[k];
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator/(const dual<N>& a, const dual<N>& b) {  // (a'- (a/b) b') / b
  const double q = a.v / b.v, inv = 1.0 / b.v;
  dual<N> r(q);
  LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = (a.d[k] - q * b.d[k]) * inv;
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator+(const dual<N>& a, double b) {
  dual<N> r = a;
  r.v += b;
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator-(const dual<N>& a, double b) {
  dual<N> r = a;
  r.v -= b;
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator*(const dual<N>& a, double b) { return a.chain(a.v * b, b); }
template <int N> [[nodiscard]] constexpr dual<N> operator/(const dual<N>& a, double b) { return a.chain(a.v / b, 1.0 / b); }
template <int N> [[nodiscard]] constexpr dual<N> operator+(double a, const dual<N>& b) {
  dual<N> r = b;
  r.v = a + b.v;
  return r;
}
template <int N> [[nodiscard]] constexpr dual<N> operator-(double a, const dual<N>& b) { return b.chain(a - b.v, -1.0); }
template <int N> [[nodiscard]] constexpr dual<N> operator*(double a, const dual<N>& b) { return b.chain(a * b.v, a); }
template <int N> [[nodiscard]] constexpr dual<N> operator/(double a, const dual<N>& b) {  // (a / b)' = -a b' / b^2
  const double q = a / b.v;
  return b.chain(q, -q / b.v);
}

// Comparisons look at the real part only (branches follow the nominal flight).
template <int N> [[nodiscard]] constexpr bool operator<(const dual<N>& a, const dual<N>& b) { return a.v < b.v; }
template <int N> [[nodiscard]] constexpr bool operator>(const dual<N>& a, const dual<N>& b) { return a.v > b.v; }
template <int N> [[nodiscard]] constexpr bool operator<=(const dual<N>& a, const dual<N>& b) { return a.v <= b.v; }
template <int N> [[nodiscard]] constexpr bool operator>=(const dual<N>& a, const dual<N>& b) { return a.v >= b.v; }
template <int N> [[nodiscard]] constexpr bool operator==(const dual<N>& a, const dual<N>& b) { return a.v == b.v; }

template <int N> [[nodiscard]] dual<N> sqrt(const dual<N>& x) {
  const double s = std::sqrt(x.v);
  return x.chain(s, 0.5 / s);
}
template <int N> [[nodiscard]] dual<N> sin(const dual<N>& x) { return x.chain(std::sin(x.v), std::cos(x.v)); }
template <int N> [[nodiscard]] dual<N> cos(const dual<N>& x) { return x.chain(std::cos(x.v), -std::sin(x.v)); }
template <int N> [[nodiscard]] dual<N> exp(const dual<N>& x) {
  const double e = std::exp(x.v);
  return x.chain(e, e);
}
template <int N> [[nodiscard]] dual<N> log(const dual<N>& x) { return x.chain(std::log(x.v), 1.0 / x.v); }
/// x^p for a constant exponent: d/dx = p x^(p-1) = p x^p / x.
template <int N> [[nodiscard]] dual<N> pow(const dual<N>& x, double p) {
  const double y = std::pow(x.v, p);
  return x.chain(y, p * y / x.v);
}
template <int N> [[nodiscard]] dual<N> abs(const dual<N>& x) { return x.v < 0.0 ? -x : x; }
template <int N> [[nodiscard]] dual<N> asin(const dual<N>& x) {
  return x.chain(std::asin(x.v), 1.0 / std::sqrt(1.0 - x.v * x.v));
}
/// atan2(y, x): d = (x dy - y dx) / (x^2 + y^2).
template <int N> [[nodiscard]] dual<N> atan2(const dual<N>& y, const dual<N>& x) {
  dual<N> r(std::atan2(y.v, x.v));
  const double q = x.v * x.v + y.v * y.v;
  LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = (x.v * y.d[k] - y.v * x.d[k]) / q;
  return r;
}
template <int N> [[nodiscard]] dual<N> hypot(const dual<N>& a, const dual<N>& b) {
  dual<N> r(std::hypot(a.v, b.v));
  LVTRAJ_UNROLL for (int k = 0; k < N; ++k) r.d[k] = (a.v * a.d[k] + b.v * b.d[k]) / r.v;
  return r;
}
/// remainder(x, period) for a constant period: a shift by a multiple of the period, slope 1.
template <int N> [[nodiscard]] dual<N> remainder(const dual<N>& x, double period) {
  return x.chain(std::remainder(x.v, period), 1.0);
}
template <int N> [[nodiscard]] bool isfinite(const dual<N>& x) {
  bool ok = std::isfinite(x.v);
  for (const double g : x.d) ok = ok && std::isfinite(g);
  return ok;
}

}  // namespace lvtraj

namespace Eigen {
template <int N>
struct NumTraits<lvtraj::dual<N>> : GenericNumTraits<double> {
  using Real = lvtraj::dual<N>;
  using NonInteger = lvtraj::dual<N>;
  using Nested = lvtraj::dual<N>;
  using Literal = double;
  enum { IsComplex = 0, IsInteger = 0, IsSigned = 1, RequireInitialization = 1, ReadCost = 1, AddCost = N + 1, MulCost = 3 * N + 1 };
  static inline Real epsilon() { return Real(std::numeric_limits<double>::epsilon()); }
  static inline Real dummy_precision() { return Real(1e-12); }
  static inline Real highest() { return Real(std::numeric_limits<double>::max()); }
  static inline Real lowest() { return Real(std::numeric_limits<double>::lowest()); }
  static inline int digits10() { return std::numeric_limits<double>::digits10; }
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<lvtraj::dual<N>, double, BinaryOp> {
  using ReturnType = lvtraj::dual<N>;
};
template <int N, typename BinaryOp>
struct ScalarBinaryOpTraits<double, lvtraj::dual<N>, BinaryOp> {
  using ReturnType = lvtraj::dual<N>;
};
}  // namespace Eigen
