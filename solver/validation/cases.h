// The validation cases of `twinmix validate`: analytic flows run with the full solver, reported as
// error against run time.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "solver/scene/scene.h"

namespace twinmix::validation {

// The analytic flows, by the word `twinmix validate` takes.
// spin-up: Taylor-Couette start-up across the extruder's channel (the screw's root and the
// barrel, water, omega = 1 rad/s), compared mid-transient: the near-wall viscous flow of the
// studies' impellers, where the other cases are slow flows at steady state or in a 1 mm channel.
enum class Case { Poiseuille, Couette, TaylorCouette, Annulus, SpinUp };
NLOHMANN_JSON_SERIALIZE_ENUM(Case, {{Case::Poiseuille, "poiseuille"},
                                    {Case::Couette, "couette"},
                                    {Case::TaylorCouette, "taylor-couette"},
                                    {Case::Annulus, "annulus"},
                                    {Case::SpinUp, "spin-up"}})
inline constexpr Case kCases[] = {Case::Poiseuille, Case::Couette, Case::TaylorCouette,
                                  Case::Annulus, Case::SpinUp};

struct CaseResult {
  Case flow = Case::Poiseuille;
  scene::WallModel wall_model = scene::WallModel::Adami2012;
  double dp_mm = 0;
  std::size_t fluid_particles = 0;
  std::size_t wall_particles = 0;
  std::size_t steps = 0;
  double end_time_s = 0;
  double wall_seconds = 0;
  // CPU time of the whole process over the run (all threads): on a shared machine it is the figure
  // that load does not inflate.
  double cpu_seconds = 0;
  double l2_error = 0;    // sqrt(sum |v - v_exact|^2 / sum |v_exact|^2) over fluid particles
  double linf_error = 0;  // max |v - v_exact| / max |v_exact|
  double max_density_deviation = 0;  // max |rho / rho0 - 1| at the end
  // Fluid behind a wall surface, checked every 50 steps and at the end: the most particles at one
  // check, the deepest (in dp), and the first time one was deeper than the scene's
  // stability.max_wall_penetration_dp, where `twinmix run` would have stopped the run as unstable
  // (the case runs on to its end time, so that its error can still be compared; its report says so).
  std::size_t most_inside_walls = 0;
  double deepest_inside_dp = 0;
  std::optional<double> beyond_bound_at_s;
  int threads = 1;
  nlohmann::json with = nlohmann::json::object();  // the merge patch the case ran with
  // The profile across the flow (y for the channel, r for the annuli), in 10 bins between the
  // walls: each bin's centre (mm), particles, and mean speed of the fluid and of the exact flow
  // (mm/s), so that a level's error can be placed (beside a wall or in the bulk).
  struct Bin {
    double at_mm = 0;
    std::size_t particles = 0;
    double speed_mm_s = 0, exact_speed_mm_s = 0;
  };
  std::vector<Bin> profile;

  nlohmann::json to_json() const;
};

// The scene of a case at one resolution, as user JSON (defaults filled by scene::resolve).
nlohmann::json case_scene(Case flow, double dp_mm, scene::WallModel wall_model);

// Resolutions run when --dp is not given, coarsest first.
std::vector<double> default_ladder(Case flow);

// Runs the case and compares with the analytic solution at the end time. with: a JSON merge patch
// (RFC 7386) of the case's scene, to measure what a setting does to the error (for example the
// wall background pressure); empty = the case as it is.
CaseResult run_case(Case flow, double dp_mm, scene::WallModel wall_model,
                    const nlohmann::json& with = nlohmann::json::object());

}  // namespace twinmix::validation
