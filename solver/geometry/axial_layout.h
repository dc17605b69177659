// How the cross-section turns along z. An impeller is a chain of pieces over the periodic length,
// each either a helical sweep of the profile (a screw section) or a prism (one kneading disc).
//
// Conventions (docs/geometry.md): the phase is the angle of impeller 1's tips at t = 0; a
// right-handed element conveys toward +z when the impellers turn counter-clockwise about +z
// (omega > 0), which makes its phase fall along z: d(phase)/dz = -2 pi / lead for a right-handed
// screw, and disc k + 1 is turned by -beta from disc k (beta > 0 is a right-handed stagger).
// Joins are continuous, except that a disc following a disc is turned by one stagger.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "solver/scene/scene.h"

namespace twinmix::geometry {

enum class ElementKind { Screw, Kneading };

// The paper gives its lengths to 0.01 mm (66.67 mm for 200/3 mm): a screw section rounded so
// turns by up to 0.036 deg too much or too little. A step in phase below 0.1 deg moves the tips by
// R_t x 0.1 deg = 0.04 mm, a twentieth of the paper's dp: such a seam counts as none (periodic),
// and such a step between pieces as a continuous join.
constexpr double kPhaseStepTolerance_rad = 0.1 * M_PI / 180;

// One section with every default taken from the scene, SI units.
struct SectionSpec {
  ElementKind kind = ElementKind::Screw;
  double length_m = 0;
  double lead_m = 0;        // screw: axial advance of one full 360 deg turn
  int handedness = 1;       // screw: +1 right-handed, -1 left-handed
  double stagger_rad = 0;   // kneading: beta, signed; > 0 right-handed
  double disc_width_m = 0;  // kneading: nominal width d; the discs fill the section exactly
  std::string path;         // JSON path of the section: "geometry" or "geometry.sections[i]"
};

struct AxialPiece {
  double z0_m = 0, z1_m = 0;
  double phase0_rad = 0;   // phase of the cross-section at z0
  double twist_rad_m = 0;  // d(phase)/dz: 0 for a disc
  int section = 0;

  double phase(double z_m) const { return phase0_rad + twist_rad_m * (z_m - z0_m); }
  double end_phase() const { return phase(z1_m); }
};

// The sections a scene describes: one for a screw or kneading element, the list for combined.
std::vector<SectionSpec> section_specs(const scene::GeometryParams& geometry);

// Number of discs of a kneading section: its length over the disc width, rounded.
int disc_count(const SectionSpec& section);

// Signed twist of a screw of this lead and handedness over a length: -2 pi h L / lead.
double screw_phase_change_rad(double length_m, double lead_m, int handedness);

class AxialLayout {
 public:
  explicit AxialLayout(std::vector<SectionSpec> sections);

  double length_m() const { return length_m_; }
  const std::vector<SectionSpec>& sections() const { return sections_; }
  const std::vector<AxialPiece>& pieces() const { return pieces_; }
  double wrap_z(double z_m) const;
  std::size_t piece_at(double z_m) const;  // z wrapped into [0, L)
  double phase(double z_m) const;

  // The phase change of each section, its entry step included (what the section contributes to
  // the total twist).
  const std::vector<double>& section_phase_change_rad() const { return section_change_; }
  // Phase the pattern would continue with at z = L (after the seam's own stagger step when a disc
  // follows a disc across it): the total phase change over one period.
  double total_phase_change_rad() const { return total_change_; }
  // The step in phase across the seam z = L -> 0, reduced modulo pi (the profile's symmetry)
  // into (-pi/2, pi/2]: zero for a periodic impeller.
  double seam_mismatch_rad() const;
  // The geometric step in phase from the end of piece k - 1 to the start of piece k (cyclically:
  // piece 0 follows the last across the seam), reduced modulo pi; non-zero between staggered
  // discs and at a seam that does not match.
  double step_before_piece_rad(std::size_t k) const;

 private:
  std::vector<SectionSpec> sections_;
  std::vector<AxialPiece> pieces_;
  std::vector<double> section_change_;
  double length_m_ = 0;
  double total_change_ = 0;
};

// Angle reduced modulo pi into (-pi/2, pi/2].
double reduce_half_turn(double angle_rad);

}  // namespace twinmix::geometry
