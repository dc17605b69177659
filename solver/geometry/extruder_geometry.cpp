#include "solver/geometry/extruder_geometry.h"

#include <algorithm>

namespace twinmix::geometry {
namespace {

constexpr double kMm = 1e-3;

Barrel make_barrel(const scene::GeometryParams& g) {
  return Barrel(g.barrel_radius_mm * kMm, (g.tip_radius_mm + g.root_radius_mm + g.gap_mm) * kMm);
}

Impeller make_impeller(const scene::Scene& s, const Barrel& barrel, int index) {
  const scene::GeometryParams& g = s.geometry;
  return Impeller(BooyProfile(g.tip_radius_mm * kMm, g.root_radius_mm * kMm),
                  AxialLayout(section_specs(g)), barrel.bore_centre(index),
                  index == 0 ? 0.0 : kSecondImpellerOffset_rad, s.drive.omega_rad_s,
                  s.drive.spin_up_s);
}

}  // namespace

ExtruderGeometry::ExtruderGeometry(const scene::Scene& scene)
    : barrel_(make_barrel(scene.geometry)),
      impellers_{make_impeller(scene, barrel_, 0), make_impeller(scene, barrel_, 1)} {}

double ExtruderGeometry::body_signed_distance(int body, const Eigen::Vector3d& p, double t_s,
                                              double cap_m) const {
  if (body == kBarrelBody) return barrel_.signed_distance(Vec2(p.x(), p.y()));
  return impellers_[body - kLeftImpellerBody].signed_distance(p, t_s, cap_m);
}

double ExtruderGeometry::signed_distance(const Eigen::Vector3d& p, double t_s, double cap_m) const {
  double d = barrel_.signed_distance(Vec2(p.x(), p.y()));
  for (const Impeller& imp : impellers_) {
    // Outside, an impeller matters only nearer than the walls found so far, which caps its
    // search; inside, that cap would leave the depth a bound (Impeller::signed_distance), so it is
    // measured again under the caller's cap.
    double di = imp.signed_distance(p, t_s, std::min(cap_m, std::max(d, 0.0)));
    if (di < 0) di = imp.signed_distance(p, t_s, cap_m);
    d = std::min(d, di);
  }
  return d;
}

double ExtruderGeometry::slice_signed_distance(const Vec2& p, double z_m, double t_s) const {
  double d = barrel_.signed_distance(p);
  for (const Impeller& imp : impellers_) d = std::min(d, imp.slice_signed_distance(p, z_m, t_s));
  return d;
}

}  // namespace twinmix::geometry
