// The run's inside test (analysis::WallPenetration) over the simulation's own grid, as the
// stability check and the error indicators use it, against the same test over a grid of its own:
// the same depth behind the walls for every fluid particle of the paper's kneading block after a
// few steps, with some particles put beside and inside its walls.
#include "solver/analysis/error_indicators.h"

#include <gtest/gtest.h>

#include <cmath>

#include "solver/geometry/extruder.h"
#include "solver/sph/simulation.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

TEST(WallPenetration, TheSimulationsGridGivesTheDepthsOfAGridOfItsOwn) {
  const scene::Scene sc = testing::on_lattice({{"geometry", {{"element", "kneading"}}},
                                               {"resolution", {{"dp_mm", 3.0}}},
                                               {"fluid", {{"fill_fraction", 1.0}}}});
  sph::Simulation sim(sc, build_extruder(sc));
  for (int k = 0; k < 30; ++k) sim.step(1.0);  // off the lattice: no two walls at one distance
  const double dp = sim.constants().dp_m;
  // The lattice keeps dp / 2 off the walls, so few fluid particles have a wall particle within
  // dp: put 50 of them 0.1 dp in front of wall particles of every layer, some deep inside a
  // solid, and restore (which rebuilds the grid at the new positions).
  sph::Particles state = sim.particles();
  const std::size_t n_wall = state.n_wall(), n_fluid = state.n_fluid;
  for (std::size_t m = 0; m < 50; ++m) {
    const std::size_t i = m * (n_fluid / 50), w = n_fluid + m * (n_wall / 50), v = w - n_fluid;
    state.x[i] = state.x[w] + 0.1 * dp * state.nx[v];
    state.y[i] = state.y[w] + 0.1 * dp * state.ny[v];
    state.z[i] = state.z[w] + 0.1 * dp * state.nz[v];
  }
  sim.restore(state, sim.time(), sim.steps(), sim.last_dt());
  const sph::Particles& ps = sim.particles();
  const analysis::WallPenetration own(ps, sim.domain(), dp), shared(ps, sim.grid(), dp);
  std::size_t near_walls = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double d = own.depth_behind_surface_m(i);
    ASSERT_EQ(d, shared.depth_behind_surface_m(i)) << "fluid particle " << i;
    near_walls += std::isfinite(d);
    EXPECT_EQ(own.escaped(i), shared.escaped(i));
  }
  EXPECT_GE(near_walls, 50u);
  const std::size_t inside = analysis::count_fluid_in_solids(ps, sim.domain(), dp).inside;
  EXPECT_GT(inside, 10u);  // the ones put beside a deeper layer
  EXPECT_EQ(inside, analysis::count_fluid_in_solids(ps, shared, {}, 0).inside);
}

}  // namespace
}  // namespace twinmix::geometry
