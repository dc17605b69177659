// HDF5 snapshots at the times of analysis.snapshot_times_s, indexed by one XDMF file: each is
// written at the first output at or after its requested time (outputs fall every
// time.output_every_s). Fields beyond the core ones: colour flags of the two tracked volumes,
// local M where the mixing measure runs, FTLE of the last closed window where computed.
#pragma once

#include <memory>
#include <vector>

#include "solver/analysis/analysis.h"
#include "solver/analysis/ftle_analysis.h"
#include "solver/analysis/mixing_analysis.h"
#include "solver/analysis/tracked_volumes.h"
#include "solver/io/snapshot.h"

namespace twinmix::analysis {

class SnapshotAnalysis : public Analysis {
 public:
  // out_dir empty: snapshots are kept in memory and written by finish() into its out_dir.
  // mixing and ftle may be null.
  SnapshotAnalysis(const scene::Scene& scene, const sph::Simulation& sim, std::string out_dir,
                   const MixingAnalysis* mixing, const FtleAnalysis* ftle);
  void at_output(const sph::Simulation& sim) override;
  void finish(const sph::Simulation& sim, io::RunResult& result,
              const std::string& out_dir) override;
  nlohmann::json state() const override;
  void restore(const nlohmann::json& state) override;

  static constexpr const char* kDirectory = "snapshots";
  static constexpr const char* kSeries = "particles";

 private:
  struct Pending {
    double t_s;
    sph::Particles particles;
    std::vector<io::Field> fields;
  };
  std::vector<io::Field> extra_fields(const sph::Particles& ps) const;
  void write(double t_s, const sph::Particles& ps, const std::vector<io::Field>& fields,
             const std::string& out_dir);

  std::vector<double> times_s_;  // requested, ascending
  std::size_t next_ = 0;
  double tolerance_s_;
  std::string out_dir_;
  const MixingAnalysis* mixing_;
  const FtleAnalysis* ftle_;
  TrackedVolumes volumes_;
  std::unique_ptr<io::SnapshotSeries> series_;
  std::vector<Pending> pending_;
  nlohmann::json written_ = nlohmann::json::array();
};

}  // namespace twinmix::analysis
