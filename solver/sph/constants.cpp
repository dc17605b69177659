#include "solver/sph/constants.h"

#include <algorithm>

#include "solver/sph/viscosity_xi.h"

namespace twinmix::sph {
namespace {
// rho0 f / c^2 along the axes that are not periodic: along a periodic axis no pressure gradient
// can balance a body force (a driven channel), so the fluid at rest has none.
Eigen::Vector3d hydrostatic_density_gradient(double rho0, const Eigen::Vector3d& f, double c,
                                             const Domain& domain) {
  if (f.isZero()) return Eigen::Vector3d::Zero();  // also where no c is set (a bare test setup)
  Eigen::Vector3d g = rho0 * f / (c * c);
  for (int d = 0; d < 3; ++d) {
    if (domain.periodic[d]) g[d] = 0;
  }
  return g;
}
}  // namespace

Constants derive_constants(const scene::Scene& scene, const Setup& setup) {
  constexpr double kMm = 1e-3;
  constexpr double kSoundOverFlowSpeed = 10;  // eq. (5): c^2 = 100 V^2
  const double dp = scene.resolution.dp_mm * kMm;
  const double h = scene.resolution.h_over_dp * dp;
  const double rho0 = scene.fluid.density_kg_m3;
  const double V = scene.fluid.max_speed_m_s > 0 ? scene.fluid.max_speed_m_s : setup.max_speed_m_s;
  const double c = scene.fluid.sound_speed_m_s > 0
                       ? scene.fluid.sound_speed_m_s
                       : std::max(kSoundOverFlowSpeed * V, setup.clearance_sound_speed_m_s);
  const double xi = scene.physics.viscosity_xi > 0
                        ? scene.physics.viscosity_xi
                        : calibrated_viscosity_xi(scene.resolution.h_over_dp, scene.physics.eta2_over_h2);
  return Constants{
      dp,
      h,
      rho0,
      scene.fluid.viscosity_pa_s,
      V,
      c,
      scene.time.cfl,
      scene.time.force_cfl,
      setup.body_force_m_s2,
      hydrostatic_density_gradient(rho0, setup.body_force_m_s2, c, setup.domain),
      scene.wall.model,
      scene.physics.density_filter_every_steps,
      scene.wall.push_out,
      WallBackgroundPressure{scene.wall.background_pressure_over_b * rho0 * c * c / EquationOfStateCole{rho0, c}.gamma,
                             scene.wall.background_pressure_faded},
      DensityDiffusionMolteni2009{scene.physics.density_diffusion_delta},
      CubicSplineKernel(h),
      EquationOfStateCole{rho0, c},
      ViscosityCleary1998{xi, scene.physics.eta2_over_h2 * h * h},
      BoundaryForceMonaghan2003{c, h, dp},
      WallEdgeNormals{},  // found by the Simulation from its walls
  };
}

}  // namespace twinmix::sph
