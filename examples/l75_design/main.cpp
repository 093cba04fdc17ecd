// VLS-Alfa's upper stage designed for maximum payload to the paper's 500 km circular orbit:
// chamber pressure, mixture ratio, area ratio, vacuum thrust and propellant load -> components (CEA
// thermochemistry, chamber, gas-generator cycle, tanks, mass-estimating relations) -> the restartable stage ->
// VLS-Alfa -> the direct method's optimal trajectory -> payload. Outer loop: the parallel particle swarm, then the
// gradient method on the envelope-theorem sensitivities. Prints the design's Isp and dry mass next to the paper's
// 315 s and 1022.5 kg and the payload gained; writes payload against propellant load and a contour of payload over
// propellant load x area ratio (CSV + PNG).
#include <chrono>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <limits>
#include <string>
#include <vector>

#include <lvtraj/design/upper_stage.hpp>
#include <lvtraj/optimize/pso.hpp>

#include "support/report.hpp"

namespace {

using namespace lvtraj;
namespace alfa = vehicles::vls_alfa;
using design::upper_stage_design_problem;
using vec = design::design_vector;
using clock_type = std::chrono::steady_clock;

const char* description = "VLS-Alfa's L75-class upper stage designed for maximum payload";
const char* keys =
    "--set keys: threads, seed, swarm, iterations, gradient_iterations (integers), grid (points per axis),\n"
    "  calibrated (1, the default: the designed masses scaled so the L75 from components weighs the paper's 1022.5 kg;\n"
    "  0: the mass-estimating relations as published)\n";

double seconds_since(clock_type::time_point t0) { return std::chrono::duration<double>(clock_type::now() - t0).count(); }

nlohmann::json design_json(const vec& p, const design::design_evaluation& e) {
  nlohmann::json j;
  j["chamber_pressure_bar"] = p[design::chamber_pressure] / 1e5;
  j["mixture_ratio"] = p[design::mixture_ratio];
  j["area_ratio"] = p[design::area_ratio];
  j["vacuum_thrust_kN"] = p[design::vacuum_thrust] / 1e3;
  j["propellant_mass_kg"] = p[design::propellant_mass];
  j["vacuum_isp_s"] = e.stage.engine.vacuum_isp();
  j["dry_mass_kg"] = e.stage.dry_mass();
  j["payload_kg"] = e.inner.payload;
  j["exit_diameter_m"] = e.exit_diameter;
  j["thrust_to_weight_at_ignition"] = e.thrust_to_weight;
  j["peak_acceleration_g"] = e.peak_acceleration / earth::standard_gravity;
  j["peak_dynamic_pressure_kPa"] = e.peak_dynamic_pressure / 1e3;
  return j;
}

void print_design(const char* name, const vec& p, const design::design_evaluation& e) {
  std::printf("%-26s | %6.1f | %5.3f | %6.1f | %6.1f | %7.0f | %7.2f | %7.1f | %5.3f | %4.2f | %4.2f | %5.1f | %8.2f\n", name,
              p[design::chamber_pressure] / 1e5, p[design::mixture_ratio], p[design::area_ratio],
              p[design::vacuum_thrust] / 1e3, p[design::propellant_mass], e.stage.engine.vacuum_isp(), e.stage.dry_mass(),
              e.exit_diameter, e.thrust_to_weight, e.peak_acceleration / earth::standard_gravity,
              e.peak_dynamic_pressure / 1e3, e.inner.payload);
}

}  // namespace

int main(int argc, char** argv) try {
  auto args = example::cli::parse(argc, argv, "l75_design", description, keys);
  using swarm = optimize::particle_swarm<upper_stage_design_problem>;
  auto pso = swarm::options::constriction();
  pso.threads = 2;
  pso.swarm_size = 16;
  pso.max_iterations = 15;
  pso.c_scale.setConstant(1.0);     // c = max(0, g), g relative to its limit
  pso.constraint_tolerance = 0.0;   // the design constraints are met, not nearly met
  design::gradient_options grad;
  grad.max_iterations = 400;  // measured: the projected gradient falls below 1 kg in ~300 (steepest ascent)
  int grid = 9;
  int calibrated = 1;
  // Upper limits: beyond them a run takes hours (a typo, not a study).
  args.integer("threads", pso.threads, 1, 256);
  args.integer("seed", pso.seed, std::uint64_t{0}, std::numeric_limits<std::uint64_t>::max());
  args.integer("swarm", pso.swarm_size, 1, 10'000);
  args.integer("iterations", pso.max_iterations, 1, 10'000);
  args.integer("gradient_iterations", grad.max_iterations, 0, 100'000);
  args.integer("grid", grid, 2, 50);
  args.integer("calibrated", calibrated, 0, 1);
  args.check_all_used();
  vec lower, upper;
  lower << 20e5, 1.1, 20.0, 40e3, 4000.0;     // inside the LOX/ethanol CEA data (5-250 bar, MR 1-2.4, eps 2-300)
  upper << 200e5, 2.4, 290.0, 250e3, 30000.0;
  example::outputs out(args, "l75_design.json");

  std::printf("VLS-Alfa's upper stage (LOX/ethanol gas generator) designed for maximum payload to 500 km circular\n");
  args.echo();
  const auto t0 = clock_type::now();
  auto base = design::l75_stage();
  // Calibration: the component L75 weighs what the paper estimated for the same 6900 kg stage (a technology factor
  // on the designed masses), so the payload gained is the design's and not the relations' lighter structure.
  if (calibrated == 1)
    base.mass_factor = vehicle::calibrated_mass_factor(propulsion::thermochemistry(propulsion::cea::lox_ethanol), base,
                                                       alfa::upper_dry_mass);
  std::printf("Designed masses x %.3f (%s)\n", base.mass_factor,
              calibrated == 1 ? "calibrated: the L75 from components weighs the paper's 1022.5 kg"
                              : "the mass-estimating relations as published");
  const upper_stage_design_problem problem(base, lower, upper);  // solves the nominal design
  const auto paper_problem = problem.inner_problem_for(alfa::make());
  const auto paper = mission::maximise_payload(paper_problem, problem.warm_start());
  if (!paper.at_optimum()) throw std::runtime_error("the paper's stage: inner solve " + std::string(to_string(paper.summary.status)));
  const double setup_s = seconds_since(t0);

  const auto t1 = clock_type::now();
  const auto swarm_result = swarm(pso).solve(problem);
  const double swarm_s = seconds_since(t1);
  if (!swarm_result.feasible) throw std::runtime_error("particle swarm: " + std::string(to_string(swarm_result.status)));
  const auto swarm_eval = problem.evaluate_design(swarm_result.x);

  const auto t2 = clock_type::now();
  const auto best = design::maximise_design(problem, swarm_result.x, grad);
  const double gradient_s = seconds_since(t2);
  if (!best.at.ok()) throw std::runtime_error(std::string("gradient method: ") + design::to_string(best.status));

  const vec nominal_p = upper_stage_design_problem::parameters_of(base);
  std::printf("\n%-26s | %6s | %5s | %6s | %6s | %7s | %7s | %7s | %5s | %4s | %4s | %5s | %8s\n", "design", "Pc bar", "MR",
              "eps", "F kN", "m_p kg", "Isp s", "dry kg", "De m", "T/W", "a g", "q kPa", "payload");
  std::printf("%-26s | %6s | %5s | %6s | %6.1f | %7.0f | %7.2f | %7.1f | %5s | %4s | %4s | %5.1f | %8.2f\n",
              "paper (Table 6, text)", "", "", "", 73.5, 6900.0, alfa::upper_isp, alfa::upper_dry_mass, "", "", "",
              (1.0 + paper.summary.g[0]) * problem.limits().max_dynamic_pressure / 1e3, paper.payload);
  print_design("L75 from components", nominal_p, problem.nominal());
  print_design("particle swarm", swarm_result.x, swarm_eval);
  print_design("+ gradient (envelope)", best.p, best.at);
  const double gain = best.at.inner.payload - paper.payload;
  std::printf("\nDesigned stage: Isp %.2f s (paper 315 s), dry mass %.1f kg (paper 1022.5 kg); payload %+.2f kg over the "
              "paper's stage (%+.2f kg over the component L75)\n",
              best.at.stage.engine.vacuum_isp(), best.at.stage.dry_mass(), gain,
              best.at.inner.payload - problem.nominal().inner.payload);
  std::printf("Particle swarm: %d x %d, %lld designs (%lld without an inner optimum), %.2f s on %d threads; gradient "
              "method: %s after %d iterations, %d inner solves, %lld flights, %.2f s (||projected gradient|| %.3f kg)\n",
              pso.swarm_size, swarm_result.iterations, swarm_result.evaluations, swarm_result.failed_evaluations, swarm_s,
              pso.threads, design::to_string(best.status), best.iterations, best.inner_solves, best.flights, gradient_s,
              best.projected_gradient);
  std::printf("Flights per design evaluation (an inner solve warm-started from the nominal optimum): %.0f in the "
              "gradient method; %d flights per envelope gradient\n",
              static_cast<double>(best.flights - 2LL * design::num_design_variables * best.iterations) / best.inner_solves,
              2 * design::num_design_variables);
  std::printf("Active constraints at the design:");
  for (int k = 0; k < design::num_design_constraints; ++k)
    if (best.at.g[static_cast<std::size_t>(k)] > -1e-3) std::printf(" %s", design::design_constraint_names[static_cast<std::size_t>(k)]);
  std::printf("\n");

  // Payload against propellant load, and over propellant load x area ratio, the other variables at the design.
  const auto t3 = clock_type::now();
  auto sweep_point = [&](double m_prop, double eps) {
    vec p = best.p;
    p[design::propellant_mass] = m_prop;
    p[design::area_ratio] = eps;
    return problem.evaluate_design(p, best.at.inner.x);  // warm-started from the design's own inner optimum
  };
  const double m_lo = 0.5 * best.p[design::propellant_mass], m_hi = 1.25 * best.p[design::propellant_mass];
  const double e_lo = 0.5 * best.p[design::area_ratio], e_hi = std::min(upper[design::area_ratio], 1.25 * best.p[design::area_ratio]);
  auto at = [](double lo, double hi, int k, int n) { return lo + (hi - lo) * k / (n - 1); };
  const int line_points = 2 * grid + 1;
  const auto line_csv = out.file("l75_payload_vs_propellant.csv", [&](std::ostream& os) {
    os << "propellant_kg,payload_kg,feasible,vacuum_isp_s,dry_mass_kg,peak_acceleration_g\n";
    for (int k = 0; k < line_points; ++k) {
      const auto e = sweep_point(at(m_lo, m_hi, k, line_points), best.p[design::area_ratio]);
      if (!e.ok()) continue;
      os << at(m_lo, m_hi, k, line_points) << ',' << e.inner.payload << ',' << (e.feasible() ? 1 : 0) << ','
         << e.stage.engine.vacuum_isp() << ',' << e.stage.dry_mass() << ',' << e.peak_acceleration / earth::standard_gravity << '\n';
    }
  });
  const auto grid_csv = out.file("l75_payload_grid.csv", [&](std::ostream& os) {
    os << "# propellant_kg,area_ratio,payload_kg,feasible (blank lines between the propellant loads: gnuplot's grid)\n";
    for (int i = 0; i < grid; ++i) {
      for (int j = 0; j < grid; ++j) {
        const double m = at(m_lo, m_hi, i, grid), eps = at(e_lo, e_hi, j, grid);
        const auto e = sweep_point(m, eps);
        os << m << ',' << eps << ',' << (e.ok() ? e.inner.payload : std::numeric_limits<double>::quiet_NaN()) << ','
           << (e.feasible() ? 1 : 0) << '\n';
      }
      os << '\n';
    }
  });
  const double sweep_s = seconds_since(t3);
  std::printf("Sweeps: %d + %d x %d inner solves in %.2f s\n", line_points, grid, grid, sweep_s);

  nlohmann::json js;
  js["paper"] = {{"vacuum_isp_s", alfa::upper_isp}, {"dry_mass_kg", alfa::upper_dry_mass}, {"payload_kg", paper.payload}};
  js["l75_from_components"] = design_json(nominal_p, problem.nominal());
  js["particle_swarm"] = design_json(swarm_result.x, swarm_eval);
  js["particle_swarm"]["evaluations"] = swarm_result.evaluations;
  js["particle_swarm"]["wall_time_s"] = swarm_s;
  js["design"] = design_json(best.p, best.at);
  js["design"]["gradient_status"] = design::to_string(best.status);
  js["design"]["gradient_iterations"] = best.iterations;
  js["design"]["flights"] = best.flights;
  js["design"]["wall_time_s"] = gradient_s;
  js["gain_over_paper_kg"] = gain;
  js["inputs"] = {{"calibrated", calibrated}, {"mass_factor", base.mass_factor}, {"threads", pso.threads}, {"seed", pso.seed}, {"swarm", pso.swarm_size}, {"iterations", pso.max_iterations},
                  {"gradient_iterations", grad.max_iterations}, {"grid", grid}, {"setup_s", setup_s}, {"sweep_s", sweep_s}};
  out.json(js);
  if (args.plots) {
    out.draw("l75_payload_vs_propellant.png",
                    "set terminal pngcairo size 900,600\nset output ARG1\nset datafile separator ','\n"
                    "set title 'VLS-Alfa upper stage: payload to 500 km against propellant load (other variables at the design)'\n"
                    "set xlabel 'propellant load [kg]'\nset ylabel 'payload [kg]'\nset grid\nset key bottom right\n"
                    "plot ARG2 every ::1 using 1:2 with linespoints title 'payload', "
                    "'' every ::1 using 1:($3 > 0 ? $2 : 1/0) with points pt 7 title 'design constraints met'\n",
                    {line_csv.string()});
    out.draw("l75_payload_contour.png",
                    "set terminal pngcairo size 900,700\nset output ARG1\nset datafile separator ','\n"
                    "set title \"VLS-Alfa upper stage: payload [kg] over propellant load x area ratio\\n(other variables at the design; above the design's area ratio the nozzle exit is wider than the stage)\"\n"
                    "set xlabel 'propellant load [kg]'\nset ylabel 'area ratio'\nset view map\n"
                    "set pm3d at b interpolate 4,4\nset contour base\nset cntrparam levels 12\nunset surface\nset key off\n"
                    "splot ARG2 using 1:2:3 with pm3d, '' using 1:2:3 with lines lc 'black' nosurface\n",
                    {grid_csv.string()});
  }
  out.commit();
  std::printf("wrote %s, l75_payload_vs_propellant.csv and l75_payload_grid.csv in %s\n", out.json_path().c_str(),
              args.out_dir.c_str());
  if (args.plots) std::printf("wrote l75_payload_vs_propellant.png and l75_payload_contour.png in %s\n", args.out_dir.c_str());
  return best.at.feasible() ? 0 : 2;
} catch (const std::exception& e) {
  std::cerr << "l75_design: " << e.what() << '\n';
  return 1;
}
