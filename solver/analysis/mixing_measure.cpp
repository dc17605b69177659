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
  if (field.colour.size() != n)
    throw std::invalid_argument("mixing measure: one colour per particle");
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
double mixing_value(const double* local_counts, const std::vector<double>& unit_global,
                    double m_min) {
  double dot = 0, norm2 = 0;
  for (std::size_t k = 0; k < unit_global.size(); ++k) {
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

std::vector<VolumeMixing> local_mixing_volumes(const sph::Particles& ps,
                                               const sph::NeighbourGrid& grid,
                                               const std::vector<std::uint8_t>& member,
                                               int volumes) {
  if (volumes < 1 || volumes > kMaxVolumes)
    throw std::invalid_argument("mixing measure: 1 to 8 volumes");
  if (member.size() != ps.size())
    throw std::invalid_argument("mixing measure: one mask per particle");
  const std::size_t n = ps.size();
  std::vector<std::vector<double>> s_g(volumes);
  std::vector<double> m_min(volumes);
  std::vector<VolumeMixing> out(volumes);
  for (int k = 0; k < volumes; ++k) {
    double in = 0;
    for (std::uint8_t bits : member) in += (bits >> k) & 1;
    s_g[k] = unit_ratio({double(n) - in, in});
    m_min[k] = mixing_minimum(s_g[k]);
  }
  std::vector<std::uint32_t> any;
  for (std::size_t i = 0; i < n; ++i) {
    if (member[i]) any.push_back(static_cast<std::uint32_t>(i));
  }
  std::vector<std::vector<double>> m(volumes, std::vector<double>(n));
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t a = 0; a < any.size(); ++a) {
    const std::size_t i = any[a];
    int in[kMaxVolumes] = {};
    int total = 1;  // the particle itself
    for (int k = 0; k < volumes; ++k) in[k] = (member[i] >> k) & 1;
    grid.for_each_neighbour(ps, i, [&](std::size_t j, double, double, double, double) {
      ++total;
      const std::uint8_t bits = member[j];
      for (int k = 0; k < volumes; ++k) in[k] += (bits >> k) & 1;
    });
    for (int k = 0; k < volumes; ++k) {
      if (!((member[i] >> k) & 1)) continue;
      const double counts[2] = {double(total - in[k]), double(in[k])};
      m[k][i] = mixing_value(counts, s_g[k], m_min[k]);
    }
  }
  for (int k = 0; k < volumes; ++k) {
    for (std::uint32_t i : any) {
      if ((member[i] >> k) & 1) out[k].at.push_back(i), out[k].m.push_back(m[k][i]);
    }
  }
  return out;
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
