// A scene: every input of one SPH run, in groups, with units in the key names. Every parameter
// is declared once, in parameters.def (name, unit, default, range, description): the structs
// below take their fields and defaults from it, and resolve() checks a user's JSON against it.
#pragma once

#include <nlohmann/json.hpp>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace twinmix::scene {

// geometry.element: an extruder's impeller (a combined one is made of sections), or a validation
// geometry. Declared once: its words in the scene JSON are the serializer's, and the choices of
// its declaration (parameters.def) come from kElements.
enum class Element { Kneading, Screw, Combined, Channel, Annulus };
NLOHMANN_JSON_SERIALIZE_ENUM(Element, {{Element::Kneading, "kneading"},
                                       {Element::Screw, "screw"},
                                       {Element::Combined, "combined"},
                                       {Element::Channel, "channel"},
                                       {Element::Annulus, "annulus"}})
inline constexpr Element kElements[] = {Element::Kneading, Element::Screw, Element::Combined,
                                        Element::Channel, Element::Annulus};
// Screw, kneading or combined: an extruder (the others are the validation geometries).
inline bool is_extruder(Element e) {
  return e == Element::Screw || e == Element::Kneading || e == Element::Combined;
}

// wall.model: Adami, Hu & Adams (2012) dummy layers, or Monaghan, Kos & Issa (2003) boundary
// forces (the paper's). The same enum selects the wall terms of the time step (sph/walls.h).
enum class WallModel { Adami2012, Monaghan2003 };
NLOHMANN_JSON_SERIALIZE_ENUM(WallModel, {{WallModel::Adami2012, "adami"},
                                         {WallModel::Monaghan2003, "monaghan"}})
inline constexpr WallModel kWallModels[] = {WallModel::Adami2012, WallModel::Monaghan2003};

// A choice's word as the scene JSON writes it ("kneading", "monaghan").
template <class Choice>
std::string word(Choice c) {
  return nlohmann::json(c).get<std::string>();
}

// geometry.handedness: a right-handed screw conveys in +z when it turns counter-clockwise.
enum class Handedness { Right, Left };
NLOHMANN_JSON_SERIALIZE_ENUM(Handedness, {{Handedness::Right, "right"}, {Handedness::Left, "left"}})
inline constexpr Handedness kHandednesses[] = {Handedness::Right, Handedness::Left};

// The choice whose word this is ("kneading" is Element::Kneading), or nullopt.
template <class Choice, std::size_t N>
std::optional<Choice> parse_word(const std::string& text, const Choice (&all)[N]) {
  for (Choice c : all)
    if (word(c) == text) return c;
  return std::nullopt;
}

// One section of a combined impeller (Figure 2 of the paper). Its keys are checked by
// resolve.cpp (check_section); unset optional ones take the geometry's value.
struct Section {
  Element element = Element::Screw;  // screw or kneading
  double length_mm = 0;
  double lead_mm = 0;                       // screw only; 0 means geometry.lead_mm
  std::optional<Handedness> handedness{};  // screw only; unset means geometry.handedness
  double stagger_deg = 0;                   // kneading only; 0 means geometry.stagger_deg
};
void to_json(nlohmann::json& j, const Section& s);  // the keys set, as a user writes them
void from_json(const nlohmann::json& j, Section& s);

// The paper's combined impeller (Figure 2): screw, kneading block, screw.
std::vector<Section> paper_sections();

// The fields of one group, with their defaults, from parameters.def.
#define TWINMIX_FIELD(kind, type, name, def, min, max, unit, description) type name = def;

// The extruder (section 3 of the paper), or a validation geometry: a plane channel (walls at
// y = 0 and y = H, periodic in x and z) or an annulus (cylinders about z, periodic in z).
struct GeometryParams {
#define TWINMIX_GEOMETRY TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

struct FluidParams {
#define TWINMIX_FLUID TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

struct DriveParams {
#define TWINMIX_DRIVE TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

struct ResolutionParams {
#define TWINMIX_RESOLUTION TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

struct WallParams {
#define TWINMIX_WALL TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

struct TimeParams {
#define TWINMIX_TIME TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

struct StabilityParams {
#define TWINMIX_STABILITY TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

struct PhysicsParams {
#define TWINMIX_PHYSICS TWINMIX_FIELD
#include "solver/scene/parameters.def"
};

#undef TWINMIX_FIELD

struct Scene {
  GeometryParams geometry;
  FluidParams fluid;
  DriveParams drive;
  ResolutionParams resolution;
  WallParams wall;
  TimeParams time;
  PhysicsParams physics;
  StabilityParams stability;
  nlohmann::json analysis;  // group of analysis requests; interpreted by the analysis library
  nlohmann::json resolved;  // the whole scene with every default filled in
};

struct Error {
  std::string path{};    // JSON path, e.g. "fluid.viscosity_pa_s"
  std::string reason{};  // human readable
};

struct Resolution {
  Scene scene;
  std::vector<Error> errors;
  std::vector<std::string> warnings;
  bool ok() const { return errors.empty(); }
};

// Checks a user's scene JSON against the declarations: unknown keys, wrong types, values out of
// range; fills every default. Never throws on bad input.
Resolution resolve(const nlohmann::json& user);

// Parses text as JSON (parse_json_text: bounded nesting) and resolves it; a JSON syntax error
// becomes an Error with path "".
Resolution resolve_text(const std::string& text);

std::string format_errors(const std::vector<Error>& errors);

}  // namespace twinmix::scene
