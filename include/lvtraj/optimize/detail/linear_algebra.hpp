#pragma once
/// \file The dense linear algebra under gradient_projection's QP (detail/qp_kernel.hpp): Cholesky factorisation
/// of the metric B = L L', triangular solves with L and L', and a one-sided-Jacobi pseudo-inverse of the scaled
/// Jacobian, on Eigen storage of fixed or run-time size (Eigen::Dynamic; the loops run to the run-time sizes).
///
/// Written as plain loops rather than Eigen's LLT / CompleteOrthogonalDecomposition because the matrices are tiny
/// (N <= ~50, M <= ~10), the Eigen decompositions cost several seconds of compile time per (N, M) instantiation,
/// and GCC 12 reports false -Warray-bounds positives inside Eigen's COD for M = 1. Nothing here allocates.
#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <limits>

namespace lvtraj::optimize::detail {

/// In-place Cholesky A = L L' (Golub & Van Loan, Algorithm 4.2.1): the lower triangle of `a` receives L, the
/// strict upper triangle is zeroed. Returns false if A is not (numerically) positive definite.
template <int N>
bool cholesky_in_place(Eigen::Matrix<double, N, N>& a) {
  const int n = static_cast<int>(a.rows());
  for (int j = 0; j < n; ++j) {
    double d = a(j, j);
    for (int k = 0; k < j; ++k) d -= a(j, k) * a(j, k);
    if (!(d > 0.0) || !std::isfinite(d)) return false;
    d = std::sqrt(d);
    a(j, j) = d;
    for (int i = j + 1; i < n; ++i) {
      double s = a(i, j);
      for (int k = 0; k < j; ++k) s -= a(i, k) * a(j, k);
      a(i, j) = s / d;
      a(j, i) = 0.0;
    }
  }
  return true;
}

/// x <- L^-1 x, L lower triangular (forward substitution), for every column of x.
template <int N, int C>
void solve_lower_in_place(const Eigen::Matrix<double, N, N>& l, Eigen::Matrix<double, N, C>& x) {
  const int n = static_cast<int>(l.rows());
  for (int c = 0; c < x.cols(); ++c) {
    for (int i = 0; i < n; ++i) {
      double s = x(i, c);
      for (int k = 0; k < i; ++k) s -= l(i, k) * x(k, c);
      x(i, c) = s / l(i, i);
    }
  }
}

/// x <- L^-T x, L lower triangular (back substitution with L').
template <int N>
void solve_lower_transpose_in_place(const Eigen::Matrix<double, N, N>& l, Eigen::Matrix<double, N, 1>& x) {
  const int n = static_cast<int>(l.rows());
  for (int i = n - 1; i >= 0; --i) {
    double s = x(i);
    for (int k = i + 1; k < n; ++k) s -= l(k, i) * x(k);
    x(i) = s / l(i, i);
  }
}

/// Moore-Penrose pseudo-inverse of J (M x N), given jt = J' (N x M), from the SVD of J' by one-sided Jacobi (Hestenes; Golub & Van
/// Loan §8.6.3): A V = W with orthogonal columns, sigma_j = ||W_j||, J^+ = sum_j W_j V_j' / sigma_j^2 over the
/// sigma_j > rank_tolerance * sigma_max. Full accuracy (no J J' squaring); a zero J gives a zero J^+.
/// `w` (N x M) and `v` (M x M) are workspace. Returns the numerical rank.
template <int N, int M>
int pseudo_inverse(const Eigen::Matrix<double, N, M>& jt, double rank_tolerance, Eigen::Matrix<double, N, M>& pinv,
                   Eigen::Matrix<double, N, M>& w, Eigen::Matrix<double, M, M>& v) {
  const int n = static_cast<int>(jt.rows()), m = static_cast<int>(jt.cols());
  w = jt;
  v.setIdentity();
  constexpr double eps = std::numeric_limits<double>::epsilon();
  for (int sweep = 0; sweep < 60; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < m - 1; ++p) {
      for (int q = p + 1; q < m; ++q) {
        const double alpha = w.col(p).squaredNorm();
        const double beta = w.col(q).squaredNorm();
        const double gamma = w.col(p).dot(w.col(q));
        if (!(std::abs(gamma) > eps * std::sqrt(alpha * beta))) continue;
        rotated = true;
        const double zeta = (beta - alpha) / (2.0 * gamma);
        const double t = std::copysign(1.0, zeta) / (std::abs(zeta) + std::sqrt(1.0 + zeta * zeta));
        const double cs = 1.0 / std::sqrt(1.0 + t * t);
        const double sn = cs * t;
        for (int i = 0; i < n; ++i) {
          const double wp = w(i, p), wq = w(i, q);
          w(i, p) = cs * wp - sn * wq;
          w(i, q) = sn * wp + cs * wq;
        }
        for (int i = 0; i < m; ++i) {
          const double vp = v(i, p), vq = v(i, q);
          v(i, p) = cs * vp - sn * vq;
          v(i, q) = sn * vp + cs * vq;
        }
      }
    }
    if (!rotated) break;
  }
  double sigma_max = 0.0;
  for (int k = 0; k < m; ++k) sigma_max = std::max(sigma_max, w.col(k).norm());
  pinv.setZero();
  int rank = 0;
  for (int k = 0; k < m; ++k) {
    const double s2 = w.col(k).squaredNorm();
    if (!(sigma_max > 0.0) || !(std::sqrt(s2) > rank_tolerance * sigma_max)) continue;
    ++rank;
    for (int c = 0; c < m; ++c) {
      const double scale = v(c, k) / s2;
      for (int i = 0; i < n; ++i) pinv(i, c) += w(i, k) * scale;
    }
  }
  return rank;
}

}  // namespace lvtraj::optimize::detail
