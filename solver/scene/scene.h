// A scene: every input of one SPH run, in groups, with units in the key names.
// The values are declared once, in parameters.cpp (name, unit, default, range, description);
// resolve() fills defaults and checks a user's JSON against those declarations.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace twinmix::scene {

// geometry.element: an extruder's impeller (a combined one is made of sections), or a validation
// geometry. Declared once: its words in the scene JSON are the serializer's, and the choices of
// its declaration (parameters.cpp) come from kElements.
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

// One section of a combined impeller (Figure 2 of the paper).
struct Section {
  Element element = Element::Screw;  // screw or kneading
  double length_mm = 0;
  double lead_mm = 0;       // screw only; 0 means geometry.lead_mm
  std::string handedness{};   // screw only; "" means geometry.handedness
  double stagger_deg = 0;   // kneading only; 0 means geometry.stagger_deg
};

struct GeometryParams {
  Element element = Element::Kneading;
  // Extruder (section 3 of the paper).
  double length_mm{};
  double tip_radius_mm{};
  double root_radius_mm{};
  double barrel_radius_mm{};
  double gap_mm{};
  double lead_mm{};
  std::string handedness{};  // right | left
  double disc_width_mm{};
  double stagger_deg{};
  std::vector<Section> sections{};
  bool accept_seam{};
  // Validation geometries: plane channel (walls at y = 0 and y = H, periodic in x and z) and
  // annulus (cylinders about the z axis, periodic in z).
  double channel_height_mm{};
  double periodic_length_mm{};
  double inner_radius_mm{};
  double outer_radius_mm{};
};

struct FluidParams {
  double density_kg_m3{};
  double viscosity_pa_s{};
  double fill_fraction{};
  double max_speed_m_s{};    // V in eq. (5); 0 = derived from the scene
  double sound_speed_m_s{};  // c in eq. (5); 0 = 10 V
  double gravity_m_s2{};     // along -y, applied only when the fluid has a free surface
  double initial_overdensity{};  // rho(t=0)/rho0 - 1 for a full fill (paper section 3)
};

struct DriveParams {
  double omega_rad_s{};       // impellers / inner cylinder
  double spin_up_s{};         // time over which the rotation rises smoothly from rest to omega
  double wall_speed_m_s{};    // channel: upper wall speed along x (Couette)
  double body_force_m_s2{};   // channel: along x; annulus: along z (Poiseuille driving)
};

struct ResolutionParams {
  double dp_mm{};
  double h_over_dp{};
  bool packed_start{};  // extruders: the fluid relaxed against the walls before t = 0
};

struct WallParams {
  WallModel model = WallModel::Adami2012;
  int layers{};         // adami: number of dummy layers; 0 = ceil(2h/dp)
  bool push_out{};      // return fluid found behind a wall surface to it (wall_push_out.cpp)
};

struct TimeParams {
  double end_s{};
  double output_every_s{};
  double cfl{};        // factor of eq. (7)
  double force_cfl{};  // factor of the acceleration criterion dt = k sqrt(h/|a|)
};

struct StabilityParams {
  double max_density_deviation{};  // |rho / rho0 - 1| beyond which a run stops as unstable
  double max_wall_penetration_dp{};  // depth behind a wall surface, in dp, beyond which it stops
};

struct PhysicsParams {
  double viscosity_xi{};   // xi of eq. (6)
  double eta2_over_h2{};   // eta^2 / h^2 of eq. (6)
  int density_filter_every_steps{};  // Shepard filter of the density every N steps; 0 = none
  double density_diffusion_delta{};  // delta of the density diffusion (D1); 0 = none
};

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
