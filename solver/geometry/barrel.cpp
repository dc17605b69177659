#include "solver/geometry/barrel.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace twinmix::geometry {

Barrel::Barrel(double bore_radius_m, double centre_distance_m)
    : bore_radius_m_(bore_radius_m), centre_distance_m_(centre_distance_m) {
  if (!(centre_distance_m > 0 && centre_distance_m < 2 * bore_radius_m)) {
    throw std::invalid_argument("the bores must overlap: 0 < C < 2 R_b");
  }
  boundary_ = boundary(0);
}

Vec2 Barrel::bore_centre(int bore) const {
  return {(bore == 0 ? -0.5 : 0.5) * centre_distance_m_, 0};
}

double Barrel::cusp_angle_rad(double offset_m) const {
  return std::acos(centre_distance_m_ / (2 * (bore_radius_m_ + offset_m)));
}

std::vector<Arc> Barrel::boundary(double offset_m) const {
  const double R = bore_radius_m_ + offset_m, theta_c = cusp_angle_rad(offset_m);
  return {{bore_centre(0), R, theta_c, 2 * (M_PI - theta_c)},
          {bore_centre(1), R, theta_c - M_PI, 2 * (M_PI - theta_c)}};
}

double Barrel::area_m2() const {
  return area_below(boundary_, std::numeric_limits<double>::infinity());
}

double Barrel::signed_distance(const Vec2& p) const {
  const double to_left = (p - bore_centre(0)).norm() - bore_radius_m_;
  const double to_right = (p - bore_centre(1)).norm() - bore_radius_m_;
  // Outside both bores the distance to a union of discs is the smaller distance to either; inside,
  // the nearest wall point lies on the arcs that bound the union (or at a cusp).
  if (to_left >= 0 && to_right >= 0) return -std::min(to_left, to_right);
  return distance_to_chain(boundary_, p);
}

}  // namespace twinmix::geometry
