// Cost of each analysis against the SPH step it accompanies, on a periodic box of fluid at the
// paper's resolution (dp = 0.75 mm, h = 1.5 dp): 64k particles and about 300k (the paper's
// combined extruder holds ~300k fluid particles). docs/analysis.md turns these into overheads.
#include <benchmark/benchmark.h>

#include <filesystem>
#include <map>
#include <memory>

#include "solver/analysis/error_indicator_analysis.h"
#include "solver/analysis/fill_profile_analysis.h"
#include "solver/analysis/ftle.h"
#include "solver/analysis/mixing_analysis.h"
#include "solver/analysis/sections_analysis.h"
#include "solver/analysis/snapshot_analysis.h"
#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"
#include "solver/validation/flow_geometry.h"
#include "tests/analysis/flow_box.h"

using namespace twinmix;

namespace {

constexpr double kDp = 0.75e-3;
constexpr double kSpeed = 0.025;  // omega R_t of the paper's base case

scene::Scene bench_scene() {
  return scene::resolve({{"geometry", {{"element", "kneading"}}},
                         {"fluid", {{"viscosity_pa_s", 8.9e-4}}},
                         {"resolution", {{"dp_mm", 0.75}}},
                         {"analysis",
                          {{"ftle_window_s", 1.0},
                           {"sections_z_mm", {36.0}},
                           {"fill_profile_bins", 20},
                           {"snapshot_times_s", {0.0}}}}})
      .scene;
}

// One simulation per size, built once and shared by the analysis benchmarks (they only read it).
const sph::Simulation& shared_sim(int n) {
  static std::map<int, std::unique_ptr<sph::Simulation>> cache;
  auto& slot = cache[n];
  if (!slot)
    slot = std::make_unique<sph::Simulation>(bench_scene(), test_lattice::flow_box(n, kDp, kSpeed));
  return *slot;
}

std::string scratch_dir() {
  const std::string dir =
      (std::filesystem::temp_directory_path() / "twinmix_analysis_bench").string();
  std::filesystem::create_directories(dir);
  return dir;
}

void count(benchmark::State& state, const sph::Simulation& sim) {
  state.SetItemsProcessed(state.iterations() * sim.particles().n_fluid);
  state.counters["fluid"] = static_cast<double>(sim.particles().n_fluid);
}

// The reference: one SPH time step.
void BM_AnalysisReferenceStep(benchmark::State& state) {
  sph::Simulation sim(bench_scene(), test_lattice::flow_box(int(state.range(0)), kDp, kSpeed));
  for (auto _ : state) sim.step(1e9);
  count(state, sim);
}

// <M> of both volumes at one output (fluid copy, grid of radius L = 2h, two gathers).
void BM_MixingOutput(benchmark::State& state) {
  const sph::Simulation& sim = shared_sim(int(state.range(0)));
  analysis::MixingAnalysis mixing(bench_scene(), sim);
  for (auto _ : state) mixing.at_output(sim);
  count(state, sim);
}

// Closing one FTLE window: the grid on the start positions and a fit per particle.
void BM_FtleWindow(benchmark::State& state) {
  const sph::Simulation& sim = shared_sim(int(state.range(0)));
  const sph::Particles& ps = sim.particles();
  const std::size_t n = ps.n_fluid;
  sph::Particles start;
  start.x.assign(ps.x.begin(), ps.x.begin() + n), start.y.assign(ps.y.begin(), ps.y.begin() + n);
  start.z.assign(ps.z.begin(), ps.z.begin() + n);
  std::vector<double> d(n, 0.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        analysis::ftle_field(start, sim.domain(), d, d, d, 1.0, sim.constants().kernel.support()));
  }
  count(state, sim);
}

// The displacement tracker of the FTLE at one output.
void BM_FtleTrackerOutput(benchmark::State& state) {
  const sph::Simulation& sim = shared_sim(int(state.range(0)));
  analysis::DisplacementTracker tracker;
  tracker.reset(sim.particles());
  for (auto _ : state) tracker.advance(sim.particles(), sim.domain(), 0.5);
  count(state, sim);
}

void BM_FillProfileOutput(benchmark::State& state) {
  const sph::Simulation& sim = shared_sim(int(state.range(0)));
  analysis::FillProfileAnalysis fill(bench_scene(), sim);
  for (auto _ : state) fill.at_output(sim);
  count(state, sim);
}

// On a channel of about the same fluid count with walls (y = 0 and y = H, Adami layers), so
// that the test for fluid inside a solid has walls to test against.
void BM_ErrorIndicatorsOutput(benchmark::State& state) {
  const int n = int(state.range(0));
  const scene::Scene sc = scene::resolve({{"geometry",
                                           {{"element", "channel"},
                                            {"channel_height_mm", n * kDp * 1e3},
                                            {"periodic_length_mm", n * kDp * 1e3}}},
                                          {"fluid", {{"viscosity_pa_s", 8.9e-4}}},
                                          {"drive", {{"wall_speed_m_s", kSpeed}}},
                                          {"resolution", {{"dp_mm", 0.75}}}})
                              .scene;
  sph::Simulation sim(sc, validation::build_channel(sc));
  analysis::ErrorIndicatorAnalysis errors(sim);
  for (auto _ : state) errors.at_output(sim);
  count(state, sim);
  state.counters["wall"] = static_cast<double>(sim.particles().n_wall());
}

// One flow section at the end of a run, with its CSV and SVG files (no FTLE).
void BM_SectionFinish(benchmark::State& state) {
  const sph::Simulation& sim = shared_sim(int(state.range(0)));
  analysis::SectionsAnalysis sections(bench_scene(), sim, nullptr);
  const std::string dir = scratch_dir();
  for (auto _ : state) {
    io::RunResult result;
    sections.finish(sim, result, dir);
  }
  count(state, sim);
}

// One HDF5 snapshot with its extra fields and the XDMF index.
void BM_SnapshotWrite(benchmark::State& state) {
  const sph::Simulation& sim = shared_sim(int(state.range(0)));
  const std::string dir = scratch_dir();
  for (auto _ : state) {
    analysis::SnapshotAnalysis snapshot(bench_scene(), sim, dir, nullptr, nullptr);
    snapshot.at_output(sim);
  }
  count(state, sim);
}

}  // namespace

// 40^3 = 64,000 and 67^3 = 300,763 fluid particles.
BENCHMARK(BM_AnalysisReferenceStep)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_MixingOutput)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FtleWindow)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FtleTrackerOutput)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_FillProfileOutput)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_ErrorIndicatorsOutput)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SectionFinish)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_SnapshotWrite)->Arg(40)->Arg(67)->Unit(benchmark::kMillisecond)->UseRealTime();
