// The transfer-orbit benchmark (missions/gto_demo.hpp): the GTO demonstration vehicle (vehicles/gto_demo.hpp: core
// with ground-lit and air-lit strap-ons, upper stage) to a 250 x 35786 km, 6 deg transfer orbit with all five
// elements given, maximum final mass, optimised from the crude start (straight-line pitch, no yaw, full burn),
// flights at rtol 1e-10 as in tests/mission/gto_test.cpp. Wall time per optimisation; counters: flights,
// iterations, margin.
// Run it beside its baseline, the VLS-1 direct optimisation (bench_mission.cpp):
//   lvtraj_bench --benchmark_filter='gto|max_payload/inertial_orbit_plane/neg_log10_rtol/10'
#include <lvtraj/mission/solve.hpp>
#include <lvtraj/missions/gto_demo.hpp>
#include <lvtraj/vehicles/gto_demo.hpp>

#include "common.hpp"

namespace {

namespace gto = lvtraj::missions::gto_demo;

void BM_gto_five_elements(benchmark::State& state) {
  const auto p = gto::make_problem(gto::transfer_orbit(gto::target_raan_deg, gto::target_arg_perigee_deg));
  const auto x0 = gto::crude_start(p);
  int evaluations = 0, iterations = 0;
  double margin = 0.0;
  for (auto _ : state) {
    const auto s = lvtraj::mission::solve(p, x0);
    benchmark::DoNotOptimize(s);
    if (!s.converged()) state.SkipWithError("not converged");
    evaluations = s.summary.function_evaluations + 1;  // + the flight solve() makes for the injected orbit
    iterations = s.summary.iterations;
    margin = lvtraj::mission::final_burn_variable<lvtraj::vehicles::gto_demo::upper_index>::margin(p.vehicle_at(s.x));
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["flights"] = evaluations;
  state.counters["iterations"] = iterations;
  state.counters["margin_kg"] = margin;
}
BENCHMARK(BM_gto_five_elements)->Name("optimise/gto_five_elements/max_final_mass")->Unit(benchmark::kMillisecond)
    ->UseRealTime()->ComputeStatistics("min", bench::min_of);

}  // namespace
