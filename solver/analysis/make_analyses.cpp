#include <memory>

#include "solver/analysis/analysis.h"
#include "solver/analysis/clearance_analysis.h"
#include "solver/analysis/error_indicator_analysis.h"
#include "solver/analysis/fill_profile_analysis.h"
#include "solver/analysis/ftle_analysis.h"
#include "solver/analysis/mixing_analysis.h"
#include "solver/analysis/sections_analysis.h"
#include "solver/analysis/snapshot_analysis.h"

namespace twinmix::analysis {
std::vector<std::unique_ptr<Analysis>> make_analyses(const scene::Scene& scene,
                                                     const sph::Simulation& sim,
                                                     const std::string& out_dir,
                                                     const ExactDepth& exact_depth) {
  const nlohmann::json& a = scene.analysis;
  std::vector<std::unique_ptr<Analysis>> list;
  list.push_back(std::make_unique<ErrorIndicatorAnalysis>(sim, exact_depth));

  MixingAnalysis* mixing = nullptr;
  if (scene::is_extruder(scene.geometry.element) && a.value("mixing", true)) {
    auto m = std::make_unique<MixingAnalysis>(scene, sim);
    mixing = m.get();
    list.push_back(std::move(m));
  }
  if (scene::is_extruder(scene.geometry.element) && a.value("clearances", true)) {
    list.push_back(std::make_unique<ClearanceAnalysis>(scene, sim));
  }
  FtleAnalysis* ftle = nullptr;
  if (a.value("ftle_window_s", 0.0) > 0) {
    auto f = std::make_unique<FtleAnalysis>(scene, sim);
    ftle = f.get();
    list.push_back(std::move(f));
  }
  if (a.value("fill_profile_bins", 0) > 0) {
    list.push_back(std::make_unique<FillProfileAnalysis>(scene, sim));
  }
  if (!a.value("sections_z_mm", std::vector<double>{}).empty()) {
    list.push_back(std::make_unique<SectionsAnalysis>(scene, sim, ftle));
  }
  // Last, so that a snapshot sees this output's mixing and FTLE.
  if (!a.value("snapshot_times_s", std::vector<double>{}).empty()) {
    list.push_back(std::make_unique<SnapshotAnalysis>(scene, sim, out_dir, mixing, ftle));
  }
  return list;
}

}  // namespace twinmix::analysis
