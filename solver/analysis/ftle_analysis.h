// FTLE over back-to-back windows [0, T], [T, 2T], ... of simulated time (eqs. 9-14). A window
// closes at the first output at or after its nominal end; its actual length is used.
#pragma once

#include <vector>

#include "solver/analysis/analysis.h"
#include "solver/analysis/displacement_tracker.h"
#include "solver/analysis/ftle.h"

namespace twinmix::analysis {

class FtleAnalysis : public Analysis {
 public:
  FtleAnalysis(const scene::Scene& scene, const sph::Simulation& sim);
  void at_output(const sph::Simulation& sim) override;
  void finish(const sph::Simulation& sim, io::RunResult& result,
              const std::string& out_dir) override;
  nlohmann::json state() const override;
  void restore(const nlohmann::json& state) override;

  // The field of the last closed window, by identity (empty before the first window closes),
  // and the fluid positions at that window's start, where the forward FTLE field lives.
  bool has_field() const { return !field_.sigma.empty(); }
  const FtleField& field() const { return field_; }
  const std::vector<double>& field_x() const { return field_x_; }
  const std::vector<double>& field_y() const { return field_y_; }
  const std::vector<double>& field_z() const { return field_z_; }
  double field_start_s() const { return field_start_s_; }
  double field_end_s() const { return field_end_s_; }

 private:
  struct Window {
    double start_s, end_s;
    std::size_t fitted;
    double mean, max, mean_eq11, max_eq11;  // 1/s
  };
  void close_window(const sph::Simulation& sim);

  double window_s_;
  double radius_m_;
  DisplacementTracker tracker_;
  double start_s_ = 0, last_s_ = 0;
  FtleField field_;
  std::vector<double> field_x_, field_y_, field_z_;
  double field_start_s_ = 0, field_end_s_ = 0;
  std::vector<Window> windows_;
};

}  // namespace twinmix::analysis
