#include "solver/geometry/impeller.h"

#include <algorithm>
#include <cmath>

#include "solver/geometry/sweep_distance.h"

namespace twinmix::geometry {

Impeller::Impeller(BooyProfile profile, AxialLayout layout, Vec2 axis_m, double phase_offset_rad,
                   double omega_rad_s, double spin_up_s)
    : profile_(std::move(profile)),
      layout_(std::move(layout)),
      axis_(std::move(axis_m)),
      phase_offset_rad_(phase_offset_rad) {
  motion_.axis_point = Eigen::Vector3d(axis_.x(), axis_.y(), 0);
  motion_.axis = Eigen::Vector3d::UnitZ();
  motion_.omega_rad_s = omega_rad_s;
  motion_.spin_up_s = spin_up_s;
}

double Impeller::slice_angle_rad(double z_m, double t_s) const {
  return layout_.phase(z_m) + phase_offset_rad_ + turn_angle_rad(t_s);
}

double Impeller::slice_signed_distance(const Vec2& p, double z_m, double t_s) const {
  return profile_.signed_distance(rotate(p - axis_, -slice_angle_rad(z_m, t_s)));
}

double Impeller::signed_distance(const Eigen::Vector3d& p, double t_s, double cap_m) const {
  const Vec2 q = Vec2(p.x(), p.y()) - axis_;
  const double r = q.norm();
  // Every slice contains the root disc and lies within the tip circle.
  if (r - profile_.tip_radius_m() >= cap_m) return r - profile_.tip_radius_m();
  if (profile_.root_radius_m() - r >= cap_m) return r - profile_.root_radius_m();
  const double z = layout_.wrap_z(p.z());
  const double d0 = profile_.signed_distance(rotate(q, -slice_angle_rad(z, t_s)));
  if (d0 == 0) return 0;
  const bool outside = d0 > 0;
  double best = std::abs(d0);
  const double window = std::min(best, cap_m);
  const double L = layout_.length_m();
  const double turn = phase_offset_rad_ + turn_angle_rad(t_s);
  const auto first_image = static_cast<long>(std::floor((z - window) / L));
  const auto last_image = static_cast<long>(std::floor((z + window) / L));
  for (long image = first_image; image <= last_image; ++image) {
    const double shift = image * L;
    for (const AxialPiece& piece : layout_.pieces()) {
      const double a = std::max(z - window, piece.z0_m + shift);
      const double b = std::min(z + window, piece.z1_m + shift);
      if (!(b > a)) continue;
      const SweepSegment segment{a, b, piece.phase(a - shift) + turn, piece.twist_rad_m};
      best = sweep_segment_distance(profile_, q, z, segment, outside, best);
    }
  }
  return outside ? best : -best;
}

}  // namespace twinmix::geometry
