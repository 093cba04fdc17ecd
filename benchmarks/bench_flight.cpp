// Full VLS-1 flights per second (adaptive Dormand-Prince 5(4), rtol = atol = 1e-9, to injection):
//   flight/common/... : the comparable flights -- lvtraj (each formulation), flat and OO from the same regular state
//                       at t = 20 s (after the vertical rise and lvtraj's planet-fixed start-up chart);
//   flight/pad/...    : each implementation's own complete flight from the pad (t = 0), through the Cartesian
//                       start-up chart where the planet-fixed formulation needs it;
//   flight/dense/...  : lvtraj from the pad with dense output (1 Hz samples);
//   flight/pad_odeint/...: lvtraj from the pad under odeint's step-size control (steps across the
//                       atmosphere's kinks): the baseline of flight/pad/lvtraj in the same run;
//   flight/pair/...   : lvtraj from the pad with Dormand-Prince 5(4) or Fehlberg 7(8), rtol = atol = 10^-arg.
// Counters per flight: right-hand side evaluations, accepted and rejected steps.
#include <cmath>

#include "common.hpp"

namespace {

using namespace bench;
namespace dyn = lvtraj::dynamics;

void set_counters(benchmark::State& state, std::size_t rhs, std::size_t steps, std::size_t rejected) {
  state.SetItemsProcessed(state.iterations());
  state.counters["rhs_per_flight"] = static_cast<double>(rhs);
  state.counters["steps"] = static_cast<double>(steps);
  state.counters["rejected"] = static_cast<double>(rejected);
  // right-hand sides per second inside the flights (includes the stepper's and the loop's own work)
  state.counters["rhs_rate"] = benchmark::Counter(static_cast<double>(rhs) * static_cast<double>(state.iterations()),
                                                  benchmark::Counter::kIsRate);
}

/// Times lvtraj flights `fly()`, with the counters of one.
template <class Fly>
void time_lvtraj_flights(benchmark::State& state, Fly fly) {
  std::size_t rhs = 0, steps = 0, rejected = 0, samples = 0;
  for (auto _ : state) {
    auto res = fly();
    benchmark::DoNotOptimize(res);
    if (!res.ok()) state.SkipWithError("flight failed");
    rhs = res.rhs_evaluations;
    steps = res.steps;
    rejected = res.rejected_steps;
    samples = res.samples.size();
  }
  set_counters(state, rhs, steps, rejected);
  if (samples > 0) state.counters["samples"] = static_cast<double>(samples);
}

/// odeint's step control: its own step adjuster, steps across the atmosphere's kinks, the Cartesian start-up chart
/// left at 5 m/s.
lvtraj::simulate::options before_issue12(lvtraj::simulate::options o) {
  o.controller = lvtraj::simulate::step_control::odeint;
  o.land_on_atmosphere_kinks = false;
  o.planet_fixed_min_horizontal_speed = 5.0;
  return o;
}

template <class F, bool FromPad, bool Dense = false, bool Before12 = false>
void BM_flight_lvtraj(benchmark::State& state) {
  const auto& s = setup();
  lvtraj::simulate::options o = Before12 ? before_issue12(s.options) : s.options;
  if (Dense) o.sample_interval = 1.0;
  time_lvtraj_flights(state, [&] {
    return FromPad ? lvtraj::simulate::fly<F>(s.vehicle, s.env, s.pitch, o)
                   : lvtraj::simulate::fly<F>(s.resumed, s.env, s.pitch, o, s.ic);
  });
}
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::cartesian, false)->Name("flight/common/lvtraj/cartesian")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::inertial_orbit_plane, false)
    ->Name("flight/common/lvtraj/inertial_orbit_plane")->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::planet_fixed, false)->Name("flight/common/lvtraj/planet_fixed")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

void BM_flight_flat(benchmark::State& state, bool from_pad) {
  const auto& s = setup();
  const flat::vls1_vehicle& v = from_pad ? s.flat_vehicle : s.flat_resumed;
  std::size_t rhs = 0, steps = 0, rejected = 0;
  for (auto _ : state) {
    auto res = flat::fly(v, s.flat_options);
    benchmark::DoNotOptimize(res);
    if (res.st != flat::status::ok) state.SkipWithError("flight failed");
    rhs = res.rhs_evaluations;
    steps = res.steps;
    rejected = res.rejected_steps;
  }
  set_counters(state, rhs, steps, rejected);
}
BENCHMARK_CAPTURE(BM_flight_flat, common, false)->Name("flight/common/flat/planet_fixed")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

void BM_flight_oo(benchmark::State& state, bool from_pad, bool cartesian) {
  const auto& s = setup();
  const oo::TrajectorySimulator& sim = cartesian ? s.oo_cartesian : s.oo_planet_fixed;
  std::size_t rhs = 0, steps = 0, rejected = 0;
  for (auto _ : state) {
    auto res = from_pad ? sim.fly(s.oo_vehicle, *s.oo_pitch) : sim.fly(s.oo_resumed, *s.oo_pitch, s.t0, &s.oo_start);
    benchmark::DoNotOptimize(res);
    if (res.status != oo::FlightStatus::ok) state.SkipWithError("flight failed");
    rhs = res.rhs_evaluations;
    steps = res.steps;
    rejected = res.rejected_steps;
  }
  set_counters(state, rhs, steps, rejected);
}
BENCHMARK_CAPTURE(BM_flight_oo, common, false, false)->Name("flight/common/oo/planet_fixed")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::cartesian, true)->Name("flight/pad/lvtraj/cartesian")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::inertial_orbit_plane, true)->Name("flight/pad/lvtraj/inertial_orbit_plane")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::planet_fixed, true)->Name("flight/pad/lvtraj/planet_fixed")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
BENCHMARK_CAPTURE(BM_flight_flat, pad, true)->Name("flight/pad/flat/planet_fixed")->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_CAPTURE(BM_flight_oo, pad, true, false)->Name("flight/pad/oo/planet_fixed")->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_CAPTURE(BM_flight_oo, pad_cartesian, true, true)->Name("flight/pad/oo/cartesian")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::cartesian, true, false, true)->Name("flight/pad_odeint/lvtraj/cartesian")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::inertial_orbit_plane, true, false, true)
    ->Name("flight/pad_odeint/lvtraj/inertial_orbit_plane")->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::planet_fixed, true, false, true)
    ->Name("flight/pad_odeint/lvtraj/planet_fixed")->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

// Does the higher-order pair fly VLS-1 in fewer right-hand sides? From the pad, rtol = atol = 10^-arg.
template <class F, class Stepper>
void BM_flight_pair(benchmark::State& state) {
  const auto& s = setup();
  lvtraj::simulate::options o = s.options;
  o.relative_tolerance = o.absolute_tolerance = std::pow(10.0, -static_cast<double>(state.range(0)));
  time_lvtraj_flights(state, [&] { return lvtraj::simulate::fly<F, Stepper>(s.vehicle, s.env, s.pitch, o); });
}
BENCHMARK_TEMPLATE(BM_flight_pair, dyn::cartesian, lvtraj::simulate::dormand_prince5)
    ->Name("flight/pair/dopri5/cartesian")->DenseRange(9, 12)->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_pair, dyn::cartesian, lvtraj::simulate::fehlberg78)
    ->Name("flight/pair/fehlberg78/cartesian")->DenseRange(9, 12)->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_pair, dyn::planet_fixed, lvtraj::simulate::dormand_prince5)
    ->Name("flight/pair/dopri5/planet_fixed")->DenseRange(9, 12)->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_pair, dyn::planet_fixed, lvtraj::simulate::fehlberg78)
    ->Name("flight/pair/fehlberg78/planet_fixed")->DenseRange(9, 12)->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);

BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::cartesian, true, true)->Name("flight/dense/lvtraj/cartesian")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::inertial_orbit_plane, true, true)
    ->Name("flight/dense/lvtraj/inertial_orbit_plane")->Unit(benchmark::kMicrosecond)
    ->ComputeStatistics("min", min_of);
BENCHMARK_TEMPLATE(BM_flight_lvtraj, dyn::planet_fixed, true, true)->Name("flight/dense/lvtraj/planet_fixed")
    ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);

}  // namespace
