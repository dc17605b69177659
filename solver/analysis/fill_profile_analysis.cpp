#include "solver/analysis/fill_profile_analysis.h"

#include <filesystem>
#include <fstream>
#include <stdexcept>

#include "solver/analysis/fill_profile.h"
#include "solver/io/run_result.h"

namespace twinmix::analysis {
namespace {

constexpr double kMmPerM = 1e3;

}  // namespace

FillProfileAnalysis::FillProfileAnalysis(const scene::Scene& scene, const sph::Simulation& sim)
    : bins_(scene.analysis.value("fill_profile_bins", 0)),
      slab_m_(sim.constants().dp_m),
      free_volume_per_bin_m3_(fluid_volume(sim.particles()) / scene.fluid.fill_fraction / bins_) {
  if (!sim.domain().periodic[2]) {
    throw std::invalid_argument(
        "analysis.fill_profile_bins: the fill profile needs a periodic z axis");
  }
}

void FillProfileAnalysis::at_output(const sph::Simulation& sim) {
  std::vector<double> volume = fluid_volume_per_bin(sim.particles(), sim.domain(), bins_, slab_m_);
  for (double& v : volume) v /= free_volume_per_bin_m3_;
  t_s_.push_back(sim.time());
  fraction_.push_back(std::move(volume));
}

void FillProfileAnalysis::finish(const sph::Simulation& sim, io::RunResult& result,
                                 const std::string& out_dir) {
  const sph::Domain& d = sim.domain();
  const double width = d.length(2) / bins_;
  std::vector<double> z_mm(bins_);
  for (int k = 0; k < bins_; ++k) z_mm[k] = (d.lo[2] + (k + 0.5) * width) * kMmPerM;
  result.diagnostics["fill_profile"] = {
      {"bins", bins_},
      {"bin_width_mm", width * kMmPerM},
      {"free_area_mm2", free_volume_per_bin_m3_ / width * kMmPerM * kMmPerM},
      {"z_mm", z_mm},
      {"t_s", t_s_},
      {"fraction", fraction_},
      {"method",
       "fluid volume m/rho per bin (each particle spread over its dp slab) / free volume "
       "of the bin; free volume = fluid volume at t = 0 / fluid.fill_fraction"}};
  if (out_dir.empty()) return;
  const std::string path = out_dir + "/fill_profile.csv";
  std::ofstream out(path);
  out << "# fraction of the free cross-section holding fluid; one row per output time\nt_s";
  for (double z : z_mm) out << ",z_" << z << "_mm";
  out << '\n';
  for (std::size_t r = 0; r < t_s_.size(); ++r) {
    out << t_s_[r];
    for (double f : fraction_[r]) out << ',' << f;
    out << '\n';
  }
  if (!out) throw std::runtime_error("cannot write " + path);
  result.diagnostics["fill_profile"]["file"] = "fill_profile.csv";
}

nlohmann::json FillProfileAnalysis::state() const {
  return {{"free_volume_per_bin_m3", free_volume_per_bin_m3_}, {"t_s", t_s_}, {"fraction", fraction_}};
}

void FillProfileAnalysis::restore(const nlohmann::json& s) {
  s.at("free_volume_per_bin_m3").get_to(free_volume_per_bin_m3_);
  s.at("t_s").get_to(t_s_), s.at("fraction").get_to(fraction_);
}

}  // namespace twinmix::analysis
