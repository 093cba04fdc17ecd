#pragma once
/// \file Path quantities of a flight and their peaks, found on the whole flight without missing one between steps.
///
/// The quantities (dynamic pressure, axial acceleration, q alpha and the free-molecular heat flux q V) are
/// measured from the force model at every accepted step end (simulate/fly.hpp, `options.track_path_peaks`). A
/// flight is cut into *segments* in which the state is smooth: between phase boundaries, the fairing jettison,
/// the steering law's breakpoints and the start-up chart switch. Inside a segment:
///  - a step end whose value is no lower than both neighbours brackets a maximum; it is refined by Brent's method
///    (Boost.Math `brent_find_minima`) on the C1 piecewise cubic Hermite interpolant of the two steps around it,
///    the force model being re-evaluated at each trial time;
///  - at a segment's first or last step end, the slope into the segment is probed 1e-3 of the step away; if the
///    quantity rises into the segment, the end step is refined the same way; otherwise the end value itself is the
///    maximum: an acceleration peak at a burnout is the last step end of its phase, evaluated with the propulsion
///    of the phase that ends there (exact to the integration's accuracy of the mass).
/// Error bound: the peak found is the maximum of the quantity along the interpolant to within Brent's tolerance
/// (2^-25 |t| in time, so ~0.5 |g''| (2^-25 t)^2 in value: negligible), provided the quantity has at most one
/// local maximum over any two consecutive steps. The interpolant differs from the integrated solution by the cubic
/// Hermite error, at most h^4 / 384 max |x''''| over a step of length h (de Boor, A Practical Guide to Splines,
/// ch. II): tests/simulate/path_test.cpp measures how little the peaks move with the step size.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <boost/math/tools/minima.hpp>
#include <boost/math/tools/toms748_solve.hpp>

#include "lvtraj/dynamics/forces.hpp"
#include "lvtraj/simulate/result.hpp"
#include "lvtraj/simulate/rhs.hpp"

namespace lvtraj::simulate {

/// The path quantities of the state `x` (in `Formulation`'s chart, with the steering law's own states) at `t`,
/// under the propulsion, aerodynamics and steering of `rhs`'s phase: the same force model the flight integrates.
template <class Formulation, class Atmosphere, class Aero, class Steering>
[[nodiscard]] path_point measure_path(const phase_rhs<Formulation, Atmosphere, Aero, Steering>& rhs,
                                      const state_vector<Formulation, Steering>& x, double t) {
  const auto k = Formulation::kinematics_of(x, t, rhs.env->planet);
  const auto angles = rhs.steering->angles(rhs.context(x, k, t), x.data() + Formulation::size);
  const auto f = dynamics::specific_force(*rhs.env, *rhs.propulsion, *rhs.aero, k, x[Formulation::size - 1], angles);
  const Eigen::Vector3d d = dynamics::thrust_direction(k, angles);
  const double v_rel = k.v_relative.norm();
  // alpha = atan2(|d x v|, d . v): accurate at small angles, where acos(d . v / V) is not
  const double alpha = v_rel > 0.0 ? std::atan2(d.cross(k.v_relative).norm(), d.dot(k.v_relative)) : 0.0;
  return {k.r - rhs.env->planet.radius(), v_rel, f.dynamic_pressure, f.mach, f.specific_force.dot(d), alpha};
}

/// Cubic Hermite interpolation at t in [t0, t1] of a state known with its derivative at both ends (a C1 curve
/// through the accepted steps; de Boor, ch. IV). A zero-length interval gives its end.
template <class State>
[[nodiscard]] State hermite(double t0, const State& x0, const State& dx0, double t1, const State& x1, const State& dx1,
                            double t) {
  const double h = t1 - t0;
  const double s = h > 0.0 ? std::clamp((t - t0) / h, 0.0, 1.0) : 1.0;
  const double h00 = (1 + 2 * s) * (1 - s) * (1 - s), h10 = s * (1 - s) * (1 - s), h01 = s * s * (3 - 2 * s),
               h11 = s * s * (s - 1);  // cubic Hermite basis
  return h00 * x0 + (h10 * h) * dx0 + h01 * x1 + (h11 * h) * dx1;
}

/// An accepted step [t0, t1] of a flight, with the state and its derivative at both ends (references to the
/// flight's own): what the flight's observers are shown after every step; `at(t)` is its interpolant.
template <class State>
struct step_ends {
  double t0;
  const State& x0;
  const State& dx0;
  double t1;
  const State& x1;
  const State& dx1;
  [[nodiscard]] State at(double t) const { return hermite(t0, x0, dx0, t1, x1, dx1, t); }
};

/// The time in [t0, t1] where g crosses zero, given g(t0) = g0 and g(t1) = g1 of opposite signs (or one zero),
/// by TOMS 748 (Alefeld, Potra & Shi 1995) to a bracket of a few ulps; at most 60 evaluations of g.
template <class G>
[[nodiscard]] double crossing_time(G&& g, double t0, double g0, double t1, double g1) {
  if (g0 == 0.0) return t0;
  if (g1 == 0.0) return t1;
  std::uintmax_t max_iter = 60;
  const auto bracket = boost::math::tools::toms748_solve(g, t0, t1, g0, g1, boost::math::tools::eps_tolerance<double>(), max_iter);
  return 0.5 * (bracket.first + bracket.second);
}

/// Tracks the peaks of the path quantities over the step ends of one segment at a time (see the file comment).
/// Holds the last three step ends with their states and derivatives: fixed size, no allocation.
template <class State>
class peak_finder {
 public:
  /// Adds the accepted step [t0, t1], whose end was measured as `p1`; `measure(x, t)` gives the path quantities
  /// of any state of the segment. The first step of a segment measures its start too.
  template <class Measure>
  void add_step(double t0, const State& x0, const State& dx0, double t1, const State& x1, const State& dx1,
                const path_point& p1, Measure&& measure, path_peaks& peaks) {
    if (count_ == 0) push({t0, x0, dx0, measure(x0, t0)}, peaks);
    push({t1, x1, dx1, p1}, peaks);
    if (count_ == 2) {  // the segment's start: does a quantity rise into the first step?
      bool probed = false;
      path_point probe{};
      for (std::size_t i = 0; i < path_quantity_count; ++i) {
        const auto q = static_cast<path_quantity>(i);
        if (w_[1].p[q] < w_[2].p[q]) continue;  // the maximum is not at the start's side
        if (!probed) {
          const double t = t0 + probe_fraction * (t1 - t0);
          probe = measure(hermite(t0, x0, dx0, t1, x1, dx1, t), t);
          probed = true;
        }
        if (probe[q] > w_[1].p[q]) refine(q, w_[1], w_[2], w_[2], measure, peaks);
      }
    } else {  // an interior step end with a neighbour on each side
      for (std::size_t i = 0; i < path_quantity_count; ++i) {
        const auto q = static_cast<path_quantity>(i);
        const double ga = w_[0].p[q], gb = w_[1].p[q], gc = w_[2].p[q];
        if (gb >= ga && gb >= gc && (gb > ga || gb > gc)) refine(q, w_[0], w_[1], w_[2], measure, peaks);
      }
    }
  }

  /// Ends the segment (the state may jump or change chart after it): settles a maximum at its last step end.
  template <class Measure>
  void close(Measure&& measure, path_peaks& peaks) {
    if (count_ >= 2) {
      const node& a = w_[1];
      const node& b = w_[2];
      bool probed = false;
      path_point probe{};
      for (std::size_t i = 0; i < path_quantity_count; ++i) {
        const auto q = static_cast<path_quantity>(i);
        if (b.p[q] < a.p[q]) continue;
        if (!probed) {
          const double t = b.t - probe_fraction * (b.t - a.t);
          probe = measure(hermite(a.t, a.x, a.dx, b.t, b.x, b.dx, t), t);
          probed = true;
        }
        if (probe[q] > b.p[q]) refine(q, a, a, b, measure, peaks);  // it rose and fell inside the last step
      }
    }
    count_ = 0;
  }

 private:
  static constexpr double probe_fraction = 1e-3;  ///< of the end step: where the slope into a segment is probed
  struct node {
    double t;
    State x, dx;
    path_point p;
  };

  void push(const node& n, path_peaks& peaks) {
    w_[0] = w_[1];
    w_[1] = w_[2];
    w_[2] = n;
    ++count_;
    peaks.update(n.t, n.p);
  }

  /// Brent's maximisation of quantity q on the interpolant over [a.t, c.t], made of the steps a-b and b-c
  /// (a single step when b is one of its ends). Every trial point raises the peak if it is higher.
  template <class Measure>
  void refine(path_quantity q, const node& a, const node& b, const node& c, Measure& measure, path_peaks& peaks) {
    const auto minus_g = [&](double t) {
      const bool first = t <= b.t && &a != &b;
      const State x = first ? hermite(a.t, a.x, a.dx, b.t, b.x, b.dx, t) : hermite(b.t, b.x, b.dx, c.t, c.x, c.dx, t);
      const path_point p = measure(x, t);
      if (p[q] > peaks[q].value) peaks[q] = {p[q], t, p.altitude};
      return -p[q];
    };
    std::uintmax_t max_iter = 100;
    (void)boost::math::tools::brent_find_minima(minus_g, a.t, c.t, std::numeric_limits<double>::digits / 2, max_iter);
  }

  std::array<node, 3> w_{};  ///< the last three step ends, newest last
  std::size_t count_ = 0;    ///< step ends seen in the current segment
};

}  // namespace lvtraj::simulate
