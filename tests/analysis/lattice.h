// Hand-built fluid lattices for the analysis tests.
#pragma once

#include <array>
#include <cstdint>
#include <random>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::test_lattice {

struct Lattice {
  sph::Particles particles;
  sph::Domain domain;
};

// n^3 fluid particles at ((i + 1/2) dp, ...) in the box [0, n dp)^3, periodic along the chosen
// axes, each displaced by up to `jitter` dp (fixed seed; raw mt19937 output, portable).
inline Lattice cube(int n, double dp, std::array<bool, 3> periodic, double jitter = 0,
                    unsigned seed = 11) {
  Lattice l;
  l.domain.lo = {0, 0, 0};
  l.domain.hi = {n * dp, n * dp, n * dp};
  l.domain.periodic = periodic;
  std::mt19937 rng(seed);
  auto offset = [&] { return jitter * (2.0 * rng() / double(std::mt19937::max()) - 1); };
  const double rho0 = 1000, m = rho0 * dp * dp * dp;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const double x = (i + 0.5 + offset()) * dp, y = (j + 0.5 + offset()) * dp,
                     z = (k + 0.5 + offset()) * dp;
        l.particles.add_fluid(x, y, z, m, rho0);
      }
  l.particles.finalise();
  return l;
}

// Bernoulli(p) from raw mt19937 output.
inline bool coin(std::mt19937& rng, double p) { return rng() < p * double(std::mt19937::max()); }

}  // namespace twinmix::test_lattice
