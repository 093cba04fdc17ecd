// The hybrid tests' direct solves and hybrid methods on VLS-1 and VLS-Alfa (direct_then_hybrid.hpp), compiled once.
#include "direct_then_hybrid.hpp"

#include <utility>

namespace lvtraj::test {

template <class Vehicle, std::size_t CoastIndex>
direct_then_hybrid<Vehicle, CoastIndex>::direct_then_hybrid(Vehicle v, std::size_t coast_phase, double payload_guess,
                                                            double coast_guess)
    : direct_problem(std::move(v), vehicles::vls1::environment(), {500e3}, vehicles::vls1::vertical_rise),
      direct(mission::maximise_payload(direct_problem, [&] {
        typename problem::variables x;
        x << payload_guess, coast_guess, 72.57 * units::deg, 31.47 * units::deg, -0.08 * units::deg;
        return x;
      }())),
      setup(mission::make_hybrid_setup(direct_problem, direct.x, coast_phase)) {}

template struct direct_then_hybrid<vehicles::vls1::type, vehicles::vls1::coast_index>;
template struct direct_then_hybrid<vehicles::vls_alfa::type, vehicles::vls_alfa::coast_index>;

using first = dynamics::inertial_orbit_plane;

hybrid_result_of<vls1_case> hybrid_method(const vls1_case& d, const mission::hybrid_options& o) {
  return mission::hybrid_method<first, vls1_case::coast_index>(d.setup, o);
}
hybrid_result_of<vls_alfa_case> hybrid_method(const vls_alfa_case& d, const mission::hybrid_options& o) {
  return mission::hybrid_method<first, vls_alfa_case::coast_index>(d.setup, o);
}
hybrid_result_of<vls1_case> direct_then_polish(const vls1_case& d, const mission::hybrid_options& o) {
  return mission::direct_then_polish<first, vls1_case::coast_index>(d.setup, o);
}
hybrid_result_of<vls_alfa_case> direct_then_polish(const vls_alfa_case& d, const mission::hybrid_options& o) {
  return mission::direct_then_polish<first, vls_alfa_case::coast_index>(d.setup, o);
}

}  // namespace lvtraj::test
