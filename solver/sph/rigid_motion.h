// Prescribed rigid motion of a wall body: rotation at omega about an axis through a point,
// plus a constant translation. Positions are computed from the rest position at each time, so
// walls never drift however long the run.
#pragma once

#include <Eigen/Dense>

namespace twinmix::sph {

struct RigidMotion {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       // unit vector
  double omega_rad_s = 0;
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // translation

  Eigen::Matrix3d rotation(double t) const {
    return Eigen::AngleAxisd(omega_rad_s * t, axis).toRotationMatrix();
  }
  Eigen::Vector3d position(const Eigen::Vector3d& rest, double t) const {
    return axis_point + rotation(t) * (rest - axis_point) + velocity_m_s * t;
  }
  // v = omega x r + U
  Eigen::Vector3d velocity(const Eigen::Vector3d& at, double t) const {
    return omega_rad_s * axis.cross(at - axis_point - velocity_m_s * t) + velocity_m_s;
  }
  // a = omega x (omega x r)
  Eigen::Vector3d acceleration(const Eigen::Vector3d& at, double t) const {
    const Eigen::Vector3d w = omega_rad_s * axis;
    return w.cross(w.cross(at - axis_point - velocity_m_s * t));
  }
};

}  // namespace twinmix::sph
