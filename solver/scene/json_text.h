// User JSON text (a scene file, a study file, a request body) parsed with bounded nesting.
// nlohmann::json parses any depth, but copying, comparing and printing a value recurse, so a
// document nested 100000 levels deep parses and then overflows the stack where it is first
// copied. No scene or study needs more than a handful of levels.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace twinmix::scene {

constexpr int kMaxJsonDepth = 64;

struct JsonText {
  nlohmann::json value;
  std::string error;  // "" when parsed; else "malformed JSON: ..." or the depth it passed
  bool ok() const { return error.empty(); }
};

// Never throws: syntax errors, numbers beyond double range and nesting deeper than
// kMaxJsonDepth are errors.
JsonText parse_json_text(const std::string& text);

}  // namespace twinmix::scene
