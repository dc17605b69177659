// Prescribed rigid motion of a wall body: rotation about an axis through a point, plus a constant
// translation. The rotation speed rises smoothly from rest to omega over spin_up_s (a half-cosine
// ramp; docs/physics.md), so that the weakly compressible fluid is not hit by an impulsive start.
// Positions are computed from the rest position at each time, so walls never drift.
#pragma once

#include <Eigen/Dense>
#include <cmath>

namespace twinmix::sph {

struct RigidMotion {
  Eigen::Vector3d axis_point = Eigen::Vector3d::Zero();  // m
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();       // unit vector
  double omega_rad_s = 0;                                 // after the spin-up
  double spin_up_s = 0;                                   // 0: omega from t = 0
  Eigen::Vector3d velocity_m_s = Eigen::Vector3d::Zero();  // translation

  // omega(t) = omega (1 - cos(pi t / T)) / 2 for t < T
  double omega_at(double t) const {
    if (t >= spin_up_s) return omega_rad_s;
    return omega_rad_s * 0.5 * (1 - std::cos(M_PI * t / spin_up_s));
  }
  double angular_acceleration_at(double t) const {
    if (t >= spin_up_s) return 0;
    return omega_rad_s * 0.5 * M_PI / spin_up_s * std::sin(M_PI * t / spin_up_s);
  }
  // theta(t) = integral of omega: omega (t/2 - T/(2 pi) sin(pi t/T)) during the spin-up.
  double angle_at(double t) const {
    const double T = spin_up_s;
    if (t >= T) return omega_rad_s * (t - 0.5 * T);
    return omega_rad_s * (0.5 * t - T / (2 * M_PI) * std::sin(M_PI * t / T));
  }

  Eigen::Matrix3d rotation(double t) const {
    return Eigen::AngleAxisd(angle_at(t), axis).toRotationMatrix();
  }
  Eigen::Vector3d position(const Eigen::Vector3d& rest, double t) const {
    return axis_point + rotation(t) * (rest - axis_point) + velocity_m_s * t;
  }
  // The motion's state at one time, computed once per step for all of a body's particles (the
  // spin-up's sine and cosine are not evaluated per particle).
  struct State {
    double t_s;
    Eigen::Matrix3d rotation;
    double omega_rad_s, alpha_rad_s2;
  };
  State state(double t) const { return {t, rotation(t), omega_at(t), angular_acceleration_at(t)}; }

  // v = omega(t) x r + U
  Eigen::Vector3d velocity(const Eigen::Vector3d& at, const State& s) const {
    return s.omega_rad_s * axis.cross(at - axis_point - velocity_m_s * s.t_s) + velocity_m_s;
  }
  // a = alpha(t) x r + omega(t) x (omega(t) x r)
  Eigen::Vector3d acceleration(const Eigen::Vector3d& at, const State& s) const {
    const Eigen::Vector3d r = at - axis_point - velocity_m_s * s.t_s;
    const Eigen::Vector3d w = s.omega_rad_s * axis;
    return s.alpha_rad_s2 * axis.cross(r) + w.cross(w.cross(r));
  }
};

}  // namespace twinmix::sph
