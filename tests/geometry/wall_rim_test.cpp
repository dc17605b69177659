// The Adami dummy layers at the rims of the faces between staggered kneading discs. A fluid
// particle dp/2 in front of an impeller must see, through the kernel, about as much wall as the
// solid within the layers' depth really holds there: a hole in the layers draws the fluid in
// (docs/physics.md, "Walls"). Before the rows of each layer ended on their corner line, the worst
// points beside an exposed rim saw 0.56 of it (stagger 90 deg, dp = 3 mm).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "solver/geometry/extruder.h"
#include "solver/geometry/extruder_geometry.h"
#include "solver/geometry/extruder_particles.h"
#include "solver/sph/kernel_cubic_spline.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

constexpr double kMm = 1e-3;

// The kernel-weighted volume, sum_w dp^3 W(|p - x_w|), of every wall particle (at rest).
double particle_wall_volume(const sph::Particles& ps, const sph::CubicSplineKernel& k,
                            const Eigen::Vector3d& p, double dp, double L) {
  double sum = 0;
  for (std::size_t w = 0; w < ps.n_wall(); ++w) {
    Eigen::Vector3d d = p - Eigen::Vector3d(ps.x0[w], ps.y0[w], ps.z0[w]);
    d.z() -= L * std::round(d.z() / L);
    const double r = d.norm();
    if (r < k.support()) sum += k.value(r) * dp * dp * dp;
  }
  return sum;
}

// The same integral over the solid within `depth` of any body's surface (midpoint quadrature).
double exact_wall_volume(const ExtruderGeometry& g, const sph::CubicSplineKernel& k,
                         const Eigen::Vector3d& p, double dp, double depth) {
  const double step = dp / 6, reach = k.support();
  double sum = 0;
  for (double a = -reach + step / 2; a < reach; a += step) {
    for (double b = -reach + step / 2; b < reach; b += step) {
      for (double c = -reach + step / 2; c < reach; c += step) {
        const double r = std::sqrt(a * a + b * b + c * c);
        if (r >= reach) continue;
        const Eigen::Vector3d q = p + Eigen::Vector3d(a, b, c);
        bool in = false;
        for (int body = 0; body < kBodyCount && !in; ++body) {
          const double s = g.body_signed_distance(body, q, 0, depth + dp);
          in = s < 0 && s > -depth;
        }
        if (in) sum += k.value(r) * step * step * step;
      }
    }
  }
  return sum;
}

// The kneading block at stagger 90 deg (every face between its discs half exposed), dp = 3 mm.
struct StaggeredBlock {
  scene::Scene s = testing::resolved({{"geometry", {{"element", "kneading"}, {"stagger_deg", 90}}},
                                      {"resolution", {{"dp_mm", 3.0}}},
                                      {"wall", {{"model", "adami"}}}});
  ExtruderGeometry g{s};
  ExtruderParticles ep = build_extruder_particles(s);
  double dp = s.resolution.dp_mm * kMm, L = g.length_m();
};

TEST(AdamiLayers, CoverTheRimsOfTheFacesBetweenStaggeredDiscs) {
  const StaggeredBlock block;
  const scene::Scene& s = block.s;
  const ExtruderGeometry& g = block.g;
  const ExtruderParticles& ep = block.ep;
  const sph::Particles& ps = ep.setup.particles;
  const double dp = block.dp, L = block.L;
  const double depth = ep.wall_layer_depth_m.back() + dp / 2;  // the layers' cells reach this deep
  const sph::CubicSplineKernel k(s.resolution.h_over_dp * dp);
  // Points dp/2 in front of an impeller, within dp of a face plane (z = n disc widths), clear of
  // the other bodies: every rim, exposed (convex edge) and covered (concave corner).
  const double width = s.geometry.disc_width_mm * kMm;
  struct Point {
    Eigen::Vector3d p;
    double particles;
  };
  std::vector<Point> points;
  for (double z0 = 0; z0 < L - 1e-9; z0 += width) {
    for (double dz : {-dp / 2, dp / 2}) {
      const double z = z0 + dz < 0 ? z0 + dz + L : z0 + dz;
      for (double x = -55 * kMm; x <= 55 * kMm; x += dp / 3) {
        for (double y = -28 * kMm; y <= 28 * kMm; y += dp / 3) {
          const Eigen::Vector3d p(x, y, z);
          double nearest = 1e300, other = 1e300;
          int body = -1;
          for (int b = 0; b < kBodyCount; ++b) {
            const double d = g.body_signed_distance(b, p, 0, 4 * dp);
            if (d < nearest) other = nearest, nearest = d, body = b;
            else other = std::min(other, d);
          }
          if (body == kBarrelBody || std::abs(nearest - dp / 2) > 0.05 * dp || other < 2.5 * dp) continue;
          points.push_back({p, particle_wall_volume(ps, k, p, dp, L)});
        }
      }
    }
  }
  ASSERT_GT(points.size(), 100u);
  // The points with the least wall particle volume, against the solid they really face.
  std::sort(points.begin(), points.end(),
            [](const Point& a, const Point& b) { return a.particles < b.particles; });
  double worst = 1e300;
  for (std::size_t i = 0; i < 20; ++i) {
    const double ratio = points[i].particles / exact_wall_volume(g, k, points[i].p, dp, depth);
    worst = std::min(worst, ratio);
  }
  RecordProperty("worst_ratio", std::to_string(worst));
  // A missing row along a rim takes a third of the wall away (0.56 measured); the Cartesian
  // rows of a curved surface stay within 15 % of the exact volume.
  EXPECT_GT(worst, 0.8) << "lowest ratio of wall particle to solid kernel volume beside a rim";
}


// Under a covered rim (one disc's side standing on the next one's face: a concave edge seen from
// the fluid) the solid's layers round the edge as quarter circles of their depth about it
// (docs/physics.md, "Walls"). The side's rows end on the face's plane and the face's lattice ends
// on the rim, so until 2026-12-22 nothing sampled those quarters: a point of the solid there lay
// up to 1.48 dp from the nearest wall particle (measured by this test on that sampling), where a
// lattice of dp leaves at most 0.87 dp, and fluid at dp 1 mm entered the solid there
// (docs/reliability.md). Every point of the solid between the first and the last layer under such a
// rim must have a wall particle within 1 dp.
TEST(AdamiLayers, FillTheSolidUnderTheCoveredRims) {
  const StaggeredBlock block;
  const scene::Scene& s = block.s;
  const ExtruderGeometry& g = block.g;
  const ExtruderParticles& ep = block.ep;
  const sph::Particles& ps = ep.setup.particles;
  const double dp = block.dp, L = block.L;
  const double first = ep.wall_layer_depth_m.front(), last = ep.wall_layer_depth_m.back();
  const double width = s.geometry.disc_width_mm * kMm;
  const Impeller& imp = g.impeller(1);
  double worst = 0;
  std::size_t points = 0;
  for (double z0 = width; z0 < L - 1e-9; z0 += width) {  // the faces inside the block
    for (double dz = -last + dp / 8; dz < last; dz += dp / 4) {
      const double z = z0 + dz, z_across = z0 - (dz > 0 ? dp / 2 : -dp / 2);
      for (double x = -5 * kMm; x <= 50 * kMm; x += dp / 4) {
        for (double y = -28 * kMm; y <= 28 * kMm; y += dp / 4) {
          const Vec2 q(x, y);
          // In the solid of both slices, within the layers' depth of the slice across the face's
          // side: under a covered rim.
          const double across = imp.slice_signed_distance(q, z_across, 0);
          if (!(imp.slice_signed_distance(q, z, 0) < 0 && across < 0 && across > -last)) continue;
          const Eigen::Vector3d p(x, y, z);
          const double depth = -imp.signed_distance(p, 0, 4 * dp);
          if (depth < first || depth > last) continue;
          double nearest2 = 1e300;
          for (std::size_t w = 0; w < ps.n_wall(); ++w) {
            if (ps.body[w] != kLeftImpellerBody + 1) continue;
            Eigen::Vector3d d = p - Eigen::Vector3d(ps.x0[w], ps.y0[w], ps.z0[w]);
            d.z() -= L * std::round(d.z() / L);
            nearest2 = std::min(nearest2, d.squaredNorm());
          }
          ++points;
          worst = std::max(worst, std::sqrt(nearest2) / dp);
        }
      }
    }
  }
  ASSERT_GT(points, 100u);
  RecordProperty("worst_nearest_dp", std::to_string(worst));
  RecordProperty("points", std::to_string(points));
  EXPECT_LT(worst, 1.0) << "farthest point of the solid under a covered rim from its nearest wall "
                           "particle, in dp, over " << points << " points";
}

}  // namespace
}  // namespace twinmix::geometry
