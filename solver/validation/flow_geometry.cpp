#include "solver/validation/flow_geometry.h"

#include <cmath>
#include <stdexcept>

#include "solver/validation/analytic.h"

namespace twinmix::validation {
namespace {

constexpr double kMm = 1e-3;

int wall_layers(const scene::Scene& scene) {
  if (scene.wall.model == scene::WallModel::Monaghan2003) return 1;
  if (scene.wall.layers > 0) return scene.wall.layers;
  return static_cast<int>(std::ceil(2 * scene.resolution.h_over_dp - 1e-9));
}

int count_along(double length_m, double dp_m) {
  return std::max(1, static_cast<int>(std::lround(length_m / dp_m)));
}

}  // namespace

double periodic_length_m(const scene::Scene& scene) {
  const double dp = scene.resolution.dp_mm * kMm;
  if (scene.geometry.periodic_length_mm > 0) return scene.geometry.periodic_length_mm * kMm;
  const double three_cells = 3 * 2 * scene.resolution.h_over_dp * dp;
  return (std::floor(three_cells / dp) + 1) * dp;
}

sph::Setup build_channel(const scene::Scene& scene) {
  const double dp = scene.resolution.dp_mm * kMm;
  const double H = scene.geometry.channel_height_mm * kMm;
  const double L = periodic_length_m(scene);
  const int nx = count_along(L, dp), ny = count_along(H, dp);
  const double dx = L / nx, dy = H / ny;
  const double rho0 = scene.fluid.density_kg_m3;
  const double m = rho0 * dx * dy * dx;
  const bool single_layer = scene.wall.model == scene::WallModel::Monaghan2003;

  sph::Setup s;
  s.domain.lo = {0, 0, 0};
  s.domain.hi = {L, H, L};
  s.domain.periodic = {true, false, true};
  for (int k = 0; k < nx; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) s.particles.add_fluid((i + 0.5) * dx, (j + 0.5) * dy, (k + 0.5) * dx, m, rho0);
  const int layers = wall_layers(scene);
  for (int wall = 0; wall < 2; ++wall) {
    const double normal_y = wall == 0 ? 1 : -1;
    for (int l = 0; l < layers; ++l) {
      const double offset = single_layer ? 0 : (l + 0.5) * dy;
      const double y = wall == 0 ? -offset : H + offset;
      for (int k = 0; k < nx; ++k)
        for (int i = 0; i < nx; ++i)
          s.particles.add_wall((i + 0.5) * dx, y, (k + 0.5) * dx, 0, normal_y, 0, m, rho0, wall, offset);
    }
  }
  s.bodies.resize(2);
  s.bodies[1].velocity_m_s = Eigen::Vector3d(scene.drive.wall_speed_m_s, 0, 0);
  s.body_force_m_s2 = Eigen::Vector3d(scene.drive.body_force_m_s2, 0, 0);
  s.max_speed_m_s = channel_flow_speed_m_s(scene);
  return s;
}

double channel_flow_speed_m_s(const scene::Scene& scene) {
  const double H = scene.geometry.channel_height_mm * kMm;
  const double nu = scene.fluid.viscosity_pa_s / scene.fluid.density_kg_m3;
  const double u_poiseuille = nu > 0 ? std::abs(scene.drive.body_force_m_s2) * H * H / (8 * nu) : 0;
  return std::abs(scene.drive.wall_speed_m_s) + u_poiseuille;
}

double annulus_flow_speed_m_s(const scene::Scene& scene) {
  const double R1 = scene.geometry.inner_radius_mm * kMm, R2 = scene.geometry.outer_radius_mm * kMm;
  const double F = scene.drive.body_force_m_s2;
  const double nu = scene.fluid.viscosity_pa_s / scene.fluid.density_kg_m3;
  double u_axial = 0;
  for (int k = 0; k <= 100 && nu > 0; ++k) {
    u_axial = std::max(u_axial, std::abs(annular_poiseuille_u_z(R1 + (R2 - R1) * k / 100, R1, R2, F, nu)));
  }
  return std::hypot(std::abs(scene.drive.omega_rad_s) * R1, u_axial);
}

sph::Setup build_annulus(const scene::Scene& scene) {
  const double dp = scene.resolution.dp_mm * kMm;
  const double R1 = scene.geometry.inner_radius_mm * kMm, R2 = scene.geometry.outer_radius_mm * kMm;
  const double L = periodic_length_m(scene);
  const int nz = count_along(L, dp), nr = count_along(R2 - R1, dp);
  const double dz = L / nz, dr = (R2 - R1) / nr;
  const double rho0 = scene.fluid.density_kg_m3;
  const bool single_layer = scene.wall.model == scene::WallModel::Monaghan2003;

  sph::Setup s;
  s.domain.lo = {0, 0, 0};
  s.domain.hi = {0, 0, L};
  s.domain.periodic = {false, false, true};
  // One ring of particles at radius r; odd rings are turned by half a spacing.
  auto ring = [&](double r, int index, bool fluid, double normal_sign, int body, double depth) {
    const int n_theta = std::max(3, static_cast<int>(std::lround(2 * M_PI * r / dp)));
    const double m = rho0 * (2 * M_PI * r / n_theta) * dr * dz;
    for (int k = 0; k < nz; ++k) {
      for (int j = 0; j < n_theta; ++j) {
        const double theta = 2 * M_PI * (j + 0.5 * (index % 2)) / n_theta;
        const double c = std::cos(theta), sn = std::sin(theta), z = (k + 0.5) * dz;
        if (fluid) {
          s.particles.add_fluid(r * c, r * sn, z, m, rho0);
        } else {
          s.particles.add_wall(r * c, r * sn, z, normal_sign * c, normal_sign * sn, 0, m, rho0, body, depth);
        }
      }
    }
  };
  for (int k = 0; k < nr; ++k) ring(R1 + (k + 0.5) * dr, k, true, 0, 0, 0);
  const int layers = wall_layers(scene);
  for (int l = 0; l < layers; ++l) {
    const double offset = single_layer ? 0 : (l + 0.5) * dr;
    if (R1 - offset <= 0.25 * dp) throw std::invalid_argument("geometry.inner_radius_mm: too small for the wall layers");
    ring(R1 - offset, l + 1, false, 1, 0, offset);
    ring(R2 + offset, l + 1, false, -1, 1, offset);
  }
  s.bodies.resize(2);
  s.bodies[0].omega_rad_s = scene.drive.omega_rad_s;
  s.bodies[0].spin_up_s = scene.drive.spin_up_s;
  s.body_force_m_s2 = Eigen::Vector3d(0, 0, scene.drive.body_force_m_s2);
  s.max_speed_m_s = annulus_flow_speed_m_s(scene);
  return s;
}

}  // namespace twinmix::validation
