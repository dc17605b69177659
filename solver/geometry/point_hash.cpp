#include "solver/geometry/point_hash.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace twinmix::geometry {
namespace {

// Cell indices along x and y stay far inside this (the extruder is a few hundred cells across).
constexpr std::int64_t kCellsPerAxis = 1 << 20;

}  // namespace

PointHash::PointHash(double cell_m, double periodic_length_m)
    : cell_m_(cell_m), length_m_(periodic_length_m) {
  if (!(cell_m > 0 && periodic_length_m > 0)) throw std::invalid_argument("PointHash: bad sizes");
  cells_z_ = std::max<std::int64_t>(1, static_cast<std::int64_t>(std::floor(length_m_ / cell_m_)));
  cell_z_m_ = length_m_ / cells_z_;
}

std::int64_t PointHash::cell_index(double v) const {
  return static_cast<std::int64_t>(std::floor(v / cell_m_)) + kCellsPerAxis / 2;
}

std::int64_t PointHash::key(std::int64_t i, std::int64_t j, std::int64_t k) const {
  k = ((k % cells_z_) + cells_z_) % cells_z_;
  return (i * kCellsPerAxis + j) * cells_z_ + k;
}

double PointHash::dz(double a, double b) const {
  const double d = a - b;
  return d - length_m_ * std::nearbyint(d / length_m_);
}

std::size_t PointHash::insert(const Eigen::Vector3d& p) {
  const auto k = static_cast<std::int64_t>(std::floor(p.z() / cell_z_m_));
  cells_[key(cell_index(p.x()), cell_index(p.y()), k)].push_back(
      static_cast<std::uint32_t>(points_.size()));
  points_.push_back(p);
  return points_.size() - 1;
}

template <class F>
void PointHash::visit(const Eigen::Vector3d& p, double radius_m, F&& f) const {
  const auto reach = static_cast<std::int64_t>(std::ceil(radius_m / cell_m_));
  const auto reach_z = std::min<std::int64_t>(
      static_cast<std::int64_t>(std::ceil(radius_m / cell_z_m_)), (cells_z_ - 1) / 2);
  const std::int64_t ci = cell_index(p.x()), cj = cell_index(p.y());
  const auto ck = static_cast<std::int64_t>(std::floor(p.z() / cell_z_m_));
  for (std::int64_t i = ci - reach; i <= ci + reach; ++i) {
    for (std::int64_t j = cj - reach; j <= cj + reach; ++j) {
      for (std::int64_t k = ck - reach_z; k <= ck + reach_z; ++k) {
        auto it = cells_.find(key(i, j, k));
        if (it == cells_.end()) continue;
        for (std::uint32_t index : it->second) {
          const Eigen::Vector3d& q = points_[index];
          const double d =
              std::sqrt((p.x() - q.x()) * (p.x() - q.x()) + (p.y() - q.y()) * (p.y() - q.y()) +
                        dz(p.z(), q.z()) * dz(p.z(), q.z()));
          f(index, d);
        }
      }
    }
  }
}

bool PointHash::any_within(const Eigen::Vector3d& p, double radius_m) const {
  bool found = false;
  visit(p, radius_m, [&](std::uint32_t, double d) { found = found || d < radius_m; });
  return found;
}

double PointHash::nearest_distance(std::size_t i, double max_radius_m) const {
  double best = max_radius_m;
  visit(points_[i], max_radius_m, [&](std::uint32_t j, double d) {
    if (j != i) best = std::min(best, d);
  });
  return best;
}

double PointHash::distance_to_nearest(const Eigen::Vector3d& p, double max_radius_m) const {
  double best = max_radius_m;
  visit(p, max_radius_m, [&](std::uint32_t, double d) { best = std::min(best, d); });
  return best;
}

}  // namespace twinmix::geometry
