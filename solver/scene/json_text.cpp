#include "solver/scene/json_text.h"

namespace twinmix::scene {

JsonText parse_json_text(const std::string& text) {
  using nlohmann::json;
  JsonText out;
  bool too_deep = false;
  // Returning false discards what is being built, so nothing deeper than the limit is kept while
  // the parser reads on to the end.
  const json::parser_callback_t limit_depth = [&too_deep](int depth, json::parse_event_t, json&) {
    if (depth > kMaxJsonDepth) too_deep = true;
    return !too_deep;
  };
  try {
    out.value = json::parse(text, limit_depth);
  } catch (const json::exception& e) {  // syntax errors, and numbers beyond double range
    out.value = nullptr;
    out.error = std::string("malformed JSON: ") + e.what();
    return out;
  }
  if (too_deep) {
    out.value = nullptr;
    out.error = "JSON nested deeper than " + std::to_string(kMaxJsonDepth) + " levels";
  }
  return out;
}

}  // namespace twinmix::scene
