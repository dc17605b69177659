// geometry_report: the figures of `twinmix geometry --json`.
#include <cmath>

#include "solver/geometry/extruder.h"
#include "solver/geometry/extruder_particles.h"
#include "solver/geometry/fill_level.h"
#include "solver/geometry/measurements.h"
#include "solver/geometry/point_hash.h"
#include "solver/geometry/wall_spacing.h"
#include "solver/sph/constants.h"

namespace twinmix::geometry {
namespace {

using nlohmann::json;
constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180;
// Angles over a revolution at which the clearances are measured: every degree.
constexpr int kAnglesPerTurn = 360;

double tidy(double v) { return v + 0.0; }  // -0 reads as 0

json sections_json(const AxialLayout& layout) {
  json out = json::array();
  double z = 0;
  for (std::size_t i = 0; i < layout.sections().size(); ++i) {
    const SectionSpec& s = layout.sections()[i];
    json j = {{"element", s.kind == ElementKind::Screw ? scene::Element::Screw : scene::Element::Kneading},
              {"z0_mm", z / kMm},
              {"z1_mm", (z + s.length_m) / kMm},
              {"twist_deg", -layout.section_phase_change_rad()[i] / kDeg}};
    if (s.kind == ElementKind::Screw) {
      j["lead_mm"] = s.lead_m / kMm;
      j["handedness"] = s.handedness > 0 ? scene::Handedness::Right : scene::Handedness::Left;
    } else {
      j["discs"] = disc_count(s);
      j["disc_width_mm"] = s.length_m / disc_count(s) / kMm;
      j["stagger_deg"] = s.stagger_rad / kDeg;
    }
    out.push_back(j);
    z += s.length_m;
  }
  return out;
}

}  // namespace

json geometry_report(const scene::Scene& scene) {
  return geometry_report(scene, build_extruder_particles(scene));
}

json geometry_report(const scene::Scene& scene, const ExtruderParticles& ep) {
  const ExtruderGeometry g(scene);
  const BooyProfile& profile = g.profile();
  const double dp = scene.resolution.dp_mm * kMm;
  const RangeOverTurn gap = impeller_gap_over_turn(g, kAnglesPerTurn);
  const RangeOverTurn clearance = barrel_clearance_over_turn(g, kAnglesPerTurn);
  const double free_area = g.barrel().area_m2() - 2 * profile.area_m2();
  const sph::Particles& ps = ep.setup.particles;
  std::vector<std::size_t> by_body(kBodyCount, 0);
  for (std::size_t w = 0; w < ps.n_wall(); ++w) ++by_body[ps.body[w]];
  const WallSpacing spacing = wall_spacing(ep, dp);
  const sph::Constants constants = sph::derive_constants(scene, ep.setup);
  const bool partial = scene.fluid.fill_fraction < 1;
  // The start's kernel sums, over the particles farther than 2h below a free surface.
  const double h = scene.resolution.h_over_dp * dp;
  const std::vector<double> all_sums = kernel_sums(ps, ep.setup.domain, h, dp * dp * ep.dz_m, dp * dp * dp);
  std::vector<double> sums;
  for (std::size_t a = 0; a < ps.n_fluid; ++a) {
    if (!partial || ps.y[a] < ep.fill_level_m - 2 * h) sums.push_back(all_sums[a]);
  }
  const auto spread_json = [](const KernelSumSpread& s) {
    return json{{"min", s.min}, {"p01", s.p01}, {"median", s.median}, {"p99", s.p99}, {"max", s.max}};
  };
  json packing = nullptr;
  if (ep.packing) {
    packing = {{"iterations", ep.packing->iterations},
               {"seconds", ep.packing->seconds},
               {"final_rms_move_dp", ep.packing->final_rms_move_dp},
               {"inside_solid", ep.packing->inside_solid},
               {"kernel_sum_before", spread_json(ep.packing->before)},
               {"kernel_sum_after", spread_json(ep.packing->after)}};
  } else if (ep.packing_from_cache) {
    packing = {{"from_cache", true}};
  }
  return {
      {"element", scene.geometry.element},
      {"tip_radius_mm", profile.tip_radius_m() / kMm},
      {"root_radius_mm", profile.root_radius_m() / kMm},
      {"barrel_radius_mm", g.barrel().bore_radius_m() / kMm},
      {"tip_angle_deg", profile.tip_angle_rad() / kDeg},
      {"flank_half_angle_deg", profile.flank_half_angle_rad() / kDeg},
      {"wiping_distance_C0_mm", profile.wiping_distance_m() / kMm},
      {"centre_distance_C_mm", g.centre_distance_m() / kMm},
      {"gap_g_mm", g.gap_m() / kMm},
      {"gap_min_over_turn_mm", gap.min_m / kMm},
      {"gap_max_over_turn_mm", gap.max_m / kMm},
      {"tip_barrel_clearance_mm", clearance.min_m / kMm},
      {"profile_area_mm2", profile.area_m2() / (kMm * kMm)},
      {"profile_perimeter_mm", profile.perimeter_m() / kMm},
      {"barrel_area_mm2", g.barrel().area_m2() / (kMm * kMm)},
      {"free_area_mm2", free_area / (kMm * kMm)},
      {"free_volume_mm3", free_volume_m3(g) / (kMm * kMm * kMm)},
      {"periodic_length_mm", g.length_m() / kMm},
      {"twist_deg", -g.layout().total_phase_change_rad() / kDeg},
      {"seam_deg", tidy(g.layout().seam_mismatch_rad() / kDeg)},
      {"sections", sections_json(g.layout())},
      {"dp_mm", scene.resolution.dp_mm},
      {"wall_model", scene.wall.model},
      {"wall_layers", ep.wall_layer_depth_m.size()},
      {"fluid_particles", ps.n_fluid},
      {"wall_particles", ps.n_wall()},
      {"wall_particles_by_body",
       {{"barrel", by_body[kBarrelBody]},
        {"left_impeller", by_body[kLeftImpellerBody]},
        {"right_impeller", by_body[kRightImpellerBody]}}},
      {"lattice_sites_free_space", ep.full_lattice_count},
      // The particles' cells (dp^2 dz each) cover this much of the free volume: the lattice
      // keeps dp/2 from the walls, so about dp/2 along the walls is left to the initial
      // over-density; the packed start fills the whole free space.
      {"lattice_volume_fraction", ep.full_lattice_count * dp * dp * ep.dz_m / free_volume_m3(g)},
      {"packed_start", scene.resolution.packed_start},
      {"packing", packing},
      {"kernel_sum_at_start", spread_json(spread_of(sums))},
      {"fill_fraction_requested", scene.fluid.fill_fraction},
      {"fill_fraction_achieved", ep.fill_fraction_achieved},
      {"fill_level_mm", partial ? json(ep.fill_level_m / kMm) : json(nullptr)},
      {"wall_spacing_min_mm", spacing.min_m / kMm},
      {"wall_spacing_mean_mm", spacing.mean_m / kMm},
      {"wall_spacing_min_dp", spacing.min_m / dp},
      {"wall_spacing_mean_dp", spacing.mean_m / dp},
      {"omega_rad_s", g.omega_rad_s()},
      {"max_speed_m_s", constants.max_speed_m_s},
      {"sound_speed_m_s", constants.c_m_s},
      {"gravity_m_s2", tidy(-ep.setup.body_force_m_s2.y())},
      {"warnings", ep.setup.warnings},
  };
}

}  // namespace twinmix::geometry
