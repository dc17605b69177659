// The fill profile along z at every output (Figures 18-19): fluid volume per axial bin over the
// free volume of the bin.
//
// The free cross-section of these extruders is the same at every z and time (each section is
// the one profile turned about the screw axes), so the free volume of a bin is V_free dz / L with
// V_free = (fluid volume at t = 0) / fluid.fill_fraction: exact to the lattice for a full fill;
// for a partial fill it assumes the builder reached the requested fraction (the geometry report
// gives the achieved one).
#pragma once

#include <vector>

#include "solver/analysis/analysis.h"

namespace twinmix::analysis {

class FillProfileAnalysis : public Analysis {
 public:
  FillProfileAnalysis(const scene::Scene& scene, const sph::Simulation& sim);
  void at_output(const sph::Simulation& sim) override;
  void finish(const sph::Simulation& sim, io::RunResult& result,
              const std::string& out_dir) override;
  nlohmann::json state() const override;
  void restore(const nlohmann::json& state) override;

 private:
  int bins_;
  double slab_m_;
  double free_volume_per_bin_m3_;
  std::vector<double> t_s_;
  std::vector<std::vector<double>> fraction_;
};

}  // namespace twinmix::analysis
