// Small hand-built particle setups shared by the SPH tests.
#pragma once

#include <random>

#include "solver/scene/scene.h"
#include "solver/sph/setup.h"

namespace twinmix::test_setups {

// A fully periodic box of n^3 fluid particles on a lattice of spacing dp, each displaced by up to
// `jitter` dp and given a random velocity of up to `speed` m/s (fixed seed).
inline sph::Setup periodic_box(int n, double dp, double jitter, double speed, unsigned seed = 7) {
  sph::Setup s;
  const double L = n * dp, rho0 = 1000;
  s.domain.lo = {0, 0, 0};
  s.domain.hi = {L, L, L};
  s.domain.periodic = {true, true, true};
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5 + jitter * u(rng)) * dp, y = (j + 0.5 + jitter * u(rng)) * dp,
                     z = (k + 0.5 + jitter * u(rng)) * dp;
        s.particles.add_fluid(x, y, z, rho0 * dp * dp * dp, rho0 * (1 + 0.002 * u(rng)));
        const std::size_t a = s.particles.size() - 1;
        s.particles.vx[a] = speed * u(rng), s.particles.vy[a] = speed * u(rng);
        s.particles.vz[a] = speed * u(rng);
      }
  s.max_speed_m_s = speed;
  return s;
}

// A slab of n x layers x n fluid particles of density rho on a lattice of spacing dp, each
// displaced by up to 0.2 dp (fixed seed), periodic in x and z, with a free surface on both sides
// in y; with `wall_layers`, dummy wall particles of density rho_wall below it (y < 0, normal +y).
inline sph::Setup slab(int n, int layers, double dp, double rho, int wall_layers, double rho_wall) {
  sph::Setup s;
  const double L = n * dp, m = 1000 * dp * dp * dp;
  s.domain.lo = {0, -10 * dp, 0};
  s.domain.hi = {L, (layers + 10) * dp, L};
  s.domain.periodic = {true, false, true};
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.2, 0.2);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < layers; ++j)
      for (int i = 0; i < n; ++i)
        s.particles.add_fluid((i + 0.5 + u(rng)) * dp, (j + 0.5 + u(rng)) * dp,
                              (k + 0.5 + u(rng)) * dp, m, rho);
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < wall_layers; ++j)
      for (int i = 0; i < n; ++i)
        s.particles.add_wall((i + 0.5) * dp, -(j + 0.5) * dp, (k + 0.5) * dp, 0, 1, 0, m,
                             rho_wall, 0, (j + 0.5) * dp);
  s.particles.finalise();
  return s;
}

}  // namespace twinmix::test_setups
