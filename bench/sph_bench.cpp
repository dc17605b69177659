// Kernels of the SPH step on a periodic box of fluid at the run resolution (h = 1.5 dp):
// neighbour grid build, wall extrapolation-free fluid rates, and a whole step.
#include <benchmark/benchmark.h>

#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"
#include "tests/sph/test_setups.h"

using namespace twinmix;

namespace {

scene::Scene box_scene() {
  return scene::resolve({{"geometry", {{"element", "channel"}}},
                         {"fluid", {{"viscosity_pa_s", 8.9e-4}}},
                         {"resolution", {{"dp_mm", 0.75}}}})
      .scene;
}

sph::Setup box(int n) { return test_setups::periodic_box(n, 0.75e-3, 0.1, 0.025); }

void BM_NeighbourGrid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  sph::Setup s = box(n);
  s.particles.finalise();
  sph::NeighbourGrid grid;
  for (auto _ : state) grid.build(s.particles, s.domain, 3 * 0.75e-3);
  state.SetItemsProcessed(state.iterations() * s.particles.size());
}

void BM_FluidRates(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const scene::Scene sc = box_scene();
  sph::Setup s = box(n);
  s.particles.finalise();
  const sph::Constants k = sph::derive_constants(sc, s);
  sph::NeighbourGrid grid;
  grid.build(s.particles, s.domain, k.kernel.support());
  sph::NeighbourList list;
  list.build(s.particles, grid, true);
  sph::Rates rates;
  const sph::WallKinematics walls;  // at rest
  for (auto _ : state) sph::compute_fluid_rates(s.particles, list, k, walls, rates);
  state.SetItemsProcessed(state.iterations() * s.particles.size());
}

void BM_Step(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  sph::Simulation sim(box_scene(), box(n));
  for (auto _ : state) sim.step(1e9);
  state.SetItemsProcessed(state.iterations() * sim.particles().size());
  state.counters["particles"] = static_cast<double>(sim.particles().size());
}

}  // namespace

void BM_NeighbourList(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  sph::Setup s = box(n);
  s.particles.finalise();
  sph::NeighbourGrid grid;
  grid.build(s.particles, s.domain, 3 * 0.75e-3);
  sph::NeighbourList list;
  for (auto _ : state) list.build(s.particles, grid, true);
  state.SetItemsProcessed(state.iterations() * s.particles.size());
}

BENCHMARK(BM_NeighbourGrid)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_NeighbourList)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FluidRates)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_Step)->Arg(10)->Arg(20)->Arg(40)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_MAIN();
