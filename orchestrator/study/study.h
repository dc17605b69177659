// A study expanded for one tier: every point as a fully resolved, validated scene with its run id.
// expand_study() never throws on bad input: every problem of every point is in `errors`, with its
// study path and scene path, and a study with any error must be refused whole.
#pragma once

#include <cstddef>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "orchestrator/study/study_spec.h"

namespace twinmix::orchestrator {

struct StudyPoint {
  std::size_t index = 0;
  nlohmann::json parameters;  // {"geometry.stagger_deg": 60, ...}: the values this point sets
  nlohmann::json scene;       // resolved by run::validate_scene, every default filled in
  std::string run_id;
};

struct ExpandedStudy {
  std::string study_id;  // 16 hex digits of SHA-256 over {model_version, spec, tier}
  std::string name;
  std::string description;
  std::string tier;  // "" when none was chosen
  nlohmann::json spec;
  std::string model_version;
  std::vector<StudyPoint> points;
  std::vector<std::string> parameter_names;  // the paths the points set, sorted
  std::vector<StudyError> errors;
  std::vector<StudyError> warnings;  // from the scenes (e.g. an unresolved gap) and duplicates
  bool ok() const { return errors.empty(); }
};

ExpandedStudy expand_study(const nlohmann::json& spec, const std::string& tier);

// Parses text first; a JSON syntax error is one StudyError with an empty path.
ExpandedStudy expand_study_text(const std::string& text, const std::string& tier);

// The id a study gets (also usable before expansion, e.g. to find an existing study).
std::string study_id_for(const nlohmann::json& spec, const std::string& tier,
                         const std::string& model);

}  // namespace twinmix::orchestrator
