// The dispersion campaign machinery: the counter-based generator against its published known answers, the
// distributions' moments, the dispersed atmosphere, and a toy campaign whose output is linear in its dispersions:
// its mean and sd against the analytic ones, its records bit-identical for any thread count and after a resume
// from a checkpoint cut short, and failing samples recorded with their status while the campaign goes on.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "lvtraj/atmosphere/us76.hpp"
#include "lvtraj/dispersion/atmosphere.hpp"
#include "lvtraj/dispersion/campaign.hpp"
#include "lvtraj/dispersion/random.hpp"
#include "lvtraj/dispersion/statistics.hpp"

namespace {

using namespace lvtraj;
namespace disp = lvtraj::dispersion;

TEST(Philox, MatchesRandom123KnownAnswers) {
  // Random123's tests/kat_vectors, the three philox4x32 10 lines (counter, key, expected output).
  using A4 = std::array<std::uint32_t, 4>;
  EXPECT_EQ(disp::philox4x32_10({0, 0, 0, 0}, {0, 0}), (A4{0x6627e8d5, 0xe169c58d, 0xbc57ac4c, 0x9b00dbd8}));
  EXPECT_EQ(disp::philox4x32_10({0xffffffff, 0xffffffff, 0xffffffff, 0xffffffff}, {0xffffffff, 0xffffffff}),
            (A4{0x408f276d, 0x41c83b0e, 0xa20bc7c6, 0x6d5451fd}));
  EXPECT_EQ(disp::philox4x32_10({0x243f6a88, 0x85a308d3, 0x13198a2e, 0x03707344}, {0xa4093822, 0x299f31d0}),
            (A4{0xd16cfe09, 0x94fdcceb, 0x5001e420, 0x24126ea1}));
}

TEST(Distributions, MomentsAndValidation) {
  const auto n = disp::distribution::normal_3sigma(1.0, 0.3);
  EXPECT_EQ(n.mean(), 1.0);
  EXPECT_DOUBLE_EQ(n.standard_deviation(), 0.1);
  const auto u = disp::distribution::uniform(-1.0, 3.0);
  EXPECT_EQ(u.mean(), 1.0);
  EXPECT_DOUBLE_EQ(u.standard_deviation(), 4.0 / std::sqrt(12.0));
  EXPECT_EQ(disp::distribution::none(2.5).sample({0.3, 0.7}), 2.5);
  EXPECT_THROW((void)disp::distribution::normal_3sigma(0.0, -1.0), invalid_input);
  EXPECT_THROW((void)disp::distribution::uniform(1.0, 0.0), invalid_input);
  // Draws are in the open interval (0, 1) and depend on (seed, index, k) only.
  const auto a = disp::draw(7, 123, 4), b = disp::draw(7, 123, 4), c = disp::draw(7, 124, 4);
  EXPECT_EQ(a.u1, b.u1);
  EXPECT_NE(a.u1, c.u1);
  EXPECT_GT(a.u1, 0.0);
  EXPECT_LT(a.u2, 1.0);
}

TEST(ScaledDensity, ScalesOnlyTheDensity) {
  const atmosphere::us76 base;
  const disp::scaled_density<atmosphere::us76, 3> identity(base);
  const disp::scaled_density<atmosphere::us76, 3> s(base, 0.10, {0.0, 20e3, 40e3}, {0.0, 0.2, -0.1});
  for (const double h : {0.0, 10e3, 30e3, 60e3}) {
    const auto b = base.at<double>(h), i = identity.at<double>(h), d = s.at<double>(h);
    EXPECT_EQ(i.density, b.density);
    EXPECT_EQ(d.pressure, b.pressure);  // the thrust's ambient pressure is not dispersed
    EXPECT_EQ(d.temperature, b.temperature);
    // delta: linear between the nodes (10 km: half of 0.2; 30 km: half-way from 0.2 to -0.1), held above 40 km
    const double delta = h == 0.0 ? 0.0 : h == 10e3 ? 0.1 : h == 30e3 ? 0.05 : -0.1;
    EXPECT_NEAR(d.density / b.density, 1.1 * (1.0 + delta), 1e-15);  // a few roundings of a product
  }
  EXPECT_THROW((disp::scaled_density<atmosphere::us76, 3>(base, -1.0, {0.0, 1.0, 2.0}, {0.0, 0.0, 0.0})), invalid_input);
}

TEST(DensityProfile, NodesCorrelateAsExpMinusDistanceOverLength) {
  const disp::density_profile<3> p{{0.0, 10e3, 30e3}, {0.3, 0.3, 0.3}, 10e3};
  constexpr int n = 20000;
  double s01 = 0, s02 = 0, s00 = 0;
  for (int i = 0; i < n; ++i) {
    std::array<double, 3> z{};
    for (std::uint32_t k = 0; k < 3; ++k) z[k] = disp::standard_normal(disp::draw(5, static_cast<std::uint64_t>(i), k));
    const auto d = p.deviations(z);
    s00 += d[0] * d[0];
    s01 += d[0] * d[1];
    s02 += d[0] * d[2];
  }
  // Correlations exp(-1) = 0.368 and exp(-3) = 0.050; a sample correlation's standard error is (1 - r^2) / sqrt(n)
  // <= 0.007, and the variance's relative standard error sqrt(2 / n) = 0.01: 4 standard errors each.
  EXPECT_NEAR(s00 / n, 0.01, 4 * 0.01 * 0.01);
  EXPECT_NEAR(s01 / s00, std::exp(-1.0), 0.028);
  EXPECT_NEAR(s02 / s00, std::exp(-3.0), 0.028);
}

/// y = 2 + 3 a + 0.5 b with a ~ N(0, sigma 0.1) (3-sigma 0.3) and b ~ U(-1, 1): mean 2, variance
/// 9 (0.01) + 0.25 / 3. Every 97th sample "misses its orbit", every 101st throws: both are recorded and skipped.
struct linear_toy {
  std::uint64_t seed = 11;
  static constexpr double mean = 2.0;
  static double sd() { return std::sqrt(9.0 * 0.01 + 0.25 / 3.0); }
  static std::vector<std::string> columns() { return {"margin_kg", "a", "b"}; }
  disp::sample_record operator()(std::uint64_t i) const {
    if (i % 101 == 5) throw std::runtime_error("toy evaluation error");
    const double a = disp::distribution::normal_3sigma(0.0, 0.3).sample(disp::draw(seed, i, 0));
    const double b = disp::distribution::uniform(-1.0, 1.0).sample(disp::draw(seed, i, 1));
    if (i % 97 == 3) return {i, disp::sample_status::orbit_not_reached, {disp::absent, a, b}};
    return {i, disp::sample_status::ok, {2.0 + 3.0 * a + 0.5 * b, a, b}};
  }
};

std::vector<std::uint64_t> all(std::uint64_t n) {
  std::vector<std::uint64_t> v(n);
  std::iota(v.begin(), v.end(), 0);
  return v;
}

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ToyCampaign, LinearOutputMatchesAnalyticMeanAndSd) {
  constexpr std::uint64_t n = 20000;
  const auto records = disp::evaluate(linear_toy{}, all(n), 2);
  const auto columns = linear_toy::columns();
  const std::vector<double> levels{0.9973}, percentiles{0.5};
  const auto st = disp::summarise(records, columns, 0, 2.0, levels, percentiles);
  // Failures recorded and counted, the campaign went on: 207 every-97th and 198 every-101st (5 samples are both).
  EXPECT_EQ(st.by_status[static_cast<int>(disp::sample_status::orbit_not_reached)], 207u - 2u);
  EXPECT_EQ(st.by_status[static_cast<int>(disp::sample_status::error)], 198u);
  EXPECT_EQ(records[5].status, disp::sample_status::error);
  EXPECT_TRUE(std::isnan(records[5].values[0]));
  const auto& y = st.columns[0];
  const double m = static_cast<double>(y.count);
  // Sampling errors: the mean's sd / sqrt(m) = 0.0030; the sd's ~ sd / sqrt(2 m) = 0.0021 (normal-like output, the
  // uniform part only lowers it). Bounds of 4 standard errors: a false failure has probability ~6e-5.
  EXPECT_NEAR(y.mean, linear_toy::mean, 4.0 * linear_toy::sd() / std::sqrt(m));
  EXPECT_NEAR(y.standard_deviation, linear_toy::sd(), 4.0 * linear_toy::sd() / std::sqrt(2.0 * m));
  // 2 % of the samples failed: the 99.73 % reserve is not covered.
  EXPECT_FALSE(st.reserves[0].covered());
  EXPECT_NEAR(st.failure_rate, (205.0 + 198.0) / n, 1e-15);
}

TEST(ToyCampaign, RecordsAreBitIdenticalForAnyThreadCount) {
  const auto one = disp::evaluate(linear_toy{}, all(3000), 1);
  for (const int threads : {2, 3, 7}) {
    std::vector<int> seen(3000, 0);  // the callback runs under evaluate()'s lock: no race on seen
    const auto many = disp::evaluate(linear_toy{}, all(3000), threads, [&](const disp::sample_record& r) { ++seen[r.index]; });
    EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 3000);  // every record reported exactly once
    ASSERT_EQ(many.size(), one.size());
    for (std::size_t k = 0; k < one.size(); ++k) EXPECT_EQ(disp::to_csv_line(many[k]), disp::to_csv_line(one[k]));
  }
}

TEST(ToyCampaign, ResumesFromACheckpointCutShortWithTheSameResultFile) {
  const auto dir = std::filesystem::temp_directory_path() / "lvtraj_dispersion_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto columns = linear_toy::columns();
  constexpr std::uint64_t n = 500;
  // The reference: everything in one go.
  auto ref = disp::evaluate(linear_toy{}, all(n), 2);
  disp::sort_and_check(ref, n);
  disp::write_records((dir / "ref.csv").string(), columns, ref);
  const std::string cp = (dir / "run.checkpoint").string();
  {
    disp::checkpoint c(cp, "toy seed=11", columns);
    const std::vector<std::uint64_t> first{7, 3, 400, 5, 8, 9};
    c.append(disp::evaluate(linear_toy{}, first, 2));
  }
  // A kill in the middle of a line: the last record is cut short.
  std::filesystem::resize_file(cp, std::filesystem::file_size(cp) - 4);
  EXPECT_THROW(disp::checkpoint(cp, "toy seed=12", columns), std::runtime_error);  // another campaign's file
  std::vector<disp::sample_record> records;
  {
    disp::checkpoint c(cp, "toy seed=11", columns);
    ASSERT_EQ(c.resumed().size(), 5u);  // the cut record is dropped
    const auto todo = disp::pending(n, c.resumed());
    EXPECT_EQ(todo.size(), n - 5);
    const auto rest = disp::evaluate(linear_toy{}, todo, 3);
    c.append(rest);
    records = c.resumed();
    records.insert(records.end(), rest.begin(), rest.end());
  }
  disp::sort_and_check(records, n);
  disp::write_records((dir / "run.csv").string(), columns, records);
  EXPECT_EQ(file_text(dir / "run.csv"), file_text(dir / "ref.csv"));
  // The completed checkpoint reads back whole: nothing left to compute.
  disp::checkpoint done(cp, "toy seed=11", columns);
  EXPECT_EQ(done.resumed().size(), n);
  EXPECT_TRUE(disp::pending(n, done.resumed()).empty());
  std::filesystem::remove_all(dir);
}

TEST(Records, RoundTripThroughTheirCsvLineExactly) {
  disp::sample_record r{42, disp::sample_status::ascent_failed, {0.1, disp::absent, -1.0 / 3.0, 1e-300, 6.02214076e23}};
  const std::string line = disp::to_csv_line(r);
  disp::sample_record back;
  ASSERT_TRUE(disp::from_csv_line(std::string_view(line).substr(0, line.size() - 1), r.values.size(), back));
  EXPECT_EQ(back.index, 42u);
  EXPECT_EQ(back.status, disp::sample_status::ascent_failed);
  EXPECT_EQ(back.values[0], 0.1);
  EXPECT_TRUE(std::isnan(back.values[1]));
  EXPECT_EQ(back.values[2], -1.0 / 3.0);
  EXPECT_EQ(back.values[3], 1e-300);
  EXPECT_EQ(disp::to_csv_line(back), line);
  EXPECT_FALSE(disp::from_csv_line("42,ok,1.0", r.values.size(), back));  // too few values
}

TEST(Statistics, QuantileAndReserve) {
  const std::vector<double> v{1.0, 2.0, 3.0, 4.0};
  EXPECT_EQ(disp::quantile(v, 0.0), 1.0);
  EXPECT_EQ(disp::quantile(v, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(disp::quantile(v, 0.5), 2.5);  // Hyndman-Fan 7: h = 1.5
  // Margins 10..109 kg, nominal 60 kg: Q_0.1 = 10 + 0.1 * 99 = 19.9 kg, so the 90 % reserve is 40.1 kg.
  std::vector<disp::sample_record> r;
  for (std::uint64_t i = 0; i < 100; ++i) r.push_back({i, disp::sample_status::ok, {10.0 + static_cast<double>(i)}});
  const std::vector<std::string> columns{"margin_kg"};
  const std::vector<double> levels{0.9}, none;
  const auto st = disp::summarise(r, columns, 0, 60.0, levels, none);
  EXPECT_NEAR(st.reserves[0].reserve, 40.1, 1e-12);
}

}  // namespace
