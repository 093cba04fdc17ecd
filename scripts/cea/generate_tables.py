#!/usr/bin/python3
"""Tabulates NASA CEA rocket performance (through Debian's rocketcea) for lvtraj's thermochemistry.

Run with Debian's own interpreter, /usr/bin/python3 (rocketcea is packaged for it only):

    /usr/bin/python3 scripts/cea/generate_tables.py        # rewrites include/lvtraj/propulsion/cea/cea_<pair>.hpp
    /usr/bin/python3 scripts/cea/generate_tables.py --evaluate lox_lh2 < points > values

--evaluate reads lines "pc_Pa mixture_ratio area_ratio" and prints, per line, the same quantities the tables hold
(the validation test, tests/propulsion/thermochemistry_test.cpp, compares the C++ interpolant against them).

CEA problem: infinite-area combustor (rocketcea's default), chamber pressure Pc, oxidiser-to-fuel mass ratio MR,
nozzle area ratio eps = A_e/A_t; "shifting" is equilibrium composition through the nozzle, "frozen" is the
composition frozen at the chamber. Tabulated quantities (SI):
  per (Pc, MR):      chamber temperature [K], chamber molecular weight [kg/kmol], chamber isentropic exponent gamma,
                     c* [m/s] (shifting and frozen: CEA's frozen c* uses the frozen throat);
  per (Pc, MR, eps): vacuum Isp [s] and ln(Pc/Pe) (shifting and frozen).
The vacuum thrust coefficient is C_F,vac = g0 Isp_vac / c* (CEA's own definition, so it is not stored twice).
"""
import math
import os
import sys

from rocketcea import cea_obj
from rocketcea.cea_obj import CEA_Obj, add_new_fuel, add_new_oxidizer

PSIA = 6894.757293168361   # [Pa] per psia (rocketcea's pressure unit)
FT = 0.3048                # [m] per ft (rocketcea's c* unit is ft/s)
RANKINE = 5.0 / 9.0        # [K] per degR

# The composite solid: AP oxidiser, aluminium + HTPB fuel in the mass ratio 18 : 14 (the classic
# 68 % AP / 18 % Al / 14 % HTPB booster propellant at MR = 68/32 = 2.125). Cards as rocketcea's own AL, HTPB, AP.
add_new_fuel("AL_HTPB", """fuel AL(cr) AL 1 wt%=56.25 h,cal=0.0 t(k)=298.15
fuel R-45(HTPB) C 7.3165 H 10.3360 O 0.1063 wt%=43.75 h,cal=1200.0 t(k)=298.15""")
add_new_oxidizer("AP", "oxid NH4CLO4(I) wt%=100.00")

# name, label, CEA oxidiser, CEA fuel, MR range (around each pair's optimum Isp), frozen available.
# CEA stops a frozen expansion once condensed Al2O3 falls below its temperature range, so the aluminised solid
# has shifting data only.
PAIRS = [
    ("lox_lh2", "LOX/LH2", "LOX", "LH2", (3.0, 8.0), True),
    ("lox_rp1", "LOX/RP-1", "LOX", "RP-1", (1.6, 3.4), True),
    ("lox_ch4", "LOX/CH4", "LOX", "CH4", (2.2, 4.2), True),
    ("lox_ethanol", "LOX/ethanol", "LOX", "Ethanol", (1.0, 2.4), True),
    ("n2o4_udmh", "N2O4/UDMH", "N2O4", "UDMH", (1.4, 3.4), True),
    ("ap_al_htpb", "AP/Al/HTPB", "AP", "AL_HTPB", (1.6, 3.0), False),
]
PC_BAR = (5.0, 250.0)      # chamber pressure range [bar], logarithmic grid
EPS = (2.0, 300.0)         # area ratio range, logarithmic grid
N_PC, N_MR, N_EPS = 9, 13, 12


def cea_point(cea, pc_pa, mr, eps, frozen_available):
    """One CEA evaluation in SI: (Tc, M, gamma, [c*], [Isp_vac], [ln(Pc/Pe)]), lists over (shifting, frozen)."""
    pc = pc_pa / PSIA
    isp, cstar, tc, mw, gam = cea.get_IvacCstrTc_ChmMwGam(Pc=pc, MR=mr, eps=eps)
    ratio = cea.get_PcOvPe(Pc=pc, MR=mr, eps=eps)
    cstars, isps, ratios = [cstar * FT], [isp], [math.log(ratio)]
    if frozen_available:
        isp_f, cstar_f, _ = cea.getFrozen_IvacCstrTc(Pc=pc, MR=mr, eps=eps)
        ratio_f = cea_obj.py_cea.rockt.app[cea.i_exit]  # Pc/Pe of the run just made, as get_PcOvPe reads it
        cstars.append(cstar_f * FT)
        isps.append(isp_f)
        ratios.append(math.log(ratio_f))
    values = [tc * RANKINE, mw, gam] + cstars + isps + ratios
    if not all(math.isfinite(v) and v > 0.0 for v in values):
        raise RuntimeError(f"CEA failed at Pc={pc_pa} Pa, MR={mr}, eps={eps}: {values}")
    return values[0], values[1], values[2], cstars, isps, ratios


def grid(lo, hi, n, logarithmic):
    """n points from lo to hi (exactly), uniform in ln x or in x."""
    if logarithmic:
        inner = [math.exp(math.log(lo) + (math.log(hi) - math.log(lo)) * k / (n - 1)) for k in range(1, n - 1)]
    else:
        inner = [lo + (hi - lo) * k / (n - 1) for k in range(1, n - 1)]
    return [lo] + inner + [hi]


def fmt(values):
    lines, row = [], []
    for v in values:
        row.append(f"{v:.7g}")
        if len(row) == 10:
            lines.append("    " + ", ".join(row) + ",")
            row = []
    if row:
        lines.append("    " + ", ".join(row) + ",")
    return "\n".join(lines)


def generate(pair, out_dir):
    name, label, ox, fuel, (mr_lo, mr_hi), frozen = pair
    cea = CEA_Obj(oxName=ox, fuelName=fuel)
    pcs = grid(PC_BAR[0] * 1e5, PC_BAR[1] * 1e5, N_PC, True)
    mrs = grid(mr_lo, mr_hi, N_MR, False)
    epss = grid(EPS[0], EPS[1], N_EPS, True)
    modes = 2 if frozen else 1
    tc, mw, gam = [], [], []
    cstar = [[] for _ in range(modes)]
    isp = [[] for _ in range(modes)]
    ratio = [[] for _ in range(modes)]
    for pc in pcs:
        for mr in mrs:
            for k, eps in enumerate(epss):
                t, m, g, c, i, r = cea_point(cea, pc, mr, eps, frozen)
                if k == 0:
                    tc.append(t), mw.append(m), gam.append(g)
                    for j in range(modes):
                        cstar[j].append(c[j])
                for j in range(modes):
                    isp[j].append(i[j])
                    ratio[j].append(r[j])
    mode_names = ["shifting", "frozen"][:modes]
    arrays = [("chamber_temperature", tc), ("molecular_weight", mw), ("gamma", gam)]
    for j, mode in enumerate(mode_names):
        arrays += [(f"cstar_{mode}", cstar[j]), (f"isp_vacuum_{mode}", isp[j]), (f"ln_pressure_ratio_{mode}", ratio[j])]
    body = "\n".join(f"inline constexpr double {name}_{a}[] = {{\n{fmt(v)}\n}};" for a, v in arrays)

    def ref(mode, quantity):
        return f"{name}_{quantity}_{mode}" if mode in mode_names else "nullptr"

    text = f"""#pragma once
/// \\file The {label} CEA table of propulsion::thermochemistry (propulsion::cea::{name}), GENERATED by
/// scripts/cea/generate_tables.py from NASA CEA (rocketcea): do not edit.
/// {label}: oxidiser "{ox}", fuel "{fuel}" (rocketcea cards), infinite-area combustor.
/// Grid: Pc {PC_BAR[0]}-{PC_BAR[1]} bar ({N_PC} points, logarithmic), MR {mr_lo}-{mr_hi} ({N_MR} points, uniform),
/// eps {EPS[0]}-{EPS[1]} ({N_EPS} points, logarithmic); {"shifting and frozen" if frozen else "shifting only"}.
/// 2-D arrays are [Pc][MR], 3-D arrays [Pc][MR][eps]; SI units (K, kg/kmol, m/s, s).
#include "lvtraj/propulsion/thermochemistry.hpp"

namespace lvtraj::propulsion::cea {{

{body}

inline constexpr cea_table {name}{{
    "{label}",
    {{"chamber_pressure", {pcs[0]:.17g}, {pcs[-1]:.17g}, {N_PC}, true}},
    {{"mixture_ratio", {mrs[0]:.17g}, {mrs[-1]:.17g}, {N_MR}, false}},
    {{"area_ratio", {epss[0]:.17g}, {epss[-1]:.17g}, {N_EPS}, true}},
    {name}_chamber_temperature,
    {name}_molecular_weight,
    {name}_gamma,
    {{{ref("shifting", "cstar")}, {ref("frozen", "cstar")}}},
    {{{ref("shifting", "isp_vacuum")}, {ref("frozen", "isp_vacuum")}}},
    {{{ref("shifting", "ln_pressure_ratio")}, {ref("frozen", "ln_pressure_ratio")}}},
}};

}}  // namespace lvtraj::propulsion::cea
"""
    path = os.path.join(out_dir, f"cea_{name}.hpp")
    with open(path, "w") as f:
        f.write(text)
    print(f"wrote {path}")


def evaluate(name):
    pair = next((p for p in PAIRS if p[0] == name), None)
    if pair is None:
        sys.exit(f"unknown pair {name}")
    cea = CEA_Obj(oxName=pair[2], fuelName=pair[3])
    for line in sys.stdin:
        if not line.strip():
            continue
        pc, mr, eps = (float(x) for x in line.split())
        t, m, g, c, i, r = cea_point(cea, pc, mr, eps, pair[5])
        print(" ".join(f"{v:.10g}" for v in [t, m, g] + c + i + r))


if __name__ == "__main__":
    if len(sys.argv) == 3 and sys.argv[1] == "--evaluate":
        evaluate(sys.argv[2])
    else:
        here = os.path.dirname(os.path.abspath(__file__))
        out = os.path.join(here, "..", "..", "include", "lvtraj", "propulsion", "cea")
        for p in PAIRS:
            generate(p, os.path.normpath(out))
