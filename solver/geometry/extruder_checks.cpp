// check_extruder: consistency of the radii, whole discs, the neighbour grid, and periodicity.
#include <cmath>
#include <iomanip>
#include <sstream>

#include "solver/geometry/axial_layout.h"
#include "solver/geometry/booy_profile.h"
#include "solver/geometry/extruder.h"
#include "solver/geometry/wall_layers.h"

namespace twinmix::geometry {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180;
// A kneading section must hold a whole number of discs to within 1 % of a disc (the paper's
// 137.53 mm block is 11.0024 discs of 12.5 mm); the discs are then stretched to fill it.
constexpr double kWholeDiscTolerance = 0.01;
// The neighbour grid needs three cells of 2h along the periodic axis.
constexpr int kNeighbourCellsAlongZ = 3;
constexpr int kMaxDiscsSearched = 1000;

std::string mm(double metres) {
  std::ostringstream s;
  s << std::setprecision(6) << metres / kMm;
  return s.str() + " mm";
}

std::string deg(double radians) {
  std::ostringstream s;
  s << std::setprecision(6) << std::round(radians / kDeg * 1000) / 1000;
  return s.str() + " deg";
}

bool periodic(double phase_change_rad) {
  return std::abs(reduce_half_turn(phase_change_rad)) <= kPhaseStepTolerance_rad;
}

std::string both(double below_m, double above_m, const std::string& joint = " and ") {
  if (below_m <= 0) return mm(above_m);
  return mm(below_m) + joint + mm(above_m);
}

std::string nearest_lengths(double below_m, double above_m) {
  return below_m > 0 ? "the nearest periodic lengths are " + both(below_m, above_m)
                     : "the nearest periodic length is " + mm(above_m);
}

std::string section_name(const SectionSpec& s) {
  return s.kind == ElementKind::Screw ? "screw" : "kneading";
}

void check_radii(const scene::GeometryParams& g, std::vector<scene::Error>& errors) {
  const double Rt = g.tip_radius_mm * kMm, Rs = g.root_radius_mm * kMm,
               Rb = g.barrel_radius_mm * kMm;
  const std::string profile = BooyProfile::invalid_reason(Rt, Rs);
  if (!profile.empty()) errors.push_back({"geometry.root_radius_mm", profile});
  if (!(Rb > Rt)) {
    errors.push_back(
        {"geometry.barrel_radius_mm", "must exceed the tip radius R_t = " + mm(Rt) +
                                          ": the tips pass the barrel at the clearance R_b - R_t"});
  }
  const double C = Rt + Rs + g.gap_mm * kMm;
  if (!(C < 2 * Rb)) {
    errors.push_back({"geometry.gap_mm", "the centreline distance C = R_t + R_s + g = " + mm(C) +
                                             " must be below 2 R_b = " + mm(2 * Rb) +
                                             ", or the two bores do not meet"});
  }
}

void check_whole_discs(const std::vector<SectionSpec>& sections,
                       std::vector<scene::Error>& errors) {
  for (const SectionSpec& s : sections) {
    if (s.kind != ElementKind::Kneading) continue;
    const double discs = s.length_m / s.disc_width_m;
    const double whole = std::max(1.0, std::round(discs));
    if (std::abs(discs - whole) <= kWholeDiscTolerance) continue;
    std::ostringstream n;
    n << std::setprecision(4) << discs;
    const std::string path = s.path == "geometry" ? "geometry.length_mm" : s.path + ".length_mm";
    errors.push_back({path, mm(s.length_m) + " is not a whole number of " + mm(s.disc_width_m) +
                                " discs (" + n.str() + "); use " +
                                both(std::floor(discs) * s.disc_width_m,
                                     std::ceil(discs) * s.disc_width_m, " or ")});
  }
}

// Screw element: the twist 360 L / lead deg is a multiple of 180 for multiples of half the lead.
scene::Error screw_seam(const SectionSpec& s, double change_rad) {
  const double unit = s.lead_m / 2;
  const double L = s.length_m;
  return {"geometry.length_mm",
          "a screw of lead " + mm(s.lead_m) + " turns by " + deg(std::abs(change_rad)) + " over " +
              mm(L) +
              ", not a multiple of 180 deg, so the impeller does not repeat across the "
              "periodic boundary; " +
              nearest_lengths(std::floor(L / unit) * unit, std::ceil(L / unit) * unit) +
              " (multiples of half the lead); or set geometry.accept_seam"};
}

// Kneading element: n discs staggered by beta are periodic when n beta is a multiple of 180 deg.
scene::Error kneading_seam(const SectionSpec& s, double change_rad) {
  const int n = disc_count(s);
  int period = 0;
  for (int k = 1; k <= kMaxDiscsSearched && period == 0; ++k) {
    if (periodic(k * s.stagger_rad)) period = k;
  }
  std::string nearest =
      "no number of discs up to " + std::to_string(kMaxDiscsSearched) + " makes it periodic";
  if (period > 0) {
    const double unit = period * (s.length_m / n);
    const int below = (n / period) * period, above = (n / period + 1) * period;
    nearest = nearest_lengths(below * s.length_m / n, above * s.length_m / n) + " (multiples of " +
              std::to_string(period) + " discs, " + mm(unit) + ")";
  }
  std::ostringstream beta;
  beta << std::setprecision(6) << s.stagger_rad / kDeg;
  return {"geometry.stagger_deg", beta.str() + " deg makes the kneading block non-periodic over " +
                                      mm(s.length_m) + " (" + std::to_string(n) + " discs of " +
                                      mm(s.length_m / n) + " turn by " + deg(std::abs(change_rad)) +
                                      " in all, not a multiple of 180 deg); " + nearest +
                                      "; or set geometry.accept_seam"};
}

// Combined impeller: names the lengths of its last screw section that would close the twist.
scene::Error combined_seam(const AxialLayout& layout) {
  const auto& sections = layout.sections();
  std::string parts;
  for (std::size_t i = 0; i < sections.size(); ++i) {
    parts += (i ? ", " : "") + section_name(sections[i]) + " " +
             deg(-layout.section_phase_change_rad()[i]);
  }
  std::string nearest;
  for (std::size_t j = sections.size(); j-- > 0;) {
    const SectionSpec& s = sections[j];
    if (s.kind != ElementKind::Screw) continue;
    // Changing this section's length by dl changes the phase by -h 2 pi dl / lead.
    const double rate = screw_phase_change_rad(1, s.lead_m, s.handedness);
    const double excess = std::fmod(layout.total_phase_change_rad(), M_PI);
    double below = 0, above = 0;
    for (int k = -2; k <= 2; ++k) {
      const double length = s.length_m + (k * M_PI - excess) / rate;
      if (length <= 0) continue;
      if (length < s.length_m && length > below) below = length;
      if (length > s.length_m && (above == 0 || length < above)) above = length;
    }
    const double others = layout.length_m() - s.length_m;
    nearest = "; the nearest periodic lengths of " + s.path + " are " + both(below, above) +
              " (a total of " + both(below > 0 ? below + others : 0, above + others) + ")";
    break;
  }
  return {"geometry.sections",
          "the sections turn by " + deg(std::abs(layout.total_phase_change_rad())) + " in all (" +
              parts +
              "; right-handed positive), not a multiple of 180 deg, so the impeller does "
              "not repeat across the periodic boundary" +
              nearest + "; or set geometry.accept_seam"};
}

}  // namespace

std::vector<scene::Error> check_extruder(const scene::Scene& scene) {
  std::vector<scene::Error> errors;
  const scene::GeometryParams& g = scene.geometry;
  if (!scene::is_extruder(g.element)) {
    return {{"geometry.element", "\"" + scene::word(g.element) + "\" is not an extruder element"}};
  }
  if (g.element == scene::Element::Combined && g.sections.empty()) {
    return {{"geometry.sections", "a combined impeller needs at least one section"}};
  }
  check_radii(g, errors);
  const std::vector<SectionSpec> sections = section_specs(g);
  check_whole_discs(sections, errors);
  if (!errors.empty()) return errors;

  const AxialLayout layout(sections);
  const double dp = scene.resolution.dp_mm * kMm;
  const double support = 2 * scene.resolution.h_over_dp * dp;
  if (layout.length_m() < kNeighbourCellsAlongZ * support) {
    errors.push_back({g.element == scene::Element::Combined ? "geometry.sections" : "geometry.length_mm",
                      "the periodic length " + mm(layout.length_m()) + " must hold " +
                          std::to_string(kNeighbourCellsAlongZ) + " neighbour cells of 2h = " +
                          mm(support) + " (at least " + mm(kNeighbourCellsAlongZ * support) + ")"});
  }
  const double deepest = deepest_wall_layer_m(scene);
  if (deepest >= g.root_radius_mm * kMm) {
    errors.push_back({"wall.layers", "the dummy layers reach " + mm(deepest) +
                                         " into the impellers, beyond the root radius " +
                                         mm(g.root_radius_mm * kMm) + "; use fewer or a finer dp"});
  }
  if (scene.fluid.fill_fraction >= 1 && scene.drive.omega_rad_s == 0 &&
      scene.fluid.max_speed_m_s == 0 && scene.fluid.sound_speed_m_s == 0) {
    errors.push_back({"drive.omega_rad_s",
                      "0 leaves a full extruder without a characteristic "
                      "speed (V = omega R_t, c = 10 V); set "
                      "fluid.max_speed_m_s or fluid.sound_speed_m_s"});
  }
  if (g.accept_seam || periodic(layout.total_phase_change_rad())) return errors;
  if (g.element == scene::Element::Screw) {
    errors.push_back(screw_seam(sections[0], layout.total_phase_change_rad()));
  } else if (g.element == scene::Element::Kneading) {
    errors.push_back(kneading_seam(sections[0], layout.total_phase_change_rad()));
  } else {
    errors.push_back(combined_seam(layout));
  }
  return errors;
}

}  // namespace twinmix::geometry
