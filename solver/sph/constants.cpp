#include "solver/sph/constants.h"

#include "solver/sph/viscosity_xi.h"

namespace twinmix::sph {

Constants derive_constants(const scene::Scene& scene, const Setup& setup) {
  constexpr double kMm = 1e-3;
  constexpr double kSoundOverFlowSpeed = 10;  // eq. (5): c^2 = 100 V^2
  const double dp = scene.resolution.dp_mm * kMm;
  const double h = scene.resolution.h_over_dp * dp;
  const double rho0 = scene.fluid.density_kg_m3;
  const double V = scene.fluid.max_speed_m_s > 0 ? scene.fluid.max_speed_m_s : setup.max_speed_m_s;
  const double c = scene.fluid.sound_speed_m_s > 0 ? scene.fluid.sound_speed_m_s
                                                   : kSoundOverFlowSpeed * V;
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
      scene.wall.model == "monaghan" ? WallModel::Monaghan2003 : WallModel::Adami2012,
      scene.physics.density_filter_every_steps,
      scene.wall.push_out,
      CubicSplineKernel(h),
      EquationOfStateCole{rho0, c},
      ViscosityCleary1998{xi, scene.physics.eta2_over_h2 * h * h},
      BoundaryForceMonaghan2003{c, h, dp},
  };
}

}  // namespace twinmix::sph
