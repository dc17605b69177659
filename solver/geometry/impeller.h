// One impeller: the Booy profile swept along its axial layout, turning rigidly about its axis
// (parallel to z) at omega. Lengths in m, angles in rad, times in s.
#pragma once

#include <Eigen/Dense>
#include <limits>

#include "solver/geometry/axial_layout.h"
#include "solver/geometry/booy_profile.h"
#include "solver/sph/rigid_motion.h"

namespace twinmix::geometry {

class Impeller {
 public:
  // phase_offset_rad turns the whole impeller (pi/2 for the second screw).
  Impeller(BooyProfile profile, AxialLayout layout, Vec2 axis_m, double phase_offset_rad,
           double omega_rad_s, double spin_up_s = 0);

  const BooyProfile& profile() const { return profile_; }
  const AxialLayout& layout() const { return layout_; }
  const Vec2& axis() const { return axis_; }
  double phase_offset_rad() const { return phase_offset_rad_; }
  double omega_rad_s() const { return motion_.omega_rad_s; }
  // The rigid motion of its wall particles (about the axis, at omega after the spin-up): the one
  // definition of how far the impeller has turned.
  const sph::RigidMotion& motion() const { return motion_; }
  // The rotation angle at time t.
  double turn_angle_rad(double t_s) const { return motion_.angle_at(t_s); }

  // Angle of the tips of the cross-section at height z and time t.
  double slice_angle_rad(double z_m, double t_s) const;
  // Signed distance within the plane z alone (its magnitude bounds the 3D one from above).
  double slice_signed_distance(const Vec2& p, double z_m, double t_s) const;
  // Exact 3D signed distance, negative inside. It is exact whenever |d| < cap_m; otherwise the
  // value has the right sign and |value| >= cap_m (a cap makes far points cheap).
  double signed_distance(const Eigen::Vector3d& p, double t_s,
                         double cap_m = std::numeric_limits<double>::infinity()) const;

 private:
  BooyProfile profile_;
  AxialLayout layout_;
  Vec2 axis_;
  double phase_offset_rad_;
  sph::RigidMotion motion_;
};

}  // namespace twinmix::geometry
