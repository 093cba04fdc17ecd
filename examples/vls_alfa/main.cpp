// VLS-Alfa against VLS-1 to the same 500 km circular orbit from Alcantara, by the hybrid method (direct method
// through the atmosphere, costate-free law in vacuum, PSO + polish); prints both payloads and the gain, writes
// the data and the figures of the paper's Fig. 9 (relative velocity and altitude against time, both vehicles).
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include <lvtraj/lvtraj.hpp>
#include <lvtraj/mission/hybrid.hpp>
#include <lvtraj/vehicles/vls_alfa.hpp>

#include "../common/report.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
namespace alfa = vehicles::vls_alfa;
using F = dynamics::inertial_orbit_plane;
using units::deg;

const char* usage =
    "usage: vls_alfa [--out DIR] [--json PATH] [--no-plots] [--set key=value ...]\n"
    "  keys: threads, seed, swarm, iterations, target_altitude_km, upper_dry_mass_kg (VLS-Alfa)\n";

struct settings {
  mission::hybrid_options hybrid{};
  double target_km = 500.0;
  double upper_dry = alfa::upper_dry_mass;
};

struct outcome {
  std::string name;
  double direct = 0, margin = 0, depletion = 0, zero_margin = 0, seconds = 0;
  std::array<double, 3> residuals{};
  bool converged = false;
  nlohmann::json json;
  std::filesystem::path csv;
};

template <std::size_t CoastIndex, class Vehicle>
outcome run(const std::string& name, Vehicle v, std::size_t coast_phase, double payload_guess, double coast_guess,
            const settings& s, const std::filesystem::path& out_dir) {
  const auto t0 = std::chrono::steady_clock::now();
  using P = mission::max_payload_problem<F, Vehicle, atmosphere::us76, CoastIndex>;
  const P direct_problem(std::move(v), vls1::environment(), {s.target_km * 1000.0}, vls1::vertical_rise);
  typename P::variables x0;
  x0 << payload_guess, coast_guess, 72.57 * deg, 31.47 * deg, -0.08 * deg;
  const auto direct = mission::maximise_payload(direct_problem, x0);
  const auto setup = mission::make_hybrid_setup(direct_problem, direct.x, coast_phase);
  const bool tty = isatty(fileno(stderr)) != 0;  // a progress line only on a terminal
  const auto h = mission::hybrid_method<F, CoastIndex>(setup, s.hybrid, [&](int it, double best, double viol) {
    if (tty && it % 10 == 0)
      std::fprintf(stderr, "\r%-28s PSO iteration %4d: propellant %.3f kg, violation %.2e   ", name.c_str(), it, best, viol);
  });
  if (tty) std::fprintf(stderr, "\r%100s\r", "");
  if (!h.converged()) std::printf("%s:\n  mode (i):  %s\n  mode (ii): %s\n", name.c_str(), h.mode_i.message().c_str(), h.mode_ii.message().c_str());
  outcome o;
  o.name = name;
  o.direct = direct.payload;
  o.margin = h.margin;
  o.depletion = h.payload_depletion;
  o.zero_margin = h.payload_zero_margin;
  o.residuals = h.residuals_ii;
  o.converged = direct.converged() && h.converged();
  o.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  simulate::options dense;
  dense.sample_interval = 1.0;
  const auto [lower, upper] = mission::fly_hybrid<F, CoastIndex>(setup, h.mode_ii.x, dense);
  std::vector<simulate::sample> samples(lower.samples.begin(), lower.samples.end());
  samples.insert(samples.end(), upper.samples.begin(), upper.samples.end());
  std::string file = name;
  for (auto& ch : file) ch = std::isalnum(static_cast<unsigned char>(ch)) ? static_cast<char>(std::tolower(ch)) : '_';
  o.csv = out_dir / (file + ".csv");
  example::write_csv(o.csv, samples);

  const auto& x = h.mode_ii.x;
  o.json = {{"vehicle", name},
            {"direct", {{"payload_kg", direct.payload}, {"t_coast_s", direct.coast}, {"beta1_deg", direct.beta[0] / deg},
                        {"beta2_deg", direct.beta[1] / deg}, {"beta3_deg", direct.beta[2] / deg},
                        {"status", std::string(to_string(direct.summary.status))}}},
            {"hybrid",
             {{"mode_i_fixed_payload", {{"payload_kg", direct.payload}, {"margin_kg", h.margin},
                                        {"propellant_used_kg", h.propellant_used},
                                        {"beta0_deg", h.mode_i.x[0] / deg}, {"zhat0", h.mode_i.x[1]},
                                        {"t_coast_s", h.mode_i.x[2]}, {"final_burn_s", h.mode_i.x[3]},
                                        {"status", std::string(to_string(h.mode_i.status))},
                                        {"pso", {{"iterations", h.swarm.iterations}, {"evaluations", h.swarm.evaluations},
                                                 {"violation", h.swarm.violation}}},
                                        {"zero_margin_payload_kg", h.payload_zero_margin}}},
              {"mode_ii_depletion", {{"payload_kg", x[0]}, {"beta0_deg", x[1] / deg}, {"zhat0", x[2]}, {"t_coast_s", x[3]},
                                     {"residuals", {{"radius_m", h.residuals_ii[0]}, {"radial_speed_mps", h.residuals_ii[1]},
                                                    {"speed_mps", h.residuals_ii[2]}}},
                                     {"status", std::string(to_string(h.mode_ii.status))}}}}},
            {"wall_time_s", o.seconds}};
  return o;
}

}  // namespace

int main(int argc, char** argv) try {
  auto args = example::cli::parse(argc, argv, usage);
  settings s;
  double threads = 2, seed = static_cast<double>(s.hybrid.seed), swarm = s.hybrid.swarm_size, iterations = s.hybrid.max_iterations;
  args.apply("threads", threads);
  args.apply("seed", seed);
  args.apply("swarm", swarm);
  args.apply("iterations", iterations);
  args.apply("target_altitude_km", s.target_km);
  args.apply("upper_dry_mass_kg", s.upper_dry);
  args.check_all_used();
  s.hybrid.threads = static_cast<int>(threads);
  s.hybrid.seed = static_cast<std::uint64_t>(seed);
  s.hybrid.swarm_size = static_cast<int>(swarm);
  s.hybrid.max_iterations = static_cast<int>(iterations);

  std::printf("VLS-1 and VLS-Alfa to a %.0f km circular orbit from Alcantara: hybrid method (PSO %d particles, %d threads)\n",
              s.target_km, s.hybrid.swarm_size, s.hybrid.threads);
  std::vector<outcome> rows;
  rows.push_back(run<vls1::coast_index>("VLS-1", vls1::make(vls1::reading::pressure_thrust), 3, 270.5, 347.71, s, args.out_dir));
  for (const auto reading : {alfa::reading::from_text, alfa::reading::as_printed}) {
    auto v = alfa::make(reading);
    v.template element<alfa::coast_index>().stage.structure_.dry_mass = s.upper_dry;
    rows.push_back(run<alfa::coast_index>(std::string("VLS-Alfa ") + alfa::to_string(reading), v, alfa::coast_phase, 200.0,
                                          300.0, s, args.out_dir));
  }
  std::printf("\n%-38s | %12s | %14s | %14s | %14s | %-28s | %5s\n", "vehicle", "direct [kg]", "(i) margin [kg]",
              "(i) payload[kg]", "(ii) payload", "(ii) residuals dr, du, dv", "time");
  bool ok = true;
  nlohmann::json js;
  for (const auto& r : rows) {
    std::printf("%-38s | %12.3f | %14.3f | %14.3f | %14.3f | %8.1e %8.1e %8.1e | %4.2fs%s\n", r.name.c_str(), r.direct, r.margin,
                r.zero_margin, r.depletion, r.residuals[0], r.residuals[1], r.residuals[2], r.seconds,
                r.converged ? "" : "  NOT CONVERGED");
    ok = ok && r.converged;
    js["results"].push_back(r.json);
  }
  const double gain = rows[1].depletion - rows[0].depletion;
  std::printf("\nVLS-Alfa (text reading) against VLS-1: %+.2f kg (%+.1f %%)\n", gain, 100.0 * gain / rows[0].depletion);
  std::printf("Mode (i) payload = the payload at which the minimum-propellant solution leaves zero margin.\n");
  js["gain_kg"] = gain;
  js["inputs"] = {{"target_altitude_km", s.target_km}, {"threads", s.hybrid.threads}, {"seed", s.hybrid.seed},
                  {"swarm", s.hybrid.swarm_size}, {"iterations", s.hybrid.max_iterations}, {"upper_dry_mass_kg", s.upper_dry}};
  const auto json_path = args.json_path.value_or(args.out_dir / "vls_alfa.json");
  example::write_json(json_path, js);
  std::printf("wrote %s and the CSV files in %s\n", json_path.c_str(), args.out_dir.c_str());
  if (args.plots) {
    const std::vector<example::series> curves{{rows[0].csv, "VLS-1"}, {rows[1].csv, "VLS-Alfa"}};
    example::plot_profile(args.out_dir / "vls_alfa_velocity.png", "VLS-1 and VLS-Alfa: velocity relative to the Earth (Fig. 9a)",
                          3, "relative speed [m/s]", curves, example::figure_style::compare);
    example::plot_profile(args.out_dir / "vls_alfa_altitude.png", "VLS-1 and VLS-Alfa: altitude (Fig. 9b)", 2,
                          "altitude [km]", curves, example::figure_style::compare);
    std::printf("wrote vls_alfa_velocity.png and vls_alfa_altitude.png in %s\n", args.out_dir.c_str());
  }
  return ok ? 0 : 2;
} catch (const std::exception& e) {
  std::cerr << "vls_alfa: " << e.what() << '\n';
  return 1;
}
