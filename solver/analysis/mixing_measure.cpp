#include "solver/analysis/mixing_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace twinmix::analysis {
namespace {

// Relative widening of the search radius so that pairs at exactly L are inside.
constexpr double kRadiusTieTolerance = 1e-9;

void check_field(const ColourField& field, std::size_t n) {
  if (field.colours < 2) throw std::invalid_argument("mixing measure: needs at least two colours");
  if (field.colour.size() != n) throw std::invalid_argument("mixing measure: one colour per particle");
}

}  // namespace

std::vector<double> unit_ratio(const std::vector<double>& counts) {
  double norm2 = 0;
  for (double c : counts) norm2 += c * c;
  std::vector<double> s(counts.size(), 0.0);
  if (norm2 == 0) return s;
  const double inv = 1 / std::sqrt(norm2);
  for (std::size_t k = 0; k < counts.size(); ++k) s[k] = counts[k] * inv;
  return s;
}

double mixing_minimum(const std::vector<double>& unit_global) {
  return *std::min_element(unit_global.begin(), unit_global.end());
}

// Eq. (8) with s_g . s_g = 1.
double mixing_value(const std::vector<double>& local_counts, const std::vector<double>& unit_global,
                    double m_min) {
  double dot = 0, norm2 = 0;
  for (std::size_t k = 0; k < local_counts.size(); ++k) {
    dot += local_counts[k] * unit_global[k];
    norm2 += local_counts[k] * local_counts[k];
  }
  if (norm2 == 0) return std::numeric_limits<double>::quiet_NaN();
  return (dot / std::sqrt(norm2) - m_min) / (1 - m_min);
}

std::vector<double> global_unit_ratio(const ColourField& field) {
  check_field(field, field.colour.size());
  std::vector<double> counts(field.colours, 0.0);
  for (std::uint16_t c : field.colour) counts.at(c) += 1;
  return unit_ratio(counts);
}

double inclusive_radius(double length_m) { return length_m * (1 + kRadiusTieTolerance); }

std::vector<double> local_mixing(const sph::Particles& ps, const sph::NeighbourGrid& grid,
                                 const ColourField& field, const std::vector<std::uint32_t>& at) {
  check_field(field, ps.size());
  const std::vector<double> s_g = global_unit_ratio(field);
  const double m_min = mixing_minimum(s_g);
  std::vector<double> m(at.size());
#pragma omp parallel
  {
    std::vector<double> counts(field.colours);
#pragma omp for schedule(dynamic, 1024)
    for (std::size_t k = 0; k < at.size(); ++k) {
      const std::size_t i = at[k];
      std::fill(counts.begin(), counts.end(), 0.0);
      counts[field.colour[i]] = 1;  // the sub-region is centred on the particle itself
      grid.for_each_neighbour(ps, i, [&](std::size_t j, double, double, double, double) {
        counts[field.colour[j]] += 1;
      });
      m[k] = mixing_value(counts, s_g, m_min);
    }
  }
  return m;
}

double ordered_mean(const std::vector<double>& values) {
  if (values.empty()) return std::numeric_limits<double>::quiet_NaN();
  double sum = 0;
  for (double v : values) sum += v;
  return sum / static_cast<double>(values.size());
}

double mean_mixing(const sph::Particles& ps, const sph::Domain& domain, const ColourField& field,
                   const std::vector<std::uint32_t>& at, double length_m) {
  sph::NeighbourGrid grid;
  grid.build(ps, domain, inclusive_radius(length_m));
  return ordered_mean(local_mixing(ps, grid, field, at));
}

}  // namespace twinmix::analysis
