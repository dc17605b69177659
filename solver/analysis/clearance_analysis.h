// Fluid in the clearances of an extruder (docs/analysis.md, "Clearances"): whether the 1.5 mm
// gaps the paper calls an "impenetrable barrier" (its section 7) hold fluid, measured on the
// exact geometry at every output:
// - the tip clearances, the space within c = R_b - R_t of both the barrel and an impeller (the
//   lands of the flights and kneading tips): the fluid volume there over their volume;
// - the intermeshing gap, within g of both impellers: the fluid particles there;
// - the fluid particles that changed bore (left x < 0, right x > 0) since the previous output,
//   by direction, per second of simulated time;
// - the fluid particles that passed over a tip of their bore's impeller since the previous
//   output (their angle about its axis, in the frame of the slice they are in, crossed a tip's
//   line), ahead of the impeller's turn or behind it, per second.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/analysis/analysis.h"
#include "solver/geometry/extruder_geometry.h"

namespace twinmix::analysis {

class ClearanceAnalysis : public Analysis {
 public:
  ClearanceAnalysis(const scene::Scene& scene, const sph::Simulation& sim);
  void at_output(const sph::Simulation& sim) override;
  void finish(const sph::Simulation& sim, io::RunResult& result,
              const std::string& out_dir) override;
  nlohmann::json state() const override;
  void restore(const nlohmann::json& state) override;

  double tip_region_volume_m3() const { return tip_volume_m3_; }

 private:
  // Where a point is: in a tip clearance, in the intermeshing gap, or neither.
  enum class Region : std::uint8_t { None, Tip, Intermesh };
  Region region_of(const Eigen::Vector3d& p, double t_s) const;
  // The angle of p about its bore's impeller axis in the frame of that impeller's slice at z
  // (its tips along 0 and pi), in (-pi, pi].
  double slice_frame_angle(const Eigen::Vector3d& p, int bore, double t_s) const;
  double tip_region_volume(double t_s) const;

  geometry::ExtruderGeometry geometry_;
  double slab_m_;  // |x| below this keeps a particle's previous bore (no flicker at x = 0)
  double tip_volume_m3_;
  std::vector<std::int8_t> bore_;  // by identity: -1 left, +1 right
  std::vector<double> t_s_, tip_fraction_;
  std::vector<std::int64_t> intermesh_particles_;
  std::int64_t to_right_ = 0, to_left_ = 0;
  std::vector<double> tip_angle_;  // by identity: the unwrapped slice-frame angle
  std::int64_t over_tips_ahead_ = 0, over_tips_behind_ = 0;
};

}  // namespace twinmix::analysis
