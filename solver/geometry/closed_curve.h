// A closed plane curve as a dense counter-clockwise polyline: the cross-section of one layer of
// wall particles (the profile or barrel surface, or a surface offset into the solid). SI units.
#pragma once

#include <functional>
#include <vector>

#include "solver/geometry/arc.h"

namespace twinmix::geometry {

class ClosedCurve {
 public:
  // Samples a closed chain of arcs with vertices at most max_spacing_m apart; every arc end is a
  // vertex, and at() then gives points on the arcs themselves.
  static ClosedCurve from_arcs(const std::vector<Arc>& chain, double max_spacing_m);
  // The star-shaped curve with radius radius_m[i] at angle 2 pi i / n about the origin.
  static ClosedCurve from_polar(const std::vector<double>& radius_m);

  const std::vector<Vec2>& points() const { return points_; }
  // Arc length from the first vertex to vertex i (i = size gives the whole length).
  const std::vector<double>& arc_length() const { return arc_length_; }
  double length_m() const { return arc_length_.back(); }
  // Arc-length positions of the vertices where the curve turns by more than min_turn_rad (the
  // tip edges of a profile, the cusps of the barrel).
  std::vector<double> sharp_corners(double min_turn_rad) const;
  // Point and unit tangent at arc length s (taken modulo the length): on the arcs for a curve made
  // from arcs, else on the polyline.
  void at(double s_m, Vec2& point, Vec2& tangent) const;

 private:
  void finish();
  std::vector<Vec2> points_;
  std::vector<double> arc_length_;
  std::vector<Arc> arcs_;            // from_arcs: the exact pieces
  std::vector<double> arc_start_s_;  // arc length at the start of each arc, on the polyline
};

// The curve where a body-frame signed distance (negative inside a star-shaped solid about the
// origin) equals -depth_m, found by bisection along `rays` rays from the origin up to r_max_m.
// With half_turn_symmetric, rays over half a turn are computed and turned by pi for the rest.
ClosedCurve inner_level_curve(const std::function<double(const Vec2&)>& signed_distance,
                              double depth_m, double r_max_m, int rays, bool half_turn_symmetric);

}  // namespace twinmix::geometry
