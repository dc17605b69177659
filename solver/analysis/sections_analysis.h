// Flow sections on planes z = const (the paper's Figure 6) at the end of the run: FTLE of the
// last closed window, axial velocity and in-plane velocity on a regular grid of spacing dp,
// written as CSV and drawn as SVG; the peak in-plane speed and mean axial velocity per plane.
#pragma once

#include <vector>

#include "solver/analysis/analysis.h"
#include "solver/analysis/ftle_analysis.h"

namespace twinmix::analysis {

class SectionsAnalysis : public Analysis {
 public:
  // ftle may be null (no FTLE in the sections then).
  SectionsAnalysis(const scene::Scene& scene, const sph::Simulation& sim, const FtleAnalysis* ftle);
  void at_output(const sph::Simulation&) override {}
  void finish(const sph::Simulation& sim, io::RunResult& result,
              const std::string& out_dir) override;
  nlohmann::json state() const override { return nlohmann::json::object(); }  // nothing kept
  void restore(const nlohmann::json&) override {}

 private:
  std::vector<double> z_mm_;
  const FtleAnalysis* ftle_;
};

}  // namespace twinmix::analysis
