// A circular arc in the plane: every cross-section curve of the extruder (Booy profile, barrel
// bores and their offsets) is a chain of these. Lengths in m, angles in rad.
#pragma once

#include <Eigen/Dense>
#include <vector>

namespace twinmix::geometry {

using Vec2 = Eigen::Vector2d;

struct Arc {
  Vec2 centre = Vec2::Zero();
  double radius = 0;
  double start_rad = 0;  // angle of the first end about the centre
  double sweep_rad = 0;  // signed angular extent; > 0 is counter-clockwise

  Vec2 point(double angle_rad) const;
  Vec2 start() const { return point(start_rad); }
  Vec2 end() const { return point(start_rad + sweep_rad); }
  double length() const;
  // True when the direction of angle_rad about the centre lies within the arc.
  bool covers(double angle_rad) const;
  // Exact Euclidean distance from p to the arc (to its nearer end when p projects outside it).
  double distance(const Vec2& p) const;
  // The integral of x dy along the arc, restricted to the part with y < level_m. By Green's
  // theorem the area of a region bounded by arcs traversed counter-clockwise is the sum of
  // these over its arcs; the chords on y = level that close a clipped region add nothing (dy = 0).
  double x_dy_below(double level_m) const;

  Arc rotated(double angle_rad) const;  // about the origin
  Arc translated(const Vec2& by) const;
};

// Area enclosed by a closed chain of counter-clockwise arcs, restricted to y < level_m
// (level_m = +infinity gives the whole area).
double area_below(const std::vector<Arc>& chain, double level_m);

// Distance from p to the nearest arc of a chain.
double distance_to_chain(const std::vector<Arc>& chain, const Vec2& p);

// Rotates a 2D vector counter-clockwise by angle_rad.
Vec2 rotate(const Vec2& v, double angle_rad);

// Angle reduced into [0, 2 pi).
double wrap_angle(double angle_rad);

}  // namespace twinmix::geometry
