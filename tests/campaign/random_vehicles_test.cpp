// The random-vehicle campaign: VLS-1-like vehicles with random data (absurd ones included), random sites
// (the equator among them) and random pitch programs, each flown in the three formulations. Checked: no crash, no
// hang (a wall-clock bound per flight), no NaN behind `ok`, bounded samples, and the three formulations agree on
// the status and on the states at every event. LVTRAJ_CAMPAIGN_VEHICLES=N flies N vehicles instead of 3000.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>

#include "lvtraj/dynamics/cartesian.hpp"
#include "lvtraj/dynamics/inertial_orbit_plane.hpp"
#include "lvtraj/dynamics/planet_fixed.hpp"
#include "lvtraj/simulate/fly.hpp"
#include "lvtraj/vehicles/vls1.hpp"

namespace {

using namespace lvtraj;
namespace vls1 = vehicles::vls1;
using clock_type = std::chrono::steady_clock;

struct random_case {
  vls1::type vehicle;
  earth::site site;
  control::polynomial_pitch pitch;
  simulate::options options;
  std::string description;
};

class generator {
 public:
  explicit generator(std::uint64_t seed) : rng_(seed) {}

  random_case next() {
    const auto st = [&](const vehicle::table_row& nominal, const char* who) {
      vehicle::table_row r = nominal;
      const bool absurd = chance(0.1);  // masses over six decades, burn times over nine
      r.propellant_mass *= absurd ? decades(-3, 3) : uniform(0.5, 1.5);
      r.dry_mass *= absurd ? decades(-3, 3) : uniform(0.5, 1.5);
      r.burn_time *= absurd ? decades(-9, 1) : uniform(0.5, 2.0);  // 2x longer: thrust/weight < 1 happens
      r.isp_vacuum = uniform(150.0, 450.0);
      r.cd_s *= uniform(0.0, 3.0);
      r.exit_area = chance(0.5) ? uniform(0.0, 2.0) : 0.0;
      return vehicle::burn<vehicle::solid_stage>{vehicle::make_stage<propulsion::solid_motor>(r, who)};
    };
    const double coast = chance(0.2) ? 0.0 : uniform(0.0, 1000.0);
    const double payload = chance(0.1) ? decades(-2, 4) : uniform(0.0, 600.0);
    random_case c{vehicle::make_vehicle(payload, st(vls1::stage1, "s1"), st(vls1::stage2, "s2"), st(vls1::stage3, "s3"),
                                        vehicle::coast{coast, {}}, st(vls1::stage4, "s4")),
                  {}, {}, {}, {}};
    const double u = uniform(0.0, 1.0);
    const double lat_deg = u < 0.15 ? 0.0 : u < 0.25 ? (chance(0.5) ? 1e-9 : -1e-9) : uniform(-85.0, 85.0);
    c.site = earth::site::from_degrees(lat_deg, uniform(-180.0, 180.0), chance(0.2) ? uniform(0.0, 3000.0) : 0.0);
    const double t_v = uniform(0.0, 20.0), t_b1 = t_v + decades(-1, 2.5), t_bf = t_b1 + decades(0, 3);
    c.pitch = control::polynomial_pitch::from_degrees(t_v, t_b1, t_bf, uniform(-30.0, 120.0), uniform(-60.0, 90.0),
                                                      uniform(-90.0, 90.0));
    c.options.max_steps = 20'000;  // a flight's work is bounded by this and by max_samples
    if (chance(0.1)) c.options.sample_interval = decades(-3, 1);
    char d[256];
    std::snprintf(d, sizeof d, "site %.9g deg, payload %.4g kg, coast %.4g s, lift-off %.4g kg, pitch (%.3g %.3g %.3g) s",
                  lat_deg, payload, coast, c.vehicle.liftoff_mass(), t_v, t_b1, t_bf);
    c.description = d;
    return c;
  }

 private:
  double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng_); }
  double decades(double a, double b) { return std::pow(10.0, uniform(a, b)); }
  bool chance(double p) { return uniform(0.0, 1.0) < p; }
  std::mt19937_64 rng_;
};

/// Wall-clock bound of one flight: a hang detector, not a speed requirement. A flight is bounded by max_steps
/// (2e4 steps, ~20 ms at ~1 us per step; ~0.5 s under the sanitizers); 10 s is far above either.
constexpr double hang_bound_s = 10.0;

template <class F>
auto fly_timed(const random_case& c, double& seconds) {
  auto env = vls1::environment();
  env.site = c.site;
  const auto t0 = clock_type::now();
  auto res = simulate::fly<F>(c.vehicle, env, c.pitch, c.options);
  seconds = std::chrono::duration<double>(clock_type::now() - t0).count();
  return res;
}

template <class Result>
void expect_sound(const Result& res, const random_case& c, double seconds, const char* who) {
  EXPECT_LT(seconds, hang_bound_s) << who << ": " << c.description;
  EXPECT_LE(res.samples.capacity(), c.options.max_samples) << who << ": " << c.description;  // memory bounded
  if (c.options.sample_interval == 0.0) {
    EXPECT_EQ(res.samples.capacity(), 0u) << who;
  }
  if (!res.ok()) return;
  EXPECT_TRUE(res.final_state.allFinite()) << who << ": NaN behind ok, " << c.description;
  EXPECT_TRUE(res.final_inertial.position.allFinite() && res.final_inertial.velocity.allFinite()) << who;
  for (const auto& e : res.events()) EXPECT_TRUE(e.state.allFinite() && e.inertial.position.allFinite()) << who;
  for (const auto& s : res.samples) EXPECT_TRUE(std::isfinite(s.altitude) && std::isfinite(s.mass)) << who;
}

/// The formulations integrate one physical model, so their states at every event differ by integration error
/// only. For VLS-1 at rtol 1e-10 that is ~1 cm and 1e-5 m/s (tests/dynamics/equivalence_test.cpp). The random
/// vehicles include stages burning in 1e-9 of their nominal time (1e9 times the thrust), flights of up to
/// ~3000 s and arcs near each chart's singularity (the planet-fixed one near vertical flight after its start-up,
/// the 1st near v = 0, before each hands back to the Cartesian chart), where rtol 1e-10 per step is amplified.
/// Measured over 10,000 vehicles (this seed): at most 1.2e-5 of |r| and 4e-5 of |v|. The bound is 1e-4 of the
/// reference state's |r| and |v|.
constexpr double relative_bound = 1e-4;

struct comparison {
  double worst_position = 0.0, worst_velocity = 0.0;
};

template <class A, class B>
void expect_same_flight(const A& a, const B& b, const random_case& c, const char* who, comparison& worst) {
  ASSERT_EQ(a.status, b.status) << who << ": " << to_string(a.status) << " vs " << to_string(b.status) << ", "
                                << c.description;
  ASSERT_EQ(a.events().size(), b.events().size()) << who << ": " << c.description;
  // The ground-impact record is the first state below the surface: it depends on each chart's step sequence.
  const std::size_t n = a.events().size() - (a.status == simulate::status::ground_impact ? 1 : 0);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& x = a.events()[k].inertial;
    const auto& y = b.events()[k].inertial;
    const double dp = (x.position - y.position).norm(), dv = (x.velocity - y.velocity).norm();
    const double rp = dp / y.position.norm(), rv = dv / y.velocity.norm();
    EXPECT_LT(rp, relative_bound) << who << ", event " << k << ": " << dp << " m, " << c.description;
    EXPECT_LT(rv, relative_bound) << who << ", event " << k << ": " << dv << " m/s, " << c.description;
    worst.worst_position = std::max(worst.worst_position, rp);
    worst.worst_velocity = std::max(worst.worst_velocity, rv);
  }
}

TEST(Campaign, RandomVehiclesFlyAlikeInEveryFormulation) {
  const char* env_n = std::getenv("LVTRAJ_CAMPAIGN_VEHICLES");
  const long n = env_n != nullptr ? std::atol(env_n) : 3000;
  generator gen(20261215);
  comparison worst;
  std::size_t ok = 0, impacts = 0, other = 0;
  double total_s = 0.0, max_s = 0.0;
  const char* env_case = std::getenv("LVTRAJ_CAMPAIGN_CASE");  // re-fly one case alone, with details
  const long only = env_case != nullptr ? std::atol(env_case) : -1;
  for (long i = 0; i < n; ++i) {
    const auto c = gen.next();
    if (only >= 0 && i != only) continue;
    double sa = 0, sb = 0, sc = 0;
    const auto ref = fly_timed<dynamics::cartesian>(c, sc);
    const auto a = fly_timed<dynamics::inertial_orbit_plane>(c, sa);
    const auto b = fly_timed<dynamics::planet_fixed>(c, sb);
    expect_sound(ref, c, sc, "Cartesian");
    expect_sound(a, c, sa, "1st");
    expect_sound(b, c, sb, "2nd");
    total_s += sa + sb + sc;
    max_s = std::max({max_s, sa, sb, sc});
    if (only >= 0)
      for (const auto* f : {&ref.final_inertial, &a.final_inertial, &b.final_inertial})
        std::printf("  t = %.9g s, r = %.9g m, v = %.9g m/s, m = %.9g kg\n", ref.final_time, f->position.norm(),
                    f->velocity.norm(), f->mass);
    if (only >= 0) std::printf("  steps %zu %zu %zu, final times %.9g %.9g %.9g\n", ref.steps, a.steps, b.steps, ref.final_time, a.final_time, b.final_time);
    ok += ref.ok();
    impacts += ref.status == simulate::status::ground_impact;
    other += !ref.ok() && ref.status != simulate::status::ground_impact;
    expect_same_flight(a, ref, c, "1st vs Cartesian", worst);
    expect_same_flight(b, ref, c, "2nd vs Cartesian", worst);
  }
  std::printf("%ld vehicles x 3 formulations: %zu ok, %zu ground impact, %zu stopped by a limit or a non-finite state; "
              "worst event difference %.3g of |r|, %.3g of |v|; flights %.3g ms on average, %.3g ms at most (wall clock)\n",
              n, ok, impacts, other, worst.worst_position, worst.worst_velocity, 1e3 * total_s / (3.0 * n), 1e3 * max_s);
}

}  // namespace
