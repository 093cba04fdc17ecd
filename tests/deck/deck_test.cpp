// Mission decks (deck/): the three paper decks build the numbers of vehicles/*.hpp and fly bit-identically to the
// type lists; malformed decks and bad --set values are refused, each with its JSON path, the value and what was
// expected, before anything is built or flown.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <gtest/gtest.h>

#include "lvtraj/deck/build.hpp"
#include "lvtraj/deck/dispersions.hpp"
#include "lvtraj/deck/parse.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/missions/gto_demo.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/ariane5.hpp"
#include "lvtraj/vehicles/gto_demo.hpp"
#include "lvtraj/vehicles/vls1.hpp"
#include "lvtraj/vehicles/vls_alfa.hpp"

namespace {

using namespace lvtraj;
using deck::json;

std::string deck_path(const char* name) { return std::string(LVTRAJ_SOURCE_DIR) + "/examples/missions/" + name; }

bool same_bits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

/// Two vehicles in their environments fly the same bits, the type list under `typed_law`, the deck's under `deck_law`.
template <class Typed, class TypedEnv, class Env, class TypedLaw, class DeckLaw>
void expect_same_flight(const Typed& typed, const TypedEnv& typed_env, const deck::deck_vehicle& v, const Env& env,
                        const TypedLaw& typed_law, const DeckLaw& deck_law) {
  EXPECT_EQ(v.liftoff_mass(), typed.liftoff_mass());
  const auto a = simulate::fly<dynamics::inertial_orbit_plane>(typed, typed_env, typed_law);
  const auto b = simulate::fly<dynamics::inertial_orbit_plane>(v, env, deck_law);
  ASSERT_TRUE(a.ok());
  ASSERT_TRUE(b.ok());
  ASSERT_EQ(a.events().size(), b.events().size());
  for (std::size_t k = 0; k < a.events().size(); ++k) {
    const auto &x = a.events()[k], &y = b.events()[k];
    EXPECT_EQ(x.kind, y.kind) << k;
    EXPECT_TRUE(same_bits(x.t, y.t)) << k << ": " << x.t << " vs " << y.t;
    EXPECT_TRUE(same_bits(x.mass_after, y.mass_after)) << k << ": " << x.mass_after << " vs " << y.mass_after;
    for (int i = 0; i < 3; ++i) {
      EXPECT_TRUE(same_bits(x.inertial.position[i], y.inertial.position[i])) << k;
      EXPECT_TRUE(same_bits(x.inertial.velocity[i], y.inertial.velocity[i])) << k;
    }
  }
  EXPECT_EQ(a.rhs_evaluations, b.rhs_evaluations);
}

/// The deck's vehicle in the deck's environment, and the type list in its own, fly the same bits (under the deck's
/// polynomial pitch, or the given laws: the type list's, then the deck's).
template <class Typed, class TypedEnv, class TypedLaw = int, class DeckLaw = int>
void expect_flies_like(const char* file, const Typed& typed, const TypedEnv& typed_env, const TypedLaw& typed_law = {},
                       const DeckLaw& deck_law = {}) {
  SCOPED_TRACE(file);
  const auto d = deck::load(deck_path(file));
  const auto v = deck::make_vehicle(d.vehicle);
  const auto env = deck::make_environment(d.environment);
  EXPECT_EQ(env.site.latitude, typed_env.site.latitude);
  EXPECT_EQ(env.site.longitude, typed_env.site.longitude);
  if constexpr (std::is_same_v<TypedLaw, int>) {
    const auto pitch = deck::polynomial_pitch_of(d.mission.steering, v);
    expect_same_flight(typed, typed_env, v, env, pitch, pitch);
  } else {
    expect_same_flight(typed, typed_env, v, env, typed_law, deck_law);
  }
}

TEST(Deck, PaperDecksFlyBitIdenticalToTheTypeLists) {
  expect_flies_like("vls1.json", vehicles::vls1::make(), vehicles::vls1::environment());
  expect_flies_like("ariane5.json", vehicles::ariane5::make(), vehicles::ariane5::environment());
  expect_flies_like("vls_alfa.json", vehicles::vls_alfa::make(), vehicles::vls1::environment());
}

// The transfer-orbit deck is tests/mission/gto_test.cpp's problem at its crude start: the demonstrator's vehicle
// (its two booster groups as 4 and 2 identical boosters) under the 5-node table, padded to the deck's 8 nodes
// (the padding repeats the last node: the same angles), flies the same bits.
TEST(Deck, GtoDeckIsTheDemonstratorAtItsCrudeStart) {
  namespace gto = missions::gto_demo;
  const auto p = gto::make_problem(gto::transfer_orbit(gto::target_raan_deg, gto::target_arg_perigee_deg));
  const auto x = gto::crude_start(p);
  const auto typed_table = control::angle_table<gto::nodes>::from_parameters(gto::node_times, std::span<const double>(x.data() + 1, 2 * gto::nodes),
                                                                            gto::vertical_rise);
  const auto d = deck::load(deck_path("gto_demo.json"));
  const auto deck_table = deck::angle_table_of(d.mission.steering);
  for (std::size_t k = 0; k < gto::nodes; ++k) {
    EXPECT_EQ(deck_table.pitch[k], typed_table.pitch[k]) << k;
    EXPECT_EQ(deck_table.time[k], typed_table.time[k]) << k;
  }
  expect_flies_like("gto_demo.json", vehicles::gto_demo::make(), vehicles::gto_demo::environment(), typed_table, deck_table);
}

TEST(Deck, PaperDecksHoldThePapersNumbers) {
  const auto d = deck::load(deck_path("vls1.json"));
  ASSERT_EQ(d.vehicle.stages.size(), 4u);
  const vehicle::table_row rows[] = {vehicles::vls1::stage1, vehicles::vls1::stage2, vehicles::vls1::stage3, vehicles::vls1::stage4};
  for (std::size_t k = 0; k < 4; ++k) {
    const auto& r = d.vehicle.stages[k].row;
    EXPECT_EQ(r.propellant_mass, rows[k].propellant_mass) << k;
    EXPECT_EQ(r.dry_mass, rows[k].dry_mass) << k;
    EXPECT_EQ(r.isp_vacuum, rows[k].isp_vacuum) << k;
    EXPECT_EQ(r.burn_time, rows[k].burn_time) << k;
    EXPECT_EQ(r.cd_s, rows[k].cd_s) << k;
  }
  EXPECT_EQ(d.vehicle.stages[0].row.exit_area, vehicles::vls1::default_first_stage_exit_area);  // reading (b)
  EXPECT_EQ(*d.vehicle.stages[2].coast_after, vehicles::vls1::paper_coast);
  EXPECT_EQ(d.mission.target.altitude, 500e3);
  // the deck's pitch program is the paper's (Table 3) up to the knot's rounding: t_b1 = m / (m / t_b)
  const auto pitch = deck::polynomial_pitch_of(d.mission.steering, deck::make_vehicle(d.vehicle));
  const auto paper = vehicles::vls1::paper_pitch();
  EXPECT_NEAR(pitch.t_b1, paper.t_b1, 1e-12);  // two roundings of a 62.8 s burn time
  EXPECT_NEAR(pitch.t_bf, paper.t_bf, 1e-12);
  EXPECT_EQ(pitch.beta1, paper.beta1);
  const auto a5 = deck::load(deck_path("ariane5.json"));
  ASSERT_EQ(a5.vehicle.booster_groups.size(), 1u);
  EXPECT_EQ(a5.vehicle.booster_groups[0].count, 2);
  EXPECT_EQ(a5.vehicle.booster_groups[0].count * a5.vehicle.booster_groups[0].booster.row.propellant_mass,
            vehicles::ariane5::boosters.propellant_mass);
}

// ---- malformed decks ---------------------------------------------------------------------------------------------

json base() { return deck::read_json(deck_path("vls1.json")); }
json ariane() { return deck::read_json(deck_path("ariane5.json")); }
json gto() { return deck::read_json(deck_path("gto_demo.json")); }
json inclined() { return deck::read_json(deck_path("ariane5_51deg.json")); }
json phased() { return deck::read_json(deck_path("vls1_linear_tangent.json")); }

/// Expects `d` to be refused by parse() with a message containing every one of `parts`.
void expect_refused(const json& d, const std::vector<std::string>& parts) {
  try {
    (void)deck::parse(d);
    ADD_FAILURE() << "accepted: " << d.dump();
  } catch (const deck::deck_error& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << "\n  lacks: " << p;
  }
}

enum class from { vls1, ariane5, gto, inclined, phased };

struct bad_deck {
  const char* what;
  std::function<void(json&)> change;
  std::vector<std::string> message;
  from deck = from::vls1;
};

TEST(Deck, MalformedDecksAreNamedErrors) {
  const std::vector<bad_deck> cases = {
      {"missing payload", [](json& j) { j["vehicle"].erase("payload_kg"); }, {"vehicle.payload_kg: missing", "must be a number >= 0"}},
      {"missing dry mass", [](json& j) { j["vehicle"]["stages"][0].erase("dry_mass_kg"); }, {"vehicle.stages[0].dry_mass_kg: missing", "> 0"}},
      {"missing environment", [](json& j) { j.erase("environment"); }, {"environment: missing", "an object"}},
      {"missing engine", [](json& j) { j["vehicle"]["stages"][3].erase("engine"); }, {"vehicle.stages[3].engine: missing"}},
      {"a number as a string", [](json& j) { j["vehicle"]["stages"][1]["propellant_kg"] = "7140"; },
       {"vehicle.stages[1].propellant_kg = \"7140\": must be a number > 0 (got a string)"}},
      {"a non-numeric string", [](json& j) { j["vehicle"]["stages"][1]["engine"]["isp_vacuum_s"] = "abc"; },
       {"vehicle.stages[1].engine.isp_vacuum_s = \"abc\": must be a number > 0"}},
      {"a boolean mass", [](json& j) { j["vehicle"]["payload_kg"] = true; }, {"vehicle.payload_kg = true: must be a number >= 0 (got a boolean)"}},
      {"stages as an object", [](json& j) { j["vehicle"]["stages"] = json::object(); }, {"vehicle.stages = {}: must be an array of 1 to 5 stages"}},
      {"NaN", [](json& j) { j["vehicle"]["stages"][1]["engine"]["isp_vacuum_s"] = std::nan(""); },
       {"vehicle.stages[1].engine.isp_vacuum_s", "must be a finite number > 0"}},
      {"unknown key (typo)", [](json& j) { j["vehicle"]["stages"][0]["dry_mas_kg"] = 6200; },
       {"vehicle.stages[0].dry_mas_kg: unknown key", "known here: name, engine_type, dry_mass_kg"}},
      {"unknown top-level key", [](json& j) { j["vehicles"] = json::object(); }, {"vehicles: unknown key"}},
      {"unknown engine key", [](json& j) { j["vehicle"]["stages"][0]["engine"]["isp_vac_s"] = 1; }, {"vehicle.stages[0].engine.isp_vac_s: unknown key"}},
      {"negative dry mass", [](json& j) { j["vehicle"]["stages"][0]["dry_mass_kg"] = -3; }, {"vehicle.stages[0].dry_mass_kg = -3: must be > 0"}},
      {"zero propellant", [](json& j) { j["vehicle"]["stages"][2]["propellant_kg"] = 0; }, {"vehicle.stages[2].propellant_kg = 0: must be > 0"}},
      {"negative Isp (the issue's example)", [](json& j) { j["vehicle"]["stages"][1]["engine"]["isp_vacuum_s"] = -3; },
       {"vehicle.stages[1].engine.isp_vacuum_s = -3: must be > 0"}},
      {"negative payload", [](json& j) { j["vehicle"]["payload_kg"] = -1.5; }, {"vehicle.payload_kg = -1.5: must be >= 0"}},
      {"sea-level Isp above vacuum Isp", [](json& j) { j["vehicle"]["stages"][1]["engine"]["isp_sea_level_s"] = 300.0; },
       {"vehicle.stages[1].engine.isp_sea_level_s = 300.0: must be <= isp_vacuum_s = 279.1"}},
      {"both sea-level Isp and exit area", [](json& j) { j["vehicle"]["stages"][0]["engine"]["isp_sea_level_s"] = 240.0; },
       {"vehicle.stages[0].engine.exit_area_m2 = 1.8: must be absent when isp_sea_level_s is given"}},
      {"two engine forms", [](json& j) { j["vehicle"]["stages"][1]["engine"]["thrust_vacuum_N"] = 3e5; },
       {"vehicle.stages[1].engine: must have exactly one of isp_vacuum_s (with burn_time_s) or thrust_vacuum_N", "not both"}},
      {"no engine form", [](json& j) { j["vehicle"]["stages"][1]["engine"] = json::object(); }, {"vehicle.stages[1].engine: must have exactly one of"}},
      {"zero mass flow", [](json& j) { j["vehicle"]["stages"][1]["engine"] = {{"thrust_vacuum_N", 3e5}, {"mass_flow_kg_s", 0}}; },
       {"vehicle.stages[1].engine.mass_flow_kg_s = 0: must be > 0"}},
      {"empty stage list", [](json& j) { j["vehicle"]["stages"] = json::array(); }, {"vehicle.stages = []: must be an array of 1 to 5 stages", "(got 0)"}},
      {"six stages (unsupported shape)", [](json& j) { for (int k = 0; k < 2; ++k) j["vehicle"]["stages"].push_back(j["vehicle"]["stages"][1]); },
       {"vehicle.stages", "the supported shape: 1 to 5 serial stages", "(got 6)"}},
      {"three booster groups (unsupported shape)",
       [](json& j) { auto g = j["vehicle"]["booster_groups"][0]; j["vehicle"]["booster_groups"] = {g, g, g}; },
       {"vehicle.booster_groups", "the supported shape: 0 to 2", "(got 3)"}, from::ariane5},
      {"coast after the last stage (unsupported shape)", [](json& j) { j["vehicle"]["stages"][3]["coast_after_s"] = 10; },
       {"vehicle.stages[3].coast_after_s = 10", "coasts are supported between two stages, not after the last"}},
      {"a solid motor restarting", [](json& j) {
         j["vehicle"]["stages"][3]["restart"] = {{"first_burn_propellant_kg", 400}, {"first_burn_time_s", 30}, {"coast_s", 100}, {"second_burn_time_s", 30}};
       }, {"vehicle.stages[3].restart", "must be absent for a solid motor (only a liquid engine restarts)"}},
      {"zero boosters", [](json& j) { j["vehicle"]["booster_groups"][0]["count"] = 0; },
       {"vehicle.booster_groups[0].count = 0: must be an integer in [1, 64]"}, from::ariane5},
      {"a fractional booster count", [](json& j) { j["vehicle"]["booster_groups"][0]["count"] = 2.5; },
       {"vehicle.booster_groups[0].count = 2.5: must be an integer in [1, 64]"}, from::ariane5},
      {"negative ignition time", [](json& j) { j["vehicle"]["booster_groups"][0]["ignition_time_s"] = -1; },
       {"vehicle.booster_groups[0].ignition_time_s = -1: must be >= 0"}, from::ariane5},
      {"target below the surface", [](json& j) { j["mission"]["target"]["altitude_km"] = -5; },
       {"mission.target.altitude_km = -5: must be >= 100 km (above the surface and the sensible atmosphere)"}},
      {"target inside the atmosphere", [](json& j) { j["mission"]["target"]["altitude_km"] = 50; }, {"mission.target.altitude_km = 50: must be >= 100 km"}},
      {"apogee below perigee", [](json& j) { j["mission"]["target"] = {{"type", "elliptic"}, {"perigee_altitude_km", 300}, {"apogee_altitude_km", 200}}; },
       {"mission.target.apogee_altitude_km = 200.0: must be >= perigee_altitude_km = 300"}},
      {"unknown atmosphere", [](json& j) { j["environment"]["atmosphere"]["model"] = "us62"; },
       {"environment.atmosphere.model = \"us62\": must be one of \"us76\", \"exponential\", \"vacuum\""}},
      {"exponential atmosphere without its scale height", [](json& j) {
         j["environment"]["atmosphere"] = {{"model", "exponential"}, {"sea_level_density_kg_m3", 1.225}};
       }, {"environment.atmosphere.scale_height_m: missing (must be a number > 0)"}},
      {"latitude beyond the pole", [](json& j) { j["environment"]["site"] = {{"latitude_deg", 95}, {"longitude_deg", 0}}; },
       {"environment.site.latitude_deg = 95: must be in [-90, 90]"}},
      {"latitude given twice", [](json& j) { j["environment"]["site"]["latitude_deg"] = -2.4; },
       {"environment.site.latitude_deg", "must be exactly one of latitude_deg or latitude_dms"}},
      {"a g0 other than the standard", [](json& j) { j["environment"]["planet"] = {{"g0_m_s2", 9.81}}; },
       {"environment.planet.g0_m_s2 = 9.81: must be 9.80665"}},
      {"a bad launch epoch", [](json& j) { j["environment"]["launch_epoch_utc"] = "tomorrow"; },
       {"environment.launch_epoch_utc = \"tomorrow\": must be a UTC date and time"}},
      {"Mach numbers not increasing", [](json& j) {
         j["vehicle"]["stages"][0]["aero"] = {{"mach", {0.0, 2.0, 1.0}}, {"cd", {0.3, 0.5, 0.4}}, {"reference_area_m2", 1.0}};
       }, {"vehicle.stages[0].aero.mach[2] = 1.0: must be > the previous Mach number"}},
      {"a C_D table too long", [](json& j) {
         std::vector<double> m(17);
         for (std::size_t k = 0; k < m.size(); ++k) m[k] = static_cast<double>(k);
         j["vehicle"]["stages"][0]["aero"] = {{"mach", m}, {"cd", m}, {"reference_area_m2", 1.0}};
       }, {"vehicle.stages[0].aero.mach", "must be an array of 2 to 16 numbers (got 17)"}},
      {"a pitch start outside its bounds", [](json& j) { j["mission"]["steering"]["beta_deg"]["start"][1] = 95; },
       {"mission.steering.beta_deg.start[1] = 95", "in [min, max] = [0, 90]"}},
      {"an unknown objective", [](json& j) { j["mission"]["objective"] = "max_payload"; },
       {"mission.objective = \"max_payload\": must be one of \"maximum_payload\", \"maximum_final_mass\", \"minimum_time\""}},
      {"a tolerance outside its range", [](json& j) { j["mission"]["solver"]["relative_tolerance"] = 1e-3; },
       {"mission.solver.relative_tolerance = 0.001: must be in [1e-14, 1e-07]"}},
      {"maximum payload without a payload variable", [](json& j) { j["mission"]["variables"].erase("payload_kg"); },
       {"mission.variables.payload_kg: missing (must be given: the objective maximum_payload varies it)"}},
      {"a restart's first burn using all the propellant", [](json& j) {
         j["vehicle"]["stages"][3]["engine_type"] = "liquid";
         j["vehicle"]["stages"][3]["restart"] = {{"first_burn_propellant_kg", 820}, {"first_burn_time_s", 30}, {"coast_s", 100}, {"second_burn_time_s", 30}};
       }, {"vehicle.stages[3].restart.first_burn_propellant_kg = 820", "< propellant_kg = 820"}},
      {"the deck is not an object", [](json& j) { j = json::array({1, 2}); }, {"the deck = [1,2]: must be an object"}},
      // the table-steered shapes (examples/missions/gto_demo.json, ariane5_51deg.json)
      {"an angle table without its yaw", [](json& j) { j["mission"]["steering"].erase("yaw_deg"); },
       {"mission.steering.yaw_deg: missing"}, from::gto},
      {"a pitch node count unlike the node times", [](json& j) { j["mission"]["steering"]["pitch_deg"]["start"].push_back(0); },
       {"mission.steering.pitch_deg.start", "must be an array of 5 to 5 numbers (got 6)"}, from::gto},
      {"nine table nodes", [](json& j) { j["mission"]["steering"]["node_times_s"] = {10, 20, 30, 40, 50, 60, 70, 80, 90}; },
       {"mission.steering.node_times_s", "must be an array of 2 to 8 numbers (got 9)"}, from::gto},
      {"table nodes not increasing", [](json& j) { j["mission"]["steering"]["node_times_s"][2] = 50; },
       {"mission.steering.node_times_s[2] = 50.0: must be > the previous node time"}, from::gto},
      {"a yaw node beyond 90 deg", [](json& j) { j["mission"]["steering"]["yaw_deg"]["max"][1] = 120; },
       {"mission.steering.yaw_deg.max[1] = 120: must be in [-90, 90]"}, from::gto},
      {"a keplerian target without its RAAN", [](json& j) { j["mission"]["target"].erase("raan_deg"); },
       {"mission.target.raan_deg: missing"}, from::gto},
      {"an inclination beyond 180 deg", [](json& j) { j["mission"]["target"]["inclination_deg"] = 190; },
       {"mission.target.inclination_deg = 190: must be in [0, 180]"}, from::gto},
      {"a transfer orbit's perigee in the atmosphere", [](json& j) { j["mission"]["target"]["perigee_altitude_km"] = 80; },
       {"mission.target.perigee_altitude_km = 80: must be >= 100 km"}, from::gto},
      {"a cut-off fraction of 1.5", [](json& j) { j["mission"]["variables"]["final_burn"]["min_fraction"] = 1.5; },
       {"mission.variables.final_burn.min_fraction = 1.5: must be in (0, 1]"}, from::gto},
      {"a launch delay beyond a day", [](json& j) { j["mission"]["variables"]["launch_delay_s"]["max"] = 1e5; },
       {"mission.variables.launch_delay_s.max = 100000.0: must be in [-86400, 86400]"}, from::gto},
      {"a plane table without its azimuth", [](json& j) { j["mission"]["steering"].erase("azimuth_deg"); },
       {"mission.steering.azimuth_deg: missing"}, from::inclined},
      {"an azimuth start outside its bounds", [](json& j) { j["mission"]["steering"]["azimuth_deg"]["start"] = 80; },
       {"mission.steering.azimuth_deg.start = 80.0: must be in [min, max] = [0, 70]"}, from::inclined},
      {"an azimuth beyond 180 deg", [](json& j) { j["mission"]["steering"]["azimuth_deg"]["max"] = 200; },
       {"mission.steering.azimuth_deg.max = 200: must be in [-180, 180]"}, from::inclined},
      {"a typo in a plane table", [](json& j) { j["mission"]["steering"]["azimuth"] = 30; },
       {"mission.steering.azimuth: unknown key"}, from::inclined},
      {"an unknown steering family", [](json& j) { j["mission"]["steering"]["family"] = "plane_table"; },
       {"mission.steering.family = \"plane_table\": must be one of \"polynomial_pitch\", \"angle_table\", \"inertial_plane_table\""},
       from::inclined},
      // the per-phase steering (examples/missions/vls1_linear_tangent.json)
      {"a linear tangent from a stage beyond the last", [](json& j) { j["mission"]["steering"]["phases"][1]["from_stage"] = 4; },
       {"mission.steering.phases[1].from_stage = 4: must be an integer in [1, 3]"}, from::phased},
      {"a linear tangent from the first stage, by name", [](json& j) { j["mission"]["steering"]["phases"][1]["from_stage"] = "stage1"; },
       {"mission.steering.phases[1].from_stage = \"stage1\": must be a stage after the first (the polynomial pitch flies from lift-off)"},
       from::phased},
      {"a linear tangent from a stage not in the vehicle", [](json& j) { j["mission"]["steering"]["phases"][1]["from_stage"] = "stage5"; },
       {"mission.steering.phases[1].from_stage: no such stage (must be a stage's name or index: stage1 or 0, stage2 or 1"}, from::phased},
      {"a linear tangent from a fractional stage", [](json& j) { j["mission"]["steering"]["phases"][1]["from_stage"] = 2.5; },
       {"mission.steering.phases[1].from_stage = 2.5: must be a stage's name or index (got a number)"}, from::phased},
      {"an unknown family inside phases", [](json& j) { j["mission"]["steering"]["phases"][1]["family"] = "bilinear_tangent"; },
       {"mission.steering.phases[1].family = \"bilinear_tangent\": must be one of \"linear_tangent\""}, from::phased},
      {"the phases in the other order", [](json& j) {
         auto& p = j["mission"]["steering"]["phases"];
         std::swap(p[0], p[1]);
       }, {"mission.steering.phases[0].family = \"linear_tangent\": must be one of \"polynomial_pitch\""}, from::phased},
      {"phases together with a family", [](json& j) { j["mission"]["steering"]["family"] = "polynomial_pitch"; },
       {"mission.steering.family = \"polynomial_pitch\": must be absent with phases (each phase names its family)"}, from::phased},
      {"three phases", [](json& j) { j["mission"]["steering"]["phases"].push_back(j["mission"]["steering"]["phases"][1]); },
       {"mission.steering.phases", "must be an array of 2 to 2 steering phases (the supported set: [polynomial_pitch, linear_tangent]) (got 3)"},
       from::phased},
      {"a linear tangent without its rate", [](json& j) { j["mission"]["steering"]["phases"][1].erase("tan_pitch_rate_per_s"); },
       {"mission.steering.phases[1].tan_pitch_rate_per_s: missing (must be an object"}, from::phased},
      {"a linear tangent without its stage", [](json& j) { j["mission"]["steering"]["phases"][1].erase("from_stage"); },
       {"mission.steering.phases[1].from_stage: missing (must be a stage's name or index)"}, from::phased},
      {"a linear tangent's pitch0 at 90 deg", [](json& j) { j["mission"]["steering"]["phases"][1]["pitch0_deg"]["max"] = 90; },
       {"mission.steering.phases[1].pitch0_deg.max = 90: must be in (-90, 90)"}, from::phased},
      {"a polynomial pitch phase with a knot", [](json& j) { j["mission"]["steering"]["phases"][0]["knot"] = "first_burnout"; },
       {"mission.steering.phases[0].knot: unknown key (known here: family, vertical_rise_s, last_knot, beta_deg)"}, from::phased},
      {"an unknown last knot", [](json& j) { j["mission"]["steering"]["phases"][0]["last_knot"] = "injection"; },
       {"mission.steering.phases[0].last_knot = \"injection\": must be one of \"segment_end\", \"final_burnout\""}, from::phased},
      {"a vertical rise beside the phases", [](json& j) { j["mission"]["steering"]["vertical_rise_s"] = 6; },
       {"mission.steering.vertical_rise_s: unknown key (known here: phases)"}, from::phased},
  };
  ASSERT_GE(cases.size(), 30u);
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    json j = c.deck == from::ariane5 ? ariane() : c.deck == from::gto ? gto() : c.deck == from::inclined ? inclined()
           : c.deck == from::phased  ? phased() : base();
    c.change(j);
    expect_refused(j, c.message);
  }
}

// The per-phase steering's linear tangent takes over at the named stage's first sub-phase (VLS-1: stage 1, 2, 3, the
// coast, stage 4), by name or index; a stage that leaves the polynomial pitch one sub-phase (its knot at the first
// burnout would be its end) is refused by its JSON path when the vehicle is built.
TEST(Deck, PhasedSteeringStartsAtTheNamedStage) {
  const auto d = deck::load(deck_path("vls1_linear_tangent.json"));
  ASSERT_EQ(d.mission.steering.family, deck::phased_family);
  EXPECT_EQ(d.mission.steering.linear_tangent_stage, 3);
  EXPECT_DOUBLE_EQ(d.mission.steering.beta.start[1], 31.47 * units::deg);
  EXPECT_EQ(d.mission.steering.pitch0.max, 60.0);  // degrees, the law's layout
  EXPECT_EQ(d.mission.steering.last_knot, "segment_end");  // the default
  const auto v = deck::make_vehicle(d.vehicle);
  EXPECT_EQ(deck::linear_tangent_phase_of(d.mission.steering, v), 4u);
  json j = phased();
  j["mission"]["steering"]["phases"][1]["from_stage"] = 2;  // stage3, by index
  EXPECT_EQ(deck::linear_tangent_phase_of(deck::parse(j).mission.steering, v), 2u);
  j["mission"]["steering"]["phases"][1]["from_stage"] = "stage2";
  try {
    (void)deck::linear_tangent_phase_of(deck::parse(j).mission.steering, v);
    ADD_FAILURE() << "accepted a linear tangent from stage2";
  } catch (const deck::deck_error& e) {
    EXPECT_NE(std::string(e.what()).find("mission.steering.phases[1].from_stage = 1: must be a stage that leaves the polynomial "
                                         "pitch two sub-phases or more (it starts at sub-phase 1"),
              std::string::npos)
        << e.what();
  }
}

/// Writes `text` to a temporary deck file and expects read_json to refuse it with `part`.
void expect_file_refused(const std::string& text, const std::string& part) {
  const auto path = std::filesystem::temp_directory_path() / ("lvtraj_bad_deck_" + std::to_string(std::hash<std::string>{}(text)) + ".json");
  std::ofstream(path) << text;
  try {
    (void)deck::read_json(path.string());
    ADD_FAILURE() << "accepted: " << text;
  } catch (const deck::deck_error& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
  std::filesystem::remove(path);
}

TEST(Deck, FilesThatAreNotDecksAreNamedErrors) {
  expect_file_refused("", "empty file (must be a JSON object)");
  expect_file_refused("  \n\t ", "empty file");
  expect_file_refused("{ vehicle: 1 }", "not JSON");
  expect_file_refused("{\"vehicle\": {\"payload_kg\": NaN}}", "not JSON");  // JSON has no NaN
  expect_file_refused("{\"a\": 1", "not JSON");
  try {
    (void)deck::read_json("/nonexistent/deck.json");
    ADD_FAILURE();
  } catch (const deck::deck_error& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/deck.json: cannot be read"), std::string::npos) << e.what();
  }
}

// ---- --set overrides ---------------------------------------------------------------------------------------------

TEST(Deck, OverridesSetValuesByPathOrStageName) {
  json j = base();
  EXPECT_EQ(deck::apply_override(j, "stage2.propellant_kg=5000"), "vehicle.stages[1].propellant_kg");
  EXPECT_EQ(deck::apply_override(j, "vehicle.stages[0].engine.exit_area_m2=1.5"), "vehicle.stages[0].engine.exit_area_m2");
  EXPECT_EQ(deck::apply_override(j, "mission.target.altitude_km=650.5"), "mission.target.altitude_km");
  EXPECT_EQ(deck::apply_override(j, "environment.atmosphere.model=vacuum"), "environment.atmosphere.model");
  const auto d = deck::parse(j);
  EXPECT_EQ(d.vehicle.stages[1].row.propellant_mass, 5000.0);
  EXPECT_EQ(d.vehicle.stages[0].row.exit_area, 1.5);
  EXPECT_EQ(d.mission.target.altitude, 650.5e3);
  EXPECT_EQ(d.environment.atmosphere, "vacuum");
  json a = ariane();
  deck::apply_override(a, "boosters.count=4");  // a booster group by its name; an integer stays an integer
  EXPECT_EQ(deck::parse(a).vehicle.booster_groups[0].count, 4);
}

/// Expects apply_override (then parse) to refuse `assignment` with a message containing `part`.
void expect_override_refused(const std::string& assignment, std::initializer_list<std::string> parts) {
  SCOPED_TRACE(assignment);
  json j = base();
  try {
    deck::apply_override(j, assignment);
    (void)deck::parse(j);
    ADD_FAILURE() << "accepted";
  } catch (const deck::deck_error& e) {
    for (const auto& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos) << e.what() << "\n  lacks: " << p;
  }
}

TEST(Deck, BadOverridesAreNamedErrors) {
  expect_override_refused("stage2.propellant_kg=abc",
                          {"--set stage2.propellant_kg=abc: vehicle.stages[1].propellant_kg must be a finite decimal number, got \"abc\""});
  expect_override_refused("stage2.propellant_kg=", {"vehicle.stages[1].propellant_kg must be a finite decimal number, got an empty value"});
  expect_override_refused("stage2.propellant_kg=nan", {"must be a finite decimal number, got \"nan\""});
  expect_override_refused("stage2.propellant_kg=1e400", {"must be a finite decimal number, got \"1e400\""});
  expect_override_refused("stage2.propellant_kg=5000kg", {"got \"5000kg\""});
  expect_override_refused("stage2.propellant_kg=-5", {"vehicle.stages[1].propellant_kg = -5: must be > 0"});
  expect_override_refused("stage2.propelant_kg=5", {"vehicle.stages[1].propelant_kg: unknown key"});
  expect_override_refused("stage9.propellant_kg=1", {"--set stage9.propellant_kg=1: unknown key", "stage1, stage2, stage3, stage4"});
  expect_override_refused("vehicle.stages[7].propellant_kg=1", {"vehicle.stages[7]: no such element (vehicle.stages has 4 elements)"});
  expect_override_refused("vehicle.stages[x].propellant_kg=1", {"the index must be a whole number"});
  expect_override_refused("stage2.propellant_kg", {"--set stage2.propellant_kg: must be key=value"});
  expect_override_refused("=5", {"must be key=value"});
  expect_override_refused("mission.target.altitude_km=-20", {"mission.target.altitude_km = -20: must be >= 100 km"});
}

// ---- the dispersions section ---------------------------------------------------------------------------------------

json alfa() { return deck::read_json(deck_path("vls_alfa.json")); }

TEST(Deck, DispersionsSectionReadsByStageNameOrIndex) {
  const auto d = deck::load(deck_path("vls_alfa.json"));
  ASSERT_TRUE(d.dispersions);
  const auto& x = *d.dispersions;
  EXPECT_EQ(x.reserve, 40.0);
  ASSERT_EQ(x.stages.size(), 3u);
  EXPECT_EQ(x.stages[2].isp.standard_deviation(), 0.005 / 3.0);  // normal_3sigma stores sigma = 3-sigma / 3
  EXPECT_EQ(x.density_scale.kind, dispersion::distribution::shape::uniform);
  EXPECT_EQ(x.profile_altitude.back(), 80e3);
  EXPECT_EQ(x.beta0_min, -20.0 * units::deg);
  const auto set = deck::make_dispersions(x);
  EXPECT_EQ(set.stages, 3u);
  EXPECT_EQ(set.profile.nodes, 8u);
  EXPECT_EQ(set.size(), 4u * 3u + 5u + 8u);
  EXPECT_EQ(set.names()[8], "d_stage3_mass_flow");
  // by index: "2" is the upper stage
  json j = alfa();
  j["dispersions"]["stages"].erase("upper");
  j["dispersions"]["stages"]["2"] = {{"isp_relative", {{"distribution", "uniform"}, {"min", -0.01}, {"max", 0.02}}}};
  const auto by_index = deck::parse(j);
  EXPECT_DOUBLE_EQ(by_index.dispersions->stages[2].isp.mean(), 0.005);  // (min + max) / 2, one rounding
  EXPECT_EQ(by_index.dispersions->stages[2].mass_flow.kind, dispersion::distribution::shape::fixed);  // not given: none
  // 0.9973 is always among the reserve's probabilities
  j["dispersions"]["reserve_probabilities"] = {0.95};
  EXPECT_EQ(deck::parse(j).dispersions->probabilities, (std::vector<double>{0.95, 0.9973}));
  EXPECT_EQ(deck::last_stage_ignition_phase(deck::make_vehicle(d.vehicle)), 2u);  // after the two solid stages
}

TEST(Deck, MalformedDispersionsAreNamedErrors) {
  const std::vector<bad_deck> cases = {
      {"no reserve", [](json& j) { j["dispersions"].erase("reserve_kg"); }, {"dispersions.reserve_kg: missing"}},
      {"negative reserve", [](json& j) { j["dispersions"]["reserve_kg"] = -1; }, {"dispersions.reserve_kg = -1: must be > 0"}},
      {"an unknown stage", [](json& j) { j["dispersions"]["stages"]["stage9"] = json::object(); },
       {"dispersions.stages.stage9: no such stage (must be a stage's name or index: stage1 or 0, stage2 or 1, upper or 2)"}},
      {"a stage by name and index", [](json& j) { j["dispersions"]["stages"]["0"] = json::object(); },
       {"dispersions.stages.", "stage 0 is given twice (by its name and its index)"}},
      {"an unknown quantity", [](json& j) { j["dispersions"]["stages"]["upper"]["thrust_relative"] = json::object(); },
       {"dispersions.stages.upper.thrust_relative: unknown key", "known here: mass_flow_relative"}},
      {"an unknown distribution", [](json& j) { j["dispersions"]["drag_relative"]["distribution"] = "gaussian"; },
       {"dispersions.drag_relative.distribution = \"gaussian\": must be one of \"normal\", \"uniform\""}},
      {"a negative 3-sigma", [](json& j) { j["dispersions"]["stages"]["upper"]["isp_relative"]["three_sigma"] = -0.01; },
       {"dispersions.stages.upper.isp_relative.three_sigma = -0.01: must be in [0, 1)"}},
      {"a relative 3-sigma of 100 %", [](json& j) { j["dispersions"]["drag_relative"]["three_sigma"] = 1.0; },
       {"dispersions.drag_relative.three_sigma = 1.0: must be in [0, 1)"}},
      {"a 3-sigma as a string", [](json& j) { j["dispersions"]["drag_relative"]["three_sigma"] = "0.1"; },
       {"dispersions.drag_relative.three_sigma = \"0.1\": must be a number in [0, 1) (got a string)"}},
      {"a uniform with max < min", [](json& j) { j["dispersions"]["density_scale_relative"]["max"] = -0.05; },
       {"dispersions.density_scale_relative.max = -0.05: must be >= min = -0.03"}},
      {"a uniform's key on a normal", [](json& j) { j["dispersions"]["drag_relative"]["min"] = 0; },
       {"dispersions.drag_relative.min: unknown key"}},
      {"a lift-off error beyond a minute", [](json& j) { j["dispersions"]["liftoff_delay_s"]["three_sigma"] = 100; },
       {"dispersions.liftoff_delay_s.three_sigma = 100: must be in [0, 60]"}},
      {"profile altitudes not increasing", [](json& j) { j["dispersions"]["density_profile"]["altitude_km"][3] = 5; },
       {"dispersions.density_profile.altitude_km[3] = 5.0: must be > the previous altitude"}},
      {"profile sizes differ", [](json& j) { j["dispersions"]["density_profile"]["three_sigma_relative"].erase(0); },
       {"dispersions.density_profile.three_sigma_relative", "must be an array of 8 to 8 numbers (got 7)"}},
      {"too many profile nodes", [](json& j) { j["dispersions"]["density_profile"]["altitude_km"].push_back(90); },
       {"dispersions.density_profile.altitude_km", "must be an array of 2 to 8 numbers (got 9)"}},
      {"no profile", [](json& j) { j["dispersions"].erase("density_profile"); }, {"dispersions.density_profile: missing"}},
      {"a zero correlation length", [](json& j) { j["dispersions"]["density_profile"]["correlation_length_km"] = 0; },
       {"dispersions.density_profile.correlation_length_km = 0: must be > 0"}},
      {"a probability of 1", [](json& j) { j["dispersions"]["reserve_probabilities"] = {0.9, 1.0}; },
       {"dispersions.reserve_probabilities[1] = 1.0: must be in (0, 1)"}},
      {"guidance bounds reversed", [](json& j) { j["dispersions"]["guidance"]["zhat0"]["max"] = -7; },
       {"dispersions.guidance.zhat0.max = -7.0: must be > min = -6"}},
      {"a typo in the section", [](json& j) { j["dispersions"]["drag_relativ"] = json::object(); },
       {"dispersions.drag_relativ: unknown key", "known here: reserve_kg"}},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    json j = alfa();
    c.change(j);
    expect_refused(j, c.message);
  }
  // --set reaches the section by its JSON path
  json j = alfa();
  EXPECT_EQ(deck::apply_override(j, "dispersions.stages.upper.isp_relative.three_sigma=0.01"),
            "dispersions.stages.upper.isp_relative.three_sigma");
  EXPECT_EQ(deck::parse(j).dispersions->stages[2].isp.standard_deviation(), 0.01 / 3.0);
}

/// The same deviations applied to the type list and to the deck's sequence vehicle give the same flight, bit for bit
/// (dispersion::apply reads the sequence's run-time stages through the type list's burn<> and restart<> code).
TEST(Deck, DispersedSequenceFliesLikeTheDispersedTypeList) {
  const auto d = deck::load(deck_path("vls_alfa.json"));
  const auto set = deck::make_dispersions(*d.dispersions);
  dispersion::dispersion_set<3, deck::max_profile_nodes> typed_set;  // the same distributions in the type list's capacity
  std::copy(set.stage.begin(), set.stage.begin() + 3, typed_set.stage.begin());
  typed_set.drag = set.drag;
  typed_set.density = set.density;
  typed_set.profile = set.profile;
  typed_set.liftoff_clock = set.liftoff_clock;
  typed_set.pitch_over_time = set.pitch_over_time;
  typed_set.pitch_over_rate = set.pitch_over_rate;
  for (const std::uint64_t sample : {0u, 7u}) {
    SCOPED_TRACE(sample);
    const auto dev = set.draw(5, sample);
    const auto typed_dev = typed_set.draw(5, sample);
    EXPECT_EQ(dev.values(), typed_dev.values()) << "the draws do not depend on the capacity";
    auto v = deck::make_vehicle(d.vehicle);
    auto typed = vehicles::vls_alfa::make();
    dispersion::apply(dev, v);
    dispersion::apply(typed_dev, typed);
    const auto pitch = deck::polynomial_pitch_of(d.mission.steering, v);
    expect_same_flight(typed, vehicles::vls1::environment(), v, deck::make_environment(d.environment), pitch, pitch);
  }
  // a deviation set of another size is refused by name
  auto short_dev = set.draw(5, 0);
  short_dev.stages = 2;
  auto v = deck::make_vehicle(d.vehicle);
  EXPECT_THROW(dispersion::apply(short_dev, v), invalid_input);
}

}  // namespace
