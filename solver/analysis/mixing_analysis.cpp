#include "solver/analysis/mixing_analysis.h"

#include <cmath>
#include <limits>

#include "solver/analysis/error_indicators.h"
#include "solver/analysis/fluid_set.h"
#include "solver/analysis/mixing_measure.h"
#include "solver/io/run_result.h"

namespace twinmix::analysis {
namespace {

constexpr double kDefaultLengthOverH = 2.0;  // L = 2h, the paper's section 3
constexpr double kMPerMm = 1e-3;

// L: analysis.mixing_length_mm where it is set (> 0), else mixing_length_over_h x h.
double mixing_length_m(const scene::Scene& scene, double h_m) {
  const double fixed_mm = scene.analysis.value("mixing_length_mm", 0.0);
  if (fixed_mm > 0) return fixed_mm * kMPerMm;
  return scene.analysis.value("mixing_length_over_h", kDefaultLengthOverH) * h_m;
}

}  // namespace

MixingAnalysis::MixingAnalysis(const scene::Scene& scene, const sph::Simulation& sim)
    : length_m_(mixing_length_m(scene, sim.constants().h_m)),
      volumes_(mark_tracked_volumes(sim.particles())) {}

void MixingAnalysis::at_output(const sph::Simulation& sim) {
  if (count_non_finite(sim.particles()) > 0) {  // the neighbour grid needs finite positions
    constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
    t_s_.push_back(sim.time()), mean_one_.push_back(kNaN), mean_two_.push_back(kNaN);
    return;
  }
  const sph::Particles fluid = fluid_positions(sim.particles());
  const std::vector<std::uint32_t> slot = fluid_slots(sim.particles());
  sph::NeighbourGrid grid;
  grid.build(fluid, sim.domain(), mixing_search_radius(length_m_));
  // Bit 0: Volume One, bit 1: Volume Two (each U = 2: the volume and the rest, section 4).
  std::vector<std::uint8_t> member(slot.size());
  for (std::size_t i = 0; i < slot.size(); ++i) {
    member[i] = static_cast<std::uint8_t>(volumes_.one[slot[i]] | (volumes_.two[slot[i]] << 1));
  }
  const std::vector<VolumeMixing> v = local_mixing_volumes(fluid, grid, member, 2);
  auto by_id = [&](const VolumeMixing& vm, std::vector<double>& local) {
    local.assign(slot.size(), std::numeric_limits<double>::quiet_NaN());
    for (std::size_t k = 0; k < vm.at.size(); ++k) local[slot[vm.at[k]]] = vm.m[k];
    return ordered_mean(vm.m);
  };
  t_s_.push_back(sim.time());
  mean_one_.push_back(by_id(v[0], local_one_));
  mean_two_.push_back(by_id(v[1], local_two_));
}

void MixingAnalysis::finish(const sph::Simulation& sim, io::RunResult& result,
                            const std::string&) {
  result.curves = {t_s_, {}, {}};
  for (std::size_t k = 0; k < t_s_.size(); ++k) {
    result.curves.volume_one.push_back(io::finite_or_none(mean_one_[k]));
    result.curves.volume_two.push_back(io::finite_or_none(mean_two_[k]));
  }
  std::size_t n_one = 0, n_two = 0;
  for (std::size_t s = 0; s < volumes_.one.size(); ++s)
    n_one += volumes_.one[s], n_two += volumes_.two[s];
  result.diagnostics["mixing"] = {
      {"length_m", length_m_},
      {"length_over_h", length_m_ / sim.constants().h_m},
      {"colours", 2},
      {"volume_one_particles", n_one},
      {"volume_two_particles", n_two},
      {"fluid_particles", volumes_.one.size()},
      {"reading",
       "eq. (8) with unit colour-ratio vectors, averaged over the volume's particles "
       "(docs/paper-notes.md)"}};
}

nlohmann::json MixingAnalysis::state() const {
  return {{"volume_one", volumes_.one}, {"volume_two", volumes_.two}, {"t_s", t_s_},
          {"mean_one", mean_one_},      {"mean_two", mean_two_},      {"local_one", local_one_},
          {"local_two", local_two_}};
}

void MixingAnalysis::restore(const nlohmann::json& s) {
  s.at("volume_one").get_to(volumes_.one), s.at("volume_two").get_to(volumes_.two);
  s.at("t_s").get_to(t_s_), s.at("mean_one").get_to(mean_one_), s.at("mean_two").get_to(mean_two_);
  s.at("local_one").get_to(local_one_), s.at("local_two").get_to(local_two_);
}

}  // namespace twinmix::analysis
