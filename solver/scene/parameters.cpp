// The table of scene parameters, built from their one declaration (parameters.def).
#include <algorithm>
#include <type_traits>
#include <sstream>

#include "solver/scene/parameter.h"

namespace twinmix::scene {
namespace {

using nlohmann::json;

// The words of every value of a choice, for its declaration.
template <class Choice, std::size_t N>
std::vector<std::string> words(const Choice (&all)[N]) {
  std::vector<std::string> out;
  for (Choice c : all) out.push_back(word(c));
  return out;
}

template <class T>
std::vector<std::string> choices_of() {
  if constexpr (std::is_same_v<T, Element>) return words(kElements);
  if constexpr (std::is_same_v<T, Handedness>) return words(kHandednesses);
  if constexpr (std::is_same_v<T, WallModel>) return words(kWallModels);
  return {};
}

// One row of parameters.def as a declaration: its default is the field's (one Scene{} holds
// them all), or, for the analysis group, the row's.
template <class T>
Parameter declare(std::string path, ValueKind kind, json default_value, double min, double max,
                  std::string unit, std::string description,
                  std::function<void(Scene&, const json&)> assign) {
  return {std::move(path), kind,           std::move(default_value), min,
          max,             choices_of<T>(), std::move(unit),          std::move(description),
          std::move(assign)};
}

template <class Group, class T>
std::function<void(Scene&, const json&)> bind(Group Scene::*group, T Group::*field) {
  return [group, field](Scene& s, const json& v) { (s.*group).*field = v.get<T>(); };
}

std::vector<Parameter> declare_all() {
  const Scene defaults;
  std::vector<Parameter> table;
#define TWINMIX_GROUP_ROW(group, kind, type, name, def, min, max, unit, description)          \
  table.push_back(declare<type>(#group "." #name, ValueKind::kind, json(defaults.group.name), \
                                min, max, unit, description,                                  \
                                bind(&Scene::group, &decltype(Scene::group)::name)));
#define TWINMIX_GEOMETRY(...) TWINMIX_GROUP_ROW(geometry, __VA_ARGS__)
#define TWINMIX_FLUID(...) TWINMIX_GROUP_ROW(fluid, __VA_ARGS__)
#define TWINMIX_DRIVE(...) TWINMIX_GROUP_ROW(drive, __VA_ARGS__)
#define TWINMIX_RESOLUTION(...) TWINMIX_GROUP_ROW(resolution, __VA_ARGS__)
#define TWINMIX_WALL(...) TWINMIX_GROUP_ROW(wall, __VA_ARGS__)
#define TWINMIX_TIME(...) TWINMIX_GROUP_ROW(time, __VA_ARGS__)
#define TWINMIX_PHYSICS(...) TWINMIX_GROUP_ROW(physics, __VA_ARGS__)
#define TWINMIX_STABILITY(...) TWINMIX_GROUP_ROW(stability, __VA_ARGS__)
#define TWINMIX_ANALYSIS(kind, type, name, def, min, max, unit, description)                 \
  table.push_back(declare<type>("analysis." #name, ValueKind::kind, [] {                      \
                                  type value = def;                                          \
                                  return json(value);                                        \
                                }(), min, max, unit, description,                            \
                                [](Scene& s, const json& v) { s.analysis[#name] = v; }));
#include "solver/scene/parameters.def"
#undef TWINMIX_GROUP_ROW
  return table;
}

}  // namespace

void to_json(json& j, const Section& s) {
  j = {{"element", s.element}, {"length_mm", s.length_mm}};
  if (s.lead_mm != 0) j["lead_mm"] = s.lead_mm;
  if (s.handedness) j["handedness"] = *s.handedness;
  if (s.stagger_deg != 0) j["stagger_deg"] = s.stagger_deg;
}

void from_json(const json& j, Section& s) {
  s.element = j.at("element").get<Element>();  // screw or kneading: check_section
  s.length_mm = j.at("length_mm").get<double>();
  s.lead_mm = j.value("lead_mm", 0.0);
  s.handedness.reset();
  if (j.contains("handedness")) s.handedness = j["handedness"].get<Handedness>();
  s.stagger_deg = j.value("stagger_deg", 0.0);
}

std::vector<Section> paper_sections() {
  constexpr double kScrew_mm = 66.67, kKneading_mm = 137.53;
  Section screw, kneading;
  screw.length_mm = kScrew_mm;
  kneading.element = Element::Kneading;
  kneading.length_mm = kKneading_mm;
  return {screw, kneading, screw};
}

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> table = declare_all();
  return table;
}

const Parameter* find_parameter(const std::string& path) {
  const auto& table = parameters();
  auto it = std::find_if(table.begin(), table.end(),
                         [&](const Parameter& p) { return p.path == path; });
  return it == table.end() ? nullptr : &*it;
}

std::string parameters_markdown() {
  std::ostringstream out;
  out << "| key | unit | default | allowed | description |\n|---|---|---|---|---|\n";
  for (const auto& p : parameters()) {
    std::string allowed;
    switch (p.kind) {
      case ValueKind::Number:
      case ValueKind::Integer:
      case ValueKind::NumberList: {
        std::ostringstream r;
        r << "[" << p.min << ", " << p.max << "]";
        allowed = r.str();
        break;
      }
      case ValueKind::Boolean: allowed = "true, false"; break;
      case ValueKind::Choice:
        for (const auto& c : p.choices) allowed += (allowed.empty() ? "" : ", ") + c;
        break;
      case ValueKind::Sections: allowed = "list of sections"; break;
    }
    out << "| `" << p.path << "` | " << p.unit << " | `" << p.default_value.dump() << "` | "
        << allowed << " | " << p.description << " |\n";
  }
  return out.str();
}

}  // namespace twinmix::scene
