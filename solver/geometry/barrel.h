// The barrel: two cylindrical bores of radius R_b about the screw axes at x = -C/2 and x = +C/2
// (y = 0), merged into a figure-8; the plane x = 0 is midway. Lengths in m.
#pragma once

#include <vector>

#include "solver/geometry/arc.h"

namespace twinmix::geometry {

class Barrel {
 public:
  // Requires 0 < C < 2 R_b (the bores overlap); throws std::invalid_argument otherwise.
  Barrel(double bore_radius_m, double centre_distance_m);

  double bore_radius_m() const { return bore_radius_m_; }
  double centre_distance_m() const { return centre_distance_m_; }
  // Axis of bore 0 (left, x = -C/2) or 1 (right, x = +C/2).
  Vec2 bore_centre(int bore) const;

  // The angle, at the left bore's centre and from +x, of the cusps where the bores (grown by
  // offset_m) meet: theta_c = arccos(C / (2 (R_b + offset))).
  double cusp_angle_rad(double offset_m = 0) const;
  // The boundary of the two bores grown by offset_m (into the barrel wall), counter-clockwise:
  // the left bore's arc from the upper cusp round to the lower one, then the right bore's arc.
  std::vector<Arc> boundary(double offset_m = 0) const;
  double area_m2() const;

  // Exact signed distance to the bore surface: positive inside the bores (the fluid side),
  // negative in the barrel wall.
  double signed_distance(const Vec2& p) const;

 private:
  double bore_radius_m_;
  double centre_distance_m_;
  std::vector<Arc> boundary_;
};

}  // namespace twinmix::geometry
