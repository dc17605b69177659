// The validation cases of `twinmix validate`: analytic flows run with the full solver, reported as
// error against run time.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/scene/scene.h"

namespace twinmix::validation {

// The analytic flows, by the word `twinmix validate` takes.
enum class Case { Poiseuille, Couette, TaylorCouette, Annulus };
NLOHMANN_JSON_SERIALIZE_ENUM(Case, {{Case::Poiseuille, "poiseuille"},
                                    {Case::Couette, "couette"},
                                    {Case::TaylorCouette, "taylor-couette"},
                                    {Case::Annulus, "annulus"}})
inline constexpr Case kCases[] = {Case::Poiseuille, Case::Couette, Case::TaylorCouette,
                                  Case::Annulus};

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
  int threads = 1;

  nlohmann::json to_json() const;
};

// The scene of a case at one resolution, as user JSON (defaults filled by scene::resolve).
nlohmann::json case_scene(Case flow, double dp_mm, scene::WallModel wall_model);

// Resolutions run when --dp is not given, coarsest first.
std::vector<double> default_ladder(Case flow);

// Runs the case and compares with the analytic solution at the end time.
CaseResult run_case(Case flow, double dp_mm, scene::WallModel wall_model);

}  // namespace twinmix::validation
