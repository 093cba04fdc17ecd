#pragma once
/// \file What every speed benchmark shares: VLS-1 (reading (b), the paper's Table 3 pitch program), the flight
/// options (adaptive Dormand-Prince 5(4), rtol = atol = 1e-9), the common regular start (t = 20 s) and states along
/// the flight, built once per process (function-local statics, constructed outside every timed loop).
#include <algorithm>
#include <cstddef>
#include <memory>
#include <vector>
#include <benchmark/benchmark.h>

#include <lvtraj/dynamics/cartesian.hpp>
#include <lvtraj/dynamics/inertial_orbit_plane.hpp>
#include <lvtraj/dynamics/planet_fixed.hpp>
#include <lvtraj/simulate/fly.hpp>
#include <lvtraj/vehicles/vls1.hpp>

#include "baselines/flat_vls1.hpp"
#include "baselines/oo_vls1.hpp"
#include "baselines/trajectory_points.hpp"

namespace bench {

namespace vls1 = lvtraj::vehicles::vls1;
using pitch_type = lvtraj::control::polynomial_pitch;
using env_type = lvtraj::dynamics::environment<lvtraj::atmosphere::us76>;

inline constexpr double flight_tolerance = 1e-9;  ///< rtol = atol of every benchmarked flight

/// VLS-1 in all three implementations, from the pad and from the common start.
struct vls1_setup {
  // lvtraj
  vls1::type vehicle = vls1::make();
  env_type env = vls1::environment();
  pitch_type pitch = vls1::paper_pitch();
  lvtraj::simulate::options options = [] {
    lvtraj::simulate::options o;
    o.relative_tolerance = o.absolute_tolerance = flight_tolerance;
    return o;
  }();
  double t0 = baselines::common_start_time;
  lvtraj::dynamics::cartesian_state start = baselines::vls1_state_at(t0);
  vls1::type resumed = baselines::vls1_resumed(t0);
  lvtraj::simulate::initial_condition ic{t0, start};
  // flat
  flat::vls1_vehicle flat_vehicle = flat::make_vls1();
  flat::vls1_vehicle flat_resumed = [this] {
    const double c[6] = {start.position[0], start.position[1], start.position[2],
                         start.velocity[0], start.velocity[1], start.velocity[2]};
    return flat::resume_vls1(t0, c);
  }();
  flat::flight_options flat_options = [] {
    flat::flight_options o;
    o.rtol = o.atol = flight_tolerance;
    return o;
  }();
  // object-oriented
  oo::LaunchVehicle oo_vehicle = oo::make_vls1();
  oo::LaunchVehicle oo_resumed =
      oo::make_vls1(vls1::paper_payload, vls1::paper_coast, vls1::default_first_stage_exit_area, t0);
  std::unique_ptr<oo::Steering> oo_pitch = oo::make_vls1_pitch();
  oo::SimulationOptions oo_options = [] {
    oo::SimulationOptions o;
    o.relative_tolerance = o.absolute_tolerance = flight_tolerance;
    return o;
  }();
  oo::TrajectorySimulator oo_planet_fixed = oo::make_vls1_simulator("planet_fixed", oo_options);
  oo::TrajectorySimulator oo_cartesian = oo::make_vls1_simulator("cartesian", oo_options);
  oo::CartesianState oo_start{start.position, start.velocity, 0.0};
  // states along the flight: every second from the common start to injection, in every phase
  std::vector<baselines::point> points = baselines::trajectory_points(vehicle, env, pitch, t0, 1.0);
  std::vector<baselines::phase_type> phases = baselines::phases_of(vehicle);
};

/// The fastest repetition: on a shared machine, interference only ever adds time, so the minimum over repetitions is
/// the least disturbed estimate (reported beside Google Benchmark's mean, median and stddev as `_min`).
inline double min_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

inline const vls1_setup& setup() {
  static const vls1_setup s;
  return s;
}

}  // namespace bench
