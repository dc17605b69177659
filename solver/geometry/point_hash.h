// A uniform hash grid of points for spacing queries, periodic along z (SI units): used to keep
// wall particles apart while they are placed, and to measure their spacing.
#pragma once

#include <Eigen/Dense>
#include <cstdint>
#include <unordered_map>
#include <vector>

namespace twinmix::geometry {

class PointHash {
 public:
  // cell_m: the largest radius queried should not exceed it much (queries visit 27 cells per
  // cell of radius). periodic_length_m: the period along z (> 0).
  PointHash(double cell_m, double periodic_length_m);

  std::size_t insert(const Eigen::Vector3d& p);  // returns the point's index
  const std::vector<Eigen::Vector3d>& points() const { return points_; }
  // True when a stored point lies closer than radius_m to p (z taken periodically).
  bool any_within(const Eigen::Vector3d& p, double radius_m) const;
  // Distance from stored point i to its nearest other stored point, or max_radius_m when none is
  // nearer than that.
  double nearest_distance(std::size_t i, double max_radius_m) const;
  // Distance from any p to the nearest stored point, or max_radius_m when none is nearer.
  double distance_to_nearest(const Eigen::Vector3d& p, double max_radius_m) const;

 private:
  std::int64_t key(std::int64_t i, std::int64_t j, std::int64_t k) const;
  std::int64_t cell_index(double v) const;
  double dz(double a, double b) const;  // minimum-image z separation
  template <class F>
  void visit(const Eigen::Vector3d& p, double radius_m, F&& f) const;

  double cell_m_;
  double cell_z_m_;
  double length_m_;
  std::int64_t cells_z_;
  std::vector<Eigen::Vector3d> points_;
  std::unordered_map<std::int64_t, std::vector<std::uint32_t>> cells_;
};

}  // namespace twinmix::geometry
