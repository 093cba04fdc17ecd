#pragma once
/// \file Applies a `--set key=value` override to a mission deck's JSON, by JSON path or by a stage's or booster
/// group's name, before the deck is parsed.
#include <charconv>
#include <cmath>
#include <cstddef>
#include <string>
#include <string_view>
#include <system_error>
#include <vector>

#include "lvtraj/deck/reader.hpp"

namespace lvtraj::deck {

/// Applies one override "key=value" to a deck's JSON: the key is a JSON path ("vehicle.stages[1].propellant_kg") or
/// starts with a stage's or booster group's name ("stage2.propellant_kg" for the stage named "stage2"). The value
/// takes the type of the value it replaces: a number must be a whole decimal number (no trailing characters, finite),
/// an integer an integer, a string any text; a key absent from the deck takes the value as JSON (else as a string).
/// The deck is parsed afterwards (parse), with every check.
/// \param deck the deck's JSON, changed in place
/// \param assignment "key=value"
/// \returns the JSON path that was set
/// \throws deck_error naming the key, the value as typed and what was expected
inline std::string apply_override(json& deck, std::string_view assignment) {
  const std::string text(assignment);
  const auto eq = text.find('=');
  const auto bad = [&](const std::string& what) -> deck_error { return {text, "--set " + text + ": " + what}; };
  if (eq == std::string::npos || eq == 0) throw bad("must be key=value");
  const std::string key = text.substr(0, eq), value = text.substr(eq + 1);
  // the path's parts: names and [indices]
  std::vector<std::string> parts;
  {
    std::string part;
    for (std::size_t i = 0; i <= key.size(); ++i) {
      const char c = i < key.size() ? key[i] : '.';
      if (c == '.' || c == '[') {
        if (!part.empty()) parts.push_back(part);
        else if (c == '.' && (i == 0 || key[i - 1] != ']')) throw bad("the key has an empty part");
        part.clear();
        if (c == '[') {
          const auto close = key.find(']', i);
          if (close == std::string::npos || close == i + 1) throw bad("the key has an unclosed or empty [index]");
          parts.push_back(key.substr(i, close - i + 1));
          i = close;
        }
      } else {
        part += c;
      }
    }
  }
  if (parts.empty()) throw bad("the key is empty");
  json* node = &deck;
  std::string path;
  if (!deck.is_object()) throw bad("the deck is not a JSON object");
  if (parts[0] != "environment" && parts[0] != "vehicle" && parts[0] != "mission" && parts[0] != "dispersions") {
    // a stage's or booster group's name
    std::string names;
    json* found = nullptr;
    for (const char* list : {"stages", "booster_groups"}) {
      if (!deck.contains("vehicle") || !deck["vehicle"].is_object() || !deck["vehicle"].contains(list) || !deck["vehicle"][list].is_array()) continue;
      auto& a = deck["vehicle"][list];
      for (std::size_t k = 0; k < a.size(); ++k) {
        if (!a[k].is_object() || !a[k].contains("name") || !a[k]["name"].is_string()) continue;
        const std::string n = a[k]["name"].get<std::string>();
        names += (names.empty() ? "" : ", ") + n;
        if (n == parts[0] && found == nullptr) {
          found = &a[k];
          path = std::string("vehicle.") + list + "[" + std::to_string(k) + "]";
        }
      }
    }
    if (found == nullptr)
      throw bad("unknown key: it must start with environment, vehicle, mission, dispersions or a stage's or booster group's name" +
                (names.empty() ? std::string() : " (" + names + ")"));
    node = found;
    parts.erase(parts.begin());
    if (parts.empty()) throw bad("the key names a stage, not one of its values");
  }
  for (std::size_t i = 0; i < parts.size(); ++i) {
    const std::string& p = parts[i];
    const bool last = i + 1 == parts.size();
    if (p.front() == '[') {
      std::size_t index = 0;
      const auto [end, ec] = std::from_chars(p.data() + 1, p.data() + p.size() - 1, index);
      if (ec != std::errc{} || end != p.data() + p.size() - 1) throw bad(path + p + ": the index must be a whole number");
      if (!node->is_array() || index >= node->size())
        throw bad(path + p + ": no such element (" + path + " has " + (node->is_array() ? std::to_string(node->size()) + " elements" : "no elements: it is not an array") + ")");
      node = &(*node)[index];
      path += p;
    } else {
      if (!node->is_object()) throw bad((path.empty() ? p : path) + ": " + path + " is not an object");
      path += (path.empty() ? "" : ".") + p;
      if (!node->contains(p) && !last) throw bad(path + ": no such object in the deck");
      node = &(*node)[p];
    }
  }
  json& target = *node;
  // a number: a whole decimal number (an integer stays one, so that count or max_iterations keep their type)
  const auto number = [&] {
    const std::string expected = "a finite decimal number";
    if (value.empty()) throw bad(path + " must be " + expected + ", got an empty value");
    const char* first = value.data() + (value[0] == '+' ? 1 : 0);
    const char* end_of = value.data() + value.size();
    long long i = 0;
    if (const auto [end, ec] = std::from_chars(first, end_of, i); ec == std::errc{} && end == end_of) {
      target = i;
      return;
    }
    double v = 0.0;
    const auto [end, ec] = std::from_chars(first, end_of, v);
    if (ec != std::errc{} || end != end_of || !std::isfinite(v)) throw bad(path + " must be " + expected + ", got \"" + value + "\"");
    target = v;
  };
  if (target.is_number()) number();
  else if (target.is_boolean()) {
    if (value != "true" && value != "false") throw bad(path + " must be true or false, got \"" + value + "\"");
    target = value == "true";
  } else if (target.is_string()) {
    target = value;
  } else {
    const json parsed = json::parse(value, nullptr, false);
    target = parsed.is_discarded() ? json(value) : parsed;
  }
  return path;
}

}  // namespace lvtraj::deck
