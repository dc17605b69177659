#include "solver/analysis/error_indicator_analysis.h"

#include <algorithm>
#include <cmath>

#include "solver/analysis/error_indicators.h"
#include "solver/analysis/fill_profile.h"
#include "solver/io/run_result.h"

namespace twinmix::analysis {
namespace {

// The fluid particle that maximises f (non-finite values skipped), and that maximum (0 and
// index 0 when there is no fluid or every value is non-finite).
template <class F>
std::pair<double, std::size_t> largest(const sph::Particles& ps, F f) {
  double best = 0;
  std::size_t at = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const double v = f(i);
    if (std::isfinite(v) && v > best) best = v, at = i;
  }
  return {best, at};
}

std::pair<double, std::size_t> fastest(const sph::Particles& ps) {
  const auto [v2, at] = largest(ps, [&](std::size_t i) {
    return ps.vx[i] * ps.vx[i] + ps.vy[i] * ps.vy[i] + ps.vz[i] * ps.vz[i];
  });
  return {std::sqrt(v2), at};
}

double largest_speed_m_s(const sph::Particles& ps) { return fastest(ps).first; }

nlohmann::json position_mm(const sph::Particles& ps, std::size_t i) {
  if (ps.n_fluid == 0) return {0.0, 0.0, 0.0};
  return {ps.x[i] * 1e3, ps.y[i] * 1e3, ps.z[i] * 1e3};
}

// The columns of the history, empty.
nlohmann::json empty_history() {
  nlohmann::json h = nlohmann::json::object();
  for (const char* key : {"t_s", "density_deviation", "densest_at_mm", "max_speed_m_s",
                          "fastest_at_mm", "particles_inside_solid"}) {
    h[key] = nlohmann::json::array();
  }
  return h;
}

}  // namespace

ErrorIndicatorAnalysis::ErrorIndicatorAnalysis(const sph::Simulation& sim, ExactDepth exact_depth)
    : exact_depth_(std::move(exact_depth)),
      mass0_kg_(fluid_mass(sim.particles())),
      volume0_m3_(fluid_volume(sim.particles())),
      fluid0_(sim.particles().n_fluid),
      history_(empty_history()) {}

void ErrorIndicatorAnalysis::at_output(const sph::Simulation& sim) {
  const sph::Particles& ps = sim.particles();
  last_output_s_ = sim.time();
  const double rho0 = sim.constants().rho0_kg_m3;
  const auto [deviation, densest] =
      largest(ps, [&](std::size_t i) { return std::abs(ps.rho[i] / rho0 - 1); });
  const auto [speed_m_s, fastest_i] = fastest(ps);
  max_density_deviation_ = std::max(max_density_deviation_, deviation);
  max_speed_m_s_ = std::max(max_speed_m_s_, speed_m_s);
  nlohmann::json inside = nullptr;
  const double dv = std::abs(fluid_volume(ps) / volume0_m3_ - 1);
  if (std::isfinite(dv)) max_volume_change_ = std::max(max_volume_change_, dv);
  if (count_non_finite(ps) == 0) {
    const SolidPenetration p = count_fluid_in_solids(
        ps, WallPenetration(ps, sim.grid(), sim.constants().dp_m), exact_depth_, sim.time());
    last_inside_ = p.inside, last_escaped_ = p.escaped;
    max_inside_ = std::max(max_inside_, p.inside);
    max_escaped_ = std::max(max_escaped_, p.escaped);
    inside = p.inside;
  }
  history_["t_s"].push_back(sim.time());
  history_["density_deviation"].push_back(deviation);
  history_["densest_at_mm"].push_back(position_mm(ps, densest));
  history_["max_speed_m_s"].push_back(speed_m_s);
  history_["fastest_at_mm"].push_back(position_mm(ps, fastest_i));
  history_["particles_inside_solid"].push_back(inside);
}

void ErrorIndicatorAnalysis::finish(const sph::Simulation& sim, io::RunResult& result,
                                    const std::string&) {
  const sph::Particles& ps = sim.particles();
  const double rho0 = sim.constants().rho0_kg_m3;
  const double final_deviation = max_density_deviation(ps, rho0);
  result.error_indicators = {
      {"max_density_deviation", std::max(max_density_deviation_, final_deviation)},
      {"final_density_deviation", final_deviation},
      {"max_speed_m_s", std::max(max_speed_m_s_, largest_speed_m_s(ps))},
      {"final_max_speed_m_s", largest_speed_m_s(ps)},
      {"mass_relative_change", io::finite_or_null(fluid_mass(ps) / mass0_kg_ - 1)},
      {"fluid_particles_lost",
       static_cast<long long>(fluid0_) - static_cast<long long>(ps.n_fluid)},
      {"max_volume_relative_change", max_volume_change_},
      {"final_volume_relative_change", io::finite_or_null(fluid_volume(ps) / volume0_m3_ - 1)},
      {"max_particles_inside_solid", max_inside_},
      {"final_particles_inside_solid", last_inside_},
      {"max_particles_escaped", max_escaped_},
      {"final_particles_escaped", last_escaped_},
      {"last_checked_s", last_output_s_},
      {"non_finite_particles", count_non_finite(ps)},
      {"inside_solid_test",
       exact_depth_ ? "nearest wall particle within dp, fluid behind its tangent plane by more "
                      "than 0.25 dp, confirmed by the exact geometry; escaped: more than dp "
                      "outside the wall box along a non-periodic axis"
                    : "nearest wall particle within dp, fluid behind its tangent plane by more "
                      "than 0.25 dp; escaped: more than dp outside the wall box along a "
                      "non-periodic axis"}};
  result.diagnostics["error_history"] = history_;
  result.diagnostics["error_history"]["reading"] =
      "at every output: the largest |rho / rho0 - 1| over the fluid and the position (x, y, z, "
      "mm; z wrapped into the periodic length) of its particle, the fastest fluid particle's "
      "speed and position, the count inside a solid (null where non-finite particles stopped "
      "the count); docs/analysis.md";
}

nlohmann::json ErrorIndicatorAnalysis::state() const {
  return {{"mass0_kg", mass0_kg_},         {"volume0_m3", volume0_m3_},
          {"fluid0", fluid0_},             {"max_density_deviation", max_density_deviation_},
          {"max_volume_change", max_volume_change_}, {"max_inside", max_inside_},
          {"max_escaped", max_escaped_},   {"last_inside", last_inside_},
          {"last_escaped", last_escaped_}, {"last_output_s", last_output_s_},
          {"max_speed_m_s", max_speed_m_s_}, {"history", history_}};
}

void ErrorIndicatorAnalysis::restore(const nlohmann::json& s) {
  s.at("mass0_kg").get_to(mass0_kg_), s.at("volume0_m3").get_to(volume0_m3_);
  s.at("fluid0").get_to(fluid0_), s.at("max_density_deviation").get_to(max_density_deviation_);
  s.at("max_volume_change").get_to(max_volume_change_), s.at("max_inside").get_to(max_inside_);
  s.at("max_escaped").get_to(max_escaped_), s.at("last_inside").get_to(last_inside_);
  s.at("last_escaped").get_to(last_escaped_), s.at("last_output_s").get_to(last_output_s_);
  s.at("max_speed_m_s").get_to(max_speed_m_s_);
  // A checkpoint written before the history was kept has none: the resumed run's history then
  // starts at the resume.
  history_ = s.value("history", empty_history());
}

}  // namespace twinmix::analysis
