// `lvtraj optimise DECK` with mission.solver.method "hybrid" or "direct_then_polish" (mission/hybrid.hpp, the paper's
// method as the vls_alfa example runs it): the direct method's optimum, then the costate-free vacuum law from the
// start of the vehicle's free coast, mode (i) (payload fixed, minimum propellant: the margin) and mode (ii) (maximum
// payload, last burn to depletion); "hybrid" starts mode (i) from a particle swarm, "direct_then_polish" from the
// direct optimum's pitch continued into the law (no swarm). Its own translation unit: the swarm and three problem
// types are ~1 min of compile.
#include <chrono>
#include <cstdio>
#include <string>

#include <lvtraj/mission/hybrid.hpp>

#include "direct.hpp"
#include "optimise.hpp"

namespace lvtraj_command {

outcome solve_hybrid(const lvtraj::deck::description& d, example::outputs* out, const std::string& stem, int threads) {
  using namespace lvtraj;
  direct_problem<0>::variables x_direct;
  auto o = direct_outcome<0>(d, out, stem, &x_direct);  // the direct optimum's trajectory is the one written
  if (!o.usable || !o.converged) return o;
  const auto t0 = std::chrono::steady_clock::now();
  const auto p = make_direct_problem<0>(d);
  // the vacuum part starts at the free coast's sub-phase
  const std::size_t coast_phase = p.model().element<0>().free_coast_phase();
  const auto setup = mission::make_hybrid_setup(p, x_direct, coast_phase);
  mission::hybrid_options ho;
  ho.threads = threads;
  ho.bounds.payload_min = d.mission.payload.min;
  ho.bounds.payload_max = d.mission.payload.max;
  if (d.mission.final_burn_min_fraction) ho.bounds.burn_fraction_min = *d.mission.final_burn_min_fraction;
  const bool swarm = d.mission.method == "hybrid";
  const auto h = swarm ? mission::hybrid_method<dynamics::inertial_orbit_plane, 0>(setup, ho)
                       : mission::direct_then_polish<dynamics::inertial_orbit_plane, 0>(setup, ho);
  const char* method = swarm ? "hybrid" : "polish";
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const std::string status_i(to_string(h.mode_i.status)), status_ii(to_string(h.mode_ii.status));
  appendf(o.table, "%-10s %12.2f | mode (i): margin %.3f kg at the direct payload, zero-margin payload %.2f kg (%s) | "
          "mode (ii): payload %.2f kg (%s), residuals %.1e m %.1e %.1e m/s\n",
          method, h.payload_depletion, h.margin, h.payload_zero_margin, status_i.c_str(), h.payload_depletion,
          status_ii.c_str(), h.residuals_ii[0], h.residuals_ii[1], h.residuals_ii[2]);
  const std::string label = d.mission.method + ": ";
  appendf(o.table, "%-48s %.2f (mode (ii)); margin %.3f kg at the direct payload\n", (label + "payload [kg]").c_str(),
          h.payload_depletion, h.margin);
  appendf(o.table, "%-48s %s / %s, %.2f s on %d thread(s)\n", (label + "solver mode (i) / (ii)").c_str(), status_i.c_str(),
          status_ii.c_str(), seconds, threads);
  o.payload = h.payload_depletion;
  o.converged = h.converged();
  o.status = status_ii;
  o.seconds += seconds;
  o.summary[d.mission.method] = {{"payload_kg", h.payload_depletion},
                         {"margin_kg", h.margin},
                         {"payload_zero_margin_kg", h.payload_zero_margin},
                         {"mode_i_status", status_i},
                         {"mode_ii_status", status_ii},
                         {"residuals_mode_ii", {{"radius_m", h.residuals_ii[0]},
                                                {"radial_speed_mps", h.residuals_ii[1]},
                                                {"speed_mps", h.residuals_ii[2]}}},
                         {"swarm_evaluations", h.swarm.evaluations},
                         {"converged", h.converged()},
                         {"seconds", seconds}};
  return o;
}

}  // namespace lvtraj_command
