#pragma once
/// \file Reads a whole mission deck (JSON, schema in docs/deck.md) into a validated deck::description, its
/// sections by the deck/read_*.hpp readers, every error a deck::deck_error naming the JSON path, the value and
/// what was expected.
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "lvtraj/deck/description.hpp"
#include "lvtraj/deck/overrides.hpp"
#include "lvtraj/deck/read_dispersions.hpp"
#include "lvtraj/deck/read_environment.hpp"
#include "lvtraj/deck/read_mission.hpp"
#include "lvtraj/deck/read_vehicle.hpp"
#include "lvtraj/deck/reader.hpp"

namespace lvtraj::deck {

/// Parses and validates a deck.
/// \param deck the deck's JSON document
/// \returns its description, in SI units
/// \throws deck_error naming the first bad value's JSON path, the value and what was expected
[[nodiscard]] inline description parse(const json& deck) {
  object_reader top(deck, "");
  description d;
  d.environment = detail::parse_environment(top.object("environment"));
  d.vehicle = detail::parse_vehicle(top.object("vehicle"));
  d.mission = detail::parse_mission(top.object("mission"), d.vehicle);
  if (top.has("dispersions")) d.dispersions = detail::parse_dispersions(top.object("dispersions"), d.vehicle);
  if (top.has("description")) (void)top.string("description");  // free text
  top.finish({"environment", "vehicle", "mission", "dispersions", "description"});
  return d;
}

/// Reads a deck file's JSON (not yet parsed into a description: overrides go in between).
/// \throws deck_error for a missing or empty file or one that is not JSON
[[nodiscard]] inline json read_json(const std::string& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw deck_error(file, file + ": cannot be read (must be a readable mission deck file)");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) throw deck_error(file, file + ": empty file (must be a JSON object)");
  try {
    return json::parse(text);
  } catch (const json::parse_error& e) {
    throw deck_error(file, file + ": not JSON (" + e.what() + ")");
  }
}

/// Reads a deck file, applies the overrides in order and parses it.
/// \param file the deck's path
/// \param overrides "key=value" assignments (apply_override)
/// \returns the validated description
/// \throws deck_error for any bad file, override or value
[[nodiscard]] inline description load(const std::string& file, const std::vector<std::string>& overrides = {}) {
  json j = read_json(file);
  for (const auto& o : overrides) apply_override(j, o);
  return parse(j);
}

}  // namespace lvtraj::deck
