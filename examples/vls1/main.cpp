// VLS-1 maximum payload into a 500 km circular orbit from Alcantara, by the direct method, in both formulations
// and both data readings; prints the paper's Tables 1-3 beside ours, writes CSV, JSON and PNG figures.
#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <string>

#include <lvtraj/lvtraj.hpp>

#include "support/report.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using units::deg;

const char* description = "VLS-1 maximum payload to a circular orbit (the paper's Tables 1-3, Figs. 5-7)";
const char* keys =
    "--set keys: stageN.dry_mass_kg, stageN.propellant_kg, stageN.isp_s, stageN.burn_time_s, stageN.cd_s_m2 (N = 1..4),\n"
    "            stage1.exit_area_m2 (reading (b)), target_altitude_km, vertical_rise_s, rtol\n";

struct inputs {
  std::array<vehicle::table_row, 4> rows{vls1::stage1, vls1::stage2, vls1::stage3, vls1::stage4};
  double exit_area = vls1::default_first_stage_exit_area;
  double target_km = 500.0;
  double vertical_rise = vls1::vertical_rise;
  double rtol = 1e-10;
};

vls1::type make_vehicle(const inputs& in, vls1::reading r) {
  auto row1 = in.rows[0];
  if (r == vls1::reading::pressure_thrust) row1.exit_area = in.exit_area;
  using vehicle::burn;
  using vehicle::solid_stage;
  using vehicle::make_stage;
  return vehicle::make_vehicle(vls1::paper_payload, burn<solid_stage>{make_stage<propulsion::solid_motor>(row1, "stage1")},
                               burn<solid_stage>{make_stage<propulsion::solid_motor>(in.rows[1], "stage2")},
                               burn<solid_stage>{make_stage<propulsion::solid_motor>(in.rows[2], "stage3")},
                               vehicle::coast{vls1::paper_coast, {}},
                               burn<solid_stage>{make_stage<propulsion::solid_motor>(in.rows[3], "stage4")});
}

template <class F>
using problem = mission::max_payload_problem<F, vls1::type, atmosphere::us76, vls1::coast_index>;

template <class F>
typename problem<F>::variables paper_start() {
  typename problem<F>::variables x;
  x << vls1::paper_payload, vls1::paper_coast, 72.57 * deg, 31.47 * deg, -0.08 * deg;
  return x;
}

template <class F>
using solved = example::optimum<problem<F>>;

template <class F>
problem<F> make_problem(const inputs& in, vls1::reading r, const mission::direct_bounds& bounds = {}) {
  simulate::options fo;
  fo.relative_tolerance = fo.absolute_tolerance = in.rtol;
  return problem<F>(make_vehicle(in, r), vls1::environment(), {in.target_km * 1000.0}, in.vertical_rise, fo, bounds);
}

template <class F>
solved<F> solve(const inputs& in, vls1::reading r, const mission::direct_bounds& bounds = {}) {
  return example::optimise_and_sample(make_problem<F>(in, r, bounds), paper_start<F>());
}

template <class P>
nlohmann::json summary_json(const mission::payload_result<P>& r, vls1::reading reading) {
  return {{"reading", vls1::to_string(reading)},
          {"payload_kg", r.payload},
          {"t_coast_s", r.coast},
          {"t_v_s", r.vertical_rise},
          {"beta1_deg", r.beta[0] / deg},
          {"beta2_deg", r.beta[1] / deg},
          {"beta3_deg", r.beta[2] / deg},
          {"residuals", {{"radius_m", r.residuals[0]}, {"radial_speed_mps", r.residuals[1]}, {"speed_mps", r.residuals[2]}}},
          {"sensitivity", {{"payload_per_km_altitude_kg", r.sensitivity[0] * 1000.0},
                           {"payload_per_mps_radial_speed_kg", r.sensitivity[1]},
                           {"payload_per_mps_speed_kg", r.sensitivity[2]}}},
          {"optimizer", {{"status", std::string(to_string(r.summary.status))},
                         {"converged", r.converged()},
                         {"iterations", r.summary.iterations},
                         {"evaluations", r.summary.function_evaluations},
                         {"constraint_violation", r.summary.constraint_violation}}}};
}

// Paper, Table 1 (1st formulation) and Table 2 (2nd formulation), at the event times.
constexpr std::array<double, 6> t1_h{0.0, 23.5, 75.4, 154.5, 498.1, 499.8}, t1_u{0.0, 763.5, 1023.9, 1927.9, 69.8, 1.2},
    t1_v{421.5, 1390.0, 2729.1, 4947.7, 4700.4, 7612.6}, t1_omega{90.0, 90.4, 91.5, 93.4, 107.5, 111.2};
constexpr std::array<double, 6> t2_h{0.0, 23.4, 75.2, 154.4, 498.0, 499.9}, t2_v{0.0, 1211.0, 2493.5, 4881.4, 4213.5, 7116.8},
    t2_xi{-44.4, -44.2, -43.4, -41.8, -29.1, -25.7}, t2_phi{-2.4, -2.4, -2.4, -2.4, -2.2, -2.1},
    t2_gamma{90.0, 38.9, 24.2, 23.3, 1.0, 0.0}, t2_zeta{0.0, 0.4, 0.4, 0.5, 1.1, 1.3};

void print_table1(const solved<dynamics::inertial_orbit_plane>& s, double R) {
  using F = dynamics::inertial_orbit_plane;
  std::printf("\nTable 1 - 1st formulation, states at the events (ours | paper | difference)\n");
  std::printf("%8s | %29s | %29s | %29s | %29s | %6s %6s\n", "t [s]", "h [km]", "u [m/s]", "v [m/s]",
              "in-plane angle [deg] (*)", "i[deg]", "O[deg]");
  const auto ev = s.flight.events();
  const double w0 = ev[0].state[F::arg_latitude];
  for (std::size_t k = 0; k < 6 && k < ev.size(); ++k) {
    const auto& x = ev[k].state;
    std::printf("%8.1f | %s | %s | %s | %s | %6.2f %6.2f\n", ev[k].t, example::cmp((x[F::r] - R) / 1000.0, t1_h[k]).c_str(),
                example::cmp(x[F::u], t1_u[k]).c_str(), example::cmp(x[F::v], t1_v[k]).c_str(),
                example::cmp((x[F::arg_latitude] - w0) / deg, t1_omega[k] - 90.0, 2).c_str(), x[F::inclination] / deg,
                x[F::raan] / deg);
  }
  std::printf("(*) ours: argument of latitude travelled since lift-off; paper: its 'Omega' column minus 90 deg\n"
              "    (the table's headings do not match its contents: see ../shared notes and docs/paper.md).\n");
}

void print_table2(const solved<dynamics::planet_fixed>& s, double R) {
  using F = dynamics::planet_fixed;
  std::printf("\nTable 2 - 2nd formulation, states at the events (ours | paper | difference)\n");
  std::printf("%8s | %29s | %29s | %29s | %29s | %29s | %29s\n", "t [s]", "h [km]", "V [m/s]", "xi [deg]", "phi [deg]",
              "gamma [deg]", "zeta [deg]");
  const auto ev = s.flight.events();
  for (std::size_t k = 0; k < 6 && k < ev.size(); ++k) {
    const auto& x = ev[k].state;
    std::printf("%8.1f | %s | %s | %s | %s | %s | %s\n", ev[k].t, example::cmp((x[F::r] - R) / 1000.0, t2_h[k]).c_str(),
                example::cmp(x[F::speed], t2_v[k]).c_str(), example::cmp(x[F::longitude] / deg, t2_xi[k]).c_str(),
                example::cmp(x[F::latitude] / deg, t2_phi[k], 2).c_str(),
                example::cmp(x[F::flight_path] / deg, t2_gamma[k]).c_str(), example::cmp(x[F::heading] / deg, t2_zeta[k]).c_str());
  }
}

template <class F>
void print_table3_row(const char* name, const solved<F>& s, const std::array<double, 5>& paper) {
  if (!s.usable()) {
    std::printf("%-34s | no payload: %s\n", name, s.failure.c_str());
    return;
  }
  const auto& r = s.opt;
  std::printf("%-34s | %s | %s | %s | %s | %s | %-10s %3d it %4d ev | %8.2e %8.2e %8.2e\n", name,
              example::cmp(r.payload, paper[0], 2).c_str(), example::cmp(r.coast, paper[1], 2).c_str(),
              example::cmp(r.beta[0] / deg, paper[2], 2).c_str(), example::cmp(r.beta[1] / deg, paper[3], 2).c_str(),
              example::cmp(r.beta[2] / deg, paper[4], 2).c_str(), std::string(to_string(r.summary.status)).c_str(),
              r.summary.iterations, r.summary.function_evaluations, r.residuals[0], r.residuals[1], r.residuals[2]);
}

}  // namespace

int main(int argc, char** argv) try {
  auto args = example::cli::parse(argc, argv, "vls1", description, keys);
  using range = example::range;
  inputs in;
  for (int k = 0; k < 4; ++k) {
    const std::string s = "stage" + std::to_string(k + 1) + ".";
    args.number(s + "dry_mass_kg", in.rows[k].dry_mass, range::positive());
    args.number(s + "propellant_kg", in.rows[k].propellant_mass, range::positive());
    args.number(s + "isp_s", in.rows[k].isp_vacuum, range::positive());
    args.number(s + "burn_time_s", in.rows[k].burn_time, range::positive());
    args.number(s + "cd_s_m2", in.rows[k].cd_s, range::non_negative());
  }
  args.number("stage1.exit_area_m2", in.exit_area, range::non_negative());
  args.number("target_altitude_km", in.target_km, range::positive());
  args.number("vertical_rise_s", in.vertical_rise, range::non_negative());
  args.number("rtol", in.rtol, range::open(0.0, 1.0));
  args.check_all_used();
  // The pitch program's first knot is the 1st stage's burnout: the vertical rise must end before it.
  args.require(in.vertical_rise < in.rows[0].burn_time, "vertical_rise_s", in.vertical_rise,
               "< stage1.burn_time_s = " + example::full_precision(in.rows[0].burn_time) + " (the pitch program's first knot)");
  args.validate_model([&] {
    for (const auto reading : {vls1::reading::as_printed, vls1::reading::pressure_thrust}) {
      using F = dynamics::inertial_orbit_plane;
      const auto p = make_problem<F>(in, reading);
      (void)p.plan_at(paper_start<F>());
    }
  });
  example::outputs out(args, "vls1.json");

  const double R = earth::wgs84::equatorial_radius;
  std::printf("VLS-1 (paper Table 5) to a %.0f km circular orbit from Alcantara; direct method, t_v = %.1f s, rtol %.0e\n",
              in.target_km, in.vertical_rise, in.rtol);
  std::printf("Reading (b) assumes a 1st-stage nozzle exit area of %.2f m^2 (4 boosters together).\n", in.exit_area);
  args.echo();

  nlohmann::json js;
  js["inputs"] = {{"target_altitude_km", in.target_km}, {"vertical_rise_s", in.vertical_rise}, {"rtol", in.rtol},
                  {"first_stage_exit_area_m2_reading_b", in.exit_area}};
  for (int k = 0; k < 4; ++k) {
    const auto& r = in.rows[k];
    js["inputs"]["stages"].push_back({{"propellant_kg", r.propellant_mass}, {"dry_mass_kg", r.dry_mass},
                                      {"isp_s", r.isp_vacuum}, {"burn_time_s", r.burn_time}, {"cd_s_m2", r.cd_s}});
  }

  bool all_converged = true;
  const std::array<double, 5> paper1{270.5, 347.71, 72.57, 31.47, -0.08}, paper2{269.40, 347.48, 72.86, 31.61, -0.07};
  std::printf("\nTable 3 - optimised control parameters (ours | paper | difference), status, injection residuals\n");
  std::printf("%-34s | %29s | %29s | %29s | %29s | %29s | %-25s | %s\n", "case", "payload [kg]", "t_coast [s]",
              "beta1 [deg]", "beta2 [deg]", "beta3 [deg]", "optimiser", "dr [m], du, dv [m/s]");
  std::vector<example::series> curves;
  std::optional<solved<dynamics::inertial_orbit_plane>> main1;
  std::optional<solved<dynamics::planet_fixed>> main2;
  bool all_usable = true;
  for (const auto reading : {vls1::reading::as_printed, vls1::reading::pressure_thrust}) {
    const std::string tag = reading == vls1::reading::as_printed ? "a" : "b";
    auto s1 = solve<dynamics::inertial_orbit_plane>(in, reading);
    auto s2 = solve<dynamics::planet_fixed>(in, reading);
    print_table3_row(("1st formulation, reading (" + tag + ")").c_str(), s1, paper1);
    print_table3_row(("2nd formulation, reading (" + tag + ")").c_str(), s2, paper2);
    all_converged = all_converged && s1.opt.converged() && s2.opt.converged();
    all_usable = all_usable && s1.usable() && s2.usable();
    js["results"]["first_formulation"]["reading_" + tag] = summary_json(s1.opt, reading);
    js["results"]["second_formulation"]["reading_" + tag] = summary_json(s2.opt, reading);
    js["results"]["first_formulation"]["reading_" + tag]["events"] = example::events_json(s1.flight.events(), R);
    js["results"]["second_formulation"]["reading_" + tag]["events"] = example::events_json(s2.flight.events(), R);
    const auto csv1 = out.csv("vls1_first_formulation_reading_" + tag + ".csv", s1.flight.samples);
    const auto csv2 = out.csv("vls1_second_formulation_reading_" + tag + ".csv", s2.flight.samples);
    if (reading == vls1::reading::pressure_thrust) {
      curves = {{csv1, "1st formulation"}, {csv2, "2nd formulation"}};
      main1 = std::move(s1);
      main2 = std::move(s2);
    }
  }
  // The paper's beta3 = -0.08 deg held fixed: how close does the coast come to the paper's?
  mission::direct_bounds fixed_beta3;
  fixed_beta3.beta3_min = fixed_beta3.beta3_max = -0.08 * deg;
  const auto held = solve<dynamics::inertial_orbit_plane>(in, vls1::reading::pressure_thrust, fixed_beta3);
  print_table3_row("1st, reading (b), beta3 held -0.08", held, paper1);
  js["results"]["first_formulation"]["reading_b_beta3_held"] = summary_json(held.opt, vls1::reading::pressure_thrust);
  all_converged = all_converged && held.opt.converged();
  if (!all_usable || !held.usable()) {
    std::printf("\nNo output written (the previous files in %s are untouched): at least one optimisation gave no "
                "trajectory (see the table).\n", args.out_dir.c_str());
    return 2;
  }
  const double payload_ratio = main2->opt.payload / main1->opt.payload - 1.0;
  std::printf("2nd vs 1st formulation payload, reading (b): %+.4f %%; payload sensitivity: %.3f kg per km of target "
              "altitude, %.3f kg per m/s of injection speed\n",
              100.0 * payload_ratio, main1->opt.sensitivity[0] * 1000.0, main1->opt.sensitivity[2]);

  print_table1(*main1, R);
  print_table2(*main2, R);

  // Which reading matches the paper: fly the paper's own Table 3 parameters forward under each.
  std::printf("\nThe paper's Table 3 parameters flown forward (1st formulation): altitude at the events [km]\n");
  std::printf("%8s | %9s | %20s | %20s\n", "t [s]", "Table 1", "reading (a) (diff)", "reading (b) (diff)");
  std::array<std::vector<double>, 2> fwd{};
  std::vector<double> fwd_t;
  for (int rd = 0; rd < 2; ++rd) {
    const auto reading = rd == 0 ? vls1::reading::as_printed : vls1::reading::pressure_thrust;
    const auto f = make_problem<dynamics::inertial_orbit_plane>(in, reading).fly(paper_start<dynamics::inertial_orbit_plane>());
    const auto ev = f.events();  // only the events the flight reached
    for (std::size_t k = 0; k < 6 && k < ev.size(); ++k) {
      fwd[rd].push_back((ev[k].inertial.position.norm() - R) / 1000.0);
      if (rd == 0) fwd_t.push_back(ev[k].t);
    }
    if (!f.ok()) std::printf("(reading (%s): the flight ends in %s)\n", rd == 0 ? "a" : "b", example::flight_failure(f, R).c_str());
    js["paper_parameters_forward"]["reading_" + std::string(rd == 0 ? "a" : "b")] = fwd[rd];
  }
  for (std::size_t k = 0; k < fwd[0].size() && k < fwd[1].size(); ++k)
    std::printf("%8.1f | %9.1f | %9.1f (%+8.1f) | %9.1f (%+8.1f)\n", fwd_t[k], t1_h[k], fwd[0][k],
                fwd[0][k] - t1_h[k], fwd[1][k], fwd[1][k] - t1_h[k]);

  out.json(js);
  if (args.plots) {
    out.plot("vls1_velocity.png", "VLS-1: velocity relative to the Earth (Fig. 5)", 3, "relative speed [m/s]", curves);
    out.plot("vls1_altitude.png", "VLS-1: altitude (Fig. 6)", 2, "altitude [km]", curves);
    out.plot("vls1_dynamic_pressure.png", "VLS-1: dynamic pressure (Fig. 7)", 7, "dynamic pressure [kPa]", curves);
  }
  out.commit();
  std::printf("\nwrote %s and the trajectory CSV files in %s\n", out.json_path().c_str(), args.out_dir.c_str());
  if (args.plots)
    std::printf("wrote vls1_velocity.png, vls1_altitude.png, vls1_dynamic_pressure.png in %s\n", args.out_dir.c_str());
  if (!all_converged) {
    std::printf("\nWARNING: at least one optimisation did not converge (see the status column).\n");
    return 2;
  }
  return 0;
} catch (const std::exception& e) {
  std::cerr << "vls1: " << e.what() << '\n';
  return 1;
}
