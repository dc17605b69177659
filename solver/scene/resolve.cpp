// Checks a user's scene against the parameter declarations and fills the defaults.
#include <cmath>
#include <set>
#include <sstream>

#include "solver/scene/json_text.h"
#include "solver/scene/parameter.h"

namespace twinmix::scene {
namespace {

using nlohmann::json;

std::string type_name(const json& v) { return v.type_name(); }

std::string format_number(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

std::string check_number(const Parameter& p, const json& v) {
  if (!v.is_number()) return "expected a number, got " + type_name(v);
  const double x = v.get<double>();
  if (!std::isfinite(x)) return "must be finite";
  if (x < p.min || x > p.max) {
    return format_number(x) + " is out of range [" + format_number(p.min) + ", " +
           format_number(p.max) + "]" + (p.unit.empty() ? "" : " " + p.unit);
  }
  return "";
}

std::string check_section(const json& item, std::vector<Error>& errors, const std::string& path) {
  static const std::set<std::string> known = {"element", "length_mm", "lead_mm", "handedness",
                                              "stagger_deg"};
  if (!item.is_object()) return "expected an object, got " + type_name(item);
  for (const auto& [key, value] : item.items()) {
    if (!known.count(key)) errors.push_back({path + "." + key, "unknown key"});
  }
  if (!item.contains("element") || !item["element"].is_string() ||
      (item["element"] != word(Element::Screw) && item["element"] != word(Element::Kneading))) {
    errors.push_back({path + ".element", "required: \"screw\" or \"kneading\""});
  }
  if (!item.contains("length_mm") || !item["length_mm"].is_number() ||
      !(item["length_mm"].get<double>() > 0) || item["length_mm"].get<double>() > 2000) {
    errors.push_back({path + ".length_mm", "required: a length in (0, 2000] mm"});
  }
  if (item.contains("lead_mm") &&
      (!item["lead_mm"].is_number() || !(item["lead_mm"].get<double>() >= 1) ||
       item["lead_mm"].get<double>() > 5000)) {
    errors.push_back({path + ".lead_mm", "expected a lead in [1, 5000] mm"});
  }
  if (item.contains("handedness") &&
      (!item["handedness"].is_string() ||
       !parse_word(item["handedness"].get<std::string>(), kHandednesses))) {
    errors.push_back({path + ".handedness", "expected \"right\" or \"left\""});
  }
  if (item.contains("stagger_deg") &&
      (!item["stagger_deg"].is_number() || !(std::abs(item["stagger_deg"].get<double>()) <= 180))) {
    errors.push_back({path + ".stagger_deg", "expected an angle in [-180, 180] deg"});
  }
  return "";
}

// Snapshots are written at outputs only: the multiples of time.output_every_s and time.end_s. A
// time between two outputs is refused, naming both (issue 22: such times were written at the
// next output without a word).
void check_snapshot_times(const Scene& scene, std::vector<Error>& errors) {
  constexpr double kRelativeTolerance = 1e-6;
  const double every = scene.time.output_every_s, end = scene.time.end_s;
  const json times = scene.analysis.value("snapshot_times_s", json::array());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t = times[i].get<double>();
    const std::string path = "analysis.snapshot_times_s[" + std::to_string(i) + "]";
    if (t > end * (1 + kRelativeTolerance)) {
      errors.push_back({path, format_number(t) + " s is after time.end_s = " + format_number(end) + " s"});
      continue;
    }
    const double k = std::round(t / every);
    if (std::abs(t - k * every) <= kRelativeTolerance * every ||
        std::abs(t - end) <= kRelativeTolerance * std::max(end, every)) {
      continue;
    }
    const double below = std::floor(t / every) * every;
    errors.push_back({path, format_number(t) + " s is not an output time: snapshots are written at "
                            "multiples of time.output_every_s = " + format_number(every) +
                            " s and at time.end_s (nearest: " + format_number(below) + " s and " +
                            format_number(std::min(below + every, end)) + " s)"});
  }
}

}  // namespace

std::string check_value(const Parameter& p, const json& v) {
  switch (p.kind) {
    case ValueKind::Number: return check_number(p, v);
    case ValueKind::Integer: {
      if (!v.is_number_integer()) return "expected an integer, got " + type_name(v);
      return check_number(p, v);
    }
    case ValueKind::Boolean:
      return v.is_boolean() ? "" : "expected true or false, got " + type_name(v);
    case ValueKind::Choice: {
      std::string list;
      for (const auto& c : p.choices) list += (list.empty() ? "" : ", ") + c;
      if (!v.is_string()) return "expected one of " + list + ", got " + type_name(v);
      for (const auto& c : p.choices) {
        if (v == c) return "";
      }
      return "\"" + v.get<std::string>() + "\" is not one of " + list;
    }
    case ValueKind::NumberList: {
      constexpr size_t kMaxItems = 10000;
      if (!v.is_array()) return "expected a list of numbers, got " + type_name(v);
      if (v.size() > kMaxItems) return "more than 10000 items";
      for (size_t i = 0; i < v.size(); ++i) {
        const std::string reason = check_number(p, v[i]);
        if (!reason.empty()) return "item " + std::to_string(i) + ": " + reason;
      }
      return "";
    }
    case ValueKind::Sections: {
      constexpr size_t kMaxSections = 100;
      if (!v.is_array()) return "expected a list of sections, got " + type_name(v);
      if (v.empty()) return "needs at least one section";
      if (v.size() > kMaxSections) return "more than 100 sections";
      return "";
    }
  }
  return "";
}

Resolution resolve(const json& user) {
  Resolution out;
  if (!user.is_object()) {
    out.errors.push_back({"", "a scene must be a JSON object, got " + type_name(user)});
    return out;
  }
  std::set<std::string> groups;
  for (const auto& p : parameters()) groups.insert(p.path.substr(0, p.path.find('.')));
  for (const auto& [group, body] : user.items()) {
    if (!groups.count(group)) {
      out.errors.push_back({group, "unknown group"});
      continue;
    }
    if (!body.is_object()) {
      out.errors.push_back({group, "expected an object, got " + type_name(body)});
      continue;
    }
    for (const auto& [key, value] : body.items()) {
      const std::string path = group + "." + key;
      const Parameter* p = find_parameter(path);
      if (!p) {
        out.errors.push_back({path, "unknown key"});
        continue;
      }
      const std::string reason = check_value(*p, value);
      if (!reason.empty()) out.errors.push_back({path, reason});
      if (reason.empty() && p->kind == ValueKind::Sections) {
        for (size_t i = 0; i < value.size(); ++i) {
          check_section(value[i], out.errors, path + "[" + std::to_string(i) + "]");
        }
      }
    }
  }
  if (!out.ok()) return out;

  json resolved = json::object();
  for (const auto& p : parameters()) {
    const std::string group = p.path.substr(0, p.path.find('.'));
    const std::string key = p.path.substr(p.path.find('.') + 1);
    const json* given = nullptr;
    if (user.contains(group) && user[group].contains(key)) given = &user[group][key];
    json value = given ? *given : p.default_value;
    if (p.kind == ValueKind::Number) value = value.get<double>();  // one canonical number type
    if (p.kind == ValueKind::NumberList) {
      for (auto& item : value) item = item.get<double>();
    }
    if (p.kind == ValueKind::Sections) {
      for (auto& item : value) item["length_mm"] = item["length_mm"].get<double>();
    }
    resolved[group][key] = value;
    p.assign(out.scene, value);
  }
  out.scene.resolved = resolved;

  const auto& g = out.scene.geometry;
  if (g.element == Element::Annulus && !(g.outer_radius_mm > g.inner_radius_mm)) {
    out.errors.push_back({"geometry.outer_radius_mm", "must exceed geometry.inner_radius_mm"});
  }
  if (out.scene.wall.model != WallModel::Adami2012 && out.scene.wall.background_pressure_over_b > 0) {
    out.errors.push_back({"wall.background_pressure_over_b",
                          "acts in the pairs of the Adami walls' dummies: needs wall.model \"adami\""});
  }
  if (out.scene.wall.background_pressure_faded && !(out.scene.wall.background_pressure_over_b > 0)) {
    out.errors.push_back({"wall.background_pressure_faded",
                          "fades the wall background pressure: needs wall.background_pressure_over_b > 0"});
  }
  check_snapshot_times(out.scene, out.errors);
  return out;
}

Resolution resolve_text(const std::string& text) {
  const JsonText parsed = parse_json_text(text);
  if (!parsed.ok()) {
    Resolution out;
    out.errors.push_back({"", parsed.error});
    return out;
  }
  return resolve(parsed.value);
}

std::string format_errors(const std::vector<Error>& errors) {
  std::string out;
  for (const auto& e : errors) out += (e.path.empty() ? "(scene)" : e.path) + ": " + e.reason + "\n";
  return out;
}

}  // namespace twinmix::scene
