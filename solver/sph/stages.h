// The stages of one SPH time step; simulation.cpp calls them in order.
#pragma once

#include <vector>

#include "solver/sph/constants.h"
#include "solver/sph/neighbour_list.h"
#include "solver/sph/pair_records.h"
#include "solver/sph/particles.h"
#include "solver/sph/rigid_motion.h"
#include "solver/sph/wall_kinematics.h"

namespace twinmix::sph {

// What the pair passes read of the particles that take part (fluid and, where the walls act as
// dummy particles, wall), prepared once per pass: each one's record (pair_records.h) and the mass
// the pair terms weigh it with. Scratch that a simulation keeps.
struct PairFields {
  std::vector<PairRecord> records;
  std::vector<float> mass;     // of particles mass_from, mass_from + 1, ...
  std::size_t mass_from = 0;   // n_fluid where the fluid's mass is one (RecordSource::uniform_m)
  std::vector<float> hydrostatic_scale;  // (rho / rho0)^(2 - gamma), for (D1); only with a body force
};

// Accelerations of the fluid particles, written into the given arrays (size n_fluid).
struct Rates {
  std::vector<double> ax, ay, az;
  void resize(std::size_t n) { ax.resize(n), ay.resize(n), az.resize(n); }
};

// Places every wall particle by its body's rigid motion at the kinematics' time (moving walls):
// position, velocity and normal. Wall positions are never integrated.
void move_walls(Particles& ps, const WallKinematics& walls, const Domain& domain);

// Holds every wall particle still where it is: its velocity zero (the settled start,
// Simulation::settle, with WallKinematics() for the walls' acceleration and surface velocity).
void hold_walls_still(Particles& ps);

// Pressure from density by the equation of state, eq. (4), for the fluid particles.
void update_pressure(Particles& ps, const Constants& k);

// Continuity (3) for every fluid particle at the mid-step separations r_ab - dt/2 v_ab, with the
// (half-step) velocities the particles hold: the density rate of the midpoint rule.
void compute_density_rate(const Particles& ps, const NeighbourList& list, const Constants& k,
                          double dt, std::vector<double>& drho, PairFields& scratch);
inline void compute_density_rate(const Particles& ps, const NeighbourList& list, const Constants& k,
                                 double dt, std::vector<double>& drho) {
  PairFields scratch;
  compute_density_rate(ps, list, k, dt, drho, scratch);
}

// Momentum (6) for every fluid particle, with the walls of the chosen model (walls.h), after the
// model's own work on the wall particles (the Adami extrapolation, with the walls' kinematics;
// the walls' ghost velocities are left in scratch's records).
void compute_fluid_rates(Particles& ps, const NeighbourList& list, const Constants& k,
                         const WallKinematics& walls, Rates& out, PairFields& scratch);
inline void compute_fluid_rates(Particles& ps, const NeighbourList& list, const Constants& k,
                                const WallKinematics& walls, Rates& out) {
  PairFields scratch;
  compute_fluid_rates(ps, list, k, walls, out, scratch);
}
// The same momentum pass, each fluid particle's new rate a_new used as soon as it is summed by
// the time step's corrector: v += half_dt (a_new - a) (skipped where half_dt is 0), then a = a_new.
// The same bits as compute_fluid_rates then the corrector, without an array of new rates.
void compute_fluid_rates_and_correct(Particles& ps, const NeighbourList& list, const Constants& k,
                                     const WallKinematics& walls, double half_dt, PairFields& scratch);

// Shepard filter of the density, a zeroth-order density reinitialisation (Colagrossi & Landrini
// 2003 use its first-order MLS form): rho_a = sum_b m_b W_ab / sum_b V_b W_ab over the fluid (a
// included) and, with Adami walls, the dummy particles (volume m_w / rho0, density the
// extrapolated one). Not in the paper: an option for coarse runs whose continuity density (3)
// drifts with the particles' packing (docs/physics.md). `scratch` holds the new densities until
// every particle has been filtered.
void filter_density_shepard(Particles& ps, const NeighbourList& list, const Constants& k,
                            std::vector<double>& scratch);

// Not in the paper (wall.push_out): a fluid particle more than kPushOutBeyond_dp spacings behind
// a wall surface, the tangent plane of its nearest wall particle w (depth d_w - (x - x_w) . n_w),
// is moved back onto that plane along n_w, and its velocity into the wall relative to the
// surface point's, (v - v_s) . n_w < 0, is removed. Returns how many particles were moved.
// The nearest wall particle is sought within dp, as analysis::WallPenetration does: a particle
// behind the surface and in front of the deepest layer is within 0.9 dp of a layer's particle,
// while over a wider reach the tangent plane of a flank particle beside a convex edge (the tip of
// a helical flight) puts particles of the free space 1-2 dp "behind" it (docs/physics.md).
// A particle beside the step between two kneading discs lies up to 0.13 dp behind the tangent
// plane of a nearest wall particle on the next disc while in the free space
// (analysis::kInsideToleranceDp): the quarter spacing leaves it alone.
constexpr double kPushOutBeyond_dp = 0.25;
std::size_t push_fluid_out_of_walls(Particles& ps, const NeighbourList& list,
                                    const WallKinematics& walls, double dp_m);

// Time step: eq. (7) with the acceleration criterion k sqrt(h / |a|max).
double stable_time_step(const Particles& ps, const Constants& k);
// Eq. (7) alone, at the smallest fluid density rho_min: dt = cfl h / (c + 2 xi mu / (h rho_min)).
double courant_time_step_s(const Constants& k, double rho_min_kg_m3);

}  // namespace twinmix::sph
