#include "orchestrator/study/study.h"

#include <map>
#include <set>
#include <tuple>

#include "orchestrator/study/canonical_json.h"
#include "orchestrator/study/design.h"
#include "orchestrator/study/run_identity.h"
#include "orchestrator/study/sha256.h"
#include "solver/run/run.h"
#include "solver/scene/json_text.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

constexpr std::size_t kStudyIdHexDigits = 16;

// Scene path -> study path of the value that set it, for one point.
using Origins = std::map<std::string, std::string>;

void set_scene_value(json& scene, const std::string& path, const json& value) {
  const auto dot = path.find('.');
  json& group = scene[path.substr(0, dot)];
  if (!group.is_object()) group = json::object();  // a malformed base group is reported anyway
  group[path.substr(dot + 1)] = value;
}

Origins base_origins(const json& base) {
  Origins origins;
  for (const auto& [group, body] : base.items()) {
    if (!body.is_object()) {
      origins[group] = "base." + group;
      continue;
    }
    for (const auto& [key, value] : body.items()) {
      origins[group + "." + key] = "base." + group + "." + key;
    }
  }
  return origins;
}

// The study path of an error at scene_path: the value whose path is the longest prefix of it
// (geometry.sections[1].length_mm comes from whoever set geometry.sections), else the base.
std::string study_path_of(const Origins& origins, const std::string& scene_path) {
  std::string best_key, best;
  for (const auto& [key, where] : origins) {
    const bool prefix = scene_path.compare(0, key.size(), key) == 0 &&
                        (scene_path.size() == key.size() || scene_path[key.size()] == '.' ||
                         scene_path[key.size()] == '[');
    if (prefix && key.size() > best_key.size()) {
      best_key = key;
      best = where + scene_path.substr(key.size());
    }
  }
  if (!best.empty()) return best;
  return scene_path.empty() ? "base" : "base." + scene_path + " (default)";
}

// run::validate_scene, with a check that throws refusing the point only. Returned without a copy:
// a Resolution with errors may hold uninitialised scene fields.
scene::Resolution checked(const json& scene) {
  try {
    return run::validate_scene(scene);
  } catch (const std::exception& e) {
    scene::Resolution failed{};
    failed.errors.push_back({"", std::string("the scene could not be checked: ") + e.what()});
    return failed;
  }
}

// Collects per-point problems, merging those that are the same problem at the same place.
class ErrorList {
 public:
  void add(const std::string& study_path, const std::string& scene_path, const std::string& reason,
           std::size_t point) {
    auto key = std::make_tuple(study_path, scene_path, reason);
    auto it = index_.find(key);
    if (it == index_.end()) {
      index_.emplace(key, list_.size());
      list_.push_back({study_path, scene_path, reason, {point}});
    } else {
      list_[it->second].points.push_back(point);
    }
  }
  std::vector<StudyError> take() { return std::move(list_); }

 private:
  std::map<std::tuple<std::string, std::string, std::string>, std::size_t> index_;
  std::vector<StudyError> list_;
};

}  // namespace

std::string study_id_for(const json& spec, const std::string& tier, const std::string& model) {
  const json document = {{"model_version", model}, {"spec", spec}, {"tier", tier}};
  return sha256_hex(canonical_json(document)).substr(0, kStudyIdHexDigits);
}

ExpandedStudy expand_study(const json& spec_json, const std::string& tier) {
  ExpandedStudy out;
  out.spec = spec_json;
  out.tier = tier;
  out.model_version = model_version();
  ParsedSpec parsed = parse_study_spec(spec_json);
  out.errors = std::move(parsed.errors);
  const StudySpec& spec = parsed.spec;
  out.name = spec.name;
  out.description = spec.description;

  std::vector<Assignment> tier_overrides;
  if (!tier.empty()) {
    auto it = spec.tiers.find(tier);
    if (it == spec.tiers.end()) {
      std::string names;
      for (const auto& [name, body] : spec.tiers) names += (names.empty() ? "" : ", ") + name;
      out.errors.push_back({"tiers",
                            "",
                            "no tier \"" + tier + "\" in the study" +
                                (names.empty() ? " (it has none)" : " (it has: " + names + ")"),
                            {}});
    } else {
      tier_overrides = it->second;
    }
  }
  DesignPoints design = expand_design(spec);
  if (!design.errors.empty()) {  // no points to check
    for (auto& e : design.errors) out.errors.push_back(std::move(e));
    return out;
  }

  const Origins base = base_origins(spec.base);
  ErrorList errors, warnings;
  std::set<std::string> names;
  std::map<std::string, std::size_t> first_point_of_run;
  for (std::size_t i = 0; i < design.points.size(); ++i) {
    json scene = spec.base;
    Origins origins = base;
    for (const auto& a : tier_overrides) {
      if (!a.declared) continue;  // reported once by the parser
      set_scene_value(scene, a.scene_path, a.value);
      origins[a.scene_path] = a.study_path;
    }
    StudyPoint point;
    point.index = i;
    point.parameters = json::object();
    for (const auto& a : design.points[i]) {
      if (!a.declared) continue;
      if (auto o = origins.find(a.scene_path);
          o != origins.end() && o->second.rfind("tiers", 0) == 0) {
        errors.add(o->second, a.scene_path,
                   "the tier overrides a value the study varies (" + a.study_path + ")", i);
      }
      set_scene_value(scene, a.scene_path, a.value);
      origins[a.scene_path] = a.study_path;
      point.parameters[a.scene_path] = a.value;
      names.insert(a.scene_path);
    }
    const scene::Resolution resolution = checked(scene);
    for (const auto& e : resolution.errors) {
      errors.add(study_path_of(origins, e.path), e.path, e.reason, i);
    }
    for (const auto& w : resolution.warnings) warnings.add("", "", w, i);
    if (!resolution.ok()) continue;
    point.scene = resolution.scene.resolved;
    point.run_id = run_id(point.scene, out.model_version);
    if (auto [it, fresh] = first_point_of_run.emplace(point.run_id, i); !fresh) {
      warnings.add(
          "", "",
          "the same scene as point " + std::to_string(it->second) + " (one run serves both)", i);
    }
    out.points.push_back(std::move(point));
  }
  for (auto& e : errors.take()) out.errors.push_back(std::move(e));
  out.warnings = warnings.take();
  out.parameter_names.assign(names.begin(), names.end());
  if (!out.ok()) {
    out.points.clear();
    return out;
  }
  out.study_id = study_id_for(spec_json, tier, out.model_version);
  return out;
}

ExpandedStudy expand_study_text(const std::string& text, const std::string& tier) {
  const scene::JsonText parsed = scene::parse_json_text(text);
  if (!parsed.ok()) {
    ExpandedStudy out;
    out.tier = tier;
    out.errors.push_back({"", "", parsed.error, {}});
    return out;
  }
  return expand_study(parsed.value, tier);
}

}  // namespace twinmix::orchestrator
