// <M>(t) of the paper's Volume One (cross-channel) and Volume Two (axial mixing), section 4.
#pragma once

#include <vector>

#include "solver/analysis/analysis.h"
#include "solver/analysis/tracked_volumes.h"

namespace twinmix::analysis {

class MixingAnalysis : public Analysis {
 public:
  MixingAnalysis(const scene::Scene& scene, const sph::Simulation& sim);
  void at_output(const sph::Simulation& sim) override;
  void finish(const sph::Simulation& sim, io::RunResult& result,
              const std::string& out_dir) override;
  nlohmann::json state() const override;
  void restore(const nlohmann::json& state) override;

  // Local M at the last output, by identity; NaN for particles outside the volume.
  const std::vector<double>& local_one() const { return local_one_; }
  const std::vector<double>& local_two() const { return local_two_; }

 private:
  double length_m_;
  TrackedVolumes volumes_;
  std::vector<double> t_s_, mean_one_, mean_two_;
  std::vector<double> local_one_, local_two_;
};

}  // namespace twinmix::analysis
