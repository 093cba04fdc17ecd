// The exact derivatives of one flight (mission/sensitivity.hpp) against the central
// differences they replace, with Eigen's AutoDiffScalar<Matrix<double, n, 1>> (the library's) and with a small dual
// type of our own (benchmarks/baselines/dual.hpp); and the optimisations with exact derivatives against finite
// differences, in one run: VLS-1's direct method from the paper's Table 3 point (1st formulation) and the
// transfer-orbit mission (missions/gto_demo.hpp, 12 and 20 variables) from its crude start, one thread.
#include <cmath>

#include "baselines/dual.hpp"  // the alternative measured: a small dual type of our own
#include <benchmark/benchmark.h>
#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/mission/sensitivity.hpp>
#include <lvtraj/mission/solve.hpp>
#include <lvtraj/missions/gto_demo.hpp>
#include <lvtraj/vehicles/vls1.hpp>

namespace {

namespace vls1 = lvtraj::vehicles::vls1;
using lvtraj::units::deg;
using problem = lvtraj::mission::max_payload_problem<lvtraj::dynamics::inertial_orbit_plane, vls1::type,
                                                     lvtraj::atmosphere::us76, vls1::coast_index>;
using dual = lvtraj::dual<problem::num_variables>;

problem make_problem(double rtol) {
  lvtraj::simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = rtol;
  return problem(vls1::make(), vls1::environment(), {500e3}, vls1::vertical_rise, o);
}
problem::variables paper_point() {
  problem::variables x;
  x << vls1::paper_payload, vls1::paper_coast, 72.57 * deg, 31.47 * deg, -0.08 * deg;
  return x;
}
double rtol_of(const benchmark::State& state) { return std::pow(10.0, -static_cast<double>(state.range(0))); }

/// Baselines: one flight (evaluate(), range(1) = 0), and today's gradient (range(1) = 1): central differences,
/// 2n = 10 flights at +-1e-3 of each variable's scale.
void BM_flights(benchmark::State& state) {
  const auto p = make_problem(rtol_of(state));
  const auto x = paper_point();
  const bool differences = state.range(1) == 1;
  double f = 0.0;
  problem::constraints c;
  const auto fly = [&](const problem::variables& at) {
    benchmark::DoNotOptimize(p.evaluate(at, f, c));
    benchmark::DoNotOptimize(c);
  };
  for (auto _ : state) {
    if (!differences) fly(x);
    else
      for (int j = 0; j < problem::num_variables; ++j)
        for (const double s : {-1.0, 1.0}) {
          auto xs = x;
          xs[j] += s * 1e-3 * p.variable_scales()[j];
          fly(xs);
        }
  }
  state.SetItemsProcessed(state.iterations());
}

/// The exact gradient and Jacobian with the library's scalar, Eigen's AutoDiffScalar<Matrix<double, 5, 1>>: the
/// nominal flight with its step log, then the replay.
void BM_derivatives_autodiff(benchmark::State& state) {
  const auto p = make_problem(rtol_of(state));
  const auto x = paper_point();
  for (auto _ : state) {
    const auto d = lvtraj::mission::differentiate(p, x);
    if (!d.ok) state.SkipWithError("not differentiated");
    benchmark::DoNotOptimize(d);
  }
  state.SetItemsProcessed(state.iterations());
}

/// The same with the small dual type of benchmarks/baselines/dual.hpp.
void BM_derivatives_dual(benchmark::State& state) {
  const auto p = make_problem(rtol_of(state));
  const auto x = paper_point();
  lvtraj::mission::derivative_logs logs(1 << 14);
  for (auto _ : state) {
    const auto d = lvtraj::mission::differentiate<problem, dual>(p, x, logs, [](double v, int k) { return dual::variable(v, k); });
    if (!d.ok) state.SkipWithError("not differentiated");
    benchmark::DoNotOptimize(d);
  }
  state.SetItemsProcessed(state.iterations());
}

/// An optimisation's counters: flights (evaluate() calls: a derivatives() call replays the flight evaluate() flew
/// last at its point, mission::with_flight_derivatives, which the optimiser's calls always are: counted once, 19 of
/// 19 on VLS-1 and 35 of 35 on the transfer orbit), derivative calls (replays), iterations and the result.
template <class Summary>
void report(benchmark::State& state, const Summary& r, const char* result_name, double result) {
  if (!r.converged()) state.SkipWithError("not converged");
  state.counters["flights"] = r.function_evaluations;
  state.counters["derivative_calls"] = r.derivative_evaluations;
  state.counters["iterations"] = r.iterations;
  state.counters[result_name] = result;
}

/// The direct optimisation from the paper's point: finite differences (range(1) = 0) or exact derivatives (1), on
/// range(2) threads (the finite differences' partials; the exact derivatives run on the calling thread). Wall time.
void BM_maximise_payload(benchmark::State& state) {
  const auto p = make_problem(rtol_of(state));
  const lvtraj::mission::with_flight_derivatives<problem> exact(p);
  auto o = lvtraj::mission::default_options(p);
  o.threads = static_cast<int>(state.range(2));
  for (auto _ : state) {
    const auto r = state.range(1) == 0 ? lvtraj::mission::maximise_payload(p, paper_point(), o).summary
                                       : lvtraj::mission::maximise_payload(exact, paper_point(), o).summary;
    report(state, r, "payload_kg", r.x[0]);
  }
  state.SetItemsProcessed(state.iterations());
}

namespace gto = lvtraj::missions::gto_demo;
template <std::size_t N>
gto::problem_of<N> make_gto() {
  return gto::make_problem<N>(gto::transfer_orbit(gto::target_raan_deg, gto::target_arg_perigee_deg));
}

/// The transfer-orbit mission steered by the N-node table (2 N + 2 variables: 12 with 5 nodes, 20 with 9; rtol
/// 1e-10) at its crude start: one flight (range(0) = 0) or the exact derivatives (1).
template <std::size_t N>
void BM_gto_flight_or_derivatives(benchmark::State& state) {
  const auto p = make_gto<N>();
  const auto x = gto::crude_start(p);
  double f = 0.0;
  typename gto::problem_of<N>::constraints c;
  for (auto _ : state) {
    if (state.range(0) == 0) {
      benchmark::DoNotOptimize(p.evaluate(x, f, c));
    } else {
      const auto d = lvtraj::mission::differentiate(p, x);
      if (!d.ok) state.SkipWithError("not differentiated");
      benchmark::DoNotOptimize(d);
    }
  }
  state.SetItemsProcessed(state.iterations());
}

/// The transfer-orbit solve (N-node table) from the crude start, finite differences (0) or exact derivatives (1),
/// one thread.
template <std::size_t N>
void BM_gto_solve(benchmark::State& state) {
  const auto p = make_gto<N>();
  const lvtraj::mission::with_flight_derivatives<gto::problem_of<N>> exact(p);
  auto o = lvtraj::mission::default_options(p);
  o.threads = 1;
  for (auto _ : state) {
    const auto r = state.range(0) == 0 ? lvtraj::mission::solve(p, gto::crude_start(p), o).summary
                                       : lvtraj::mission::solve(exact, gto::crude_start(p), o).summary;
    report(state, r, "mass_spent_kg", r.f);
  }
  state.SetItemsProcessed(state.iterations());
}

BENCHMARK(BM_gto_flight_or_derivatives<gto::nodes>)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_gto_solve<gto::nodes>)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_gto_flight_or_derivatives<9>)->Arg(0)->Arg(1)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_gto_solve<9>)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_flights)->Args({10, 0})->Args({12, 0})->Args({10, 1})->Args({12, 1})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_derivatives_dual)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_derivatives_autodiff)->Arg(10)->Arg(12)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_maximise_payload)->Args({10, 0, 1})->Args({10, 0, 2})->Args({10, 1, 1})->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace
