// Exact derivatives of the hybrid method's problems (mission/sensitivity.hpp): the vacuum flight resumed from the
// coast start under the costate-free law (mode (i)), and the same after the atmospheric flight flown again for each
// payload (mode (ii)), against central differences of whole flights: VLS-1, VLS-Alfa, and VLS-Alfa from its deck
// (a sequence vehicle, whose free coast was once seeded in the wrong sub-phase: a zero derivative, no mismatch).
#include <gtest/gtest.h>

#include <array>
#include <string>

#include "central_differences.hpp"
#include "lvtraj/deck/build.hpp"
#include "lvtraj/deck/parse.hpp"
#include "lvtraj/mission/hybrid.hpp"
#include "lvtraj/mission/max_payload.hpp"
#include "lvtraj/optimize/feasibility.hpp"
#include "lvtraj/vehicles/vls1.hpp"
#include "lvtraj/vehicles/vls_alfa.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;
using first = dynamics::inertial_orbit_plane;
using derivative_checks::expect_central_differences_agree;
namespace alfa = vehicles::vls_alfa;
template <class Vehicle, class Atmosphere, std::size_t CoastIndex>
using direct_problem = mission::max_payload_problem<first, Vehicle, Atmosphere, CoastIndex>;
template <class Vehicle, class Atmosphere, std::size_t CoastIndex>
using mode_i = mission::min_propellant_problem<first, Vehicle, Atmosphere, CoastIndex>;
template <class Vehicle, class Atmosphere, std::size_t CoastIndex>
using mode_ii = mission::max_payload_depletion_problem<first, Vehicle, Atmosphere, CoastIndex>;

/// The hybrid setup at a point of the direct method (payload, coast and the paper's Table 3 pitch program unless
/// given), flights at rtol 1e-12, to a 500 km circular orbit.
template <std::size_t CoastIndex, class Vehicle, class Atmosphere>
mission::hybrid_setup<Vehicle, Atmosphere> setup_at(Vehicle v, dynamics::environment<Atmosphere> env, std::size_t coast_phase,
                                                    double payload, double coast,
                                                    std::array<double, 3> beta_deg = {72.57, 31.47, -0.08}) {
  simulate::options o;
  o.relative_tolerance = o.absolute_tolerance = 1e-12;
  const direct_problem<Vehicle, Atmosphere, CoastIndex> direct(std::move(v), std::move(env), {500e3}, vls1::vertical_rise, o);
  typename direct_problem<Vehicle, Atmosphere, CoastIndex>::variables x;
  x << payload, coast, beta_deg[0] * deg, beta_deg[1] * deg, beta_deg[2] * deg;
  return mission::make_hybrid_setup(direct, x, coast_phase);
}

/// Mode (i) at a point off the optimum, with the burn cut off before depletion, so that every variable moves the
/// injection state; steps 1e-3 rad, 1e-2, 1 s, 1 s.
template <std::size_t CoastIndex, class Vehicle, class Atmosphere>
void expect_mode_i_agrees(const mission::hybrid_setup<Vehicle, Atmosphere>& setup, double coast) {
  using problem = mode_i<Vehicle, Atmosphere, CoastIndex>;
  const problem p(setup, setup.vehicle.payload_mass);
  typename problem::variables x, h;
  x << 5.0 * deg, -1.2, coast, 0.95 * p.full_burn();
  h << 1e-3, 1e-2, 1.0, 1.0;
  expect_central_differences_agree(p, x, h);
  // Its feasibility problem (the hybrid method's Newton shooting) hands on the same Jacobian, with f = 0.
  using exact = mission::with_flight_derivatives<problem>;
  const exact pe(p);
  const optimize::feasibility_problem<exact> shooting(pe);
  static_assert(optimize::provides_derivatives<optimize::feasibility_problem<exact>>);
  typename exact::variables g;
  optimize::stacked_jacobian<exact> J;
  ASSERT_TRUE(shooting.derivatives(x, g, J));
  EXPECT_EQ(g, exact::variables::Zero());
  EXPECT_EQ(J, mission::differentiate(p, x).jacobian);  // the same replay: bit for bit
  EXPECT_FALSE(exact(p, false).derivatives(x, g, J));  // switched off: the optimiser takes finite differences
}
/// Mode (ii) likewise; steps 1 kg, 1e-3 rad, 1e-2, 1 s.
template <std::size_t CoastIndex, class Vehicle, class Atmosphere>
void expect_mode_ii_agrees(const mission::hybrid_setup<Vehicle, Atmosphere>& setup, double coast) {
  using problem = mode_ii<Vehicle, Atmosphere, CoastIndex>;
  const problem p(setup);
  typename problem::variables x, h;
  x << setup.vehicle.payload_mass, 5.0 * deg, -1.2, coast;
  h << 1.0, 1e-3, 1e-2, 1.0;
  expect_central_differences_agree(p, x, h);
}

/// VLS-Alfa as `lvtraj optimise` flies it (examples/missions/vls_alfa.json): one sequence element whose free coast
/// is its sub-phase 3 (not a restartable stage's second), in the run-time atmosphere; at the deck's direct optimum.
auto deck_setup() {
  const auto d = deck::load(std::string(LVTRAJ_SOURCE_DIR) + "/examples/missions/vls_alfa.json");
  const auto v = deck::make_vehicle(d.vehicle);
  const std::size_t coast_phase = v.element<0>().free_coast_phase();
  return setup_at<0>(v, deck::make_environment(d.environment), coast_phase, 163.37, 289.37, {69.93, 40.68, 42.80});
}

// Tolerance: the required 1e-5 relative on every component, as tests/mission/sensitivity_test.cpp (the central
// differences' truncation and the flights' noise at rtol 1e-12 over h are what is left of it). Measured: at most
// 6e-7 (VLS-1, d c / d T, the cut-off).
TEST(HybridFlightSensitivities, ModeIMatchesCentralDifferences) {
  expect_mode_i_agrees<vls1::coast_index>(setup_at<vls1::coast_index>(vls1::make(), vls1::environment(), 3, 270.5, 347.71), 347.71);
  expect_mode_i_agrees<alfa::coast_index>(
      setup_at<alfa::coast_index>(alfa::make(), vls1::environment(), alfa::coast_phase, 200.0, 300.0), 300.0);
  expect_mode_i_agrees<0>(deck_setup(), 289.37);
}

// The payload's derivatives run through the atmospheric flight (lift-off mass), its hand-over state at the coast
// start and z_0's dependence on that state into the vacuum flight. Same tolerance; measured: at most 1.3e-8 (VLS-1).
TEST(HybridFlightSensitivities, ModeIIMatchesCentralDifferences) {
  expect_mode_ii_agrees<vls1::coast_index>(setup_at<vls1::coast_index>(vls1::make(), vls1::environment(), 3, 270.5, 347.71), 347.71);
  expect_mode_ii_agrees<alfa::coast_index>(
      setup_at<alfa::coast_index>(alfa::make(), vls1::environment(), alfa::coast_phase, 200.0, 300.0), 300.0);
  expect_mode_ii_agrees<0>(deck_setup(), 289.37);
}

}  // namespace
