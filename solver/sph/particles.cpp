#include "solver/sph/particles.h"

#include <algorithm>
#include <stdexcept>
#include <type_traits>

namespace twinmix::sph {

void Particles::add_fluid(double px, double py, double pz, double m, double density) {
  if (n_fluid != size()) throw std::logic_error("fluid particles must be added before walls");
  x.push_back(px), y.push_back(py), z.push_back(pz);
  vx.push_back(0), vy.push_back(0), vz.push_back(0);
  rho.push_back(density), p.push_back(0), mass.push_back(m);
  id.push_back(static_cast<std::uint32_t>(size() - 1));
  ++n_fluid;
}

void Particles::add_wall(double px, double py, double pz, double nxw, double nyw, double nzw,
                         double m, double density, std::uint16_t body_index, double depth_m) {
  x.push_back(px), y.push_back(py), z.push_back(pz);
  vx.push_back(0), vy.push_back(0), vz.push_back(0);
  rho.push_back(density), p.push_back(0), mass.push_back(m);
  id.push_back(static_cast<std::uint32_t>(size() - 1));
  x0.push_back(px), y0.push_back(py), z0.push_back(pz);
  nx0.push_back(nxw), ny0.push_back(nyw), nz0.push_back(nzw);
  body.push_back(body_index);
  depth.push_back(depth_m);
}

void Particles::finalise() {
  ax.assign(n_fluid, 0), ay.assign(n_fluid, 0), az.assign(n_fluid, 0), drho.assign(n_fluid, 0);
  nx = nx0, ny = ny0, nz = nz0;
}

double Particles::uniform_fluid_mass() const {
  if (n_fluid == 0) return 0;
  for (std::size_t i = 1; i < n_fluid; ++i) {
    if (mass[i] != mass[0]) return 0;
  }
  return mass[0];
}

void Particles::reorder_fluid(const std::vector<std::uint32_t>& old_index) {
  auto permute = [&](auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    std::vector<T> moved(n_fluid);
    for (std::size_t k = 0; k < n_fluid; ++k) moved[k] = field[old_index[k]];
    std::copy(moved.begin(), moved.end(), field.begin());
  };
  for (auto* f : {&x, &y, &z, &vx, &vy, &vz, &rho, &p, &mass, &ax, &ay, &az, &drho}) permute(*f);
  permute(id);
}

}  // namespace twinmix::sph
