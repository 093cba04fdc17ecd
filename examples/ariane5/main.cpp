// Ariane 5 (the paper's Table 4) to a 200 km circular orbit from Kourou, no coast, by the direct method in both
// formulations: prints GLOW, thrust-to-weight ratios, max q and the result table; writes CSV, JSON and figures
// (the paper's Fig. 8: altitude and relative velocity, plus dynamic pressure).
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>

#include <lvtraj/lvtraj.hpp>
#include <lvtraj/vehicles/ariane5.hpp>

#include "support/report.hpp"

namespace {

using namespace lvtraj;
namespace a5 = vehicles::ariane5;
using units::deg;

const char* description = "Ariane 5 maximum payload to a circular orbit from Kourou (the paper's Table 4, Fig. 8)";
const char* keys =
    "--set keys: {core,boosters,upper}.{propellant_kg,dry_mass_kg,isp_vacuum_s,isp_sea_level_s,burn_time_s,cd_s_m2},\n"
    "            target_altitude_km, vertical_rise_s\n";

struct inputs {
  vehicle::table_row core = a5::core, boosters = a5::boosters, upper = a5::upper;
  double target_km = a5::target_altitude / 1000.0;
  double vertical_rise = a5::vertical_rise;
};

template <class F>
using problem = mission::max_payload_problem<F, a5::type, atmosphere::us76>;

mission::direct_bounds wide_bounds() {
  mission::direct_bounds b;  // the knot at core burnout needs steep programs: widen beta1 and beta3
  b.beta1_max = 4.0;
  b.beta3_min = -3.0;
  b.beta3_max = 3.0;
  return b;
}

template <class F>
problem<F> make_problem(const inputs& in, mission::pitch_knot knot) {
  return problem<F>(a5::make(5000.0, in.core, in.boosters, in.upper), a5::environment(), {in.target_km * 1000.0},
                    in.vertical_rise, {}, wide_bounds(), knot);
}

template <class F>
typename problem<F>::variables start(mission::pitch_knot knot) {
  typename problem<F>::variables x0;  // a start that reaches space under each knot
  if (knot == mission::pitch_knot::first_burnout) x0 << 5000.0, 60.0 * deg, 30.0 * deg, 0.0 * deg;
  else x0 << 15000.0, 100.0 * deg, 20.0 * deg, -20.0 * deg;
  return x0;
}

template <class F>
example::optimum<problem<F>> solve(const inputs& in, mission::pitch_knot knot) {
  return example::optimise_and_sample(make_problem<F>(in, knot), start<F>(knot));
}

const char* knot_name(mission::pitch_knot k) {
  return k == mission::pitch_knot::first_burnout ? "t_b1 = booster separation" : "t_b1 = core burnout";
}

}  // namespace

int main(int argc, char** argv) try {
  auto args = example::cli::parse(argc, argv, "ariane5", description, keys);
  using range = example::range;
  inputs in;
  const auto stages = {std::pair{"core", &in.core}, std::pair{"boosters", &in.boosters}, std::pair{"upper", &in.upper}};
  for (auto [name, row] : stages) {
    const std::string s = std::string(name) + ".";
    args.number(s + "propellant_kg", row->propellant_mass, range::positive());
    args.number(s + "dry_mass_kg", row->dry_mass, range::positive());
    args.number(s + "isp_vacuum_s", row->isp_vacuum, range::positive());
    args.number(s + "isp_sea_level_s", row->isp_sea_level, range::non_negative());
    args.number(s + "burn_time_s", row->burn_time, range::positive());
    args.number(s + "cd_s_m2", row->cd_s, range::non_negative());
  }
  args.number("target_altitude_km", in.target_km, range::positive());
  args.number("vertical_rise_s", in.vertical_rise, range::non_negative());
  args.check_all_used();
  for (auto [name, row] : stages) {
    const std::string s = std::string(name) + ".";
    args.require(row->isp_sea_level <= row->isp_vacuum, s + "isp_sea_level_s", row->isp_sea_level,
                 "<= " + s + "isp_vacuum_s = " + example::full_precision(row->isp_vacuum));
  }
  // The pitch program's first knot is at booster separation or at the core burnout: the vertical rise ends before.
  const double first_burnout = std::min(in.core.burn_time, in.boosters.burn_time);
  args.require(in.vertical_rise < first_burnout, "vertical_rise_s", in.vertical_rise,
               "< the first burnout, min(core.burn_time_s, boosters.burn_time_s) = " + example::full_precision(first_burnout));
  args.validate_model([&] {
    using F = dynamics::inertial_orbit_plane;
    for (const auto knot : {mission::pitch_knot::first_stage_end, mission::pitch_knot::first_burnout}) {
      const auto p = make_problem<F>(in, knot);
      (void)p.plan_at(start<F>(knot));
    }
  });
  example::outputs out(args, "ariane5.json");

  std::printf("Ariane 5 (paper Table 4) to a %.0f km circular orbit from Kourou, due east; direct method, no coast\n", in.target_km);
  std::printf("Reading: 1st stage = cryogenic core (%.0f t, Isp %.0f/%.0f s, %.3f s); 2nd stage = the two solid boosters\n"
              "together (%.0f t, Isp %.0f/%.0f s, %.2f s), both lit at lift-off, boosters jettisoned at burnout; 3rd stage\n"
              "%.1f t, Isp %.0f s, %.0f s. Isp pairs are sea level / vacuum: thrust follows ambient pressure.\n",
              in.core.propellant_mass / 1000, in.core.isp_sea_level, in.core.isp_vacuum, in.core.burn_time,
              in.boosters.propellant_mass / 1000, in.boosters.isp_sea_level, in.boosters.isp_vacuum, in.boosters.burn_time,
              in.upper.propellant_mass / 1000, in.upper.isp_vacuum, in.upper.burn_time);
  args.echo();

  nlohmann::json js;
  js["inputs"] = {{"target_altitude_km", in.target_km}, {"vertical_rise_s", in.vertical_rise},
                  {"reading", "core = 1st stage, boosters = 2nd stage, parallel from lift-off; Isp sea level / vacuum"}};
  bool all_converged = true;
  std::vector<example::series> curves;
  std::printf("\n%-46s | %12s | %9s %9s %9s | %-10s | %-26s | %s\n", "case", "payload [kg]", "b1 [deg]", "b2 [deg]",
              "b3 [deg]", "optimiser", "dr [m], du, dv [m/s]", "max altitude");
  double payload_first = 0.0, payload_second = 0.0;
  for (const auto knot : {mission::pitch_knot::first_stage_end, mission::pitch_knot::first_burnout}) {
    const std::string tag = knot == mission::pitch_knot::first_burnout ? "booster_separation_knot" : "core_burnout_knot";
    const auto s1 = solve<dynamics::inertial_orbit_plane>(in, knot);
    const auto s2 = solve<dynamics::planet_fixed>(in, knot);
    auto failed = [&](const char* formulation, const auto& s) {
      if (!s.usable())
        std::printf("%-46s | no payload: %s\n", (std::string(formulation) + ", " + knot_name(knot)).c_str(), s.failure.c_str());
      return !s.usable();
    };
    const bool failed1 = failed("1st formulation", s1), failed2 = failed("2nd formulation", s2);
    if (failed1 || failed2) {
      std::printf("\nNo output written (the previous files in %s are untouched): an optimisation gave no trajectory.\n",
                  args.out_dir.c_str());
      return 2;
    }
    auto row = [&](const char* formulation, const auto& s) {
      const auto top = std::max_element(s.flight.samples.begin(), s.flight.samples.end(),
                                        [](const auto& a, const auto& b) { return a.altitude < b.altitude; });
      std::printf("%-46s | %12.2f | %9.2f %9.2f %9.2f | %-10s | %8.1e %8.1e %8.1e | %.1f km at %.0f s\n",
                  (std::string(formulation) + ", " + knot_name(knot)).c_str(), s.opt.payload, s.opt.beta[0] / deg,
                  s.opt.beta[1] / deg, s.opt.beta[2] / deg, std::string(to_string(s.opt.summary.status)).c_str(),
                  s.opt.residuals[0], s.opt.residuals[1], s.opt.residuals[2], top->altitude / 1000.0, top->t);
      all_converged = all_converged && s.opt.at_optimum();  // Ariane's 2nd formulation stalls at the noise floor
      return nlohmann::json{{"payload_kg", s.opt.payload}, {"beta1_deg", s.opt.beta[0] / deg}, {"beta2_deg", s.opt.beta[1] / deg},
                            {"beta3_deg", s.opt.beta[2] / deg}, {"t_v_s", s.opt.vertical_rise},
                            {"residuals", {{"radius_m", s.opt.residuals[0]}, {"radial_speed_mps", s.opt.residuals[1]},
                                           {"speed_mps", s.opt.residuals[2]}}},
                            {"optimizer", {{"status", std::string(to_string(s.opt.summary.status))},
                                           {"iterations", s.opt.summary.iterations},
                                           {"evaluations", s.opt.summary.function_evaluations}}},
                            {"max_altitude_km", top->altitude / 1000.0}, {"max_altitude_t_s", top->t},
                            {"events", example::events_json(s.flight.events(), earth::wgs84::equatorial_radius)}};
    };
    js["results"]["first_formulation"][tag] = row("1st formulation", s1);
    js["results"]["second_formulation"][tag] = row("2nd formulation", s2);
    const auto csv1 = out.csv("ariane5_first_formulation_" + tag + ".csv", s1.flight.samples);
    out.csv("ariane5_second_formulation_" + tag + ".csv", s2.flight.samples);
    curves.push_back({csv1, knot == mission::pitch_knot::first_burnout ? "t_{b1} = booster separation" : "t_{b1} = core burnout",
                      false});
    if (knot == mission::pitch_knot::first_burnout) {
      payload_first = s1.opt.payload;
      payload_second = s2.opt.payload;
      // The vehicle at the optimum: GLOW, thrust-to-weight, max q.
      const auto veh = a5::make(s1.opt.payload, in.core, in.boosters, in.upper);
      const auto& grp = veh.element<0>();
      const auto& core = boost::hana::at_c<0>(grp.stages);
      const auto& boost = boost::hana::at_c<1>(grp.stages);
      const double glow = veh.liftoff_mass(), g0 = earth::standard_gravity;
      const double p0 = propulsion::sea_level_pressure;
      const double tw0 = (core.engine.thrust(p0) + boost.engine.thrust(p0)) / (glow * g0);
      const auto& sep = s1.flight.events()[1];  // exists: the flight is usable (flown to its end)
      const double r = sep.inertial.position.norm(), g = earth::wgs84::mu / (r * r);
      const double p_sep = atmosphere::us76{}.at(r - earth::wgs84::equatorial_radius).pressure;
      const double tw_before = (core.engine.thrust(p_sep) + boost.engine.thrust(p_sep)) / (sep.mass_before * g);
      const double tw_after = core.engine.thrust(p_sep) / (sep.mass_after * g);
      const auto maxq = std::max_element(s1.flight.samples.begin(), s1.flight.samples.end(),
                                         [](const auto& a, const auto& b) { return a.dynamic_pressure < b.dynamic_pressure; });
      js["vehicle"] = {{"glow_kg", glow}, {"thrust_to_weight_liftoff", tw0}, {"thrust_to_weight_before_separation", tw_before},
                       {"thrust_to_weight_after_separation", tw_after}, {"max_q_kpa", maxq->dynamic_pressure / 1000.0},
                       {"max_q_t_s", maxq->t}, {"max_q_altitude_km", maxq->altitude / 1000.0}};
      std::printf("\nAt the optimum (booster-separation knot): GLOW %.1f t; thrust/weight %.2f at lift-off, %.2f just before and "
                  "%.2f just after booster separation (%.2f s, %.1f km);\nmax q %.1f kPa at %.1f s, %.1f km.\n",
                  glow / 1000.0, tw0, tw_before, tw_after, sep.t, (r - earth::wgs84::equatorial_radius) / 1000.0,
                  maxq->dynamic_pressure / 1000.0, maxq->t, maxq->altitude / 1000.0);
    }
  }
  std::printf("2nd vs 1st formulation payload (booster-separation knot): %+.4f %%\n", 100.0 * (payload_second / payload_first - 1.0));
  std::printf("Altitude profile: with thrust/weight 0.68 after booster separation the core cannot hold its altitude while it\n"
              "gains horizontal speed, so every optimum lofts the vehicle, lets it sink during the core burn and climbs again\n"
              "with the upper stage. With the pitch program's first knot at the core burnout (one quadratic over the whole\n"
              "652 s core burn) the loft overshoots the 200 km target and comes back, as in the paper's Fig. 8; with the knot\n"
              "at booster separation the loft stays below 200 km and the payload is higher.\n");

  out.json(js);
  if (args.plots) {
    using example::figure_style;
    out.plot("ariane5_altitude.png", "Ariane 5: altitude (Fig. 8a)", 2, "altitude [km]", curves, figure_style::compare);
    out.plot("ariane5_velocity.png", "Ariane 5: velocity relative to the Earth (Fig. 8b)", 3, "relative speed [m/s]", curves,
             figure_style::compare);
    out.plot("ariane5_dynamic_pressure.png", "Ariane 5: dynamic pressure", 7, "dynamic pressure [kPa]", curves,
             figure_style::compare);
  }
  out.commit();
  std::printf("wrote %s and the trajectory CSV files in %s\n", out.json_path().c_str(), args.out_dir.c_str());
  if (args.plots)
    std::printf("wrote ariane5_altitude.png, ariane5_velocity.png, ariane5_dynamic_pressure.png in %s\n", args.out_dir.c_str());
  return all_converged ? 0 : 2;
} catch (const std::exception& e) {
  std::cerr << "ariane5: " << e.what() << '\n';
  return 1;
}
