#include "solver/geometry/particle_packing.h"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "solver/sph/kernel_cubic_spline.h"
#include "solver/sph/neighbour_grid.h"
#include "solver/sph/neighbour_list.h"

namespace twinmix::geometry {
namespace {

constexpr double kClearance_dp = 0.5;     // the constraint sd >= dp/2
constexpr double kGradientStep_dp = 1e-3;  // one-sided differences of the signed distance
constexpr double kNewtonTolerance_dp = kPackingToleranceDp;  // sd this near dp/2 ends it

using Vec3 = Eigen::Vector3d;

struct KernelSums {
  std::vector<double> sum;                   // S_a
  std::vector<double> gx, gy, gz;            // grad S_a
};

KernelSums measure(const sph::Particles& ps, const sph::Domain& domain, double h,
                   double fluid_volume, double wall_volume, bool with_gradient) {
  const sph::CubicSplineKernel kernel(h);
  sph::NeighbourGrid grid;
  grid.build(ps, domain, kernel.support());
  sph::NeighbourList list;
  list.build(ps, grid, false);
  const sph::MinimumImage mi(domain);
  KernelSums out;
  const std::size_t n = ps.n_fluid;
  out.sum.assign(n, 0);
  if (with_gradient) out.gx.assign(n, 0), out.gy.assign(n, 0), out.gz.assign(n, 0);
  const double w0 = kernel.value(0);
#pragma omp parallel for schedule(static)
  for (std::size_t a = 0; a < n; ++a) {
    double s = fluid_volume * w0, gx = 0, gy = 0, gz = 0;
    auto pair = [&](std::uint32_t b, double V) {
      const double dx = mi(0, ps.x[a] - ps.x[b]), dy = mi(1, ps.y[a] - ps.y[b]),
                   dz = mi(2, ps.z[a] - ps.z[b]);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      if (r >= kernel.support()) return;
      s += V * kernel.value(r);
      const double F = V * kernel.gradient_factor(r);
      gx += F * dx, gy += F * dy, gz += F * dz;
    };
    for (std::uint32_t b : list.fluid_of(a)) pair(b, fluid_volume);
    for (std::uint32_t b : list.walls_of(a)) pair(b, wall_volume);
    out.sum[a] = s;
    if (with_gradient) out.gx[a] = gx, out.gy[a] = gy, out.gz[a] = gz;
  }
  return out;
}

Vec3 distance_gradient(const std::function<double(const Vec3&)>& sd, const Vec3& p, double s,
                       double step) {
  return Vec3(sd(p + Vec3(step, 0, 0)) - s, sd(p + Vec3(0, step, 0)) - s,
              sd(p + Vec3(0, 0, step)) - s) / step;
}

}  // namespace

std::vector<double> kernel_sums(const sph::Particles& ps, const sph::Domain& domain, double h,
                                double fluid_volume_m3, double wall_volume_m3) {
  return measure(ps, domain, h, fluid_volume_m3, wall_volume_m3, false).sum;
}

KernelSumSpread spread_of(std::vector<double> sums) {
  KernelSumSpread s;
  if (sums.empty()) return s;
  std::sort(sums.begin(), sums.end());
  const auto at = [&](double q) { return sums[std::size_t(q * double(sums.size() - 1) + 0.5)]; };
  s.min = sums.front(), s.p01 = at(0.01), s.median = at(0.5), s.p99 = at(0.99), s.max = sums.back();
  return s;
}

PackingReport pack_fluid(sph::Particles& ps, const sph::Domain& domain, double h, double dp,
                         double fluid_volume_m3, double wall_volume_m3,
                         const std::function<double(const Vec3&)>& sd,
                         const PackingOptions& options) {
  const auto start = std::chrono::steady_clock::now();
  PackingReport report;
  const std::size_t n = ps.n_fluid;
  const auto position = [&](std::size_t a) { return Vec3(ps.x[a], ps.y[a], ps.z[a]); };
  // sd at each particle's last evaluation, less how far it moved since: a lower bound on its
  // distance now (sd is 1-Lipschitz), so that sd is evaluated only where it may have fallen below
  // dp/2.
  std::vector<double> distance(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) distance[a] = sd(position(a));
  std::vector<double> bound = distance;
  std::vector<Vec3> normal(n, Vec3::Zero());
  const double clearance = kClearance_dp * dp, max_move = options.max_move_dp * dp;
  const double step = options.zeta * h * h;
  for (int it = 0; it < options.iterations; ++it) {
    const KernelSums k = measure(ps, domain, h, fluid_volume_m3, wall_volume_m3, true);
    if (it == 0) report.before = spread_of(k.sum);
    double moved2 = 0;
#pragma omp parallel for schedule(dynamic, 256) reduction(+ : moved2)
    for (std::size_t a = 0; a < n; ++a) {
      Vec3 move = -step * Vec3(k.gx[a], k.gy[a], k.gz[a]);
      const double length = move.norm();
      if (length > max_move) move *= max_move / length;
      Vec3 p = position(a) + move;
      p.z() = domain.wrap_position(2, p.z());
      double s = bound[a] - move.norm();
      const bool exact = s < clearance;
      // Back onto sd = dp/2 along the distance's gradient (Newton steps; the gradient of the last
      // step is kept, as a particle held against a wall stays beside the same surface).
      const auto project = [&](Vec3& q, double& sq) {
        for (int newton = 0; newton < 3 && sq < clearance; ++newton) {
          if (newton > 0 || normal[a].isZero()) {
            normal[a] = distance_gradient(sd, q, sq, kGradientStep_dp * dp);
            if (normal[a].squaredNorm() < 1e-6) return;
          }
          const Vec3& g = normal[a];
          Vec3 r = q + (clearance - sq) * g / g.squaredNorm();
          r.z() = domain.wrap_position(2, r.z());
          const double sr = sd(r);
          if (!(sr > sq)) {
            normal[a].setZero();  // a stale gradient: the next step computes it afresh
            continue;
          }
          q = r, sq = sr;
          if (sq >= clearance - kNewtonTolerance_dp * dp) return;
        }
      };
      if (exact) {
        s = sd(p);
        project(p, s);
        // Never nearer a wall than both dp/2 and where it was (a clearance narrower than dp keeps
        // its particles mid-way): if the relaxation's move is refused, the particle is projected
        // from where it stands instead.
        const double tolerance = kNewtonTolerance_dp * dp;
        if (s < std::min(clearance - tolerance, distance[a])) {
          p = position(a), s = sd(p);
          const double before = s;
          project(p, s);
          if (!(s > before)) continue;  // it stays
        }
        distance[a] = s;
      }
      const Vec3 delta = p - position(a);
      moved2 += delta.squaredNorm();
      bound[a] = exact ? s : bound[a] - std::sqrt(delta.squaredNorm());
      ps.x[a] = p.x(), ps.y[a] = p.y(), ps.z[a] = p.z();
    }
    report.final_rms_move_dp = std::sqrt(moved2 / double(std::max<std::size_t>(n, 1))) / dp;
    report.iterations = it + 1;
  }
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t a = 0; a < n; ++a) distance[a] = sd(position(a));
  for (std::size_t a = 0; a < n; ++a) report.inside_solid += distance[a] < 0;
  report.after = spread_of(measure(ps, domain, h, fluid_volume_m3, wall_volume_m3, false).sum);
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace twinmix::geometry
