#pragma once
// Exact derivatives of a flight (mission/sensitivity.hpp) against central differences of whole flights, and the
// transfer-orbit mission (missions/gto_demo.hpp) optimised with either: shared by sensitivity_test.cpp (VLS-1,
// Ariane 5, the 5-node transfer orbit), gto_test.cpp (the 9-node transfer orbit) and hybrid_sensitivity_test.cpp
// (the hybrid method's two problems).
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstddef>
#include <iostream>

#include "lvtraj/mission/sensitivity.hpp"
#include "lvtraj/mission/solve.hpp"
#include "lvtraj/missions/gto_demo.hpp"

namespace lvtraj::derivative_checks {

/// Fourth-order central differences (five-point stencil, truncation h^4 f^(5) / 30) of f and c along each x_j,
/// with step h_j.
template <class Problem>
void central_differences(const Problem& p, const typename Problem::variables& x, const typename Problem::variables& h,
                         typename Problem::variables& grad, Eigen::Matrix<double, Problem::num_constraints, Problem::num_variables>& jac) {
  for (int j = 0; j < Problem::num_variables; ++j) {
    std::array<double, 4> f{};
    std::array<typename Problem::constraints, 4> c{};
    const std::array<double, 4> offsets{-2.0, -1.0, 1.0, 2.0};
    for (std::size_t s = 0; s < 4; ++s) {
      auto xs = x;
      xs[j] += offsets[s] * h[j];
      ASSERT_TRUE(p.evaluate(xs, f[s], c[s]));
    }
    grad[j] = (f[0] - 8 * f[1] + 8 * f[2] - f[3]) / (12 * h[j]);
    jac.col(j) = (c[0] - 8 * c[1] + 8 * c[2] - c[3]) / (12 * h[j]);
  }
}

/// The exact derivatives at x against fourth-order central differences with steps h (rtol 1e-12 flights).
template <class Problem>
void expect_central_differences_agree(const Problem& p, const typename Problem::variables& x,
                                      const typename Problem::variables& h) {
  constexpr int n = Problem::num_variables, m = Problem::num_constraints;
  const auto d = mission::differentiate(p, x);
  ASSERT_TRUE(d.supported);
  ASSERT_TRUE(d.ok);
  // The replay's real parts are the nominal flight's, step for step (same tableau, same order of operations): to
  // roundoff, measured 0 (Ariane 5), 2e-13 m (VLS-1) and 9e-10 m (VLS-1 in the 2nd formulation, whose chart switch
  // is evaluated with Eigen's AutoDiff arithmetic; VLS-Alfa's hybrid mode (i), whose resumed start is).
  EXPECT_LT(d.replay_residual_mismatch, 1e-8);
  double f = 0.0;
  typename Problem::constraints c;
  ASSERT_TRUE(p.evaluate(x, f, c));
  EXPECT_EQ(d.f, f);  // the nominal flight is evaluate()'s
  EXPECT_EQ(d.c, c);
  typename Problem::variables grad_fd;
  Eigen::Matrix<double, m, n> jac_fd;
  central_differences(p, x, h, grad_fd, jac_fd);
  std::cout << "exact:\n" << d.jacobian << "\ncentral differences:\n" << jac_fd << "\nrelative difference:\n"
            << ((d.jacobian - jac_fd).array() / jac_fd.array().abs()) << "\ngradient, exact: " << d.gradient.transpose()
            << "; central differences: " << grad_fd.transpose() << "\n" << d.steps << " steps; replay against nominal residuals " << d.replay_residual_mismatch << "\n";
  for (int j = 0; j < n; ++j) {
    // f is -payload or the mass spent (linear in the cut-off): the differences are exact but for roundoff
    EXPECT_NEAR(d.gradient[j], grad_fd[j], 1e-9 * (1.0 + std::abs(grad_fd[j])));
    // 1e-5 relative; plus 1e-9 of the column's largest entry for an entry that is zero by symmetry (h_z does not
    // depend on a launch delay, a turn about the pole), whose central difference is its roundoff (measured 5e-13)
    const double floor = 1e-9 * jac_fd.col(j).cwiseAbs().maxCoeff();
    for (int i = 0; i < m; ++i)
      EXPECT_NEAR(d.jacobian(i, j), jac_fd(i, j), 1e-5 * std::abs(jac_fd(i, j)) + floor) << "d c" << i << " / d x" << j;
  }
}

namespace gto = missions::gto_demo;

/// The N-node transfer-orbit mission at a point off the crude start where every variable moves the flight and a
/// central difference fits inside the bounds: 300 s of launch delay, 2 deg of yaw at the nodes before the core's
/// burnout (260 s) and 0 from there, where the yaw must still carry its derivative, the upper stage cut off at 90 %
/// of its burn; against central differences with steps of 0.1 deg for the nodes and 1 s for the launch delay and the
/// cut-off, flights at rtol 1e-12.
template <std::size_t N>
void expect_transfer_orbit_matches_central_differences() {
  simulate::options flight;
  flight.relative_tolerance = flight.absolute_tolerance = 1e-12;
  const auto p = gto::make_problem<N>(gto::transfer_orbit(gto::target_raan_deg, gto::target_arg_perigee_deg), flight);
  constexpr int n = gto::problem_of<N>::num_variables;
  auto x = gto::crude_start(p);
  x[0] = 300.0;  // s of launch delay
  for (std::size_t k = 0; k < N; ++k)
    if (gto::steering_nodes<N>::times[k] < 260.0) x[static_cast<int>(1 + N + k)] = 2.0;  // deg of yaw
  x[n - 1] *= 0.9;
  auto h = gto::problem_of<N>::variables::Constant(0.1).eval();  // deg for the nodes
  h[0] = 1.0;      // s
  h[n - 1] = 1.0;  // s
  expect_central_differences_agree(p, x, h);
}

/// The N-node transfer-orbit mission solved from the crude start (rtol 1e-10 flights, default options) with finite
/// differences and with exact derivatives: both converge, to the same mass spent within 0.01 kg.
template <std::size_t N>
void expect_transfer_orbit_optima_agree() {
  const auto p = gto::make_problem<N>(gto::transfer_orbit(gto::target_raan_deg, gto::target_arg_perigee_deg));
  const mission::with_flight_derivatives<gto::problem_of<N>> exact(p);
  const auto fd = mission::solve(p, gto::crude_start(p));
  const auto ad = mission::solve(exact, gto::crude_start(p));
  ASSERT_TRUE(fd.converged()) << fd.summary.message();
  ASSERT_TRUE(ad.converged()) << ad.summary.message();
  std::cout << "finite differences: " << fd.summary.message() << "\nexact: " << ad.summary.message() << " ("
            << ad.summary.derivative_evaluations << " derivative evaluations)\n";
  // The solver's constraint tolerance is 1e-5 of the 10 m/s scale (1e-4 m/s per residual); 1e-3 m/s leaves a
  // factor of ten for the scaled norm versus each component (as gto_test.cpp's 5-node solve).
  for (const double r : ad.residuals) EXPECT_LT(std::abs(r), 1e-3);
  EXPECT_NEAR(ad.f, fd.f, 0.01);  // the required 0.01 kg of mass spent
}

}  // namespace lvtraj::derivative_checks
