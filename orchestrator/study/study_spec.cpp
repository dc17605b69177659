#include "orchestrator/study/study_spec.h"

#include <cmath>
#include <set>

#include "solver/scene/parameter.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

std::string indexed(const std::string& prefix, std::size_t i) {
  return prefix + "[" + std::to_string(i) + "]";
}

// Numbers of Integer parameters stay integers when a range produces them (2.0 -> 2).
json number_for(const scene::Parameter& parameter, double value) {
  if (parameter.kind == scene::ValueKind::Integer && value == std::trunc(value) &&
      std::abs(value) < 1e15) {
    return json(std::int64_t(value));
  }
  return json(value);
}

class Parser {
 public:
  ParsedSpec parse(const json& study) {
    if (!study.is_object()) {
      error("", "a study must be a JSON object, got " + std::string(study.type_name()));
      return std::move(out_);
    }
    static const std::set<std::string> known = {"name", "description", "base", "design",
                                                "axes", "points",      "tiers"};
    for (const auto& [key, value] : study.items()) {
      if (!known.count(key)) error(key, "unknown key of a study");
    }
    name(study);
    if (study.contains("description")) {
      if (study["description"].is_string()) {
        out_.spec.description = study["description"].get<std::string>();
      } else {
        error("description", "expected a string");
      }
    }
    if (study.contains("base")) {
      if (study["base"].is_object()) {
        out_.spec.base = study["base"];
      } else {
        error("base", "expected a scene object");
      }
    }
    design(study);
    if (study.contains("tiers")) tiers(study["tiers"]);
    return std::move(out_);
  }

 private:
  void error(const std::string& study_path, const std::string& reason) {
    out_.errors.push_back({study_path, "", reason, {}});
  }

  void name(const json& study) {
    if (!study.contains("name")) return error("name", "required: a name for the study");
    if (!study["name"].is_string() || study["name"].get<std::string>().empty()) {
      return error("name", "expected a non-empty string");
    }
    out_.spec.name = study["name"].get<std::string>();
  }

  void design(const json& study) {
    const bool has_axes = study.contains("axes"), has_points = study.contains("points");
    std::string design = has_points && !has_axes ? "list" : "grid";
    if (study.contains("design")) {
      if (!study["design"].is_string()) return error("design", "expected grid, zip or list");
      design = study["design"].get<std::string>();
    }
    if (design == "grid" || design == "zip") {
      out_.spec.design = design == "grid" ? Design::Grid : Design::Zip;
      if (has_points) error("points", "a " + design + " design takes axes, not points");
      if (!has_axes) return error("axes", "required by a " + design + " design");
      axes(study["axes"]);
    } else if (design == "list") {
      out_.spec.design = Design::List;
      if (has_axes) error("axes", "a list design takes points, not axes");
      if (!has_points) return error("points", "required by a list design");
      points(study["points"]);
    } else {
      error("design", "\"" + design + "\" is not one of grid, zip, list");
    }
  }

  // A scene path a study may set: exactly a declared parameter.
  const scene::Parameter* parameter(const std::string& scene_path, const std::string& study_path) {
    const scene::Parameter* p = scene::find_parameter(scene_path);
    if (!p) {
      out_.errors.push_back({study_path, scene_path, "unknown scene parameter", {}});
    }
    return p;
  }

  void axes(const json& axes) {
    if (!axes.is_object() || axes.empty()) {
      return error("axes", "expected an object of scene path -> list of values or range");
    }
    for (const auto& [path, values] : axes.items()) {
      const std::string study_path = quoted_path("axes", path);
      const scene::Parameter* p = parameter(path, study_path);
      Axis axis{path, {}};
      if (values.is_array()) {
        if (values.empty()) error(study_path, "needs at least one value");
        if (values.size() > kMaxAxisValues) {
          error(study_path, "more than " + std::to_string(kMaxAxisValues) + " values");
          continue;
        }
        for (std::size_t i = 0; i < values.size(); ++i) {
          axis.values.push_back({path, values[i], indexed(study_path, i), p != nullptr});
        }
      } else if (values.is_object()) {
        range(p, values, study_path, axis);
      } else {
        error(study_path, "expected a list of values or a range {start, stop, count}");
        continue;
      }
      out_.spec.axes.push_back(std::move(axis));
    }
  }

  // {start, stop, count}: count evenly spaced values, both ends included.
  void range(const scene::Parameter* p, const json& r, const std::string& study_path, Axis& axis) {
    bool ok = true;
    for (const auto& [key, value] : r.items()) {
      if (key != "start" && key != "stop" && key != "count") {
        error(study_path + "." + key, "unknown key of a range (start, stop, count)");
        ok = false;
      }
    }
    for (const char* key : {"start", "stop"}) {
      if (!r.contains(key) || !r[key].is_number() || !std::isfinite(r[key].get<double>())) {
        error(study_path + "." + key, "required: a finite number");
        ok = false;
      }
    }
    if (!r.contains("count") || !r["count"].is_number_integer() || r["count"].get<double>() < 1 ||
        r["count"].get<double>() > double(kMaxAxisValues)) {
      error(study_path + ".count",
            "required: an integer in [1, " + std::to_string(kMaxAxisValues) + "]");
      ok = false;
    }
    if (ok && p && p->kind != scene::ValueKind::Number && p->kind != scene::ValueKind::Integer) {
      error(study_path, "a range needs a numeric parameter");
      ok = false;
    }
    if (!ok) return;
    const double start = r["start"].get<double>(), stop = r["stop"].get<double>();
    const auto count = r["count"].get<std::size_t>();
    for (std::size_t i = 0; i < count; ++i) {
      // The last value is stop itself, not start + (stop - start) rounded.
      const double v = i + 1 == count && count > 1
                           ? stop
                           : start + (stop - start) * double(i) / double(count > 1 ? count - 1 : 1);
      axis.values.push_back(
          {axis.scene_path, p ? number_for(*p, v) : json(v), indexed(study_path, i), p != nullptr});
    }
  }

  std::vector<Assignment> overrides(const json& body, const std::string& study_path) {
    std::vector<Assignment> out;
    if (!body.is_object()) {
      error(study_path, "expected an object of scene path -> value");
      return out;
    }
    for (const auto& [path, value] : body.items()) {
      const std::string where = quoted_path(study_path, path);
      const bool declared = parameter(path, where) != nullptr;
      out.push_back({path, value, where, declared});
    }
    return out;
  }

  void points(const json& points) {
    if (!points.is_array() || points.empty()) {
      return error("points", "expected a non-empty list of {scene path: value} objects");
    }
    if (points.size() > kMaxStudyRuns) {
      return error("points", "more than " + std::to_string(kMaxStudyRuns) + " points");
    }
    for (std::size_t i = 0; i < points.size(); ++i) {
      out_.spec.points.push_back(overrides(points[i], indexed("points", i)));
    }
  }

  void tiers(const json& tiers) {
    if (!tiers.is_object()) return error("tiers", "expected an object of tier name -> overrides");
    for (const auto& [name, body] : tiers.items()) {
      const std::string where = quoted_path("tiers", name);
      std::vector<Assignment> list = overrides(body, where);
      out_.spec.tiers[name] = std::move(list);
    }
  }

  ParsedSpec out_;
};

}  // namespace

std::string quoted_path(const std::string& prefix, const std::string& key) {
  return prefix + "[" + json(key).dump(-1, ' ', true, json::error_handler_t::replace) + "]";
}

ParsedSpec parse_study_spec(const json& study) { return Parser().parse(study); }

std::string format_study_error(const StudyError& e) {
  std::string out = e.study_path.empty() ? "(study)" : e.study_path;
  if (!e.scene_path.empty() && e.scene_path != e.study_path) out += " (scene " + e.scene_path + ")";
  if (!e.points.empty()) {
    out += e.points.size() == 1 ? " [point " : " [points ";
    for (std::size_t i = 0; i < e.points.size(); ++i) {
      constexpr std::size_t kMaxListed = 10;
      if (i == kMaxListed) {
        out += ", ... (" + std::to_string(e.points.size()) + " in all)";
        break;
      }
      out += (i ? ", " : "") + std::to_string(e.points[i]);
    }
    out += "]";
  }
  return out + ": " + e.reason;
}

std::string format_study_errors(const std::vector<StudyError>& errors) {
  std::string out;
  for (const auto& e : errors) out += format_study_error(e) + "\n";
  return out;
}

json study_errors_json(const std::vector<StudyError>& errors) {
  json out = json::array();
  for (const auto& e : errors) {
    out.push_back({{"study_path", e.study_path},
                   {"scene_path", e.scene_path},
                   {"reason", e.reason},
                   {"points", e.points}});
  }
  return out;
}

}  // namespace twinmix::orchestrator
