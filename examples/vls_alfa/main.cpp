// VLS-Alfa against VLS-1 to the same 500 km circular orbit from Alcantara, by the hybrid method (direct method
// through the atmosphere, costate-free law in vacuum, PSO + polish); prints both payloads and the gain, writes
// the data and the figures of the paper's Fig. 9 (relative velocity and altitude against time, both vehicles).
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <lvtraj/lvtraj.hpp>
#include <lvtraj/mission/hybrid.hpp>
#include <lvtraj/vehicles/vls_alfa.hpp>

#include "support/report.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
namespace alfa = vehicles::vls_alfa;
using F = dynamics::inertial_orbit_plane;
using units::deg;

const char* description = "VLS-Alfa against VLS-1 by the hybrid method (the paper's Fig. 9)";
const char* keys =
    "--set keys: threads, seed, swarm, iterations (integers), target_altitude_km, upper_dry_mass_kg (VLS-Alfa)\n";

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
  std::string failure;  ///< empty, or why there is no payload (an optimisation's status and its cause)
  nlohmann::json json;
  std::filesystem::path csv;
};

template <std::size_t CoastIndex, class Vehicle>
mission::max_payload_problem<F, Vehicle, atmosphere::us76, CoastIndex> make_direct(Vehicle v, const settings& s) {
  return {std::move(v), vls1::environment(), {s.target_km * 1000.0}, vls1::vertical_rise};
}

template <std::size_t CoastIndex, class Vehicle>
outcome run(const std::string& name, Vehicle v, std::size_t coast_phase, double payload_guess, double coast_guess,
            const settings& s, example::outputs& out) {
  const auto t0 = std::chrono::steady_clock::now();
  const auto direct_problem = make_direct<CoastIndex>(std::move(v), s);
  typename decltype(direct_problem)::variables x0;
  x0 << payload_guess, coast_guess, 72.57 * deg, 31.47 * deg, -0.08 * deg;
  const auto solved = example::optimise_and_sample(direct_problem, x0);
  const auto& direct = solved.opt;
  outcome o;
  o.name = name;
  if (!solved.usable()) {
    o.failure = "direct method: " + solved.failure;
    return o;
  }
  const auto setup = mission::make_hybrid_setup(direct_problem, direct.x, coast_phase);
  const bool tty = isatty(fileno(stderr)) != 0;  // a progress line only on a terminal
  const auto h = mission::hybrid_method<F, CoastIndex>(setup, s.hybrid, [&](int it, double best, double viol) {
    if (tty && it % 10 == 0)
      std::fprintf(stderr, "\r%-28s PSO iteration %4d: propellant %.3f kg, violation %.2e   ", name.c_str(), it, best, viol);
  });
  if (tty) std::fprintf(stderr, "\r%100s\r", "");
  if (!h.converged()) std::printf("%s:\n  mode (i):  %s\n  mode (ii): %s\n", name.c_str(), h.mode_i.message().c_str(), h.mode_ii.message().c_str());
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
  const double R = direct_problem.environment().planet.radius();
  const std::string cause = lower.ok() ? example::flight_failure(upper, R) : example::flight_failure(lower, R);
  if (example::evaluation_failed(h.mode_i) || example::evaluation_failed(h.mode_ii) || !cause.empty()) {
    o.failure = "hybrid method: mode (i) " + std::string(to_string(h.mode_i.status)) + ", mode (ii) " +
                std::string(to_string(h.mode_ii.status)) + (cause.empty() ? "" : "; its flight ends in " + cause);
    return o;
  }
  std::vector<simulate::sample> samples(lower.samples.begin(), lower.samples.end());
  samples.insert(samples.end(), upper.samples.begin(), upper.samples.end());
  std::string file = name;
  for (auto& ch : file) ch = std::isalnum(static_cast<unsigned char>(ch)) ? static_cast<char>(std::tolower(ch)) : '_';
  o.csv = out.csv(file + ".csv", samples);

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
  auto args = example::cli::parse(argc, argv, "vls_alfa", description, keys);
  using range = example::range;
  settings s;
  s.hybrid.threads = 2;
  // Upper limits: beyond them a run takes hours (a typo, not a study); 256 threads is more than any host here.
  args.integer("threads", s.hybrid.threads, 1, 256);
  args.integer("seed", s.hybrid.seed, std::uint64_t{0}, std::numeric_limits<std::uint64_t>::max());
  args.integer("swarm", s.hybrid.swarm_size, 1, 10'000);
  args.integer("iterations", s.hybrid.max_iterations, 1, 100'000);
  args.number("target_altitude_km", s.target_km, range::positive());
  args.number("upper_dry_mass_kg", s.upper_dry, range::positive());
  args.check_all_used();
  // Every vehicle is built and checked before the first optimisation.
  const auto vls1_vehicle = vls1::make(vls1::reading::pressure_thrust);
  std::vector<alfa::type> alfa_vehicles;
  for (const auto reading : {alfa::reading::from_text, alfa::reading::as_printed}) {
    auto v = alfa::make(reading);
    v.template element<alfa::coast_index>().stage.structure_.dry_mass = s.upper_dry;
    alfa_vehicles.push_back(v);
  }
  args.validate_model([&] {
    (void)make_direct<vls1::coast_index>(vls1_vehicle, s);
    for (const auto& v : alfa_vehicles) (void)make_direct<alfa::coast_index>(v, s);
  });
  example::outputs out(args, "vls_alfa.json");

  std::printf("VLS-1 and VLS-Alfa to a %.0f km circular orbit from Alcantara: hybrid method (PSO %d particles, %d threads)\n",
              s.target_km, s.hybrid.swarm_size, s.hybrid.threads);
  args.echo();
  std::vector<outcome> rows;
  rows.push_back(run<vls1::coast_index>("VLS-1", vls1_vehicle, 3, 270.5, 347.71, s, out));
  for (std::size_t k = 0; k < alfa_vehicles.size(); ++k) {
    const auto reading = k == 0 ? alfa::reading::from_text : alfa::reading::as_printed;
    rows.push_back(run<alfa::coast_index>(std::string("VLS-Alfa ") + alfa::to_string(reading), alfa_vehicles[k],
                                          alfa::coast_phase, 200.0, 300.0, s, out));
  }
  std::printf("\n%-38s | %12s | %14s | %14s | %14s | %-28s | %5s\n", "vehicle", "direct [kg]", "(i) margin [kg]",
              "(i) payload[kg]", "(ii) payload", "(ii) residuals dr, du, dv", "time");
  bool ok = true, usable = true;
  nlohmann::json js;
  for (const auto& r : rows) {
    if (!r.failure.empty()) {
      std::printf("%-38s | no payload: %s\n", r.name.c_str(), r.failure.c_str());
      usable = false;
      continue;
    }
    std::printf("%-38s | %12.3f | %14.3f | %14.3f | %14.3f | %8.1e %8.1e %8.1e | %4.2fs%s\n", r.name.c_str(), r.direct, r.margin,
                r.zero_margin, r.depletion, r.residuals[0], r.residuals[1], r.residuals[2], r.seconds,
                r.converged ? "" : "  NOT CONVERGED");
    ok = ok && r.converged;
    js["results"].push_back(r.json);
  }
  if (!usable) {
    std::printf("\nNo output written (the previous files in %s are untouched): an optimisation gave no trajectory.\n",
                args.out_dir.c_str());
    return 2;
  }
  const double gain = rows[1].depletion - rows[0].depletion;
  std::printf("\nVLS-Alfa (text reading) against VLS-1: %+.2f kg (%+.1f %%)\n", gain, 100.0 * gain / rows[0].depletion);
  std::printf("Mode (i) payload = the payload at which the minimum-propellant solution leaves zero margin.\n");
  js["gain_kg"] = gain;
  js["inputs"] = {{"target_altitude_km", s.target_km}, {"threads", s.hybrid.threads}, {"seed", s.hybrid.seed},
                  {"swarm", s.hybrid.swarm_size}, {"iterations", s.hybrid.max_iterations}, {"upper_dry_mass_kg", s.upper_dry}};
  out.json(js);
  if (args.plots) {
    const std::vector<example::series> curves{{rows[0].csv, "VLS-1"}, {rows[1].csv, "VLS-Alfa"}};
    out.plot("vls_alfa_velocity.png", "VLS-1 and VLS-Alfa: velocity relative to the Earth (Fig. 9a)", 3,
             "relative speed [m/s]", curves, example::figure_style::compare);
    out.plot("vls_alfa_altitude.png", "VLS-1 and VLS-Alfa: altitude (Fig. 9b)", 2, "altitude [km]", curves,
             example::figure_style::compare);
  }
  out.commit();
  std::printf("wrote %s and the CSV files in %s\n", out.json_path().c_str(), args.out_dir.c_str());
  if (args.plots) std::printf("wrote vls_alfa_velocity.png and vls_alfa_altitude.png in %s\n", args.out_dir.c_str());
  return ok ? 0 : 2;
} catch (const std::exception& e) {
  std::cerr << "vls_alfa: " << e.what() << '\n';
  return 1;
}
