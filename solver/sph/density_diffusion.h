// Density diffusion, a term of the continuity equation (3) that is not in the paper
// (docs/physics.md, "Density diffusion"): the delta-SPH term of Molteni & Colagrossi (2009),
// with the dynamic density of Fourtakas et al. (2019) so that a fluid at rest under gravity is left
// as it is. With r_ab = r_a - r_b, grad_a W_ab = r_ab F and V_b = m_b / rho_b, eq. (D1):
//   d rho_a / dt += 2 delta h c sum_b V_b (rho_ab - rho^H_ab) F_ab,
//   rho_ab = rho_a - rho_b,   rho^H_ab = (rho0 f . r_ab / c^2) (s_a + s_b) / 2,
// Brookshaw's Laplacian of the density less its hydrostatic part, times the diffusivity delta h c
// (f the body force). s = (rho / rho0)^(2 - gamma) is the Cole equation's own hydrostatic
// gradient at the particle's density, d rho = rho0 f . dr / c^2 (rho / rho0)^(2 - gamma), so that
// the state at rest is left alone beside the Adami dummies, whose density comes through the full
// equation: linearised (s = 1), a pool 0.3 % compressed at its bottom sees 1.8 % of its
// hydrostatic difference as diffusible there. Antisymmetric in a and b, it moves no mass between
// particles' volumes (sum_a V_a D_a = 0) and no particle.
#pragma once

namespace twinmix::sph {

struct DensityDiffusionMolteni2009 {
  double delta = 0;  // 0 = off

  bool on() const { return delta > 0; }
  // 2 delta h c: the factor of the pair sum.
  double pair_factor(double h_m, double c_m_s) const { return 2 * delta * h_m * c_m_s; }

  // eq. (D1), one pair: the contribution of b to d rho_a / dt, from the pair factor, V_b, rho_ab,
  // rho^H_ab (Constants::hydrostatic_density_gradient . r_ab) and F.
  template <class T>
  static T rate(T pair_factor, T V_b, T rho_ab, T rho_h_ab, T F) {
    return pair_factor * V_b * (rho_ab - rho_h_ab) * F;
  }
};

}  // namespace twinmix::sph
