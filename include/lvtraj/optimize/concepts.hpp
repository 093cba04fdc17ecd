#pragma once
/// \file The problem concept shared by every optimiser in lvtraj::optimize.
///
/// An optimiser here knows nothing about rockets: it sees a bounded, constrained non-linear program
///
///     minimise f(x)  subject to  c(x) = 0,  g(x) <= 0,  lower <= x <= upper,
///
/// with the dimensions fixed at compile time (as in Ceres' tiny_solver), so that every vector and matrix a solver
/// needs is a fixed-size Eigen object allocated before the first iteration (on the stack or in the solver), or
/// given at run time (below).
///
/// Associated types and valid expressions, for a problem type P and `const P& p`:
///   - `P::num_variables`   : int constant, > 0, or Eigen::Dynamic;
///   - `P::num_constraints` : int constant, >= 0 (0 for a problem without equality constraints), or Eigen::Dynamic;
///   - `P::num_inequalities`: optional int constant, >= 0, or Eigen::Dynamic; absent means 0
///     (`num_inequalities_v<P>` reads it);
///   - `p.lower_bounds()`, `p.upper_bounds()` : `vector<P::num_variables>` (use +-infinity for a free variable);
///   - without inequalities, `p.evaluate(x, f, c)` : bool; writes f and c (`vector<P::num_constraints>`) for x
///     inside the bounds; returns false when the point cannot be evaluated at all (e.g. a simulation failed);
///   - with inequalities (`num_inequalities` not 0), instead `p.evaluate(x, f, c, g)` : bool, which also writes the
///     inequality values g (`vector<P::num_inequalities>`), each feasible where g_i <= 0.
///   `evaluate_problem(p, x, f, c, g)` calls whichever of the two P has (g is a `vector<0>` without inequalities).
/// Sizes given at run time: a dimension declared Eigen::Dynamic is read from a member, called once when a solver is
/// made (`variable_count(p)`, `constraint_count(p)`, `inequality_count(p)` read either kind):
///   - `p.variable_count()`   : int > 0, when num_variables is Eigen::Dynamic;
///   - `p.constraint_count()` : int >= 0, when num_constraints is Eigen::Dynamic;
///   - `p.inequality_count()` : int >= 0, when num_inequalities is Eigen::Dynamic.
///   The vectors are then Eigen::VectorXd: x, c and g arrive sized (evaluate writes into them and must not resize
///   them), the bounds must have variable_count() entries. A solver checks the sizes (lvtraj::invalid_input
///   naming e.g. "variable_count()" or "lower_bounds().size()") and allocates its workspace before the first
///   iteration (gradient_projection when it is made, the stateless particle_swarm at the start of solve), so that an
///   iteration allocates nothing; for a gradient_projection::solve_into() free of heap allocation the bounds should
///   be returned by const reference (a VectorXd returned by value is an allocation of the problem's). Fixed-size problems are capped by
///   Eigen's 128 KiB limit on a fixed-size object (about 120 variables); run-time sizes are not.
/// Optional, exact derivatives (`provides_derivatives<P>`):
///   - `p.derivatives(x, gradient, jacobian)` : bool; writes df/dx (`vector<P::num_variables>`) and the Jacobian of
///     the stacked [c; g] (`stacked_jacobian<P>`) at x; returns false where it cannot (the optimiser then takes
///     finite differences at that point).
/// Laws: `evaluate` is a pure function of x (same x, same f, c and g) and is safe to call concurrently on one
/// `const P` from several threads (parallel PSO relies on this). A NaN written into f, c or g is treated like
/// `false`. The optimisers assume f, c and g are smooth (twice differentiable) inside the bounds.
#include <Eigen/Core>
#include <concepts>

namespace lvtraj::optimize {

template <int N>
using vector = Eigen::Matrix<double, N, 1>;

namespace detail {
/// V::Constant(value) for a fixed-size V; an empty V for a run-time size (sized later, by the solver).
template <class V>
V constant_or_empty(double value) {
  if constexpr (V::SizeAtCompileTime == Eigen::Dynamic) return V();
  else return V::Constant(value);
}
}  // namespace detail

namespace detail {
template <class P>
consteval int declared_inequalities() {
  if constexpr (requires { P::num_inequalities; }) return P::num_inequalities;
  else return 0;
}
}  // namespace detail

/// P::num_inequalities, or 0 when P does not declare it.
template <class P>
inline constexpr int num_inequalities_v = detail::declared_inequalities<P>();

/// A compile-time dimension: > 0 (>= 0 where zero is allowed) or Eigen::Dynamic.
constexpr bool valid_dimension(int n, bool zero_allowed) {
  return n == Eigen::Dynamic || n > 0 || (zero_allowed && n == 0);
}

/// Rows of the stacked [c; g]: M + K, or Eigen::Dynamic when either is.
constexpr int stacked_rows(int m, int k) {
  return m == Eigen::Dynamic || k == Eigen::Dynamic ? Eigen::Dynamic : m + k;
}

/// The problem has inequalities (num_inequalities not 0: a positive constant or Eigen::Dynamic).
template <class P>
inline constexpr bool has_inequalities_v = num_inequalities_v<P> != 0;

template <class P>
concept constrained_problem =
    requires {
      { P::num_variables } -> std::convertible_to<int>;
      { P::num_constraints } -> std::convertible_to<int>;
    } &&
    valid_dimension(P::num_variables, false) && valid_dimension(P::num_constraints, true) &&
    valid_dimension(num_inequalities_v<P>, true) &&
    (P::num_variables != Eigen::Dynamic ||
     requires(const P& p) { { p.variable_count() } -> std::convertible_to<int>; }) &&
    (P::num_constraints != Eigen::Dynamic ||
     requires(const P& p) { { p.constraint_count() } -> std::convertible_to<int>; }) &&
    (num_inequalities_v<P> != Eigen::Dynamic ||
     requires(const P& p) { { p.inequality_count() } -> std::convertible_to<int>; }) &&
    requires(const P& p) {
      { p.lower_bounds() } -> std::convertible_to<vector<P::num_variables>>;
      { p.upper_bounds() } -> std::convertible_to<vector<P::num_variables>>;
    } &&
    ((!has_inequalities_v<P> &&
      requires(const P& p, const vector<P::num_variables>& x, double& f, vector<P::num_constraints>& c) {
        { p.evaluate(x, f, c) } -> std::same_as<bool>;
      }) ||
     (has_inequalities_v<P> &&
      requires(const P& p, const vector<P::num_variables>& x, double& f, vector<P::num_constraints>& c,
               vector<num_inequalities_v<P>>& g) {
        { p.evaluate(x, f, c, g) } -> std::same_as<bool>;
      }));

/// The number of variables of p: P::num_variables, or p.variable_count() when that is Eigen::Dynamic.
template <constrained_problem P>
int variable_count(const P& p) {
  if constexpr (P::num_variables == Eigen::Dynamic) return p.variable_count();
  else return P::num_variables;
}
/// The number of equality constraints of p: P::num_constraints, or p.constraint_count() when that is Eigen::Dynamic.
template <constrained_problem P>
int constraint_count(const P& p) {
  if constexpr (P::num_constraints == Eigen::Dynamic) return p.constraint_count();
  else return P::num_constraints;
}
/// The number of inequalities of p: num_inequalities_v<P>, or p.inequality_count() when that is Eigen::Dynamic.
template <constrained_problem P>
int inequality_count(const P& p) {
  if constexpr (num_inequalities_v<P> == Eigen::Dynamic) return p.inequality_count();
  else return num_inequalities_v<P>;
}

/// The Jacobian of the stacked [c; g] that `derivatives` fills.
template <class P>
using stacked_jacobian =
    Eigen::Matrix<double, stacked_rows(P::num_constraints, num_inequalities_v<P>), P::num_variables>;

/// P gives its own gradient and Jacobian (see the file comment).
template <class P>
concept provides_derivatives = constrained_problem<P> &&
    requires(const P& p, const vector<P::num_variables>& x, vector<P::num_variables>& g, stacked_jacobian<P>& J) {
      { p.derivatives(x, g, J) } -> std::same_as<bool>;
    };

/// p.evaluate(x, f, c, g) when P has inequalities, p.evaluate(x, f, c) (g untouched, empty) when it has none.
template <constrained_problem P>
bool evaluate_problem(const P& p, const vector<P::num_variables>& x, double& f, vector<P::num_constraints>& c,
                      [[maybe_unused]] vector<num_inequalities_v<P>>& g) {
  if constexpr (has_inequalities_v<P>) return p.evaluate(x, f, c, g);
  else return p.evaluate(x, f, c);
}

}  // namespace lvtraj::optimize
