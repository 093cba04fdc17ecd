// Missions: the VLS-1 direct method (mission::maximise_payload from the paper's Table 3 start, as in
// tests/mission/direct_test.cpp, rtol 1e-10), wall time per optimisation; and particle-swarm scaling, threads = 1 and 2
// with the same seed, on a problem whose evaluate() is one VLS-1 flight.
#include <cmath>

#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/optimize/pso.hpp>

#include "common.hpp"

namespace {

using namespace bench;
namespace dyn = lvtraj::dynamics;
using lvtraj::units::deg;

template <class F>
using problem = lvtraj::mission::max_payload_problem<F, vls1::type, lvtraj::atmosphere::us76, vls1::coast_index>;

template <class F>
problem<F> make_problem(double rtol) {
  lvtraj::simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = rtol;
  return problem<F>(vls1::make(), vls1::environment(), {500e3}, vls1::vertical_rise, o);
}

/// Arg: -log10 of the flights' tolerance (10: rtol 1e-10, as the tests and the main job; 9: the flights' benchmark
/// tolerance, where the payload agrees with rtol 1e-10 to 1e-4 kg).
template <class F>
void BM_maximise_payload(benchmark::State& state) {
  const auto p = make_problem<F>(std::pow(10.0, -static_cast<double>(state.range(0))));
  typename problem<F>::variables x0;
  x0 << vls1::paper_payload, vls1::paper_coast, 72.57 * deg, 31.47 * deg, -0.08 * deg;
  int evaluations = 0, iterations = 0;
  double payload = 0.0;
  for (auto _ : state) {
    const auto r = lvtraj::mission::maximise_payload(p, x0);
    benchmark::DoNotOptimize(r);
    if (!r.converged()) state.SkipWithError("not converged");
    evaluations = r.summary.function_evaluations;
    iterations = r.summary.iterations;
    payload = r.payload;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["flights"] = evaluations;
  state.counters["iterations"] = iterations;
  state.counters["payload_kg"] = payload;
}
BENCHMARK_TEMPLATE(BM_maximise_payload, dyn::inertial_orbit_plane)
   ->Name("optimise/max_payload/inertial_orbit_plane/neg_log10_rtol")->Arg(10)->Arg(9)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_maximise_payload, dyn::planet_fixed)
   ->Name("optimise/max_payload/planet_fixed/neg_log10_rtol")->Arg(10)->Arg(9)->Unit(benchmark::kMillisecond)->UseRealTime()
    ->ComputeStatistics("min", min_of);

/// Fixed payload (Table 3) and coast, beta3 = -0.08 deg: find (beta1, beta2) that injects at circular speed.
/// f = |v - sqrt(mu / r)| at injection [m/s]; one flight (1st formulation, rtol 1e-9) per evaluation.
struct injection_speed_problem {
  using F = dyn::inertial_orbit_plane;
  static constexpr int num_variables = 2;
  static constexpr int num_constraints = 0;
  const problem<F>* p;

  [[nodiscard]] lvtraj::optimize::vector<2> lower_bounds() const { return {60.0 * deg, 20.0 * deg}; }
  [[nodiscard]] lvtraj::optimize::vector<2> upper_bounds() const { return {85.0 * deg, 45.0 * deg}; }
  bool evaluate(const lvtraj::optimize::vector<2>& x, double& f, lvtraj::optimize::vector<0>&) const {
    problem<F>::variables z;
    z << vls1::paper_payload, vls1::paper_coast, x[0], x[1], -0.08 * deg;
    const auto plan = *p->plan_at(z);
    const auto res = p->fly(plan);
    if (!res.ok()) return false;
    const auto r = p->residuals(plan, res);
    f = std::abs(r[2]);
    return true;
  }
};

void BM_pso(benchmark::State& state) {
  const auto p = make_problem<dyn::inertial_orbit_plane>(flight_tolerance);
  const injection_speed_problem q{&p};
  using solver = lvtraj::optimize::particle_swarm<injection_speed_problem>;
  solver::options o;
  o.threads = static_cast<int>(state.range(0));
  o.seed = 20240607;
  o.max_iterations = 20;          // a fixed amount of work: 40 particles x (1 + 20) iterations = 840 flights
  o.stagnation_iterations = 0;
  const solver pso(o);
  long long evaluations = 0;
  double best = 0.0;
  for (auto _ : state) {
    const auto r = pso.solve(q);
    benchmark::DoNotOptimize(r);
    evaluations = r.evaluations;
    best = r.f;
  }
  state.SetItemsProcessed(state.iterations() * evaluations);  // flights per second
  state.counters["flights"] = static_cast<double>(evaluations);
  state.counters["best_speed_error_mps"] = best;
  state.counters["threads"] = static_cast<double>(o.threads);
}
BENCHMARK(BM_pso)->Name("optimise/pso_injection_speed/threads")->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)
    ->UseRealTime()->ComputeStatistics("min", min_of);

}  // namespace
