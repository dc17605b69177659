// A study file: a base scene, parameter axes given as scene paths, a design that combines them
// into points, and named tiers of overrides. parse_study_spec() checks the shape of the file and
// the paths; the values are checked later, scene by scene (study.h). docs/studies.md.
#pragma once

#include <cstddef>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace twinmix::orchestrator {

// Limits that keep a bad study from exhausting memory.
constexpr std::size_t kMaxAxisValues = 10000;
constexpr std::size_t kMaxStudyRuns = 10000;

// One problem with a study. study_path locates it in the study file (e.g.
// axes["geometry.stagger_deg"][1]), scene_path in the expanded scene (geometry.stagger_deg);
// points lists the expanded points it concerns (empty: the whole study).
struct StudyError {
  std::string study_path;
  std::string scene_path;
  std::string reason;
  std::vector<std::size_t> points;
};

std::string format_study_error(const StudyError& error);
std::string format_study_errors(const std::vector<StudyError>& errors);
nlohmann::json study_errors_json(const std::vector<StudyError>& errors);

enum class Design { Grid, Zip, List };

// One value a study sets in a scene, and where in the study file it came from.
// An assignment to an undeclared path is kept (declared = false) so that the design keeps its
// shape and the other errors of the study can still be found; it is reported once and never
// applied to a scene.
struct Assignment {
  std::string scene_path;  // "group.key"
  nlohmann::json value;
  std::string study_path;
  bool declared = true;
};

struct Axis {
  std::string scene_path;
  std::vector<Assignment> values;  // each with its own study path
};

struct StudySpec {
  std::string name;
  std::string description;
  nlohmann::json base = nlohmann::json::object();
  Design design = Design::Grid;
  std::vector<Axis> axes;                       // grid and zip
  std::vector<std::vector<Assignment>> points;  // list
  std::map<std::string, std::vector<Assignment>> tiers;
};

struct ParsedSpec {
  StudySpec spec;
  std::vector<StudyError> errors;
  bool ok() const { return errors.empty(); }
};

ParsedSpec parse_study_spec(const nlohmann::json& study);

// `prefix["key"]`, the study path of a key that is not an identifier (scene paths contain dots).
std::string quoted_path(const std::string& prefix, const std::string& key);

}  // namespace twinmix::orchestrator
