// A fully periodic box of fluid around x = 0 and from z = 30 mm, in a smooth periodic (ABC-like)
// flow, so that both tracked volumes of the paper's section 4 cut it. Shared by the analysis
// tests and bench/analysis_bench.cpp.
#pragma once

#include <cmath>

#include "solver/sph/setup.h"

namespace twinmix::test_lattice {

inline sph::Setup flow_box(int n, double dp_m, double speed_m_s) {
  sph::Setup s;
  const double L = n * dp_m;
  s.domain.lo = {-L / 2, -L / 2, 30e-3};
  s.domain.hi = {L / 2, L / 2, 30e-3 + L};
  s.domain.periodic = {true, true, true};
  const double k = 2 * M_PI / L, rho0 = 1000;
  for (int c = 0; c < n; ++c)
    for (int b = 0; b < n; ++b)
      for (int a = 0; a < n; ++a) {
        const double x = s.domain.lo[0] + (a + 0.5) * dp_m, y = s.domain.lo[1] + (b + 0.5) * dp_m,
                     z = s.domain.lo[2] + (c + 0.5) * dp_m;
        s.particles.add_fluid(x, y, z, rho0 * dp_m * dp_m * dp_m, rho0);
        const std::size_t i = s.particles.size() - 1;
        s.particles.vx[i] = speed_m_s * std::sin(k * z);
        s.particles.vy[i] = speed_m_s * std::sin(k * x);
        s.particles.vz[i] = speed_m_s * std::sin(k * y);
      }
  s.max_speed_m_s = speed_m_s;
  return s;
}

}  // namespace twinmix::test_lattice
