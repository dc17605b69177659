#include "solver/analysis/ftle_analysis.h"

#include <algorithm>
#include <cmath>

#include "solver/analysis/fluid_set.h"
#include "solver/io/run_result.h"

namespace twinmix::analysis {
namespace {

// A window closes at an output within this fraction of T before its nominal end (round-off).
constexpr double kWindowEndTolerance = 1e-9;

}  // namespace

FtleAnalysis::FtleAnalysis(const scene::Scene& scene, const sph::Simulation& sim)
    : window_s_(scene.analysis.value("ftle_window_s", 0.0)),
      radius_m_(sim.constants().kernel.support()) {
  tracker_.reset(sim.particles());
  start_s_ = last_s_ = sim.time();
}

void FtleAnalysis::at_output(const sph::Simulation& sim) {
  tracker_.advance(sim.particles(), sim.domain(), sim.time() - last_s_);
  last_s_ = sim.time();
  const double elapsed = sim.time() - start_s_;
  if (elapsed > 0 && elapsed >= window_s_ * (1 - kWindowEndTolerance)) close_window(sim);
}

void FtleAnalysis::close_window(const sph::Simulation& sim) {
  const double T = sim.time() - start_s_;
  const std::size_t n = tracker_.dx().size();
  sph::Particles start;  // slot order: index = identity
  start.x = tracker_.start_x(), start.y = tracker_.start_y(), start.z = tracker_.start_z();
  start.n_fluid = n;
  field_ =
      ftle_field(start, sim.domain(), tracker_.dx(), tracker_.dy(), tracker_.dz(), T, radius_m_);
  field_x_ = std::move(start.x), field_y_ = std::move(start.y), field_z_ = std::move(start.z);
  field_start_s_ = start_s_, field_end_s_ = sim.time();

  Window w{start_s_, sim.time(), 0, 0, -INFINITY, 0, -INFINITY};
  for (std::size_t s = 0; s < n; ++s) {
    if (std::isnan(field_.sigma[s])) continue;
    ++w.fitted;
    w.mean += field_.sigma[s], w.max = std::max(w.max, field_.sigma[s]);
    w.mean_eq11 += field_.sigma_eq11[s], w.max_eq11 = std::max(w.max_eq11, field_.sigma_eq11[s]);
  }
  if (w.fitted > 0) w.mean /= double(w.fitted), w.mean_eq11 /= double(w.fitted);
  windows_.push_back(w);
  tracker_.reset(sim.particles());
  start_s_ = sim.time();
}

void FtleAnalysis::finish(const sph::Simulation&, io::RunResult& result, const std::string&) {
  nlohmann::json windows = nlohmann::json::array();
  for (const Window& w : windows_) {
    const bool any = w.fitted > 0;
    windows.push_back({{"t_start_s", w.start_s},
                       {"t_end_s", w.end_s},
                       {"fitted_particles", w.fitted},
                       {"mean_1_s", any ? io::finite_or_null(w.mean) : nlohmann::json()},
                       {"max_1_s", any ? io::finite_or_null(w.max) : nlohmann::json()},
                       {"mean_eq11_1_s", any ? io::finite_or_null(w.mean_eq11) : nlohmann::json()},
                       {"max_eq11_1_s", any ? io::finite_or_null(w.max_eq11) : nlohmann::json()}});
  }
  result.diagnostics["ftle"] = {
      {"window_s", window_s_},
      {"fit_radius_m", radius_m_},
      {"method",
       "least-squares F over neighbours within 2h at the window start (eqs. 12-14); "
       "sigma = ln(largest singular value of F) / T; eq11 = ln(max |eig F|) / T"},
      {"windows", windows}};
}

nlohmann::json FtleAnalysis::state() const {
  nlohmann::json windows = nlohmann::json::array();
  for (const Window& w : windows_) {
    windows.push_back({w.start_s, w.end_s, w.fitted, w.mean, w.max, w.mean_eq11, w.max_eq11});
  }
  return {{"tracker", tracker_.state()}, {"start_s", start_s_},
          {"last_s", last_s_},           {"sigma", field_.sigma},
          {"sigma_eq11", field_.sigma_eq11}, {"field_x", field_x_},
          {"field_y", field_y_},         {"field_z", field_z_},
          {"field_start_s", field_start_s_}, {"field_end_s", field_end_s_},
          {"windows", windows}};
}

void FtleAnalysis::restore(const nlohmann::json& s) {
  tracker_.restore(s.at("tracker"));
  s.at("start_s").get_to(start_s_), s.at("last_s").get_to(last_s_);
  s.at("sigma").get_to(field_.sigma), s.at("sigma_eq11").get_to(field_.sigma_eq11);
  s.at("field_x").get_to(field_x_), s.at("field_y").get_to(field_y_);
  s.at("field_z").get_to(field_z_);
  s.at("field_start_s").get_to(field_start_s_), s.at("field_end_s").get_to(field_end_s_);
  windows_.clear();
  for (const auto& w : s.at("windows")) {
    windows_.push_back({w.at(0).get<double>(), w.at(1).get<double>(), w.at(2).get<std::size_t>(),
                        w.at(3).get<double>(), w.at(4).get<double>(), w.at(5).get<double>(),
                        w.at(6).get<double>()});
  }
}

}  // namespace twinmix::analysis
