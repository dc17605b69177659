// A run's own error indicators: how far the weakly compressible fluid strays from its reference
// density, whether mass and volume are conserved, and whether fluid has got into a solid.
#pragma once

#include <Eigen/Dense>
#include <functional>

#include <array>
#include <cstddef>
#include <memory>

#include "solver/sph/domain.h"
#include "solver/sph/neighbour_grid.h"
#include "solver/sph/particles.h"

namespace twinmix::analysis {

// max over the fluid of |rho / rho0 - 1| (non-finite densities are skipped).
double max_density_deviation(const sph::Particles& ps, double rho0_kg_m3);

// Sum of the fluid masses, kg.
double fluid_mass(const sph::Particles& ps);

// Fluid particles that have got into a solid:
//  inside: behind its nearest wall particle within dp by more than kInsideToleranceDp dp along
//          that particle's normal (the normal points into the fluid), measured from the plane of
//          the shallowest wall layer: (d_w - d_1) - (x_f - x_w) . n_w > kInsideToleranceDp dp,
//          with d_w the wall particle's depth below the surface and d_1 the shallowest depth;
//  escaped: more than dp outside the box of the wall particles along an axis that is not
//           periodic (out of reach of the test above).
// The tolerance clears the corners of the wall: beside the step between two kneading discs the
// nearest wall particle can sit on the next disc with a radial normal, and fluid particles in the
// free space then lie up to 0.13 dp behind its tangent plane (the paper's base case at t = 0,
// checked against the exact distance function of solver/geometry). With multi-layer (Adami) walls
// the shallowest layer is a dummy layer half a spacing behind the surface, so a penetration
// counts from about 0.75 dp deep; with single-layer (Monaghan) walls from 0.25 dp. Referring a
// deeper layer's particle to the shallowest layer's plane keeps a particle that has crossed the
// first layers counted: measured from its own layer it could lie in front of it.
constexpr double kInsideToleranceDp = 0.25;

// The per-particle test behind count_fluid_in_solids, shared with the run's stability check.
class WallPenetration {
 public:
  // With a grid of its own, of radius and cells 2 dp.
  WallPenetration(const sph::Particles& ps, const sph::Domain& domain, double dp_m);
  // Over `grid`: these particles' cells at their current positions, of radius at least dp (the
  // simulation's own, sph::Simulation::grid(): a run's checks build no second grid).
  WallPenetration(const sph::Particles& ps, const sph::NeighbourGrid& grid, double dp_m);

  // How far fluid particle i lies behind the wall surface, m, estimated from its nearest wall
  // particle w within dp: d_w - (x_i - x_w) . n_w (negative in front of the surface); -infinity
  // when no wall particle is within dp.
  double depth_behind_surface_m(std::size_t i) const;
  // The inside test above, from depth_behind_surface_m(i).
  bool inside(double depth_behind_surface_m) const {
    return depth_behind_surface_m - shallowest_layer_m_ > kInsideToleranceDp * dp_m_;
  }
  bool escaped(std::size_t i) const;

 private:
  void find_wall_box();

  const sph::Particles& ps_;
  double dp_m_;
  double shallowest_layer_m_ = 0;
  std::array<double, 3> lo_{}, hi_{};  // box of the wall particles
  // A grid of its own has a radius of 2 dp (cells of its radius, sph::NeighbourGrid), not dp:
  // the test needs the walls within dp, and a grid of cells much smaller than the step's own
  // (2h, 3 dp) over an extruder's box holds millions of cells (at dp / 2, about 9 million at
  // dp 0.75 mm: 100 MB of cell starts, docs/performance.md).
  static constexpr double kOwnGridRadiusDp = 2;
  std::unique_ptr<sph::NeighbourGrid> own_grid_;
  const sph::NeighbourGrid* grid_;
  sph::Domain domain_;
};

struct SolidPenetration {
  std::size_t inside = 0;
  std::size_t escaped = 0;
};

// The exact depth of a point behind the walls at time t (minus the signed distance), where the
// scene's geometry provides one (the extruders; run::run_scene passes ExtruderGeometry's).
using ExactDepth = std::function<double(const Eigen::Vector3d& p, double t_s)>;

// The fluid particles inside a solid by WallPenetration; with exact_depth, each one it flags is
// confirmed by the exact depth at time t (the wall particles' tangent planes put particles in a
// clearance narrower than dp, or beside a flight's tip, a spacing and more behind a surface they
// are in front of: measured on the packed start, docs/physics.md).
SolidPenetration count_fluid_in_solids(const sph::Particles& ps, const sph::Domain& domain,
                                       double dp_m, const ExactDepth& exact_depth = {},
                                       double t_s = 0);
// The same with the test given (WallPenetration over the simulation's grid).
SolidPenetration count_fluid_in_solids(const sph::Particles& ps, const WallPenetration& test,
                                       const ExactDepth& exact_depth, double t_s);

// Fluid particles with a non-finite position, velocity or density.
std::size_t count_non_finite(const sph::Particles& ps);

}  // namespace twinmix::analysis
