#include "solver/geometry/axial_layout.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace twinmix::geometry {
namespace {

constexpr double kMm = 1e-3;
constexpr double kDeg = M_PI / 180;

int handedness_sign(scene::Handedness handedness) {
  return handedness == scene::Handedness::Left ? -1 : 1;
}

}  // namespace

double reduce_half_turn(double angle_rad) {
  double a = std::fmod(angle_rad, M_PI);
  if (a > M_PI / 2) a -= M_PI;
  if (a <= -M_PI / 2) a += M_PI;
  return a;
}

double screw_phase_change_rad(double length_m, double lead_m, int handedness) {
  return -2 * M_PI * handedness * length_m / lead_m;
}

std::vector<SectionSpec> section_specs(const scene::GeometryParams& g) {
  auto screw = [&](double length_mm, double lead_mm, scene::Handedness hand, std::string path) {
    SectionSpec s;
    s.kind = ElementKind::Screw;
    s.length_m = length_mm * kMm;
    s.lead_m = lead_mm * kMm;
    s.handedness = handedness_sign(hand);
    s.path = std::move(path);
    return s;
  };
  auto kneading = [&](double length_mm, double stagger_deg, std::string path) {
    SectionSpec s;
    s.kind = ElementKind::Kneading;
    s.length_m = length_mm * kMm;
    s.stagger_rad = stagger_deg * kDeg;
    s.disc_width_m = g.disc_width_mm * kMm;
    s.path = std::move(path);
    return s;
  };
  if (g.element == scene::Element::Screw) return {screw(g.length_mm, g.lead_mm, g.handedness, "geometry")};
  if (g.element == scene::Element::Kneading) return {kneading(g.length_mm, g.stagger_deg, "geometry")};
  std::vector<SectionSpec> out;
  for (std::size_t i = 0; i < g.sections.size(); ++i) {
    const scene::Section& s = g.sections[i];
    const std::string path = "geometry.sections[" + std::to_string(i) + "]";
    if (s.element == scene::Element::Screw) {
      out.push_back(screw(s.length_mm, s.lead_mm > 0 ? s.lead_mm : g.lead_mm,
                          s.handedness.value_or(g.handedness), path));
    } else {
      out.push_back(
          kneading(s.length_mm, s.stagger_deg != 0 ? s.stagger_deg : g.stagger_deg, path));
    }
  }
  return out;
}

int disc_count(const SectionSpec& section) {
  return std::max(1, static_cast<int>(std::lround(section.length_m / section.disc_width_m)));
}

AxialLayout::AxialLayout(std::vector<SectionSpec> sections) : sections_(std::move(sections)) {
  if (sections_.empty()) throw std::invalid_argument("an impeller needs at least one section");
  const auto is_kneading = [&](std::size_t i) {
    return sections_[i].kind == ElementKind::Kneading;
  };
  double z = 0, phase = 0;
  for (std::size_t i = 0; i < sections_.size(); ++i) {
    const SectionSpec& s = sections_[i];
    const double phase_in = phase;
    const bool after_disc = i > 0 && is_kneading(i - 1);
    if (s.kind == ElementKind::Screw) {
      const double twist = screw_phase_change_rad(1, s.lead_m, s.handedness);
      pieces_.push_back({z, z + s.length_m, phase, twist, static_cast<int>(i)});
      phase += twist * s.length_m;
    } else {
      const int n = disc_count(s);
      const double width = s.length_m / n;
      if (after_disc) phase -= s.stagger_rad;
      for (int k = 0; k < n; ++k) {
        if (k > 0) phase -= s.stagger_rad;
        pieces_.push_back({z + k * width, z + (k + 1) * width, phase, 0, static_cast<int>(i)});
      }
    }
    z += s.length_m;
    section_change_.push_back(phase - phase_in);
  }
  pieces_.back().z1_m = z;  // exact end, whatever the rounding of the disc widths
  length_m_ = z;
  total_change_ = phase;
  // Across the seam a disc following a disc is turned by the first section's stagger.
  if (is_kneading(0) && is_kneading(sections_.size() - 1)) {
    total_change_ -= sections_[0].stagger_rad;
    section_change_[0] -= sections_[0].stagger_rad;
  }
}

double AxialLayout::wrap_z(double z_m) const {
  double w = std::fmod(z_m, length_m_);
  if (w < 0) w += length_m_;
  return w >= length_m_ ? 0 : w;
}

std::size_t AxialLayout::piece_at(double z_m) const {
  const double z = wrap_z(z_m);
  auto it = std::upper_bound(pieces_.begin(), pieces_.end(), z,
                             [](double v, const AxialPiece& p) { return v < p.z0_m; });
  return it == pieces_.begin() ? 0 : static_cast<std::size_t>(it - pieces_.begin() - 1);
}

double AxialLayout::phase(double z_m) const {
  const double z = wrap_z(z_m);
  return pieces_[piece_at(z)].phase(z);
}

double AxialLayout::seam_mismatch_rad() const { return reduce_half_turn(total_change_); }

double AxialLayout::step_before_piece_rad(std::size_t k) const {
  const AxialPiece& prev = pieces_[k == 0 ? pieces_.size() - 1 : k - 1];
  return reduce_half_turn(pieces_[k].phase0_rad - prev.end_phase());
}

}  // namespace twinmix::geometry
