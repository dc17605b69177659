// SPH interpolation on a plane section and its SVG picture.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "solver/analysis/plane_sampling.h"
#include "solver/analysis/section_picture.h"
#include "tests/analysis/lattice.h"

using namespace twinmix;

namespace {

constexpr double kDp = 1e-3;

}  // namespace

TEST(PlaneSampling, ReproducesConstantAndLinearFieldsInsideTheFluid) {
  // A lattice open along x and y (its edges are fluid boundaries), periodic in z.
  const int n = 16;
  const test_lattice::Lattice l = test_lattice::cube(n, kDp, {false, false, true}, 0.1);
  const sph::CubicSplineKernel kernel(1.5 * kDp);
  const std::size_t np = l.particles.size();
  std::vector<double> one(np, 1.0), linear(np);
  const double slope = 3.0;  // per m
  for (std::size_t i = 0; i < np; ++i) linear[i] = slope * l.particles.x[i] + 0.2;

  analysis::PlaneGrid g;
  g.z_m = 0.3 * kDp;  // near the periodic boundary in z: images must contribute
  g.x0_m = -5 * kDp, g.y0_m = -5 * kDp, g.spacing_m = 0.7 * kDp;
  g.nx = g.ny = int((n + 10) * kDp / g.spacing_m);
  const analysis::PlaneSample s =
      analysis::sample_plane(g, l.particles, l.domain, kernel, {&one, &linear});

  int inside = 0, outside = 0;
  for (int j = 0; j < g.ny; ++j) {
    for (int i = 0; i < g.nx; ++i) {
      const std::size_t p = std::size_t(j) * g.nx + i;
      const double x = g.x(i), y = g.y(j);
      const double edge = std::min({x, y, n * kDp - x, n * kDp - y});
      if (edge > 3 * kDp) {  // more than 2h inside the fluid
        ++inside;
        // About 1 (a few % off on the jittered lattice), far above the fluid threshold 0.5.
        EXPECT_NEAR(s.kernel_sum[p], 1, 0.1);
        EXPECT_NEAR(s.fields[0][p], 1, 1e-12);
        // Shepard interpolation of a linear field errs by the kernel's first moment on the
        // jittered lattice: a small fraction of h times the slope.
        EXPECT_NEAR(s.fields[1][p], slope * x + 0.2, 0.05 * slope * 1.5 * kDp);
      } else if (edge < -2 * kDp) {  // beyond the support outside the fluid
        ++outside;
        EXPECT_TRUE(std::isnan(s.fields[0][p]));
      }
    }
  }
  EXPECT_GT(inside, 50);
  EXPECT_GT(outside, 50);
}

TEST(SectionPicture, SvgHasCellsArrowsColourBarAndUnits) {
  analysis::HeatMap m;
  m.title = "in-plane velocity, z = 10.00 mm";
  m.unit = "in-plane speed (mm/s)";
  m.nx = 40, m.ny = 20, m.spacing_mm = 0.75;
  m.values.resize(800), m.arrow_u.resize(800), m.arrow_v.resize(800);
  for (int p = 0; p < 800; ++p) {
    m.values[p] = p % 40 < 5 ? NAN : p * 0.01;
    m.arrow_u[p] = 1, m.arrow_v[p] = 0.5;
  }
  m.lo = 0, m.hi = 8;
  const std::string svg = analysis::render_svg(m);
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_NE(svg.find("in-plane speed (mm/s)"), std::string::npos);
  EXPECT_NE(svg.find("x (mm)"), std::string::npos);
  EXPECT_NE(svg.find("<line"), std::string::npos);
  // The lowest of the 64 colour levels: in the colour bar and in the cells of values near 0.
  const std::string lowest = analysis::scale_colour(analysis::ColourScale::Sequential, 0.5 / 64);
  std::size_t uses = 0;
  for (std::size_t at = svg.find(lowest); at != std::string::npos; at = svg.find(lowest, at + 1))
    ++uses;
  EXPECT_GE(uses, 2u);
  EXPECT_EQ(analysis::scale_colour(analysis::ColourScale::Sequential, 0), "#440154");
  EXPECT_EQ(analysis::scale_colour(analysis::ColourScale::Diverging, 0.5), "#f7f7f7");
}
