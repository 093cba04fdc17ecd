#pragma once
/// \file Every propellant pair's CEA data, found by name (for run-time configuration). Include a single
/// cea/cea_<pair>.hpp instead when the pair is known at compile time: only what is used is compiled.
#include <array>
#include <string>
#include <string_view>

#include "lvtraj/propulsion/cea/cea_ap_al_htpb.hpp"
#include "lvtraj/propulsion/cea/cea_lox_ch4.hpp"
#include "lvtraj/propulsion/cea/cea_lox_ethanol.hpp"
#include "lvtraj/propulsion/cea/cea_lox_lh2.hpp"
#include "lvtraj/propulsion/cea/cea_lox_rp1.hpp"
#include "lvtraj/propulsion/cea/cea_n2o4_udmh.hpp"

namespace lvtraj::propulsion {

/// The generated tables, in the order of scripts/cea/generate_tables.py.
inline constexpr std::array<const cea_table*, 6> cea_tables{&cea::lox_lh2, &cea::lox_rp1,   &cea::lox_ch4,
                                                            &cea::lox_ethanol, &cea::n2o4_udmh, &cea::ap_al_htpb};

/// \param name a pair's label as its table spells it ("LOX/LH2", "LOX/RP-1", "LOX/CH4", "LOX/ethanol",
///   "N2O4/UDMH", "AP/Al/HTPB")
/// \returns its CEA data; throws invalid_input naming "propellant_pair" for any other name
[[nodiscard]] inline const cea_table& find_cea_table(std::string_view name) {
  std::string known;
  for (const cea_table* t : cea_tables) {
    if (name == t->name) return *t;
    known += (known.empty() ? "" : ", ") + std::string(t->name);
  }
  throw invalid_input("propellant_pair", name, "one of " + known);
}

}  // namespace lvtraj::propulsion
