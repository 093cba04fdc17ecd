// The thrust chamber (propulsion/nozzle.hpp) on the CEA tables: thrust from mass flow, c* and C_F, the kernel engine
// it builds, flow separation, published engines' Isp and named errors for bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "lvtraj/propulsion/cea/cea_lox_lh2.hpp"
#include "lvtraj/propulsion/cea/cea_lox_rp1.hpp"
#include "lvtraj/propulsion/nozzle.hpp"
#include "../simulate/expect_rejected.hpp"

namespace {

using namespace lvtraj;
using namespace lvtraj::propulsion;

constexpr double bar = 1e5;      // [Pa]
constexpr double psia = 6894.757293168361;  // [Pa]

thrust_chamber_design vulcain_like() {
  thrust_chamber_design d;
  d.chamber_pressure = 115 * bar;
  d.mixture_ratio = 6.1;
  d.area_ratio = 58.5;
  d.vacuum_thrust = 1.36e6;
  d.cstar_efficiency = 0.99;
  d.thrust_coefficient_efficiency = 0.98;
  return d;
}

// F_vac = mdot c* C_F,vac = Pc A_t C_F,vac, the throat carries the design thrust, and F(pa) = mdot c* C_F(pa).
TEST(ThrustChamber, ThrustIsMassFlowTimesCstarTimesThrustCoefficient) {
  const auto t = design_thrust_chamber(thermochemistry(cea::lox_lh2), vulcain_like());
  // 1e-13: the same products in a different order, a few ulps apart
  EXPECT_NEAR(t.vacuum_thrust() / 1.36e6, 1.0, 1e-13);
  EXPECT_NEAR(t.vacuum_thrust() / (115 * bar * t.throat_area * t.thrust_coefficient_vacuum), 1.0, 1e-13);
  for (const double pa : {0.0, 2e3, 3e4, 101325.0})
    EXPECT_NEAR(t.thrust(pa) / (t.mass_flow * t.cstar * t.thrust_coefficient(pa)), 1.0, 1e-13) << pa;
  EXPECT_NEAR(t.vacuum_isp() * earth::standard_gravity / (t.cstar * t.thrust_coefficient_vacuum), 1.0, 1e-15);
  // The efficiencies scale the ideal values: Isp_vac = eta_c* eta_CF Isp_vac,CEA.
  const auto ideal = thermochemistry(cea::lox_lh2).nozzle(115 * bar, 6.1, 58.5);
  EXPECT_NEAR(t.vacuum_isp() / (0.99 * 0.98 * ideal.isp_vacuum), 1.0, 1e-13);
}

// The kernel's engine built from the chamber gives the same thrust and Isp at every ambient pressure: its
// F_vac - p A_e = mdot g0 Isp_vac - p A_e model is the chamber's mdot c* (C_F,vac - eps pa / Pc).
TEST(ThrustChamber, KernelEngineReproducesThrustAtAnyAmbientPressure) {
  const auto t = design_thrust_chamber(thermochemistry(cea::lox_lh2), vulcain_like());
  const auto e = t.kernel_engine<liquid_engine>();
  EXPECT_EQ(e.mass_flow, t.mass_flow);
  EXPECT_EQ(e.exit_area, t.exit_area);
  for (const double pa : {0.0, 1e3, 1e4, 5e4, 101325.0}) {
    // 1e-13: mdot g0 Isp_vac against mdot c* C_F,vac, rounding only
    EXPECT_NEAR(e.thrust(pa) / t.thrust(pa), 1.0, 1e-13) << pa;
    EXPECT_NEAR(e.thrust(pa) / (e.mass_flow * earth::standard_gravity) / t.isp(pa), 1.0, 1e-13) << pa;
  }
  EXPECT_NEAR(e.sea_level_isp() / t.isp(sea_level_pressure), 1.0, 1e-13);
}

// Summerfield: separated where pe < 0.4 pa. An RL10B-2-like nozzle (eps 280, pe ~ 0.7 kPa) separates at sea
// level and flows full in vacuum and wherever pa < pe / 0.4 (above ~ 30 km).
TEST(ThrustChamber, SummerfieldSeparationIsFlagged) {
  thrust_chamber_design d = vulcain_like();
  d.chamber_pressure = 633 * psia;
  d.mixture_ratio = 5.88;
  d.area_ratio = 280;
  d.vacuum_thrust = 110e3;
  const auto t = design_thrust_chamber(thermochemistry(cea::lox_lh2), d);
  EXPECT_EQ(t.flow(sea_level_pressure), nozzle_flow::separated);
  EXPECT_EQ(t.flow(0.0), nozzle_flow::attached);
  const double onset = t.exit_pressure / 0.4;  // the ambient pressure at which the margin crosses 0
  EXPECT_NEAR(t.separation_margin(onset), 0.0, 1e-14);
  EXPECT_EQ(t.flow(0.99 * onset), nozzle_flow::attached);
  EXPECT_EQ(t.flow(1.01 * onset), nozzle_flow::separated);
  EXPECT_LT(t.separation_margin(sea_level_pressure), -0.9);  // pe / pa ~ 0.007
}

// Published engines: Isp from their published Pc, MR and eps (CEA shifting equilibrium) with one pair of
// efficiency factors per cycle class, against the published vacuum and sea-level Isp.
struct published_engine {
  const char* name;
  const cea_table* table;
  double pc, mr, eps;        // [Pa], -, -
  double isp_vac, isp_sl;    // published [s] (0: not published)
  double eta_cstar, eta_cf;  // the class's factors
  const char* source;
};

// Closed cycles (staged combustion, expander: all the flow leaves through the main nozzle): eta_c* = 0.99 (RPE
// ch. 3: 0.96-0.995 for large engines) and eta_CF = 0.98 (bell-nozzle divergence ~0.99 and boundary layer ~0.99).
// Open (gas-generator) cycles quoted at engine level: the turbine exhaust (2-4 % of the flow at a fraction of the
// main Isp) and fuel-film cooling lower the engine's C_F; until the cycle is modelled (feed_system.hpp), it is lumped
// into eta_CF = 0.945.
constexpr double closed_cstar = 0.99, closed_cf = 0.98, open_cstar = 0.99, open_cf = 0.945;

const published_engine engines[] = {
    {"RS-25 (SSME, 104.5 %)", &cea::lox_lh2, 2994 * psia, 6.03, 69.0, 452.3, 366.0, closed_cstar, closed_cf,
     "Rocketdyne RS-25 data (Pc 2994 psia, MR 6.03, eps 69, Isp 452.3/366 s)"},
    {"RL10B-2", &cea::lox_lh2, 633 * psia, 5.88, 280.0, 465.5, 0.0, closed_cstar, closed_cf,
     "Pratt & Whitney RL10B-2 data sheet (Pc 633 psia, MR 5.88, eps 280, Isp 465.5 s)"},
    {"RL10A-4-2", &cea::lox_lh2, 610 * psia, 5.5, 84.0, 451.0, 0.0, closed_cstar, closed_cf,
     "Pratt & Whitney RL10A-4-2 data (Pc 610 psia, MR 5.5, eps 84, Isp 451 s)"},
    {"Vulcain 2", &cea::lox_lh2, 115 * bar, 6.1, 58.5, 429.0, 318.0, open_cstar, open_cf,
     "ESA / Snecma Vulcain 2 (Pc 115 bar, MR 6.1, eps 58.5, Isp 429/318 s)"},
    {"RS-68", &cea::lox_lh2, 1488 * psia, 6.0, 21.5, 410.0, 357.0, open_cstar, open_cf,
     "Rocketdyne RS-68 (Pc 1488 psia, MR 6.0, eps 21.5, Isp 410/357 s)"},
    {"Merlin 1D", &cea::lox_rp1, 9.7e6, 2.36, 16.0, 311.0, 282.0, open_cstar, open_cf,
     "SpaceX Falcon 9 user's guide / Merlin 1D (Pc 9.7 MPa, MR 2.36, eps 16, Isp 311/282 s)"},
};

TEST(ThrustChamber, PublishedEnginesWithinThreePercent) {
  std::printf("| engine | Pc [bar] | MR | eps | eta_c* | eta_CF | Isp_vac ours / published [s] | Isp_sl ours / published [s] | pe/pa at sea level |\n");
  for (const auto& p : engines) {
    thrust_chamber_design d;
    d.chamber_pressure = p.pc;
    d.mixture_ratio = p.mr;
    d.area_ratio = p.eps;
    d.vacuum_thrust = 1e6;  // the Isp does not depend on the size
    d.cstar_efficiency = p.eta_cstar;
    d.thrust_coefficient_efficiency = p.eta_cf;
    const auto t = design_thrust_chamber(thermochemistry(*p.table), d);
    const double vac = t.vacuum_isp(), sl = t.isp(sea_level_pressure);
    std::printf("| %s | %.1f | %.2f | %.1f | %.3f | %.3f | %.1f / %.1f (%+.1f %%) | ", p.name, p.pc / bar, p.mr, p.eps,
                p.eta_cstar, p.eta_cf, vac, p.isp_vac, 100 * (vac / p.isp_vac - 1));
    if (p.isp_sl > 0)
      std::printf("%.1f / %.1f (%+.1f %%) | %.2f |\n", sl, p.isp_sl, 100 * (sl / p.isp_sl - 1),
                  t.exit_pressure / sea_level_pressure);
    else
      std::printf("- (separated) | %.3f |\n", t.exit_pressure / sea_level_pressure);
    // The acceptance bound: within 3 % of the published values.
    EXPECT_NEAR(vac / p.isp_vac, 1.0, 0.03) << p.name << ": " << p.source;
    if (p.isp_sl > 0) {
      EXPECT_NEAR(sl / p.isp_sl, 1.0, 0.03) << p.name << ": " << p.source;
    }
  }
}

TEST(ThrustChamber, BadInputGetsANamedError) {
  const thermochemistry th(cea::lox_lh2);
  const auto with = [&](auto change) {
    auto d = vulcain_like();
    change(d);
    return [=] { (void)design_thrust_chamber(th, d); };
  };
  expect_rejected(with([](auto& d) { d.cstar_efficiency = -0.9; }), "thrust_chamber.cstar_efficiency");
  expect_rejected(with([](auto& d) { d.thrust_coefficient_efficiency = 1.1; }), "thrust_chamber.thrust_coefficient_efficiency");
  expect_rejected(with([](auto& d) { d.area_ratio = 0.8; }), "thrust_chamber.area_ratio");
  expect_rejected(with([](auto& d) { d.vacuum_thrust = 0; }), "thrust_chamber.vacuum_thrust");
  expect_rejected(with([](auto& d) { d.chamber_pressure = 400 * bar; }), "chamber_pressure");  // above the data
  expect_rejected(with([](auto& d) { d.separation.exit_to_ambient = 2; }), "thrust_chamber.separation.exit_to_ambient");
}

}  // namespace
