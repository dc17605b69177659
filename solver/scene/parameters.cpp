// The single declaration of every scene parameter. Defaults are the paper's base case
// (Robinson & Cleary, section 3): kneading block, 75 mm, full, water, omega = 1 rad/s, dp = 0.75 mm.
#include <algorithm>
#include <sstream>

#include "solver/scene/parameter.h"

namespace twinmix::scene {
namespace {

using nlohmann::json;

template <class Group, class T>
std::function<void(Scene&, const json&)> bind(Group Scene::*group, T Group::*field) {
  return [group, field](Scene& s, const json& v) { (s.*group).*field = v.get<T>(); };
}

Parameter number(std::string path, double def, double lo, double hi, std::string unit,
                 std::string description, std::function<void(Scene&, const json&)> assign) {
  return {std::move(path), ValueKind::Number, def, lo, hi, {}, std::move(unit),
          std::move(description), std::move(assign)};
}

Parameter integer(std::string path, int def, int lo, int hi, std::string description,
                  std::function<void(Scene&, const json&)> assign) {
  return {std::move(path), ValueKind::Integer, def, double(lo), double(hi), {}, "",
          std::move(description), std::move(assign)};
}

Parameter choice(std::string path, std::string def, std::vector<std::string> choices,
                 std::string description, std::function<void(Scene&, const json&)> assign) {
  return {std::move(path), ValueKind::Choice, def, 0, 0, std::move(choices), "",
          std::move(description), std::move(assign)};
}

Parameter boolean(std::string path, bool def, std::string description,
                  std::function<void(Scene&, const json&)> assign) {
  return {std::move(path), ValueKind::Boolean, def, 0, 0, {}, "", std::move(description),
          std::move(assign)};
}

// The words of every value of a choice, for its declaration.
template <class Choice, std::size_t N>
std::vector<std::string> words(const Choice (&all)[N]) {
  std::vector<std::string> out;
  for (Choice c : all) out.push_back(word(c));
  return out;
}

void assign_sections(Scene& s, const json& v) {
  s.geometry.sections.clear();
  for (const auto& item : v) {
    Section section;
    section.element = item.at("element").get<Element>();  // screw or kneading: check_section
    section.length_mm = item.at("length_mm").get<double>();
    section.lead_mm = item.value("lead_mm", 0.0);
    section.handedness = item.value("handedness", std::string());
    section.stagger_deg = item.value("stagger_deg", 0.0);
    s.geometry.sections.push_back(section);
  }
}

void assign_analysis(Scene& s, const std::string& key, const json& v) { s.analysis[key] = v; }

std::vector<Parameter> declare() {
  using G = GeometryParams;
  using F = FluidParams;
  using D = DriveParams;
  using R = ResolutionParams;
  using W = WallParams;
  using T = TimeParams;
  using P = PhysicsParams;
  using S = StabilityParams;
  const auto geo = &Scene::geometry;
  const auto fl = &Scene::fluid;
  const auto dr = &Scene::drive;
  const auto re = &Scene::resolution;
  const auto wa = &Scene::wall;
  const auto ti = &Scene::time;
  const auto ph = &Scene::physics;
  const auto st = &Scene::stability;
  auto analysis = [](const std::string& key) {
    return [key](Scene& s, const json& v) { assign_analysis(s, key, v); };
  };
  const json paper_sections = json::array(
      {{{"element", "screw"}, {"length_mm", 66.67}},
       {{"element", "kneading"}, {"length_mm", 137.53}},
       {{"element", "screw"}, {"length_mm", 66.67}}});

  return {
      choice("geometry.element", word(Element::Kneading), words(kElements),
             "Impeller element of the extruder, or a validation geometry (channel: plane walls at "
             "y = 0 and y = H; annulus: coaxial cylinders about z)",
             bind(geo, &G::element)),
      number("geometry.length_mm", 75, 1, 2000, "mm",
             "Periodic length of a screw or kneading element along z (a combined impeller's is "
             "the sum of its sections)",
             bind(geo, &G::length_mm)),
      number("geometry.tip_radius_mm", 25, 1, 500, "mm", "Impeller tip radius R_t",
             bind(geo, &G::tip_radius_mm)),
      number("geometry.root_radius_mm", 13.75, 0.5, 500, "mm", "Impeller root radius R_s",
             bind(geo, &G::root_radius_mm)),
      number("geometry.barrel_radius_mm", 26.5, 1, 500, "mm", "Radius of each barrel bore R_b",
             bind(geo, &G::barrel_radius_mm)),
      number("geometry.gap_mm", 1.5, -1e-9, 50, "mm",
             "Gap g between the impellers; centreline distance C = R_t + R_s + g",
             bind(geo, &G::gap_mm)),
      number("geometry.lead_mm", 50, 1, 5000, "mm",
             "Screw lead: axial advance of one full 360 deg turn (docs/paper-notes.md)",
             bind(geo, &G::lead_mm)),
      choice("geometry.handedness", "right", {"right", "left"},
             "Screw handedness; right conveys in +z for counter-clockwise rotation (docs)",
             bind(geo, &G::handedness)),
      number("geometry.disc_width_mm", 12.5, 0.5, 500, "mm", "Kneading disc width d",
             bind(geo, &G::disc_width_mm)),
      number("geometry.stagger_deg", 30, -180, 180, "deg",
             "Kneading stagger angle beta between successive discs; its sign is the handedness",
             bind(geo, &G::stagger_deg)),
      {"geometry.sections", ValueKind::Sections, paper_sections, 0, 0, {}, "",
       "Combined impeller: ordered list of {element, length_mm[, lead_mm, handedness, "
       "stagger_deg]} along z (default: the paper's Figure 2)",
       assign_sections},
      boolean("geometry.accept_seam", false,
              "Accept a geometry whose twist over the periodic length is not a multiple of 180 deg",
              bind(geo, &G::accept_seam)),
      number("geometry.channel_height_mm", 1.0, 0.01, 1000, "mm",
             "Channel: distance H between the plane walls", bind(geo, &G::channel_height_mm)),
      number("geometry.periodic_length_mm", 0, 0, 1000, "mm",
             "Channel and annulus: periodic length (x and z for the channel, z for the annulus); "
             "0 = the smallest that holds three neighbour cells",
             bind(geo, &G::periodic_length_mm)),
      number("geometry.inner_radius_mm", 1.0, 0.01, 1000, "mm", "Annulus: inner cylinder radius",
             bind(geo, &G::inner_radius_mm)),
      number("geometry.outer_radius_mm", 2.0, 0.02, 1000, "mm", "Annulus: outer cylinder radius",
             bind(geo, &G::outer_radius_mm)),

      number("fluid.density_kg_m3", 1000, 1, 1e5, "kg/m^3", "Reference density rho0 of eq. (4)",
             bind(fl, &F::density_kg_m3)),
      number("fluid.viscosity_pa_s", 8.9e-4, 0, 1e6, "Pa s", "Dynamic viscosity mu",
             bind(fl, &F::viscosity_pa_s)),
      number("fluid.fill_fraction", 1.0, 0.01, 1.0, "",
             "Extruder: fraction of the free volume that holds fluid; below 1 there is a free "
             "surface and gravity acts",
             bind(fl, &F::fill_fraction)),
      number("fluid.max_speed_m_s", 0, 0, 1e4, "m/s",
             "Characteristic speed V of eq. (5); 0 = derived (omega R_t when full, the 0.5 m/s "
             "gravity-wave speed when partial, the analytic peak for validation flows); the fluid "
             "itself reaches 2.5 omega R_t in kneading blocks at dp 3 mm, so 1 % density needs "
             "about 3 omega R_t (docs/reliability.md)",
             bind(fl, &F::max_speed_m_s)),
      number("fluid.sound_speed_m_s", 0, 0, 1e5, "m/s", "Speed of sound c; 0 = 10 V (eq. 5)",
             bind(fl, &F::sound_speed_m_s)),
      number("fluid.gravity_m_s2", 9.81, 0, 1000, "m/s^2",
             "Gravity along -y; applied only when the fluid has a free surface",
             bind(fl, &F::gravity_m_s2)),
      number("fluid.initial_overdensity", 0.0, 0, 0.05, "",
             "rho/rho0 - 1 at t = 0 for a full fill, so that the fluid fills the space (section 3)",
             bind(fl, &F::initial_overdensity)),

      number("drive.omega_rad_s", 1.0, -1000, 1000, "rad/s",
             "Angular speed of both impellers (annulus: of the inner cylinder), about +z",
             bind(dr, &D::omega_rad_s)),
      number("drive.spin_up_s", 1.0, 0, 1e4, "s",
             "Rotation rises from rest to omega over this time (half-cosine ramp), so that the "
             "weakly compressible fluid sees no impulsive start; 0 = impulsive (docs/physics.md)",
             bind(dr, &D::spin_up_s)),
      number("drive.wall_speed_m_s", 0, -100, 100, "m/s",
             "Channel: speed of the upper wall along x (Couette)", bind(dr, &D::wall_speed_m_s)),
      number("drive.body_force_m_s2", 0, -1e4, 1e4, "m/s^2",
             "Body force per unit mass along the flow axis (x for the channel, z for the annulus)",
             bind(dr, &D::body_force_m_s2)),

      number("resolution.dp_mm", 0.75, 1e-3, 100, "mm", "Initial particle spacing dp",
             bind(re, &R::dp_mm)),
      number("resolution.h_over_dp", 1.5, 1.0, 3.0, "", "Smoothing length h / dp; support is 2h",
             bind(re, &R::h_over_dp)),
      boolean("resolution.packed_start", false,
              "Extruders: the fluid fills the whole free space and is relaxed against the walls "
              "before t = 0, so that every kernel sum is near 1 (cached per geometry and "
              "resolution); false = the lattice that keeps dp/2 from every wall, the default "
              "because a packed pool of water at dp 3 mm lost particles into the solids where the "
              "lattice's did not (docs/physics.md, \"The packed start\")",
              bind(re, &R::packed_start)),

      choice("wall.model", word(WallModel::Adami2012), words(kWallModels),
             "adami: multi-layer dummy particles with pressure extrapolation and no-slip (Adami, "
             "Hu & Adams 2012); monaghan: one layer with the normal repulsive force of Monaghan, "
             "Kos & Issa (2003), the paper's model",
             bind(wa, &W::model)),
      integer("wall.layers", 0, 0, 8, "adami: number of dummy layers; 0 = ceil(2h / dp)",
              bind(wa, &W::layers)),
      boolean("wall.push_out", false,
              "Not in the paper: each step, a fluid particle more than dp/4 behind a wall "
              "surface is put back on it and loses its velocity into the wall; for coarse runs "
              "whose unresolved clearances let fluid into the solids (docs/physics.md)",
              bind(wa, &W::push_out)),

      number("time.end_s", 60, 0, 1e6, "s", "Simulated time", bind(ti, &T::end_s)),
      number("time.output_every_s", 0.5, 1e-6, 1e6, "s",
             "Interval of simulated time between recorded outputs (curves, progress)",
             bind(ti, &T::output_every_s)),
      number("time.cfl", 0.5, 0.01, 1.0, "", "Factor of the time step criterion eq. (7)",
             bind(ti, &T::cfl)),
      number("time.force_cfl", 0.25, 0.01, 1.0, "",
             "Factor k of the acceleration criterion dt = k sqrt(h / |a|max)",
             bind(ti, &T::force_cfl)),

      number("physics.viscosity_xi", 0, 0, 100, "",
             "xi of eq. (6); 0 = calibrated so that the term gives the true viscosity on the "
             "particle lattice (5.21 at h = 1.5 dp; the continuum value is d + 2 = 5; docs/physics.md)",
             bind(ph, &P::viscosity_xi)),
      number("physics.eta2_over_h2", 0.01, 1e-6, 1, "", "eta^2 / h^2 of eq. (6)",
             bind(ph, &P::eta2_over_h2)),
      integer("physics.density_filter_every_steps", 0, 0, 1000,
              "Shepard filter of the density every N steps (zeroth-order reinitialisation), over the "
              "fluid and the dummy wall particles; 0 = none, the paper's continuity eq. (3) alone "
              "(a departure from the paper, for coarse runs; docs/physics.md)",
              bind(ph, &P::density_filter_every_steps)),
      number("physics.density_diffusion_delta", 0.1, 0, 1, "",
             "delta of the density diffusion term of the continuity equation (Molteni & "
             "Colagrossi 2009, with the hydrostatic correction of Fourtakas et al. 2019); 0 = "
             "none, the paper's continuity eq. (3) alone (a departure from the paper; "
             "docs/physics.md)",
             bind(ph, &P::density_diffusion_delta)),

      number("stability.max_density_deviation", 0.1, 1e-4, 10, "",
             "A run stops as unstable when any |rho / rho0 - 1| exceeds this (ten times the 1 % "
             "that c = 10 V promises)",
             bind(st, &S::max_density_deviation)),
      number("stability.max_wall_penetration_dp", 1.0, 0.25, 100, "dp",
             "A run stops as unstable when a fluid particle lies deeper than this behind a wall "
             "surface (in particle spacings), or escapes the walls (docs/physics.md)",
             bind(st, &S::max_wall_penetration_dp)),

      boolean("analysis.mixing", true, "Record the mixing measure <M>(t) of eq. (8)",
              analysis("mixing")),
      number("analysis.mixing_length_over_h", 2.0, 0.5, 10, "",
             "Length scale L of the mixing measure, in units of h", analysis("mixing_length_over_h")),
      number("analysis.mixing_length_mm", 0, 0, 1000, "mm",
             "Length scale L of the mixing measure in mm, the same at every resolution (the "
             "paper's is 2h at dp 0.75 mm = 2.25 mm); 0 = mixing_length_over_h x h",
             analysis("mixing_length_mm")),
      boolean("analysis.clearances", true,
              "Record the fluid in the tip clearances and the intermeshing gap, and the fluid "
              "changing bore (docs/analysis.md, \"Clearances\")",
              analysis("clearances")),
      number("analysis.ftle_window_s", 0, 0, 1e4, "s",
             "FTLE window T (eqs. 9-14); 0 = no FTLE", analysis("ftle_window_s")),
      {"analysis.sections_z_mm", ValueKind::NumberList, json::array(), -1e4, 1e4, {}, "mm",
       "Planes z = const on which flow sections are sampled (Figure 6); empty = none",
       analysis("sections_z_mm")},
      integer("analysis.fill_profile_bins", 0, 0, 10000,
              "Number of axial bins of the fill profile; 0 = none", analysis("fill_profile_bins")),
      {"analysis.snapshot_times_s", ValueKind::NumberList, json::array(), 0, 1e6, {}, "s",
       "Times at which HDF5 snapshots are written; empty = none", analysis("snapshot_times_s")},
  };
}

}  // namespace

const std::vector<Parameter>& parameters() {
  static const std::vector<Parameter> table = declare();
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
