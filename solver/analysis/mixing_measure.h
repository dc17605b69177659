// The mixing measure M(x) of the paper's eq. (8) (Robinson et al. 2008), read with colour-ratio
// vectors normalised to unit length (docs/paper-notes.md):
//   M = (s_L . s_g - M_min) / (s_g . s_g - M_min),  s = counts / |counts|,  s_g . s_g = 1,
// M_min = min_k s_g,k (the value of s_L . s_g for a sub-region of one colour). M is 0 where the
// sub-region holds one colour only and 1 where its colour ratio equals the global one.
#pragma once

#include <cstdint>
#include <vector>

#include "solver/sph/domain.h"
#include "solver/sph/neighbour_grid.h"
#include "solver/sph/particles.h"

namespace twinmix::analysis {

// One colour per particle of a set, in [0, colours); colours >= 2.
struct ColourField {
  std::vector<std::uint16_t> colour;
  int colours = 2;
};

// counts / |counts| (a zero vector stays zero).
std::vector<double> unit_ratio(const std::vector<double>& counts);

// M_min of eq. (8) for unit ratio vectors: the smallest component of the unit global ratio.
double mixing_minimum(const std::vector<double>& unit_global);

// Eq. (8) for one sub-region, from its colour counts (unit_global.size() of them).
double mixing_value(const double* local_counts, const std::vector<double>& unit_global,
                    double m_min);
inline double mixing_value(const std::vector<double>& local_counts,
                           const std::vector<double>& unit_global, double m_min) {
  return mixing_value(local_counts.data(), unit_global, m_min);
}

// The unit global ratio s_g of eq. (8) over every particle of the field.
std::vector<double> global_unit_ratio(const ColourField& field);

// The grid radius of the sub-regions of radius L: L widened by a relative 1e-6, the band in which
// a pair is a tie at r = L and counts half, whatever the rounding of its positions (a lattice
// at L = 3 dp puts 30 of a particle's 122 neighbours there).
double mixing_search_radius(double length_m);

// M at each particle listed in `at` (indices into `ps`), from the particles within L of it
// (grid built with mixing_search_radius(L); ties count half), itself included, periodic images
// found by the grid. `ps` and `field` hold the
// same particles in the same order; the grid was built on `ps`. Each particle gathers its own
// counts, so the result does not depend on the number of threads.
std::vector<double> local_mixing(const sph::Particles& ps, const sph::NeighbourGrid& grid,
                                 const ColourField& field, const std::vector<std::uint32_t>& at);

// Several tracked volumes at once, each with U = 2 (the volume and the rest of the fluid), as
// the paper's Volumes One and Two: one neighbour pass counts, around every particle that belongs
// to any volume, the particles of each volume. member[i] has bit k set when particle i is in
// volume k (k < kMaxVolumes). For each volume: its particles in index order and M at each, equal
// to local_mixing with that volume's two-colour field.
constexpr int kMaxVolumes = 8;

struct VolumeMixing {
  std::vector<std::uint32_t> at;
  std::vector<double> m;
};

std::vector<VolumeMixing> local_mixing_volumes(const sph::Particles& ps,
                                               const sph::NeighbourGrid& grid,
                                               const std::vector<std::uint8_t>& member,
                                               int volumes);

// The arithmetic mean, summed serially in order (NaN for an empty list).
double ordered_mean(const std::vector<double>& values);

// <M> over the particles `at` with length scale L: builds the grid and averages local_mixing.
double mean_mixing(const sph::Particles& ps, const sph::Domain& domain, const ColourField& field,
                   const std::vector<std::uint32_t>& at, double length_m);

}  // namespace twinmix::analysis
