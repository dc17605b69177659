// Unwrapped displacement of every fluid particle since a reference time, from its positions
// wrapped into the periodic box at successive outputs. Between two outputs the periodic image is
// the one nearest the displacement predicted by the mean of the two velocities times the elapsed
// time, so a particle may cross the box any number of times between outputs provided that the
// prediction errs by less than half a periodic length.
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/particles.h"

namespace twinmix::analysis {

class DisplacementTracker {
 public:
  // Starts from the current state: displacement zero, reference positions = current positions.
  void reset(const sph::Particles& ps);
  // Adds the displacement since the last call; elapsed_s is the simulated time since then.
  void advance(const sph::Particles& ps, const sph::Domain& domain, double elapsed_s);
  // Exact state, for checkpoints.
  nlohmann::json state() const;
  void restore(const nlohmann::json& state);

  // By identity (slot = id): reference positions (wrapped) and unwrapped displacements, m.
  const std::vector<double>& start_x() const { return x0_[0]; }
  const std::vector<double>& start_y() const { return x0_[1]; }
  const std::vector<double>& start_z() const { return x0_[2]; }
  const std::vector<double>& dx() const { return d_[0]; }
  const std::vector<double>& dy() const { return d_[1]; }
  const std::vector<double>& dz() const { return d_[2]; }

 private:
  std::vector<double> x0_[3];    // reference position
  std::vector<double> last_[3];  // position at the last call
  std::vector<double> v_[3];     // velocity at the last call
  std::vector<double> d_[3];     // unwrapped displacement since the reference
};

}  // namespace twinmix::analysis
