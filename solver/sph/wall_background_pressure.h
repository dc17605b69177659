// The wall background pressure, a term of the Adami walls' pressure pairs that is not in the paper
// (docs/physics.md, "The wall background pressure"). Adami, Hu & Adams (2012) write their equation
// of state with a background pressure chi, p = p0 ((rho / rho0)^gamma - 1) + chi, so that the
// pressure stays positive and the pair force of eq. (6) repels. Added to the whole fluid a constant
// chi cancels wherever a particle's support is full (fluid and dummies together), so it holds no
// fluid off a wall; and near a wall it distorts (0.3 and 1 times B: the density beyond 10 % within
// 50 steps, docs/reliability.md). Here chi is added in the fluid-wall pairs alone, eq. (W1):
//   dv_a/dt += -m_w chi (1 / rho_a^2 + 1 / rho_w^2) grad_a W_aw,
// a repulsion of the wall that does not depend on the fluid's pressure, so that fluid in tension
// (p < 0, where the Adami pair force vanishes or attracts) is still held off the solid.
#pragma once

namespace twinmix::sph {

struct WallBackgroundPressure {
  double chi_pa = 0;  // 0 = off
  bool faded = false;  // eq. (W2): chi per fluid particle times fade(its depth behind the walls)

  bool on() const { return chi_pa > 0; }
  // The default fraction of B = rho0 c^2 / gamma: the tension of the fluid at the paper's 1 %
  // under-density, -B (0.99^gamma - 1) = 0.068 B for gamma = 7.
  static constexpr double kDefaultOverB = 0.0679;

  // eq. (W1), one pair: the term added to the pressure coefficient -(P_a / rho_a^2 + P_w / rho_w^2)
  // of eq. (6), from chi and 1 / rho of the two particles.
  template <class T>
  static T coefficient(T chi, T inv_rho_a, T inv_rho_w) {
    return -chi * (inv_rho_a * inv_rho_a + inv_rho_w * inv_rho_w);
  }

  // eq. (W2), not in the paper: the share of chi that fluid particle a feels, from its depth d
  // behind the nearest wall surface (sph/wall_depth.h): clamp(1 + 2 d / dp, 0, 1), none at the
  // start lattice's distance dp/2 in front of the surface and beyond, all of it on the surface
  // and behind, so that fluid at rest beside a wall is not compressed by the term.
  static double fade(double depth_m, double dp_m) {
    const double share = 1 + 2 * depth_m / dp_m;
    return share < 0 ? 0 : (share > 1 ? 1 : share);
  }
};

}  // namespace twinmix::sph
