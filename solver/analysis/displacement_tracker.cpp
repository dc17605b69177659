#include "solver/analysis/displacement_tracker.h"

#include <cmath>

#include "solver/analysis/fluid_set.h"

namespace twinmix::analysis {

void DisplacementTracker::reset(const sph::Particles& ps) {
  const std::vector<std::uint32_t> slot = fluid_slots(ps);
  const std::size_t n = ps.n_fluid;
  const std::vector<double>* pos[3] = {&ps.x, &ps.y, &ps.z};
  const std::vector<double>* vel[3] = {&ps.vx, &ps.vy, &ps.vz};
  for (int a = 0; a < 3; ++a) {
    x0_[a].resize(n), last_[a].resize(n), v_[a].resize(n);
    d_[a].assign(n, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      x0_[a][slot[i]] = last_[a][slot[i]] = (*pos[a])[i];
      v_[a][slot[i]] = (*vel[a])[i];
    }
  }
}

void DisplacementTracker::advance(const sph::Particles& ps, const sph::Domain& domain,
                                  double elapsed_s) {
  const std::vector<std::uint32_t> slot = fluid_slots(ps);
  const std::vector<double>* pos[3] = {&ps.x, &ps.y, &ps.z};
  const std::vector<double>* vel[3] = {&ps.vx, &ps.vy, &ps.vz};
  for (int a = 0; a < 3; ++a) {
    const double length = domain.length(a);
    const bool periodic = domain.periodic[a];
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < ps.n_fluid; ++i) {
      const std::uint32_t s = slot[i];
      const double now = (*pos[a])[i], v_now = (*vel[a])[i];
      double step = now - last_[a][s];
      if (periodic) {
        const double predicted = 0.5 * (v_[a][s] + v_now) * elapsed_s;
        step -= length * std::nearbyint((step - predicted) / length);
      }
      d_[a][s] += step;
      last_[a][s] = now;
      v_[a][s] = v_now;
    }
  }
}

nlohmann::json DisplacementTracker::state() const {
  nlohmann::json s;
  for (int a = 0; a < 3; ++a) {
    s["x0"].push_back(x0_[a]), s["last"].push_back(last_[a]);
    s["v"].push_back(v_[a]), s["d"].push_back(d_[a]);
  }
  return s;
}

void DisplacementTracker::restore(const nlohmann::json& s) {
  for (int a = 0; a < 3; ++a) {
    s.at("x0").at(a).get_to(x0_[a]), s.at("last").at(a).get_to(last_[a]);
    s.at("v").at(a).get_to(v_[a]), s.at("d").at(a).get_to(d_[a]);
  }
}

}  // namespace twinmix::analysis
