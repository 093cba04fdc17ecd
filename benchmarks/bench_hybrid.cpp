// The hybrid method's cost. PSO wall time for the VLS-Alfa indirect phase (mode (i): coast + final burn
// under the costate-free law, resumed from the coast start) with 1 and 2 threads, and the whole hybrid run
// (direct method, PSO, Newton shooting, both polishes, the zero-margin secant) for VLS-1 and VLS-Alfa, with finite
// differences (the baseline) and with the flights' exact derivatives (mission/sensitivity.hpp).
#include <benchmark/benchmark.h>

#include <lvtraj/mission/hybrid.hpp>
#include <lvtraj/mission/max_payload.hpp>
#include <lvtraj/vehicles/vls_alfa.hpp>

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
namespace alfa = vehicles::vls_alfa;
using F = dynamics::inertial_orbit_plane;

template <class Vehicle, std::size_t CoastIndex>
struct prepared {
  using direct_problem = mission::max_payload_problem<F, Vehicle, atmosphere::us76, CoastIndex>;
  direct_problem direct;
  typename direct_problem::variables x;
  mission::hybrid_setup<Vehicle, atmosphere::us76> setup;

  prepared(Vehicle v, std::size_t coast_phase, double payload, double coast)
      : direct(std::move(v), vls1::environment(), {500e3}, vls1::vertical_rise), x(start(payload, coast)),
        setup(make_setup(direct, mission::maximise_payload(direct, x).x, coast_phase)) {}

  static typename direct_problem::variables start(double payload, double coast) {
    typename direct_problem::variables s;
    s << payload, coast, 72.57 * units::deg, 31.47 * units::deg, -0.08 * units::deg;
    return s;
  }
  static mission::hybrid_setup<Vehicle, atmosphere::us76> make_setup(const direct_problem& p,
                                                                     const typename direct_problem::variables& xo,
                                                                     std::size_t coast_phase) {
    return mission::make_hybrid_setup(p, xo, coast_phase);
  }
};

const auto& alfa_case() {
  static const prepared<alfa::type, alfa::coast_index> c(alfa::make(), alfa::coast_phase, 200.0, 300.0);
  return c;
}
const auto& vls1_case() {
  static const prepared<vls1::type, vls1::coast_index> c(vls1::make(), 3, 270.5, 347.71);
  return c;
}

/// PSO alone on the VLS-Alfa indirect phase, as the hybrid method runs it (constriction, 50 particles, 150 it).
void BM_pso_vls_alfa_indirect(benchmark::State& state) {
  const auto& c = alfa_case();
  using P1 = mission::min_propellant_problem<F, alfa::type, atmosphere::us76, alfa::coast_index>;
  const P1 p(c.setup, c.setup.vehicle.payload_mass);
  auto o = optimize::particle_swarm<P1>::options::constriction();
  o.max_iterations = 150;
  o.stagnation_iterations = 40;
  o.c_scale << 1000.0, 10.0, 10.0;
  o.constraint_tolerance = 1e-3;
  o.threads = static_cast<int>(state.range(0));
  long long evaluations = 0;
  for (auto _ : state) {
    auto s = optimize::particle_swarm<P1>(o).solve(p);
    benchmark::DoNotOptimize(s.f);
    evaluations += s.evaluations;
  }
  state.SetItemsProcessed(evaluations);  // items = vacuum-part flights
  state.counters["flights_per_solve"] = static_cast<double>(evaluations) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_pso_vls_alfa_indirect)->Name("hybrid/pso_vls_alfa_indirect/threads")->Arg(1)->Arg(2)
    ->Unit(benchmark::kMillisecond)->UseRealTime();

/// Args: threads (the swarm's), exact derivatives (0: finite differences, the baseline; 1: mission/sensitivity.hpp)
/// in the shooting and the polishes. CPU time is the process's: the finite differences run on a pool of their own
/// (noise_based_options: every core), the exact derivatives on the calling thread. Counters per run: the swarm's flights, the solves' evaluations (flights, finite
/// differences included) and derivative calls (a flight and its dual-number replay each).
template <class Case, std::size_t CoastIndex, bool Swarm = true>
void run_hybrid(benchmark::State& state, const Case& c) {
  mission::hybrid_options o;
  o.threads = static_cast<int>(state.range(0));
  o.exact_derivatives = state.range(1) != 0;
  double swarm = 0.0, evaluations = 0.0, derivative_calls = 0.0;
  for (auto _ : state) {
    const auto d = mission::maximise_payload(c.direct, c.x);  // the direct method is part of the hybrid run
    const auto setup = Case::make_setup(c.direct, d.x, c.setup.coast_phase);
    const auto h = Swarm ? mission::hybrid_method<F, CoastIndex>(setup, o) : mission::direct_then_polish<F, CoastIndex>(setup, o);
    benchmark::DoNotOptimize(h.payload_depletion);
    if (!h.converged()) state.SkipWithError("not converged");
    swarm = static_cast<double>(h.swarm.evaluations);
    evaluations = h.polish_work.evaluations;
    derivative_calls = h.polish_work.derivative_calls;
  }
  state.SetItemsProcessed(state.iterations());  // items = complete hybrid runs
  state.counters["swarm_flights"] = swarm;
  state.counters["solve_evaluations"] = evaluations;
  state.counters["derivative_calls"] = o.exact_derivatives ? derivative_calls : 0.0;  // declined calls are not work
}
void BM_hybrid_vls1(benchmark::State& state) { run_hybrid<prepared<vls1::type, vls1::coast_index>, vls1::coast_index>(state, vls1_case()); }
void BM_hybrid_vls_alfa(benchmark::State& state) {
  run_hybrid<prepared<alfa::type, alfa::coast_index>, alfa::coast_index>(state, alfa_case());
}
/// The same without the swarm (mission::direct_then_polish): the polish's share is the whole run.
void BM_direct_then_polish_vls1(benchmark::State& state) {
  run_hybrid<prepared<vls1::type, vls1::coast_index>, vls1::coast_index, false>(state, vls1_case());
}
void BM_direct_then_polish_vls_alfa(benchmark::State& state) {
  run_hybrid<prepared<alfa::type, alfa::coast_index>, alfa::coast_index, false>(state, alfa_case());
}
BENCHMARK(BM_hybrid_vls1)->Name("hybrid/total_vls1")->ArgNames({"threads", "exact"})->ArgsProduct({{1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_hybrid_vls_alfa)->Name("hybrid/total_vls_alfa")->ArgNames({"threads", "exact"})->ArgsProduct({{1, 2}, {0, 1}})
    ->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

BENCHMARK(BM_direct_then_polish_vls1)->Name("hybrid/direct_then_polish_vls1")->ArgNames({"threads", "exact"})
    ->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();
BENCHMARK(BM_direct_then_polish_vls_alfa)->Name("hybrid/direct_then_polish_vls_alfa")->ArgNames({"threads", "exact"})
    ->Args({1, 0})->Args({1, 1})->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

}  // namespace
