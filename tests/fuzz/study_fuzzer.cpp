// Fuzzes the study parser: any text through expand_study_text (parse_study_spec, the design, the
// tiers and every point's scene), with no tier and with the tier the shipped studies all have.
// A refused study must say why; an accepted one must have a run id for every point.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "orchestrator/study/study.h"

namespace {

void check(const twinmix::orchestrator::ExpandedStudy& study) {
  using namespace twinmix::orchestrator;
  if (!study.ok()) {
    if (format_study_errors(study.errors).empty() || !study.points.empty()) std::abort();
    // As the HTTP service sends it: a parse error quotes the bytes it read, valid UTF-8 or not.
    study_errors_json(study.errors).dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    return;
  }
  if (study.study_id.empty() || study.points.empty()) std::abort();
  for (const auto& point : study.points) {
    if (point.run_id.empty()) std::abort();
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  check(twinmix::orchestrator::expand_study_text(text, ""));
  check(twinmix::orchestrator::expand_study_text(text, "smoke"));
  return 0;
}
