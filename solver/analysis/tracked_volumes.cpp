#include "solver/analysis/tracked_volumes.h"

#include "solver/analysis/fluid_set.h"

namespace twinmix::analysis {

TrackedVolumes mark_tracked_volumes(const sph::Particles& ps) {
  const std::vector<std::uint32_t> slot = fluid_slots(ps);
  TrackedVolumes v;
  v.one.assign(ps.n_fluid, 0);
  v.two.assign(ps.n_fluid, 0);
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    v.one[slot[i]] = ps.x[i] < kVolumeOneXMaxM;
    v.two[slot[i]] = ps.z[i] >= kVolumeTwoZMinM && ps.z[i] < kVolumeTwoZMaxM;
  }
  return v;
}

}  // namespace twinmix::analysis
