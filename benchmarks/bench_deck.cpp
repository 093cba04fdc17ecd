// A run-time sequence vehicle (vehicle::sequence, the type every mission deck builds) against the same
// vehicle written as a compile-time type list, complete flights from the pad per second (inertial orbit-plane
// formulation, adaptive Dormand-Prince 5(4), rtol = atol = 1e-9), in the same run:
//   deck/<vehicle>/type_list : vehicles/<vehicle>.hpp's launch_vehicle<burn<...>, ...> (the baseline);
//   deck/<vehicle>/sequence  : vehicles/sequences.hpp's launch_vehicle<sequence<>> (the bound: within 1.3x);
//   deck/vls1/sequence_selectable_atmosphere : the same in a deck's environment, whose atmosphere is chosen at run
//                              time (atmosphere::selectable holding US76): everything a deck flight runs.
// The two fly bit-identical flights (tests/vehicle/sequence_test.cpp), so the difference is the element's cost.
#include <benchmark/benchmark.h>

#include <lvtraj/atmosphere/selectable.hpp>
#include <lvtraj/dynamics/inertial_orbit_plane.hpp>
#include <lvtraj/simulate/fly.hpp>
#include <lvtraj/vehicles/sequences.hpp>

#include "common.hpp"

namespace {

namespace veh = lvtraj::vehicles;
using lvtraj::control::polynomial_pitch;

lvtraj::simulate::options flight_options() {
  lvtraj::simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = bench::flight_tolerance;
  return o;
}

template <class Vehicle, class Env>
void fly_loop(benchmark::State& state, const Vehicle& v, const Env& env, const polynomial_pitch& pitch) {
  const auto o = flight_options();
  std::size_t rhs = 0;
  for (auto _ : state) {
    auto res = lvtraj::simulate::fly<lvtraj::dynamics::inertial_orbit_plane>(v, env, pitch, o);
    benchmark::DoNotOptimize(res);
    if (!res.ok()) state.SkipWithError("flight failed");
    rhs = res.rhs_evaluations;
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["rhs_per_flight"] = static_cast<double>(rhs);
}

/// Ariane 5 under the direct method's start (knot at booster separation) and the demonstrator under a plain pitch.
polynomial_pitch ariane_pitch() {
  using veh::ariane5::boosters, veh::ariane5::core, veh::ariane5::upper;
  return polynomial_pitch::from_degrees(6.0, boosters.burn_time, core.burn_time + upper.burn_time, 60.0, 30.0, 0.0);
}
polynomial_pitch gto_pitch() { return polynomial_pitch::from_degrees(8.0, 65.0, 760.0, 60.0, 35.0, 0.0); }

void BM_vls1_type_list(benchmark::State& s) { fly_loop(s, veh::vls1::make(), veh::vls1::environment(), veh::vls1::paper_pitch()); }
void BM_vls1_sequence(benchmark::State& s) { fly_loop(s, veh::sequences::vls1(), veh::vls1::environment(), veh::vls1::paper_pitch()); }
void BM_vls1_selectable(benchmark::State& s) {
  const auto e = veh::vls1::environment();
  const lvtraj::dynamics::environment<lvtraj::atmosphere::selectable> env{e.planet, e.atmosphere, e.site};
  fly_loop(s, veh::sequences::vls1(), env, veh::vls1::paper_pitch());
}
void BM_ariane5_type_list(benchmark::State& s) { fly_loop(s, veh::ariane5::make(), veh::ariane5::environment(), ariane_pitch()); }
void BM_ariane5_sequence(benchmark::State& s) { fly_loop(s, veh::sequences::ariane5(), veh::ariane5::environment(), ariane_pitch()); }
void BM_gto_type_list(benchmark::State& s) { fly_loop(s, veh::gto_demo::make(), veh::gto_demo::environment(), gto_pitch()); }
void BM_gto_sequence(benchmark::State& s) { fly_loop(s, veh::sequences::gto_demo(), veh::gto_demo::environment(), gto_pitch()); }

BENCHMARK(BM_vls1_type_list)->Name("deck/vls1/type_list")->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", bench::min_of);
BENCHMARK(BM_vls1_sequence)->Name("deck/vls1/sequence")->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", bench::min_of);
BENCHMARK(BM_vls1_selectable)->Name("deck/vls1/sequence_selectable_atmosphere")->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", bench::min_of);
BENCHMARK(BM_ariane5_type_list)->Name("deck/ariane5/type_list")->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", bench::min_of);
BENCHMARK(BM_ariane5_sequence)->Name("deck/ariane5/sequence")->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", bench::min_of);
BENCHMARK(BM_gto_type_list)->Name("deck/gto_demo/type_list")->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", bench::min_of);
BENCHMARK(BM_gto_sequence)->Name("deck/gto_demo/sequence")->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", bench::min_of);

}  // namespace
