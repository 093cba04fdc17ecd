// `lvtraj dispersions DECK`: the Monte Carlo campaign of a hybrid deck (mission.solver.method "hybrid", a restartable
// last stage) with the deck's `dispersions` section (docs/deck.md), on the deck's sequence vehicle: the nominal
// (dispersion/nominal.hpp: the direct method's maximum payload, the fixed-payload pitch program at that less the
// deck's reserve, mode (i) from the last stage's ignition), then every sample re-targeted from there
// (dispersion/retarget.hpp), run by apps/support/dispersion_runner (one process, or MPI ranks under mpirun).
// Its own translation unit: the problems on the dispersed atmosphere are ~1 min of compile.
#include <array>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <lvtraj/deck/dispersions.hpp>
#include <lvtraj/deck/parse.hpp>
#include <lvtraj/dispersion/nominal.hpp>
#include <lvtraj/dispersion/retarget.hpp>

#include "support/dispersion_runner.hpp"
#include "direct.hpp"
#include "optimise.hpp"

namespace lvtraj_command {

lvtraj::deck::description load(const std::string& file, const std::vector<std::string>& sets) {
  return lvtraj::deck::load(file, sets);
}

namespace {

using namespace lvtraj;
namespace disp = lvtraj::dispersion;
namespace runner = example::dispersion_runner;
using F = dynamics::inertial_orbit_plane;
using evaluator = disp::retargeted_upper_stage<F, deck::deck_vehicle, atmosphere::selectable, 0, deck::max_profile_nodes>;
using nominal_type = disp::nominal_solution<deck::deck_vehicle, evaluator::atmosphere_type>;

/// Refuses a deck the campaign cannot run, by its JSON path (before any flight).
void require_dispersible(const deck::description& d) {
  require_supported(d);
  if (!d.dispersions) throw deck::deck_error("dispersions", "dispersions: missing (must be an object: the campaign's dispersions, docs/deck.md)");
  if (d.mission.method != "hybrid")
    deck::fail("mission.solver.method", d.mission.method, "\"hybrid\" (lvtraj dispersions re-targets the upper stage by the hybrid method's mode (i))");
  const auto& v = d.vehicle;
  const std::string last = "vehicle.stages[" + std::to_string(v.stages.size() - 1) + "]";
  if (!v.stages.back().restart)
    throw deck::deck_error(last + ".restart", last + ".restart: missing (lvtraj dispersions needs a restartable last stage: "
                                                     "the re-targeted guidance steers its two burns and its coast)");
  if (v.free_coast_stage >= 0 && v.free_coast_stage != static_cast<int>(v.stages.size()) - 1)
    deck::fail("vehicle.free_coast_stage", v.free_coast_stage, std::to_string(v.stages.size() - 1) + ", the restartable last stage (lvtraj dispersions re-targets its coast)");
  if (!v.booster_groups.empty())
    throw deck::deck_error("vehicle.booster_groups", "vehicle.booster_groups: " + std::to_string(v.booster_groups.size()) +
                                                         " group(s) (must be absent or empty: lvtraj dispersions does not model booster dispersions)");
}

disp::nominal_inputs nominal_inputs_of(const deck::description& d, const deck::deck_vehicle& v) {
  const auto& m = d.mission;
  const auto& dd = *d.dispersions;
  disp::nominal_inputs in;
  in.target = {m.target.altitude};
  in.vertical_rise = m.steering.vertical_rise;
  in.flight = lvtraj::deck::flight_options_of(d);
  in.direct = direct_bounds_of(d);
  in.reserve = dd.reserve;
  if (m.final_burn_min_fraction) in.final_burn_min_fraction = in.bounds.burn_fraction_min = *m.final_burn_min_fraction;
  in.guidance_phase = deck::last_stage_ignition_phase(v);
  in.bounds.beta0_min = dd.beta0_min;
  in.bounds.beta0_max = dd.beta0_max;
  in.bounds.zhat0_min = dd.zhat0_min;
  in.bounds.zhat0_max = dd.zhat0_max;
  in.bounds.payload_min = m.payload.min;
  in.bounds.payload_max = m.payload.max;
  return in;
}

}  // namespace

int dispersions(const std::string& file, const std::vector<std::string>& sets, const runner::settings& s, int argc, char** argv) {
  deck::json j = deck::read_json(file);
  for (const auto& o : sets) deck::apply_override(j, o);
  const auto d = deck::parse(j);
  require_dispersible(d);
  const auto v = deck::make_vehicle(d.vehicle);
  const auto air = deck::make_environment(d.environment);
  const dynamics::environment<evaluator::atmosphere_type> env{air.planet, evaluator::atmosphere_type(air.atmosphere), air.site,
                                                             air.greenwich_sidereal_angle};
  const auto in = nominal_inputs_of(d, v);
  const auto dispersion_set = deck::make_dispersions(*d.dispersions);
  const auto x = direct_start<0>(d);
  const std::array<double, 5> x0{x[0], x[1], x[2], x[3], x[4]};
  const std::string stem = std::filesystem::path(file).stem().string();

  const runner::session mpi(argc, argv);
  return mpi.guard("lvtraj", [&] {
    const auto t0 = std::chrono::steady_clock::now();
    std::array<double, nominal_type::packed_size> packed{};
    if (mpi.rank() == 0) {
      try {
        packed = disp::solve_nominal<F, 0>(v, env, in, x0).pack();
      } catch (const disp::nominal_error& e) {
        if (mpi.ranks() > 1) throw;
        std::fprintf(stderr, "lvtraj: %s: %s\n", file.c_str(), e.what());
        return 2;  // the optimisation did not converge
      }
    }
    mpi.broadcast(packed);
    // Every rank (rank 0 too, and a single process) builds its evaluator from the numbers: the same bits.
    const auto n = disp::unpack_nominal<0>(packed, v, env, in);
    const evaluator e(n.setup, n.x, dispersion_set, s.seed, in.bounds);
    const double nominal_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    runner::campaign c;
    c.name = file + " dispersions";
    c.stem = stem + "_dispersions";
    char fp[512];
    std::snprintf(fp, sizeof fp, "lvtraj dispersions v1 deck=%016llx seed=%llu samples=%llu payload_kg=%.17g x=%.17g,%.17g,%.17g,%.17g",
                  static_cast<unsigned long long>(runner::fnv1a(j.dump())), static_cast<unsigned long long>(s.seed),
                  static_cast<unsigned long long>(s.samples), n.payload, n.x[0], n.x[1], n.x[2], n.x[3]);
    c.fingerprint = fp;
    c.columns = e.columns();
    c.margin_column = evaluator::margin_kg;
    c.payload = n.payload;
    c.max_payload = n.max_payload;
    c.nominal_margin = n.margin;
    c.probabilities = d.dispersions->probabilities;
    c.summary["deck"] = file;
    c.summary["overrides"] = sets;
    c.summary["inputs"] = {{"reserve_kg", d.dispersions->reserve}};
    c.summary["nominal"] = {{"max_payload_kg", n.max_payload}, {"payload_kg", n.payload}, {"margin_kg", n.margin},
                            {"beta0_deg", units::rad_to_deg(n.x[0])}, {"zhat0", n.x[1]}, {"coast_s", n.x[2]}, {"final_burn_s", n.x[3]},
                            {"guidance_phase", in.guidance_phase}};
    c.summary["run"] = {{"nominal_s", nominal_s}};
    const std::string upper_isp = "d_stage" + std::to_string(d.vehicle.stages.size()) + "_isp";
    c.figures = {{c.stem + "_margin.png", stem + ": propellant margin after re-targeting", "margin_kg", "", 1.0},
                 {c.stem + "_peak_q.png", stem + ": peak dynamic pressure", "peak_q_pa", "", 500.0},
                 {c.stem + "_margin_vs_upper_isp.png", stem + ": margin against the upper-stage Isp deviation", "margin_kg", upper_isp, 0.0}};
    c.evaluate = runner::evaluate_with(e);
    return runner::run(mpi, s, c);
  });
}

}  // namespace lvtraj_command
