// The packed start (docs/physics.md, "The packed start"): the fluid particles of the free space
// relaxed against the walls before t = 0, so that every particle's kernel sum
// S_a = sum_b V_b W_ab (fluid and wall particles, a included) is close to 1, instead of the
// lattice's 0.52-0.98 beside oblique walls. A particle moves down the gradient of its kernel
// sum, delta r_a = -zeta h^2 grad S_a (the relaxation SPHinXsys uses to fit particles to complex
// geometry, with a constant background pressure), the walls held fixed; the exact signed
// distance of the geometry is a hard constraint: a particle closer than dp/2 to a wall is put
// back on sd = dp/2 along the distance's gradient, where the free space is wide enough, and no
// particle ever ends inside a solid (sd < 0).
#pragma once

#include <Eigen/Dense>
#include <functional>
#include <vector>

#include "solver/sph/particles.h"
#include "solver/sph/setup.h"

namespace twinmix::geometry {

// The kernel sums of a set of fluid particles.
struct KernelSumSpread {
  double min = 0, p01 = 0, median = 0, p99 = 0, max = 0;
};

struct PackingReport {
  KernelSumSpread before, after;
  int iterations = 0;
  double seconds = 0;            // wall-clock time of the relaxation
  double final_rms_move_dp = 0;  // rms displacement of the last iteration, in dp
  std::size_t inside_solid = 0;  // particles with sd < 0 at the end: 0 by construction
};

// The projection's tolerance on sd = dp/2, in dp.
constexpr double kPackingToleranceDp = 1e-3;

struct PackingOptions {
  int iterations = 200;
  double zeta = 0.2;              // delta r = -zeta h^2 grad S
  double max_move_dp = 0.1;       // cap on one iteration's displacement
};

// Relaxes the fluid particles of `ps` (walls fixed) in `domain`, h the smoothing length, dp the
// spacing, V_fluid / V_wall the particle volumes; sd(p) the geometry's signed distance at t = 0
// (positive in the free space). Moves ps's fluid positions in place.
PackingReport pack_fluid(sph::Particles& ps, const sph::Domain& domain, double h, double dp,
                         double fluid_volume_m3, double wall_volume_m3,
                         const std::function<double(const Eigen::Vector3d&)>& sd,
                         const PackingOptions& options = {});

// The kernel sums of the fluid particles of ps, as pack_fluid measures them.
std::vector<double> kernel_sums(const sph::Particles& ps, const sph::Domain& domain, double h,
                                double fluid_volume_m3, double wall_volume_m3);
KernelSumSpread spread_of(std::vector<double> sums);

}  // namespace twinmix::geometry
