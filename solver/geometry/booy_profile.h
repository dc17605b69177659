// The self-wiping two-lobed cross-section of Booy (1978), "Geometry of fully wiped twin-screw
// equipment", Polym. Eng. Sci. 18(12): every piece is a circular arc. In the body frame the tips
// point along +-x and the roots along +-y; lengths in m, angles in rad.
#pragma once

#include <string>
#include <vector>

#include "solver/geometry/arc.h"

namespace twinmix::geometry {

class BooyProfile {
 public:
  // Requires (sqrt(2) - 1) R_t < R_s < R_t, the range in which the tip angle is positive
  // (invalid_reason() says why a pair is refused); throws std::invalid_argument otherwise.
  BooyProfile(double tip_radius_m, double root_radius_m);
  static std::string invalid_reason(double tip_radius_m, double root_radius_m);

  double tip_radius_m() const { return tip_radius_m_; }
  double root_radius_m() const { return root_radius_m_; }
  // C0 = R_t + R_s: the centreline distance at which two such profiles wipe with zero clearance.
  double wiping_distance_m() const { return tip_radius_m_ + root_radius_m_; }
  // psi = arccos(C0 / (2 R_t)): the flank half-angle (Booy 1978).
  double flank_half_angle_rad() const;
  // alpha = pi/2 - 2 psi: the angle subtended by each tip arc (and each root arc) at the axis.
  double tip_angle_rad() const;

  // The eight arcs, counter-clockwise from the start of the tip on +x: tip, flank, root, flank,
  // tip, flank, root, flank. Flanks have radius C0 and are centred at distance R_t from the axis.
  const std::vector<Arc>& arcs() const { return arcs_; }
  double area_m2() const;  // by Green's theorem over the arcs
  double perimeter_m() const;

  // Exact signed distance from p (body frame) to the profile: negative inside.
  double signed_distance(const Vec2& p) const;
  bool contains(const Vec2& p) const;

 private:
  double tip_radius_m_;
  double root_radius_m_;
  std::vector<Arc> arcs_;
  // The first quadrant, where signed_distance works: the tip edge P, the root point S, the flank
  // centre Q, and the directions (cos, sin of alpha/2) that bound the tip and root sectors.
  Vec2 tip_edge_, root_point_, flank_centre_;
  double cos_half_alpha_ = 0, sin_half_alpha_ = 0;
};

}  // namespace twinmix::geometry
