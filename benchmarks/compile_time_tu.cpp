// The translation unit whose compilation benchmarks/compile_time.sh times: the whole library through the
// umbrella header, and one mission instantiated -- the VLS-1 direct method (max_payload_problem + maximise_payload)
// in the 1st formulation, which pulls in the vehicle type list, US76, the polynomial pitch program, the simulator with
// its Cartesian start-up chart machinery, odeint's Dormand-Prince 5(4) and the gradient-projection optimiser.
#include <lvtraj/lvtraj.hpp>

int main() {
  using namespace lvtraj;
  namespace vls1 = vehicles::vls1;
  using problem =
      mission::max_payload_problem<dynamics::inertial_orbit_plane, vls1::type, atmosphere::us76, vls1::coast_index>;
  const problem p(vls1::make(), vls1::environment(), {500e3}, vls1::vertical_rise);
  problem::variables x0;
  x0 << vls1::paper_payload, vls1::paper_coast, 72.57 * units::deg, 31.47 * units::deg, -0.08 * units::deg;
  const auto r = mission::maximise_payload(p, x0);
  return r.converged() ? 0 : 1;
}
