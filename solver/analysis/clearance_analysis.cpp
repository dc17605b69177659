#include "solver/analysis/clearance_analysis.h"

#include <algorithm>
#include <cmath>

#include "solver/analysis/error_indicators.h"
#include "solver/analysis/fluid_set.h"
#include "solver/io/run_result.h"

namespace twinmix::analysis {
namespace {

constexpr double kMmPerM = 1e3;
// Samples per clearance width c (radially, about, and along z) when the tip region's volume is
// integrated on its annuli.
constexpr int kRadialSamples = 4;
constexpr double kSamplesPerClearance = 2;

double impeller_distance(const geometry::ExtruderGeometry& g, const Eigen::Vector3d& p, double t_s,
                         double cap_m) {
  return std::min(g.body_signed_distance(geometry::kLeftImpellerBody, p, t_s, cap_m),
                  g.body_signed_distance(geometry::kRightImpellerBody, p, t_s, cap_m));
}

}  // namespace

ClearanceAnalysis::ClearanceAnalysis(const scene::Scene& scene, const sph::Simulation& sim)
    : geometry_(scene), slab_m_(sim.constants().dp_m), tip_volume_m3_(tip_region_volume(0)) {
  const sph::Particles& ps = sim.particles();
  bore_.assign(ps.n_fluid, 0);
  tip_angle_.assign(ps.n_fluid, 0);
  const std::vector<std::uint32_t> slot = fluid_slots(ps);
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    bore_[slot[i]] = ps.x[i] < 0 ? -1 : 1;
    tip_angle_[slot[i]] = slice_frame_angle({ps.x[i], ps.y[i], ps.z[i]}, bore_[slot[i]], sim.time());
  }
}

double ClearanceAnalysis::slice_frame_angle(const Eigen::Vector3d& p, int bore, double t_s) const {
  const geometry::Impeller& imp = geometry_.impeller(bore < 0 ? 0 : 1);
  const double angle = std::atan2(p.y() - imp.axis().y(), p.x() - imp.axis().x()) -
                       imp.slice_angle_rad(p.z(), t_s);
  return std::remainder(angle, 2 * M_PI);
}

ClearanceAnalysis::Region ClearanceAnalysis::region_of(const Eigen::Vector3d& p,
                                                       double t_s) const {
  const double c = geometry_.tip_clearance_m(), g = geometry_.gap_m();
  const double half_c = geometry_.centre_distance_m() / 2;
  const double r = std::hypot(std::abs(p.x()) - half_c, p.y());  // from the nearer bore's axis
  if (r > geometry_.barrel().bore_radius_m() - c) {  // only there can the barrel be within c
    const double d_barrel = geometry_.body_signed_distance(geometry::kBarrelBody, p, t_s, 2 * c);
    if (d_barrel > 0 && d_barrel <= c) {
      const double d_impeller = impeller_distance(geometry_, p, t_s, 2 * c);
      if (d_impeller > 0 && d_impeller <= c) return Region::Tip;
    }
  }
  if (std::abs(p.x()) < half_c) {
    const double dl = geometry_.body_signed_distance(geometry::kLeftImpellerBody, p, t_s, 2 * g);
    const double dr = geometry_.body_signed_distance(geometry::kRightImpellerBody, p, t_s, 2 * g);
    if (dl > 0 && dr > 0 && dl <= g && dr <= g) return Region::Intermesh;
  }
  return Region::None;
}

// The tip region's volume, integrated on each bore's annulus R_b - c < r < R_b at time t by the
// midpoint rule (c / kSamplesPerClearance apart about and along z).
double ClearanceAnalysis::tip_region_volume(double t_s) const {
  const double c = geometry_.tip_clearance_m(), rb = geometry_.barrel().bore_radius_m();
  const double length = geometry_.length_m(), half_c = geometry_.centre_distance_m() / 2;
  const int n_theta = std::max(64, int(std::ceil(2 * M_PI * rb * kSamplesPerClearance / c)));
  const int n_z = std::max(8, int(std::ceil(length * kSamplesPerClearance / c)));
  const double dr = c / kRadialSamples, dtheta = 2 * M_PI / n_theta, dz = length / n_z;
  double volume = 0;
  for (int bore = 0; bore < 2; ++bore) {
    const double xc = bore == 0 ? -half_c : half_c;
    std::vector<double> per_z(n_z, 0.0);
#pragma omp parallel for schedule(static)
    for (int k = 0; k < n_z; ++k) {
      double sum = 0;
      for (int j = 0; j < n_theta; ++j) {
        for (int i = 0; i < kRadialSamples; ++i) {
          const double r = rb - c + (i + 0.5) * dr, th = (j + 0.5) * dtheta;
          const Eigen::Vector3d p(xc + r * std::cos(th), r * std::sin(th), (k + 0.5) * dz);
          // Past x = 0 the other bore's axis is the nearer one, and its annulus counts the point.
          if ((bore == 0 && p.x() > 0) || (bore == 1 && p.x() < 0)) continue;
          if (region_of(p, t_s) == Region::Tip) sum += r * dr * dtheta * dz;
        }
      }
      per_z[k] = sum;
    }
    for (double v : per_z) volume += v;  // in order: the same on any thread count
  }
  return volume;
}

void ClearanceAnalysis::at_output(const sph::Simulation& sim) {
  const sph::Particles& ps = sim.particles();
  const std::size_t n = ps.n_fluid;
  t_s_.push_back(sim.time());
  if (count_non_finite(ps) > 0) {
    tip_fraction_.push_back(std::nan("")), intermesh_particles_.push_back(-1);
    return;
  }
  const std::vector<std::uint32_t> slot = fluid_slots(ps);
  std::vector<Region> where(n);
  std::vector<double> angle(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d p(ps.x[i], ps.y[i], ps.z[i]);
    where[i] = region_of(p, sim.time());
    angle[i] = slice_frame_angle(p, bore_[slot[i]], sim.time());
  }
  double tip_volume = 0;
  std::int64_t intermesh = 0;
  for (std::size_t i = 0; i < n; ++i) {  // in index order: bit for bit on any thread count
    if (where[i] == Region::Tip) tip_volume += ps.mass[i] / ps.rho[i];
    if (where[i] == Region::Intermesh) ++intermesh;
    std::int8_t& before = bore_[slot[i]];
    const std::int8_t now = std::abs(ps.x[i]) < slab_m_ ? before : (ps.x[i] < 0 ? -1 : 1);
    double& unwrapped = tip_angle_[slot[i]];
    if (now != before) {  // into the other bore: its impeller's angle from now on
      (now > 0 ? to_right_ : to_left_) += 1;
      unwrapped = slice_frame_angle({ps.x[i], ps.y[i], ps.z[i]}, now, sim.time());
      before = now;
      continue;
    }
    // Over a tip of the same bore's impeller: the unwrapped angle crossed a multiple of pi (it
    // moves by less than pi between outputs while omega x output interval < pi).
    const double next = unwrapped + std::remainder(angle[i] - unwrapped, 2 * M_PI);
    const double crossed = std::floor(next / M_PI) - std::floor(unwrapped / M_PI);
    (crossed > 0 ? over_tips_ahead_ : over_tips_behind_) += std::int64_t(std::abs(crossed));
    unwrapped = next;
  }
  tip_fraction_.push_back(tip_volume_m3_ > 0 ? tip_volume / tip_volume_m3_ : 0.0);
  intermesh_particles_.push_back(intermesh);
}

void ClearanceAnalysis::finish(const sph::Simulation& sim, io::RunResult& result,
                               const std::string&) {
  double sum = 0, largest = 0;
  std::size_t counted = 0;
  nlohmann::json fractions = nlohmann::json::array();
  for (double f : tip_fraction_) {
    fractions.push_back(std::isfinite(f) ? nlohmann::json(f) : nlohmann::json());
    if (!std::isfinite(f)) continue;
    sum += f, largest = std::max(largest, f), ++counted;
  }
  const double span_s = t_s_.empty() ? 0 : sim.time() - t_s_.front();
  auto per_s = [span_s](std::int64_t count) {
    return span_s > 0 ? nlohmann::json(double(count) / span_s) : nlohmann::json();
  };
  result.diagnostics["clearances"] = {
      {"tip_clearance_mm", geometry_.tip_clearance_m() * kMmPerM},
      {"gap_mm", geometry_.gap_m() * kMmPerM},
      {"tip_region_volume_mm3", tip_volume_m3_ * std::pow(kMmPerM, 3)},
      {"t_s", t_s_},
      {"tip_fluid_fraction", fractions},
      {"tip_fluid_fraction_mean", counted ? nlohmann::json(sum / counted) : nlohmann::json()},
      {"tip_fluid_fraction_max", counted ? nlohmann::json(largest) : nlohmann::json()},
      {"intermesh_fluid_particles", intermesh_particles_},
      {"bore_changes_to_right", to_right_},
      {"bore_changes_to_left", to_left_},
      {"bore_changes_to_right_per_s", per_s(to_right_)},
      {"bore_changes_to_left_per_s", per_s(to_left_)},
      {"over_tips_ahead", over_tips_ahead_},
      {"over_tips_behind", over_tips_behind_},
      {"over_tips_ahead_per_s", per_s(over_tips_ahead_)},
      {"over_tips_behind_per_s", per_s(over_tips_behind_)},
      {"reading",
       "tip: within c = R_b - R_t of the barrel and of an impeller, fluid volume m/rho over the "
       "region's volume; intermesh: within g of both impellers; bore changes: sign of x at "
       "consecutive outputs, |x| < dp keeping the previous bore; over tips: the angle about the bore's "
       "impeller axis in its slice's frame crossing a tip line (0 or pi) between outputs, ahead "
       "(+, with the turn) or behind (docs/analysis.md)"}};
}

nlohmann::json ClearanceAnalysis::state() const {
  return {{"bore", bore_},
          {"t_s", t_s_},
          {"tip_fraction", tip_fraction_},
          {"intermesh", intermesh_particles_},
          {"to_right", to_right_},
          {"to_left", to_left_},
          {"tip_angle", tip_angle_},
          {"ahead", over_tips_ahead_},
          {"behind", over_tips_behind_}};
}

void ClearanceAnalysis::restore(const nlohmann::json& s) {
  s.at("bore").get_to(bore_), s.at("t_s").get_to(t_s_), s.at("tip_fraction").get_to(tip_fraction_);
  s.at("intermesh").get_to(intermesh_particles_);
  s.at("to_right").get_to(to_right_), s.at("to_left").get_to(to_left_);
  s.at("tip_angle").get_to(tip_angle_);
  s.at("ahead").get_to(over_tips_ahead_), s.at("behind").get_to(over_tips_behind_);
}

}  // namespace twinmix::analysis
