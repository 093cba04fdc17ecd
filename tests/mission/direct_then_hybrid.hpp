#pragma once
// The direct method's optimum to a 500 km circular orbit from Alcantara, and the hybrid method's setup from it:
// shared by the hybrid tests.
#include <cstddef>
#include <utility>

#include "lvtraj/mission/hybrid.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/vehicles/vls_alfa.hpp"

namespace lvtraj::test {

template <class Vehicle, std::size_t CoastIndex>
struct direct_then_hybrid {
  using problem = mission::max_payload_problem<dynamics::inertial_orbit_plane, Vehicle, atmosphere::us76, CoastIndex>;
  problem direct_problem;
  mission::payload_result<problem> direct;
  mission::hybrid_setup<Vehicle, atmosphere::us76> setup;

  direct_then_hybrid(Vehicle v, std::size_t coast_phase, double payload_guess, double coast_guess)
      : direct_problem(std::move(v), vehicles::vls1::environment(), {500e3}, vehicles::vls1::vertical_rise),
        direct(mission::maximise_payload(direct_problem, start(payload_guess, coast_guess))),
        setup(mission::make_hybrid_setup(direct_problem, direct.x, coast_phase)) {}

  static typename problem::variables start(double payload, double coast) {
    typename problem::variables x;
    x << payload, coast, 72.57 * units::deg, 31.47 * units::deg, -0.08 * units::deg;
    return x;
  }
};

}  // namespace lvtraj::test
