// The whole extruder as exact geometry at any time: the barrel (body 0, at rest) and the two
// impellers (bodies 1 and 2, at x = -C/2 and x = +C/2), the second being the first turned by
// 90 deg, both turning counter-clockwise about +z at omega for omega > 0. SI units.
#pragma once

#include <Eigen/Dense>
#include <limits>

#include "solver/geometry/barrel.h"
#include "solver/geometry/impeller.h"
#include "solver/scene/scene.h"

namespace twinmix::geometry {

constexpr int kBarrelBody = 0;
constexpr int kLeftImpellerBody = 1;
constexpr int kRightImpellerBody = 2;
constexpr int kBodyCount = 3;

// The second impeller is the first turned by a quarter turn, so that the two wipe each other.
constexpr double kSecondImpellerOffset_rad = M_PI / 2;

class ExtruderGeometry {
 public:
  // From a scene whose geometry passed check_extruder (a seam, if accepted, is kept as it is).
  // Throws std::invalid_argument for radii no extruder can have.
  explicit ExtruderGeometry(const scene::Scene& scene);

  const Barrel& barrel() const { return barrel_; }
  const BooyProfile& profile() const { return impellers_[0].profile(); }
  const AxialLayout& layout() const { return impellers_[0].layout(); }
  // impeller(0) is body 1 (left), impeller(1) is body 2 (right).
  const Impeller& impeller(int index) const { return impellers_[index]; }
  double length_m() const { return layout().length_m(); }
  double centre_distance_m() const { return barrel_.centre_distance_m(); }
  double gap_m() const { return centre_distance_m() - profile().wiping_distance_m(); }
  double tip_clearance_m() const { return barrel_.bore_radius_m() - profile().tip_radius_m(); }
  double omega_rad_s() const { return impellers_[0].omega_rad_s(); }

  // Exact signed distance from p to the wall of one body at time t, positive on the fluid side;
  // exact below cap_m, as Impeller::signed_distance.
  double body_signed_distance(int body, const Eigen::Vector3d& p, double t_s,
                              double cap_m = std::numeric_limits<double>::infinity()) const;
  // The nearest wall of any body: positive in the free space, negative inside a solid; exact
  // below cap_m.
  double signed_distance(const Eigen::Vector3d& p, double t_s,
                         double cap_m = std::numeric_limits<double>::infinity()) const;
  // The same in the plane z alone, as used for cross-sections.
  double slice_signed_distance(const Vec2& p, double z_m, double t_s) const;

 private:
  Barrel barrel_;
  Impeller impellers_[2];
};

}  // namespace twinmix::geometry
