#include "solver/analysis/mixing_measure.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace twinmix::analysis {
namespace {

// A pair within kTieBand L of r = L is a tie (a lattice puts many pairs there, docs/analysis.md)
// and counts half, whatever the rounding of its positions: the mean of counting it in and out.
constexpr double kTieBand = 1e-6;
constexpr double kTieWeight = 0.5;

// The weight of a neighbour at squared distance r2 for a grid of radius L (1 + kTieBand).
struct PairWeight {
  double inner2;  // (L (1 - kTieBand))^2
  explicit PairWeight(const sph::NeighbourGrid& grid) {
    const double length = grid.radius() / (1 + kTieBand);
    inner2 = std::pow(length * (1 - kTieBand), 2);
  }
  double operator()(double r2) const { return r2 < inner2 ? 1.0 : kTieWeight; }
};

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

double mixing_search_radius(double length_m) { return length_m * (1 + kTieBand); }

std::vector<double> local_mixing(const sph::Particles& ps, const sph::NeighbourGrid& grid,
                                 const ColourField& field, const std::vector<std::uint32_t>& at) {
  check_field(field, ps.size());
  const std::vector<double> s_g = global_unit_ratio(field);
  const double m_min = mixing_minimum(s_g);
  std::vector<double> m(at.size());
  const PairWeight weight(grid);
#pragma omp parallel
  {
    std::vector<double> counts(field.colours);
#pragma omp for schedule(dynamic, 1024)
    for (std::size_t k = 0; k < at.size(); ++k) {
      const std::size_t i = at[k];
      std::fill(counts.begin(), counts.end(), 0.0);
      counts[field.colour[i]] = 1;  // the sub-region is centred on the particle itself
      grid.for_each_neighbour(ps, i, [&](std::size_t j, double, double, double, double r2) {
        counts[field.colour[j]] += weight(r2);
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
  const PairWeight weight(grid);
#pragma omp parallel for schedule(dynamic, 1024)
  for (std::size_t a = 0; a < any.size(); ++a) {
    const std::size_t i = any[a];
    double in[kMaxVolumes] = {};
    double total = 1;  // the particle itself
    for (int k = 0; k < volumes; ++k) in[k] = (member[i] >> k) & 1;
    grid.for_each_neighbour(ps, i, [&](std::size_t j, double, double, double, double r2) {
      const double w = weight(r2);
      total += w;
      const std::uint8_t bits = member[j];
      for (int k = 0; k < volumes; ++k) in[k] += w * ((bits >> k) & 1);
    });
    for (int k = 0; k < volumes; ++k) {
      if (!((member[i] >> k) & 1)) continue;
      const double counts[2] = {total - in[k], in[k]};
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
  grid.build(ps, domain, mixing_search_radius(length_m));
  return ordered_mean(local_mixing(ps, grid, field, at));
}

}  // namespace twinmix::analysis
