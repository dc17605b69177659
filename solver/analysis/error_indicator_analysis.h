// The run's own error indicators, gathered at every output (always on; a few passes over the
// fluid per output): RunResult::error_indicators, and their history over the outputs (when and
// where the density strays most, how fast the fastest particle goes and where it is, how many
// particles are inside a solid): RunResult::diagnostics["error_history"].
#pragma once

#include "solver/analysis/analysis.h"

namespace twinmix::analysis {

class ErrorIndicatorAnalysis : public Analysis {
 public:
  explicit ErrorIndicatorAnalysis(const sph::Simulation& sim, ExactDepth exact_depth = {});
  void at_output(const sph::Simulation& sim) override;
  void finish(const sph::Simulation& sim, io::RunResult& result,
              const std::string& out_dir) override;
  nlohmann::json state() const override;
  void restore(const nlohmann::json& state) override;

 private:
  ExactDepth exact_depth_;
  double mass0_kg_, volume0_m3_;
  std::size_t fluid0_;
  double max_density_deviation_ = 0;
  double max_volume_change_ = 0;  // max |V / V0 - 1|
  std::size_t max_inside_ = 0, max_escaped_ = 0;
  std::size_t last_inside_ = 0, last_escaped_ = 0;
  double last_output_s_ = 0;
  double max_speed_m_s_ = 0;  // the fastest fluid particle over the outputs
  // diagnostics["error_history"] as it is built, one entry per output in each column (t, the
  // largest |rho / rho0 - 1| and its particle's position in mm, the fastest speed and its
  // particle's position, the count inside a solid or null where non-finite particles stopped it);
  // checkpointed as it is (its doubles round-trip through the checkpoint's CBOR).
  nlohmann::json history_;
};

}  // namespace twinmix::analysis
