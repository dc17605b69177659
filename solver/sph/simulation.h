// One SPH run: the particle state and the time step of the paper's formulation.
#pragma once

#include <optional>

#include <string>

#include "solver/scene/scene.h"
#include "solver/sph/constants.h"
#include "solver/sph/neighbour_grid.h"
#include "solver/sph/neighbour_list.h"
#include "solver/sph/setup.h"
#include "solver/sph/stages.h"

namespace twinmix::sph {

class Simulation {
 public:
  Simulation(const scene::Scene& scene, Setup setup);

  // Advances one time step, never past t_stop (so outputs fall on exact times).
  void step(double t_stop);

  // The settled start (docs/physics.md): before t = 0 the fluid moves under its own forces for
  // duration_s, the walls held at rest where they are at t = 0 and the fluid's velocity damped
  // by exp(-dt / damping_s) each step; then the fluid is put at rest and the clock at t = 0,
  // step 0, with the walls as at t = 0. Returns the steps it took.
  std::size_t settle(double duration_s, double damping_s);

  // Continues from a saved state of the same scene (a checkpoint, solver/io/checkpoint.h): the
  // particles as they were after step `steps` at time_s. Throws std::invalid_argument when an
  // array's length differs from this simulation's (another scene or resolution), and
  // ParticlesSpreadTooFar when its particles have (grid() is rebuilt at the restored positions).
  void restore(Particles state, double time_s, std::size_t steps, double last_dt);

  double time() const { return time_s_; }
  std::size_t steps() const { return steps_; }
  double last_dt() const { return last_dt_; }
  const Particles& particles() const { return particles_; }
  const Domain& domain() const { return setup_.domain; }
  // The cell grid of the particles at their current positions (radius 2h), for analyses that
  // search near a particle.
  const NeighbourGrid& grid() const { return grid_; }
  const Constants& constants() const { return constants_; }
  const Setup& setup() const { return setup_; }
  const NeighbourList& neighbours() const { return neighbours_; }

 private:
  // The grid and the step's neighbour list at the current positions (fluid re-sorted now and then).
  // The walls as at t = 0, the neighbours, pressures and accelerations at the current state.
  void place_at_time_zero();
  // One step of length dt; the walls are placed at wall_time_s (none: they stay where they are).
  void advance(double dt, std::optional<double> wall_time_s);
  void find_neighbours();
  void build_neighbour_list();  // the grid and the list at the current positions
  void integrate_density(double dt);    // continuity (3) with the half-step velocity
  // True on every physics.density_filter_every_steps-th step (never when it is 0).
  bool density_filter_due() const {
    const int every = constants_.density_filter_every_steps;
    return every > 0 && (steps_ + 1) % std::size_t(every) == 0;
  }
  // walls (adami) -> momentum (6) -> v_{n+1} = v* + dt/2 (a_{n+1} - a_n), particle by particle
  void accelerate_and_correct(double half_dt);
  void kick(double dt);                 // v += dt a (fluid)
  void drift(double dt);
  void scale_fluid_velocity(double factor);  // v *= factor (fluid)  // x += dt v (fluid), wrapped into the periodic box
  // Stores the fluid in cell order so that neighbours are near in memory; particles keep their id.
  void sort_fluid_by_cell();

  static constexpr std::size_t kReorderEverySteps = 20;
  // A grid cell (2h across) holding more than this many times the fluid particles of a uniform
  // fluid at spacing dp stops the step (sph::ParticlesCrowded): a collapse, 8 times the
  // density, whose lists would otherwise grow as the crowd squared until the memory runs out.
  static constexpr double kMostCompression = 8;
  std::size_t most_fluid_per_cell() const;

  Setup setup_;  // bodies and domain; its particles are moved into particles_
  WallKinematics walls_;  // the walls' motion at the time they were last placed (still: settling)
  Particles particles_;
  Constants constants_;
  NeighbourGrid grid_;
  NeighbourList neighbours_;  // every pass of the step reads it
  PairFields pair_fields_;  // scratch of the pair passes
  std::vector<double> filtered_rho_;  // scratch of the density filter
  double time_s_ = 0;
  double last_dt_ = 0;
  std::size_t steps_ = 0;
};

}  // namespace twinmix::sph
