// The pair terms of the paper's SPH formulation. Each works on one pair (a, b) with
// r_ab = r_a - r_b, v_ab = v_a - v_b and F = W'(r)/r, so that grad_a W_ab = r_ab F; each returns
// the contribution of b to particle a. The neighbour loop that calls them is in fluid_rates.cpp.
#pragma once

#include <Eigen/Dense>

namespace twinmix::sph {

using Vec3 = Eigen::Vector3d;

// Each term is written once, as a function of the pair's scalars over a number type T (double
// here and in the tests, float in the vectorised pair loops of pair_loops.h); the Vec3 forms below
// are the same functions applied to a pair held as vectors.

// Continuity, eq. (3): d rho_a / dt += m_b v_ab . grad_a W_ab = m_b F (v_ab . r_ab)
template <class T>
T continuity_rate(T m_b, T F, T v_dot_r) {
  return m_b * F * v_dot_r;
}

// Pressure gradient, first term of eq. (6): dv_a/dt += -m_b (P_b / rho_b^2 + P_a / rho_a^2) grad_a W_ab,
// as the coefficient of m_b F r_ab. The sum is commutative in a and b, so the pair's two
// contributions are opposite to the bit for equal masses (momentum conserved in float).
template <class T>
T pressure_coefficient(T p_over_rho2_a, T p_over_rho2_b) {
  return -(p_over_rho2_a + p_over_rho2_b);
}

// Viscous term of Cleary (1998), second term of eq. (6):
// dv_a/dt += m_b xi / (rho_a rho_b) 4 mu_a mu_b / (mu_a + mu_b) (v_ab . r_ab) / (r_ab^2 + eta^2) grad_a W_ab.
// With xi = d + 2 its continuum limit is (mu / rho) (lap v + 2 grad div v): the true viscosity
// for incompressible flow (docs/physics.md).
struct ViscosityCleary1998 {
  double xi;
  double eta2_m2;

  // xi 4 mu_a mu_b / (mu_a + mu_b): the pair's constant factor.
  double pair_factor(double mu_a, double mu_b) const {
    return mu_a + mu_b > 0 ? xi * 4 * mu_a * mu_b / (mu_a + mu_b) : 0;
  }
  // The coefficient of m_b F r_ab, from the pair factor and 1 / (rho_a rho_b) (a product taken in
  // either order gives the same bits).
  template <class T>
  static T coefficient(T pair_factor, T inv_rho_ab, T v_dot_r, T r2, T eta2) {
    return pair_factor * inv_rho_ab * v_dot_r / (r2 + eta2);
  }

  Vec3 acceleration(double m_b, double mu_a, double rho_a, double mu_b, double rho_b,
                    const Vec3& v_ab, const Vec3& r_ab, double r2, double F) const {
    return m_b * F * coefficient(pair_factor(mu_a, mu_b), 1 / (rho_a * rho_b), v_ab.dot(r_ab), r2, eta2_m2) * r_ab;
  }
};

inline double continuity(double m_b, const Vec3& v_ab, const Vec3& r_ab, double F) {
  return continuity_rate(m_b, F, v_ab.dot(r_ab));
}

inline Vec3 pressure_acceleration(double m_b, double p_a, double rho_a, double p_b, double rho_b,
                                  const Vec3& r_ab, double F) {
  return m_b * F * pressure_coefficient(p_a / (rho_a * rho_a), p_b / (rho_b * rho_b)) * r_ab;
}

// Normal repulsive boundary force of Monaghan, Kos & Issa (2003), per unit mass of fluid particle a
// from boundary particle k with normal n_k: f = m_k / (m_a + m_k) Gamma(y) chi(x) n_k, where y is
// the distance along n_k and x the tangential distance;
// Gamma(y) = 0.02 c^2 / y {2/3 (q < 2/3); 2q - 3/2 q^2 (q < 1); 1/2 (2 - q)^2 (q < 2)}, q = y/h;
// chi(x) = 1 - x / db for x < db (db the boundary particle spacing).
struct BoundaryForceMonaghan2003 {
  double c_m_s;
  double h_m;
  double spacing_m;

  Vec3 acceleration(double m_a, double m_k, const Vec3& r_ak, const Vec3& n_k) const {
    const double y = r_ak.dot(n_k);
    if (y <= 0) return Vec3::Zero();  // behind the wall: the stability check reports it
    const double x = (r_ak - y * n_k).norm();
    if (x >= spacing_m) return Vec3::Zero();
    const double q = std::max(y, 1e-3 * h_m) / h_m;
    double shape = 0;
    if (q < 2.0 / 3.0) {
      shape = 2.0 / 3.0;
    } else if (q < 1) {
      shape = 2 * q - 1.5 * q * q;
    } else if (q < 2) {
      shape = 0.5 * (2 - q) * (2 - q);
    }
    const double gamma = 0.02 * c_m_s * c_m_s / (q * h_m) * shape;
    const double chi = 1 - x / spacing_m;
    return m_k / (m_a + m_k) * gamma * chi * n_k;
  }
};

}  // namespace twinmix::sph
