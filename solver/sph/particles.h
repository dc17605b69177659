// The particle set: structure-of-arrays fields, fluid particles first, wall particles after.
// SI units throughout (m, m/s, kg, Pa).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace twinmix::sph {

struct Particles {
  // All particles, fluid in [0, n_fluid), walls in [n_fluid, size()).
  std::vector<double> x, y, z;     // position, m
  std::vector<double> vx, vy, vz;  // velocity, m/s (walls: the prescribed rigid-body velocity)
  std::vector<double> rho;         // density, kg/m^3 (walls: extrapolated, Adami model)
  std::vector<double> p;           // pressure, Pa
  std::vector<double> mass;        // kg
  std::vector<std::uint32_t> id;   // identity at creation, kept through any reordering
  std::size_t n_fluid = 0;

  // Fluid only, index i < n_fluid.
  std::vector<double> ax, ay, az;  // acceleration at the current state, m/s^2
  std::vector<double> drho;        // density rate, kg/m^3/s

  // Walls only, index w = i - n_fluid. Their acceleration and surface velocity are computed when
  // a wall model asks (WallKinematics), the Adami ghost velocity goes into the momentum pass's
  // records: none is stored here.
  std::vector<double> x0, y0, z0;      // rest position of the wall particle in its body, m
  std::vector<double> nx0, ny0, nz0;   // rest unit normal, pointing into the fluid
  std::vector<double> nx, ny, nz;      // current unit normal
  std::vector<double> depth;           // rest distance below the wall surface along the normal, m
  std::vector<std::uint16_t> body;     // index of the rigid body the particle belongs to

  std::size_t size() const { return x.size(); }
  std::size_t n_wall() const { return size() - n_fluid; }
  bool is_fluid(std::size_t i) const { return i < n_fluid; }
  // The mass every fluid particle has, or 0 where they differ (or there is no fluid).
  double uniform_fluid_mass() const;

  void add_fluid(double px, double py, double pz, double m, double density);
  // depth_m: how far below the wall surface the particle sits, along its normal (0 on the surface).
  void add_wall(double px, double py, double pz, double nxw, double nyw, double nzw, double m,
                double density, std::uint16_t body_index, double depth_m = 0);
  // Resizes the per-kind arrays after all particles are added; fluid must be added first.
  void finalise();
  // Puts fluid particle old_index[k] at position k, for every fluid array (walls stay).
  void reorder_fluid(const std::vector<std::uint32_t>& old_index);

  // Calls f(name, array) for every array, in a fixed order: what a checkpoint stores to restore
  // the state bit for bit (solver/io/checkpoint.h). Works on const and non-const particles.
  template <class Self, class F>
  static void for_each_array(Self& ps, F&& f) {
    f("x", ps.x), f("y", ps.y), f("z", ps.z), f("vx", ps.vx), f("vy", ps.vy), f("vz", ps.vz);
    f("rho", ps.rho), f("p", ps.p), f("mass", ps.mass), f("id", ps.id);
    f("ax", ps.ax), f("ay", ps.ay), f("az", ps.az), f("drho", ps.drho);
    f("x0", ps.x0), f("y0", ps.y0), f("z0", ps.z0), f("nx0", ps.nx0), f("ny0", ps.ny0);
    f("nz0", ps.nz0), f("nx", ps.nx), f("ny", ps.ny), f("nz", ps.nz), f("depth", ps.depth);
    f("body", ps.body);
  }
};

}  // namespace twinmix::sph
