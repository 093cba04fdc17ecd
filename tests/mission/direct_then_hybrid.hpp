#pragma once
// The direct method's optimum to a 500 km circular orbit from Alcantara, and the hybrid method's setup from it, for
// VLS-1 and VLS-Alfa: shared by the hybrid tests. The direct solves and both hybrid methods on these two vehicles are
// compiled once, in direct_then_hybrid.cpp (the library test_mission_hybrid and test_mission_hybrid_seeds link),
// not in every suite that runs them.
#include <cstddef>

#include "lvtraj/mission/hybrid.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/vehicles/vls1.hpp"
#include "lvtraj/vehicles/vls_alfa.hpp"

namespace lvtraj::test {

template <class Vehicle, std::size_t CoastIndex>
struct direct_then_hybrid {
  using vehicle_type = Vehicle;
  static constexpr std::size_t coast_index = CoastIndex;
  using problem = mission::max_payload_problem<dynamics::inertial_orbit_plane, Vehicle, atmosphere::us76, CoastIndex>;
  problem direct_problem;
  mission::payload_result<problem> direct;
  mission::hybrid_setup<Vehicle, atmosphere::us76> setup;

  /// Solves the direct method from the paper's Table 3 pitch program at the given payload and coast.
  direct_then_hybrid(Vehicle v, std::size_t coast_phase, double payload_guess, double coast_guess);
};

using vls1_case = direct_then_hybrid<vehicles::vls1::type, vehicles::vls1::coast_index>;
using vls_alfa_case = direct_then_hybrid<vehicles::vls_alfa::type, vehicles::vls_alfa::coast_index>;
extern template struct direct_then_hybrid<vehicles::vls1::type, vehicles::vls1::coast_index>;
extern template struct direct_then_hybrid<vehicles::vls_alfa::type, vehicles::vls_alfa::coast_index>;

/// What mission::hybrid_method and mission::direct_then_polish return on a case's setup.
template <class Case>
using hybrid_result_of = mission::hybrid_result<
    mission::detail::mode_i_problem<dynamics::inertial_orbit_plane, typename Case::vehicle_type, atmosphere::us76, Case::coast_index>,
    mission::detail::mode_ii_problem<dynamics::inertial_orbit_plane, typename Case::vehicle_type, atmosphere::us76, Case::coast_index>>;

/// mission::hybrid_method on the case's setup (first formulation).
hybrid_result_of<vls1_case> hybrid_method(const vls1_case& d, const mission::hybrid_options& o = {});
hybrid_result_of<vls_alfa_case> hybrid_method(const vls_alfa_case& d, const mission::hybrid_options& o = {});
/// mission::direct_then_polish on the case's setup (first formulation).
hybrid_result_of<vls1_case> direct_then_polish(const vls1_case& d, const mission::hybrid_options& o = {});
hybrid_result_of<vls_alfa_case> direct_then_polish(const vls_alfa_case& d, const mission::hybrid_options& o = {});

}  // namespace lvtraj::test
