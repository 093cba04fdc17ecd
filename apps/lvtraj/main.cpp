// The `lvtraj` command: vehicles and missions from a JSON mission deck (docs/deck.md), without recompiling.
//   lvtraj fly DECK [--set key=value]...       flies the deck's steering as given and prints the event table;
//   lvtraj optimise DECK [--set key=value]... [--out DIR] [--no-plots]  solves the deck's mission (optimise.cpp: the
//                                              supported shapes), prints the summary and writes JSON, CSV and PNGs;
//   lvtraj sweep DECK --vary key=a:b:n [--vary key=a:b:n] [--set ...] [--out DIR] [--threads N]  a trade study
//                                              (sweep.cpp): payload against one or two deck values, in parallel;
//   lvtraj dispersions DECK [--samples N] [--seed S] [--chunk C] [--threads T] [--out DIR] [--set ...]  the Monte
//                                              Carlo campaign of the deck's dispersions (dispersions.cpp), in one
//                                              process or under mpirun over MPI ranks.
// Exit codes: 0 ok, 1 bad deck or command line, 2 the flight did not reach its end or the optimisation did not converge.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include <lvtraj/deck/build.hpp>
#include <lvtraj/deck/description.hpp>
#include <lvtraj/dynamics/inertial_orbit_plane.hpp>
#include <lvtraj/dynamics/orbital_elements.hpp>
#include <lvtraj/simulate/fly.hpp>

#include "support/dispersion_runner.hpp"
#include "optimise.hpp"
#include "phased.hpp"

namespace {

using namespace lvtraj;

/// Flies the deck's vehicle under `steering` and prints the events and the final orbit; returns the exit code.
template <class Steering>
int fly_and_print(const deck::description& d, const deck::deck_vehicle& v, const deck::deck_environment& env, const Steering& steering) {
  simulate::options o;
  o.relative_tolerance = d.mission.relative_tolerance;
  const auto f = simulate::fly<dynamics::inertial_orbit_plane>(v, env, steering, o);
  const double R = env.planet.radius();
  std::printf("\n%10s  %-16s %-12s %12s %12s %14s %14s\n", "t [s]", "event", "part", "altitude [km]", "speed [m/s]",
              "mass before [kg]", "mass after [kg]");
  for (const auto& e : f.events()) {
    const bool of_part = e.element >= 0;
    std::printf("%10.3f  %-16s %-12s %12.3f %12.3f %14.3f %14.3f\n", e.t, vehicle::to_string(e.kind),
                of_part ? deck::part_name(d.vehicle, e.member).c_str() : "", (e.inertial.position.norm() - R) / 1000.0,
                e.inertial.velocity.norm(), e.mass_before, e.mass_after);
  }
  std::printf("\nstatus: %s at t = %.3f s after %zu steps\n", simulate::to_string(f.status), f.final_time, f.steps);
  if (!f.ok()) return 2;
  const auto el = dynamics::elements_of(f.final_inertial, env.planet);
  std::printf("final orbit: perigee %.3f km, apogee %.3f km, inclination %.4f deg, eccentricity %.6f\n",
              el.perigee_altitude / 1000.0, el.apogee_altitude / 1000.0, units::rad_to_deg(el.inclination), el.eccentricity);
  return 0;
}

int fly(const std::string& file, const std::vector<std::string>& sets) {
  const auto d = lvtraj_command::load(file, sets);
  const auto v = deck::make_vehicle(d.vehicle);
  const auto env = deck::make_environment(d.environment);
  std::printf("%s: %zu stage(s), %zu booster group(s), lift-off mass %.3f kg, payload %.3f kg; steering %s\n", file.c_str(),
              d.vehicle.stages.size(), d.vehicle.booster_groups.size(), v.liftoff_mass(), v.payload_mass,
              d.mission.steering.family.c_str());
  for (const auto& s : sets) std::printf("  --set %s\n", s.c_str());
  if (d.mission.steering.family == "polynomial_pitch") return fly_and_print(d, v, env, deck::polynomial_pitch_of(d.mission.steering, v));
  if (d.mission.steering.family == "angle_table") return fly_and_print(d, v, env, deck::angle_table_of(d.mission.steering));
  if (d.mission.steering.family == deck::phased_family) {
    const auto x0 = lvtraj_command::phased_start(d);
    return fly_and_print(d, v, env, lvtraj_command::phased_steering_of(d, v).law(x0.data(), v, std::nullopt));
  }
  return fly_and_print(d, v, env, deck::plane_table_of(d.mission.steering, d.environment.site));
}

}  // namespace

int main(int argc, char** argv) try {
  CLI::App app{"lvtraj: launch-vehicle trajectories from a JSON mission deck (docs/deck.md)", "lvtraj"};
  app.require_subcommand(1);
  std::string file;
  std::vector<std::string> sets;
  auto* fly_cmd = app.add_subcommand("fly", "fly the deck's steering as given and print the event table");
  fly_cmd->add_option("deck", file, "the mission deck (JSON)")->required();
  fly_cmd->add_option("--set", sets, "override a deck value, key=value: a JSON path (vehicle.stages[1].propellant_kg) or "
                                     "a stage's name (stage2.propellant_kg); repeatable")
      ->allow_extra_args(false);
  auto* optimise_cmd = app.add_subcommand("optimise", "solve the deck's mission (the shapes docs/deck.md lists) and write its summary, trajectory and figures");
  optimise_cmd->add_option("deck", file, "the mission deck (JSON)")->required();
  optimise_cmd->add_option("--set", sets, "override a deck value, key=value (as for fly); repeatable")->allow_extra_args(false);
  lvtraj_command::output_request out;
  std::string out_dir = out.dir.string();
  bool no_plots = false;
  optimise_cmd->add_option("--out", out_dir, "output directory (created if missing): DECK_optimise.json, .csv, _*.png")
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  optimise_cmd->add_flag("--no-plots", no_plots, "do not draw the PNG figures (no gnuplot needed)")->disable_flag_override();
  auto* sweep_cmd = app.add_subcommand("sweep", "a trade study: the optimise solution over one or two deck values, in parallel; "
                                                "writes DECK_sweep.csv, .json and .png (payload against the values)");
  std::vector<std::string> vary;
  int threads = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  sweep_cmd->add_option("deck", file, "the mission deck (JSON)")->required();
  sweep_cmd->add_option("--vary", vary, "key=a:b:n: n equally spaced values from a to b of a deck value (a --set key, e.g. "
                                        "stage2.propellant_kg=5000:9000:9); once or twice (a heat map)")
      ->required()
      ->allow_extra_args(false);
  sweep_cmd->add_option("--set", sets, "override a deck value, key=value (as for fly); repeatable")->allow_extra_args(false);
  sweep_cmd->add_option("--out", out_dir, "output directory (created if missing)")->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
  sweep_cmd->add_flag("--no-plots", no_plots, "do not draw the PNG figure (no gnuplot needed)")->disable_flag_override();
  sweep_cmd->add_option("--threads", threads, "points solved at once (default: the machine's cores)")->check(CLI::Range(1, 1024));
  auto* dispersions_cmd = app.add_subcommand("dispersions", "Monte Carlo campaign of the deck's dispersions (a hybrid deck): the "
                                                            "flight performance reserve; one process, or MPI ranks under mpirun");
  dispersions_cmd->add_option("deck", file, "the mission deck (JSON) with a dispersions section")->required();
  dispersions_cmd->add_option("--set", sets, "override a deck value, key=value (as for fly); repeatable")->allow_extra_args(false);
  example::dispersion_runner::settings campaign;
  campaign.out = "out";
  std::string campaign_out;
  bool campaign_no_plots = false;
  example::dispersion_runner::add_options(*dispersions_cmd, campaign, campaign_out, campaign_no_plots);
  if (const auto stop = example::dispersion_runner::parse_command_line(app, argc, argv, "lvtraj", "--help lists the commands")) return *stop;
  if (*fly_cmd) return fly(file, sets);
  if (*dispersions_cmd) {
    example::dispersion_runner::finish(campaign, campaign_out, campaign_no_plots);
    return lvtraj_command::dispersions(file, sets, campaign, argc, argv);
  }
  if (out_dir.empty()) {
    std::cerr << "lvtraj: --out: expected a directory, got an empty value\n";
    return 1;
  }
  out.dir = out_dir;
  out.plots = !no_plots;
  if (*optimise_cmd) return lvtraj_command::optimise(file, sets, out);
  if (*sweep_cmd) {
    std::vector<lvtraj_command::variation> parameters;
    for (const auto& v : vary) parameters.push_back(lvtraj_command::parse_variation(v));
    return lvtraj_command::sweep(file, sets, parameters, out, threads);
  }
  return 1;
} catch (const lvtraj::deck::deck_error& e) {
  std::cerr << "lvtraj: " << e.what() << '\n';
  return 1;
} catch (const lvtraj::invalid_input& e) {
  std::cerr << "lvtraj: " << e.what() << '\n';
  return 1;
} catch (const std::exception& e) {  // an output that cannot be written (io::output_error), gnuplot missing or failing
  std::cerr << "lvtraj: " << e.what() << '\n';
  return 1;
}
