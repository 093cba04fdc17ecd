#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>

#include "cea_reference.hpp"
#include "lvtraj/propulsion/cea_tables.hpp"
#include "../simulate/expect_rejected.hpp"

namespace {

using namespace lvtraj;
using propulsion::expansion;
using propulsion::thermochemistry;

// The C++ name of each table, as generate_tables.py --evaluate knows it.
const char* script_name(const propulsion::cea_table& t) {
  const std::string n = t.name;
  if (n == "LOX/LH2") return "lox_lh2";
  if (n == "LOX/RP-1") return "lox_rp1";
  if (n == "LOX/CH4") return "lox_ch4";
  if (n == "LOX/ethanol") return "lox_ethanol";
  if (n == "N2O4/UDMH") return "n2o4_udmh";
  return "ap_al_htpb";
}

double relative(double a, double b) { return std::abs(a / b - 1.0); }

// 50 random points per pair, uniform in ln Pc, MR and ln eps over the whole data range (off the grid with
// probability 1), against CEA itself run through rocketcea at the same points.
TEST(Thermochemistry, AgreesWithCeaAtRandomOffGridPoints) {
  if (!lvtraj_test::rocketcea_available()) GTEST_SKIP() << "rocketcea (/usr/bin/python3) is not installed";
  std::mt19937_64 rng(13);
  for (const propulsion::cea_table* table : propulsion::cea_tables) {
    std::vector<lvtraj_test::cea_point> pts;
    std::uniform_real_distribution<double> u(0.0, 1.0);
    const auto pick = [&](const propulsion::grid_axis& a) {
      const double s = u(rng);
      return a.logarithmic ? a.first * std::pow(a.last / a.first, s) : a.first + (a.last - a.first) * s;
    };
    for (int k = 0; k < 50; ++k) pts.push_back({pick(table->chamber_pressure), pick(table->mixture_ratio), pick(table->area_ratio)});
    const auto rows = lvtraj_test::run_cea(script_name(*table), pts);
    ASSERT_EQ(rows.size(), pts.size()) << table->name;
    const int modes = table->has(expansion::frozen) ? 2 : 1;
    for (int mode = 0; mode < modes; ++mode) {
      const thermochemistry th(*table, static_cast<expansion>(mode));
      double worst_tc = 0, worst_cstar = 0, worst_isp = 0, worst_m = 0, worst_gamma = 0, worst_pe = 0;
      for (std::size_t k = 0; k < pts.size(); ++k) {
        const auto& r = rows[k];
        ASSERT_EQ(r.size(), std::size_t(3 + 3 * modes)) << table->name;
        const auto c = th.chamber(pts[k].pc, pts[k].mr);
        const auto n = th.nozzle(pts[k].pc, pts[k].mr, pts[k].eps);
        worst_tc = std::max(worst_tc, relative(c.temperature, r[0]));
        worst_m = std::max(worst_m, relative(c.molecular_weight, r[1]));
        worst_gamma = std::max(worst_gamma, relative(c.gamma, r[2]));
        worst_cstar = std::max(worst_cstar, relative(c.cstar, r[3 + mode]));
        worst_isp = std::max(worst_isp, relative(n.isp_vacuum, r[3 + modes + mode]));
        worst_pe = std::max(worst_pe, relative(n.pressure_ratio, std::exp(r[3 + 2 * modes + mode])));
      }
      std::printf("%-12s %-8s worst relative error: Tc %.2e  c* %.2e  Isp_vac %.2e  M %.2e  gamma %.2e  Pc/Pe %.2e\n",
                  table->name, to_string(th.mode()), worst_tc, worst_cstar, worst_isp, worst_m, worst_gamma, worst_pe);
      // The acceptance bound: vacuum Isp, c* and Tc within 0.5 % of CEA.
      EXPECT_LT(worst_tc, 5e-3) << table->name;
      EXPECT_LT(worst_cstar, 5e-3) << table->name;
      EXPECT_LT(worst_isp, 5e-3) << table->name;
      // Not in the acceptance, held to what the grid gives with margin: M and gamma vary as smoothly as Tc (0.1 %);
      // Pc/Pe only feeds the separation criterion, whose empirical constant is itself uncertain by ~20 % (5 %).
      EXPECT_LT(worst_m, 1e-3) << table->name;
      EXPECT_LT(worst_gamma, 1e-3) << table->name;
      EXPECT_LT(worst_pe, 5e-2) << table->name;
    }
  }
}

// At a grid node the spline is the data (its weights are 1, 0, 0, 0 up to rounding), at the axis ends too.
TEST(Thermochemistry, PassesThroughTheData) {
  const auto& t = propulsion::cea::lox_rp1;
  const thermochemistry th(t);
  const int np = t.chamber_pressure.count, nm = t.mixture_ratio.count, ne = t.area_ratio.count;
  for (const int i : {0, 3, np - 1})
    for (const int j : {0, 5, nm - 1})
      for (const int k : {0, 7, ne - 1}) {
        const double pc = t.chamber_pressure.node(i), mr = t.mixture_ratio.node(j), eps = t.area_ratio.node(k);
        // 1e-9: the data has 7 digits; only the rounding of ln and of the weights separates the two
        EXPECT_NEAR(th.chamber(pc, mr).temperature / t.chamber_temperature[i * nm + j], 1.0, 1e-9);
        EXPECT_NEAR(th.nozzle(pc, mr, eps).isp_vacuum / t.isp_vacuum[0][(i * nm + j) * ne + k], 1.0, 1e-9);
      }
}

// Continuous first derivatives (the gradient optimiser's requirement): one-sided slopes either side of an inner
// grid line agree to O(h), while a piecewise-linear interpolant's would jump by O(1).
TEST(Thermochemistry, FirstDerivativesAreContinuousAcrossGridLines) {
  const auto& t = propulsion::cea::lox_lh2;
  const thermochemistry th(t);
  const double mr_knot = t.mixture_ratio.node(4);
  const double pc = 7e6, eps = 40.0, h = 1e-6;
  const auto isp = [&](double mr) { return th.nozzle(pc, mr, eps).isp_vacuum; };
  const double left = (isp(mr_knot) - isp(mr_knot - h)) / h, right = (isp(mr_knot + h) - isp(mr_knot)) / h;
  const double curvature_scale = std::abs(isp(mr_knot + 0.1) - 2 * isp(mr_knot) + isp(mr_knot - 0.1)) / 0.01;
  // the one-sided difference quotients differ by about h times the second derivative, plus rounding ~1e-13 / h
  EXPECT_NEAR(left, right, 4 * h * curvature_scale + 1e-6) << "dIsp/dMR at MR = " << mr_knot;
  const double eps_knot = t.area_ratio.node(5);
  const auto isp_e = [&](double e) { return th.nozzle(pc, 6.0, e).isp_vacuum; };
  const double hl = h * eps_knot;
  const double l2 = (isp_e(eps_knot) - isp_e(eps_knot - hl)) / hl, r2 = (isp_e(eps_knot + hl) - isp_e(eps_knot)) / hl;
  EXPECT_NEAR(l2 / r2, 1.0, 1e-4) << "dIsp/deps at eps = " << eps_knot;  // relative: O(h) and rounding, << 1e-4
}

// Shifting expansion extracts the recombination energy that frozen flow leaves in the gas: Isp_shifting >= Isp_frozen.
TEST(Thermochemistry, ShiftingBeatsFrozen) {
  for (const propulsion::cea_table* table : propulsion::cea_tables) {
    if (!table->has(expansion::frozen)) continue;
    const thermochemistry eq(*table, expansion::shifting), fr(*table, expansion::frozen);
    const double pc = 7e6, mr = 0.5 * (table->mixture_ratio.first + table->mixture_ratio.last), eps = 40;
    EXPECT_GT(eq.nozzle(pc, mr, eps).isp_vacuum, fr.nozzle(pc, mr, eps).isp_vacuum) << table->name;
    EXPECT_EQ(eq.chamber(pc, mr).temperature, fr.chamber(pc, mr).temperature) << table->name;  // one chamber
  }
}

TEST(Thermochemistry, BadInputGetsANamedError) {
  const thermochemistry th(propulsion::cea::lox_lh2);
  expect_rejected([] { (void)propulsion::find_cea_table("LOX/kerosene"); }, "propellant_pair");
  expect_rejected([&] { (void)th.chamber(1e5, 6.0); }, "chamber_pressure");        // 1 bar: below the data
  expect_rejected([&] { (void)th.chamber(7e6, 9.0); }, "mixture_ratio");           // above the data
  expect_rejected([&] { (void)th.chamber(7e6, std::nan("")); }, "mixture_ratio");  // never a silent NaN
  expect_rejected([&] { (void)th.nozzle(7e6, 6.0, 0.5); }, "area_ratio");          // eps < 1
  expect_rejected([&] { (void)th.nozzle(7e6, 6.0, 1.5); }, "area_ratio");          // below the data's 2
  expect_rejected([] { (void)thermochemistry(propulsion::cea::ap_al_htpb, expansion::frozen); }, "thermochemistry.expansion");
  try {
    (void)th.chamber(7e6, 9.0);
  } catch (const invalid_input& e) {
    EXPECT_NE(std::string(e.what()).find("LOX/LH2 CEA data"), std::string::npos) << e.what();  // names the data range
  }
  EXPECT_EQ(&propulsion::find_cea_table("N2O4/UDMH"), &propulsion::cea::n2o4_udmh);
}
}  // namespace
