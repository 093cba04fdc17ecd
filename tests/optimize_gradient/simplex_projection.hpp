#pragma once
// A problem sized at run time (Eigen::Dynamic, optimize/concepts.hpp) with an analytic optimum, for any number of
// variables: the Euclidean projection of a point a onto the probability simplex,
//
//     min sum_i (x_i - a_i)^2   s.t.   sum_i x_i = 1,   x >= 0.
//
// KKT (N&W Theorem 12.1): x_i = max(a_i - tau, 0) with tau such that sum_i x_i = 1, found by sorting a (Held, Wolfe
// & Crowder 1974; Duchi, Shalev-Shwartz, Singer & Chandra, ICML 2008, Fig. 1); on the free variables
// grad f = 2 (x - a) = lambda, so the equality's multiplier is lambda = -2 tau. Shared by the optimiser tests and the
// allocation test; the bounds are returned by const reference, so that a solve allocates nothing.
#include <Eigen/Core>

#include <algorithm>
#include <functional>
#include <limits>
#include <vector>

namespace lvtraj_test {

struct simplex_projection {
  static constexpr int num_variables = Eigen::Dynamic;
  static constexpr int num_constraints = Eigen::Dynamic;

  /// a_i = 1e-4 (i + 1): sum a = 1e-4 n (n + 1) / 2 (2.01 for n = 200), so that for n = 200 about 140 variables are
  /// free and 60 sit on their bound at the optimum.
  explicit simplex_projection(int n)
      : a(Eigen::VectorXd::LinSpaced(n, 1e-4, 1e-4 * n)),
        lower(Eigen::VectorXd::Zero(n)),
        upper(Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity())) {}

  [[nodiscard]] int variable_count() const { return static_cast<int>(a.size()); }
  [[nodiscard]] int constraint_count() const { return 1; }
  [[nodiscard]] const Eigen::VectorXd& lower_bounds() const { return lower; }
  [[nodiscard]] const Eigen::VectorXd& upper_bounds() const { return upper; }
  bool evaluate(const Eigen::VectorXd& x, double& f, Eigen::VectorXd& c) const {
    f = (x - a).squaredNorm();
    c(0) = x.sum() - 1;
    return true;
  }

  /// tau of the KKT conditions (Duchi et al. 2008, Fig. 1): u = a sorted descending, rho the largest j with
  /// u_j > (sum_{k<=j} u_k - 1) / j, tau = (sum_{k<=rho} u_k - 1) / rho.
  [[nodiscard]] double threshold() const {
    std::vector<double> u(a.data(), a.data() + a.size());
    std::sort(u.begin(), u.end(), std::greater<>());
    double sum = 0.0, tau = 0.0;
    for (std::size_t j = 0; j < u.size(); ++j) {
      sum += u[j];
      const double t = (sum - 1.0) / static_cast<double>(j + 1);
      if (u[j] > t) tau = t;
    }
    return tau;
  }

  Eigen::VectorXd a, lower, upper;
};

}  // namespace lvtraj_test
