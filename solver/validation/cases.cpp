#include "solver/validation/cases.h"

#include <omp.h>

#include <chrono>
#include <ctime>
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"
#include "solver/validation/analytic.h"
#include "solver/validation/flow_geometry.h"

namespace twinmix::validation {
namespace {

using nlohmann::json;

// Water-like fluid at a Reynolds number far below 1: the flows are the viscous ones of the
// extruder channels, and the time step is set by the viscous limit of eq. (7).
constexpr double kViscosity_pa_s = 1e-3;
constexpr double kDensity_kg_m3 = 1000;
constexpr double kChannelHeight_mm = 1.0;
constexpr double kInnerRadius_mm = 1.0, kOuterRadius_mm = 2.0;
constexpr double kCouetteWallSpeed_m_s = 2.5e-5;
constexpr double kPoiseuilleForce_m_s2 = 1e-4;  // Morris et al. (1997)
constexpr double kInnerOmega_rad_s = 0.025;     // inner wall speed 2.5e-5 m/s
constexpr double kAnnulusForce_m_s2 = 2e-4;     // axial peak comparable to the swirl
// End times in units of the viscous time H^2 / nu: mid-transient for the plane flows (compared
// with the series solutions), steady (slowest mode decayed to e^-10) for the cylinders.
constexpr double kChannelTime_s = 0.3;
constexpr double kCylinderTime_s = 1.0;
// spin-up: the screw's root (13.75 mm) turning in the barrel (26.5 mm) at the studies' omega, in
// the paper's water; compared at 10 s, when the boundary layer sqrt(nu t) is 2.8 mm, about a
// fifth of the channel (0.06 of its viscous time), so the comparison is of the transient.
constexpr double kSpinUpInner_mm = 13.75, kSpinUpOuter_mm = 26.5;
constexpr double kSpinUpOmega_rad_s = 1.0;
constexpr double kSpinUpViscosity_pa_s = 8.9e-4;
constexpr double kSpinUpTime_s = 10.0;

double nu() { return kViscosity_pa_s / kDensity_kg_m3; }

const TaylorCouetteStartUp& spin_up() {
  static const TaylorCouetteStartUp s(kSpinUpInner_mm * 1e-3, kSpinUpOuter_mm * 1e-3,
                                      kSpinUpOmega_rad_s, kSpinUpViscosity_pa_s / kDensity_kg_m3);
  return s;
}

Eigen::Vector3d exact_velocity(Case flow, const Eigen::Vector3d& x, double t) {
  const double H = kChannelHeight_mm * 1e-3, R1 = kInnerRadius_mm * 1e-3, R2 = kOuterRadius_mm * 1e-3;
  if (flow == Case::SpinUp) {
    const double r = std::hypot(x.x(), x.y());
    return spin_up().u_theta(r, t) * Eigen::Vector3d(-x.y() / r, x.x() / r, 0);
  }
  if (flow == Case::Poiseuille) return {poiseuille_u(x.y(), t, H, kPoiseuilleForce_m_s2, nu()), 0, 0};
  if (flow == Case::Couette) return {couette_u(x.y(), t, H, kCouetteWallSpeed_m_s, nu()), 0, 0};
  const double r = std::hypot(x.x(), x.y());
  const Eigen::Vector3d e_theta(-x.y() / r, x.x() / r, 0);
  Eigen::Vector3d v = taylor_couette_u_theta(r, R1, R2, kInnerOmega_rad_s) * e_theta;
  if (flow == Case::Annulus) v.z() = annular_poiseuille_u_z(r, R1, R2, kAnnulusForce_m_s2, nu());
  return v;
}

// How far a point lies behind the nearer wall surface of the case's flow, m (> 0: inside a wall):
// the channel's planes y = 0 and y = H, the annuli's cylinders r = R1 and r = R2.
double depth_behind_walls_m(const scene::GeometryParams& g, double x, double y) {
  if (g.element == scene::Element::Channel) return std::max(-y, y - g.channel_height_mm * 1e-3);
  const double r = std::hypot(x, y);
  return std::max(g.inner_radius_mm * 1e-3 - r, r - g.outer_radius_mm * 1e-3);
}

// Checked every this many steps, as `twinmix run` checks its stability bounds.
constexpr std::size_t kWallCheckEverySteps = 50;

}  // namespace

json CaseResult::to_json() const {
  return {{"case", flow},
          {"wall_model", wall_model},
          {"dp_mm", dp_mm},
          {"fluid_particles", fluid_particles},
          {"wall_particles", wall_particles},
          {"steps", steps},
          {"end_time_s", end_time_s},
          {"wall_seconds", wall_seconds},
          {"cpu_seconds", cpu_seconds},
          {"threads", threads},
          {"l2_error", l2_error},
          {"linf_error", linf_error},
          {"max_density_deviation", max_density_deviation},
          {"most_inside_walls", most_inside_walls},
          {"deepest_inside_dp", deepest_inside_dp},
          {"beyond_penetration_bound_at_s", beyond_bound_at_s ? json(*beyond_bound_at_s) : json(nullptr)},
          {"with", with},
          {"profile", [this] {
             json rows = json::array();
             for (const Bin& b : profile) {
               rows.push_back({{"at_mm", b.at_mm},
                               {"particles", b.particles},
                               {"speed_mm_s", b.speed_mm_s},
                               {"exact_speed_mm_s", b.exact_speed_mm_s}});
             }
             return rows;
           }()}};
}

json case_scene(Case flow, double dp_mm, scene::WallModel wall_model) {
  json s = {{"fluid", {{"viscosity_pa_s", kViscosity_pa_s}, {"density_kg_m3", kDensity_kg_m3}}},
            {"resolution", {{"dp_mm", dp_mm}}},
            {"wall", {{"model", wall_model}}},
            {"analysis", {{"mixing", false}}}};
  if (flow == Case::Poiseuille || flow == Case::Couette) {
    s["geometry"] = {{"element", scene::Element::Channel}, {"channel_height_mm", kChannelHeight_mm}};
    s["time"] = {{"end_s", kChannelTime_s}, {"output_every_s", kChannelTime_s / 10}};
    if (flow == Case::Poiseuille) s["drive"] = {{"body_force_m_s2", kPoiseuilleForce_m_s2}};
    if (flow == Case::Couette) s["drive"] = {{"wall_speed_m_s", kCouetteWallSpeed_m_s}};
  } else if (flow == Case::SpinUp) {
    s["fluid"]["viscosity_pa_s"] = kSpinUpViscosity_pa_s;
    s["geometry"] = {{"element", scene::Element::Annulus},
                     {"inner_radius_mm", kSpinUpInner_mm},
                     {"outer_radius_mm", kSpinUpOuter_mm}};
    s["time"] = {{"end_s", kSpinUpTime_s}, {"output_every_s", kSpinUpTime_s / 10}};
    s["drive"] = {{"omega_rad_s", kSpinUpOmega_rad_s}, {"spin_up_s", 0.0}};
  } else {
    s["geometry"] = {{"element", scene::Element::Annulus},
                     {"inner_radius_mm", kInnerRadius_mm},
                     {"outer_radius_mm", kOuterRadius_mm}};
    s["time"] = {{"end_s", kCylinderTime_s}, {"output_every_s", kCylinderTime_s / 10}};
    s["drive"] = {{"omega_rad_s", kInnerOmega_rad_s}, {"spin_up_s", 0.0}};
    if (flow == Case::Annulus) s["drive"]["body_force_m_s2"] = kAnnulusForce_m_s2;
  }
  return s;
}

std::vector<double> default_ladder(Case flow) {
  // H/10, H/15, H/20: below H/20 the adami Poiseuille error sits on a 0.15 % floor of the wall
  // treatment (docs/validation.md), so finer levels cost minutes and show nothing new.
  if (flow == Case::Poiseuille || flow == Case::Couette) return {0.1, 1.0 / 15, 0.05};
  // spin-up: the boundary layer 2, 3 and 4 spacings thick; 1.5 mm is 1.5 times the studies'
  // fine tier, 0.75 mm the paper's resolution.
  if (flow == Case::SpinUp) return {1.5, 1.0, 0.75};
  return {1.0 / 8, 1.0 / 11, 1.0 / 14};
}

CaseResult run_case(Case flow, double dp_mm, scene::WallModel wall_model, const json& with) {
  json user = case_scene(flow, dp_mm, wall_model);
  user.merge_patch(with);
  const scene::Resolution resolution = scene::resolve(user);
  if (!resolution.ok()) throw std::invalid_argument(scene::format_errors(resolution.errors));
  const scene::Scene& sc = resolution.scene;
  sph::Setup setup = sc.geometry.element == scene::Element::Channel ? build_channel(sc) : build_annulus(sc);

  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  sph::Simulation sim(sc, std::move(setup));
  CaseResult r;
  // The fluid behind a wall surface (the analytic one), every kWallCheckEverySteps steps and at
  // the end: what `twinmix run`'s bound max_wall_penetration_dp would stop a run for.
  auto check_walls = [&] {
    const sph::Particles& ps = sim.particles();
    std::size_t inside = 0;
    double deepest_m = 0;
    for (std::size_t i = 0; i < ps.n_fluid; ++i) {
      const double d = depth_behind_walls_m(sc.geometry, ps.x[i], ps.y[i]);
      if (d > 0) ++inside, deepest_m = std::max(deepest_m, d);
    }
    const double deepest_dp = deepest_m / (sc.resolution.dp_mm * 1e-3);
    r.most_inside_walls = std::max(r.most_inside_walls, inside);
    r.deepest_inside_dp = std::max(r.deepest_inside_dp, deepest_dp);
    if (!r.beyond_bound_at_s && deepest_dp > sc.stability.max_wall_penetration_dp) r.beyond_bound_at_s = sim.time();
  };
  while (sim.time() < sc.time.end_s) {
    sim.step(sc.time.end_s);
    if (sim.steps() % kWallCheckEverySteps == 0) check_walls();
  }
  check_walls();
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  const sph::Particles& ps = sim.particles();
  const bool channel = sc.geometry.element == scene::Element::Channel;
  const double lo_m = channel ? 0 : sc.geometry.inner_radius_mm * 1e-3;
  const double hi_m = channel ? sc.geometry.channel_height_mm * 1e-3 : sc.geometry.outer_radius_mm * 1e-3;
  constexpr int kBins = 10;
  r.profile.resize(kBins);
  for (int b = 0; b < kBins; ++b) r.profile[b].at_mm = (lo_m + (b + 0.5) * (hi_m - lo_m) / kBins) * 1e3;
  double err2 = 0, ref2 = 0, err_max = 0, ref_max = 0, rho_dev = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i) {
    const Eigen::Vector3d exact = exact_velocity(flow, {ps.x[i], ps.y[i], ps.z[i]}, sim.time());
    const Eigen::Vector3d v(ps.vx[i], ps.vy[i], ps.vz[i]);
    const Eigen::Vector3d diff = v - exact;
    err2 += diff.squaredNorm(), ref2 += exact.squaredNorm();
    err_max = std::max(err_max, diff.norm()), ref_max = std::max(ref_max, exact.norm());
    rho_dev = std::max(rho_dev, std::abs(ps.rho[i] / sc.fluid.density_kg_m3 - 1));
    const double across_m = channel ? ps.y[i] : std::hypot(ps.x[i], ps.y[i]);
    const int b = std::clamp(int((across_m - lo_m) / (hi_m - lo_m) * kBins), 0, kBins - 1);
    CaseResult::Bin& bin = r.profile[b];
    ++bin.particles, bin.speed_mm_s += v.norm() * 1e3, bin.exact_speed_mm_s += exact.norm() * 1e3;
  }
  for (CaseResult::Bin& bin : r.profile) {
    if (bin.particles > 0) bin.speed_mm_s /= bin.particles, bin.exact_speed_mm_s /= bin.particles;
  }
  r.flow = flow;
  r.wall_model = wall_model;
  r.dp_mm = dp_mm;
  r.fluid_particles = ps.n_fluid;
  r.wall_particles = ps.n_wall();
  r.steps = sim.steps();
  r.end_time_s = sim.time();
  r.wall_seconds = seconds;
  r.cpu_seconds = double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  r.l2_error = std::sqrt(err2 / ref2);
  r.linf_error = err_max / ref_max;
  r.max_density_deviation = rho_dev;
  r.threads = omp_get_max_threads();
  r.with = with;
  return r;
}

}  // namespace twinmix::validation
