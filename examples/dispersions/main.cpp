// Monte Carlo dispersion campaign on VLS-Alfa, on the type-list vehicle (vehicles/vls_alfa.hpp): each
// sample disperses the vehicle, its atmosphere and its lift-off and pitch-over, flies the atmospheric ascent on the
// nominal pitch program open-loop and re-targets the upper stage to the same 500 km orbit
// (dispersion/retarget.hpp); the flight performance reserve is the nominal margin minus the margin's (1 - p)
// quantile. `lvtraj dispersions examples/missions/vls_alfa.json` runs the same campaign from the deck (the sequence
// vehicle) and writes the same result file.
//
//   dispersions --samples 1000 --threads 2                      one process (the default)
//   mpirun -np 4 dispersions --samples 100000 --threads 1       over MPI ranks (built when MPI is found)
//
// The runner (chunks, checkpoint and resume, outputs) is apps/support/dispersion_runner: DIR/dispersions.csv
// (every sample, sorted by index: identical for any number of ranks and threads, and after a resume),
// DIR/dispersions.json and three PNG figures.
#include <array>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include <lvtraj/dispersion/nominal.hpp>
#include <lvtraj/dispersion/retarget.hpp>
#include <lvtraj/vehicles/vls_alfa.hpp>

#include "support/dispersion_runner.hpp"

namespace {

using namespace lvtraj;
namespace alfa = vehicles::vls_alfa;
namespace vls1 = vehicles::vls1;
namespace disp = lvtraj::dispersion;
namespace runner = example::dispersion_runner;
using F = dynamics::inertial_orbit_plane;
using units::deg;
constexpr std::size_t profile_nodes = 8;
using evaluator = disp::retargeted_upper_stage<F, alfa::type, atmosphere::us76, alfa::coast_index, profile_nodes>;
using nominal_type = disp::nominal_solution<alfa::type, evaluator::atmosphere_type>;

/// The illustrative 3-sigma dispersions of VLS-Alfa (assumptions: the paper gives none). Relative unless a unit says.
/// examples/missions/vls_alfa.json's `dispersions` section holds the same values.
evaluator::dispersions vls_alfa_dispersions() {
  using D = disp::distribution;
  evaluator::dispersions d;
  const disp::stage_dispersions solid{D::normal_3sigma(0, 0.02), D::normal_3sigma(0, 0.01), D::normal_3sigma(0, 0.005),
                                      D::normal_3sigma(0, 0.02)};
  const disp::stage_dispersions liquid{D::normal_3sigma(0, 0.015), D::normal_3sigma(0, 0.005), D::normal_3sigma(0, 0.003),
                                       D::normal_3sigma(0, 0.015)};
  d.stage = {solid, solid, liquid};
  d.drag = D::normal_3sigma(0, 0.15);
  d.density = D::uniform(-0.03, 0.03);
  d.profile = {{0, 10e3, 20e3, 30e3, 40e3, 50e3, 60e3, 80e3}, {0.03, 0.03, 0.05, 0.06, 0.08, 0.10, 0.12, 0.15}, 15e3};
  d.liftoff_clock = D::normal_3sigma(0, 0.1);     // [s]
  d.pitch_over_time = D::normal_3sigma(0, 0.3);   // [s]
  d.pitch_over_rate = D::normal_3sigma(0, 0.05);
  return d;
}

/// The nominal's inputs: the 500 km orbit, VLS-1's vertical rise, the default bounds and flight options.
/// The re-targeted guidance takes over at the upper stage's ignition (sub-phase 2, after the two solid stages):
/// it steers both burns and the coast. Taking over only at the coast (the hybrid method's split) leaves the first
/// burn's 5800 kg open-loop, and a dispersed first burn then misses the orbit's altitude at its apogee (46 of 100
/// samples, measured).
disp::nominal_inputs nominal_inputs(double reserve_kg) {
  disp::nominal_inputs in;
  in.target = {500e3};
  in.vertical_rise = vls1::vertical_rise;
  in.reserve = reserve_kg;
  in.guidance_phase = 2;
  in.bounds.beta0_min = -20.0 * deg;  // from the upper stage's ignition at 75 km: the first burn climbs
  in.bounds.beta0_max = 70.0 * deg;
  in.bounds.zhat0_min = -6.0;
  in.bounds.zhat0_max = 2.0;
  return in;
}

/// The environment of every flight: Alcantara, US76 (dispersed per sample).
dynamics::environment<evaluator::atmosphere_type> environment() {
  return {earth::spherical(), evaluator::atmosphere_type(atmosphere::us76{}), earth::alcantara()};
}

std::string fingerprint(const runner::settings& s, const nominal_type& n) {
  char buf[512];
  std::snprintf(buf, sizeof buf, "lvtraj dispersions v1 vehicle=vls_alfa seed=%llu samples=%llu payload_kg=%.17g x=%.17g,%.17g,%.17g,%.17g",
                static_cast<unsigned long long>(s.seed), static_cast<unsigned long long>(s.samples), n.payload, n.x[0], n.x[1],
                n.x[2], n.x[3]);
  return buf;
}

}  // namespace

int main(int argc, char** argv) try {
  runner::settings s;
  double reserve_kg = 40.0;
  std::vector<double> levels{0.9, 0.99, 0.9973};
  CLI::App app{"Monte Carlo dispersion campaign on VLS-Alfa with a re-targeted upper stage", "dispersions"};
  std::string out;
  bool no_plots = false;
  runner::add_options(app, s, out, no_plots);
  app.add_option("--reserve-kg", reserve_kg, "campaign payload = the direct method's maximum minus this [kg]")->check(CLI::PositiveNumber);
  app.add_option("--levels", levels, "probabilities of the flight performance reserve")->check(CLI::Range(0.0, 1.0));
  if (const auto stop = runner::parse_command_line(app, argc, argv, "dispersions", "--help lists the options")) return *stop;
  runner::finish(s, out, no_plots);

  const runner::session mpi(argc, argv);
  return mpi.guard("dispersions", [&] {
    const auto in = nominal_inputs(reserve_kg);
    const auto t0 = std::chrono::steady_clock::now();
    std::array<double, nominal_type::packed_size> packed{};
    const std::array<double, 5> x0{200.0, 300.0, 72.57 * deg, 31.47 * deg, -0.08 * deg};  // as examples/vls_alfa
    if (mpi.rank() == 0) packed = disp::solve_nominal<F, alfa::coast_index>(alfa::make(), environment(), in, x0).pack();
    mpi.broadcast(packed);
    // Every rank (rank 0 too, and a single process) builds its evaluator from the numbers: the same bits.
    const auto n = disp::unpack_nominal<alfa::coast_index>(packed, alfa::make(), environment(), in);
    const evaluator e(n.setup, n.x, vls_alfa_dispersions(), s.seed, in.bounds);
    const double nominal_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

    runner::campaign c;
    c.name = "VLS-Alfa dispersions";
    c.stem = "dispersions";
    c.fingerprint = fingerprint(s, n);
    c.columns = e.columns();
    c.margin_column = evaluator::margin_kg;
    c.payload = n.payload;
    c.max_payload = n.max_payload;
    c.nominal_margin = n.margin;
    c.probabilities = levels;
    c.summary["vehicle"] = "VLS-Alfa (5800 + 1100 kg), 500 km circular orbit from Alcantara";
    c.summary["inputs"] = {{"reserve_kg", reserve_kg}};
    c.summary["nominal"] = {{"max_payload_kg", n.max_payload}, {"payload_kg", n.payload}, {"margin_kg", n.margin},
                            {"beta0_deg", n.x[0] / deg}, {"zhat0", n.x[1]}, {"coast_s", n.x[2]}, {"final_burn_s", n.x[3]}};
    c.summary["run"] = {{"nominal_s", nominal_s}};
    c.figures = {{"dispersions_margin.png", "VLS-Alfa: propellant margin after re-targeting", "margin_kg", "", 1.0},
                 {"dispersions_peak_q.png", "VLS-Alfa: peak dynamic pressure", "peak_q_pa", "", 500.0},
                 {"dispersions_margin_vs_upper_isp.png", "VLS-Alfa: margin against the upper-stage Isp deviation", "margin_kg",
                  "d_stage3_isp", 0.0}};
    c.evaluate = runner::evaluate_with(e);
    return runner::run(mpi, s, c);
  });
} catch (const std::exception& ex) {
  std::fprintf(stderr, "dispersions: %s\n", ex.what());
  return 1;
}
