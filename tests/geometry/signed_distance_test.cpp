// The exact 3D signed distance of the impellers against brute force: the distance to densely
// sampled surfaces (screws) and to each disc as a separate prism (kneading blocks).
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "solver/geometry/extruder_geometry.h"
#include "tests/geometry/scenes.h"

namespace twinmix::geometry {
namespace {

using testing::paper;
using testing::resolved;
constexpr double kMm = 1e-3;

std::vector<Vec2> profile_samples(const BooyProfile& p, double spacing) {
  std::vector<Vec2> pts;
  for (const Arc& a : p.arcs()) {
    const int n = static_cast<int>(std::ceil(a.length() / spacing));
    for (int i = 0; i < n; ++i) pts.push_back(a.point(a.start_rad + a.sweep_rad * i / n));
  }
  return pts;
}

// Brute-force distance from p to the swept side surface of an impeller over z' in [lo, hi]:
// the profile samples turned to the slice angle of every sampled z'.
double sampled_side_distance(const Impeller& imp, const std::vector<Vec2>& profile,
                             const Eigen::Vector3d& p, double lo, double hi, double dz) {
  double best = 1e300;
  for (double z = lo; z <= hi; z += dz) {
    const double phi = imp.slice_angle_rad(z, 0);
    const double c = std::cos(phi), s = std::sin(phi), ddz = (p.z() - z) * (p.z() - z);
    for (const Vec2& q : profile) {
      const double x = imp.axis().x() + c * q.x() - s * q.y() - p.x();
      const double y = imp.axis().y() + s * q.x() + c * q.y() - p.y();
      best = std::min(best, x * x + y * y + ddz);
    }
  }
  return std::sqrt(best);
}

TEST(ImpellerSignedDistance, ScrewMatchesSampledHelicalSurface) {
  const ExtruderGeometry g(paper("screw", 1.5));
  const Impeller& imp = g.impeller(0);
  const double ds = 0.05 * kMm, dz = 0.015 * kMm;
  const auto profile = profile_samples(imp.profile(), ds);
  const double k = 2 * M_PI / (50 * kMm);
  // A point of the surface is within half a sample cell's perimeter of a sample.
  const double bound = 0.5 * (ds + dz * std::hypot(1.0, k * 25 * kMm));
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-1, 1), uz(0, g.length_m());
  int tested = 0;
  while (tested < 60) {
    const Eigen::Vector3d p(imp.axis().x() + 27 * kMm * u(rng), 27 * kMm * u(rng), uz(rng));
    const double slice = imp.slice_signed_distance(Vec2(p.x(), p.y()), p.z(), 0);
    if (std::abs(slice) > 6 * kMm) continue;
    ++tested;
    const double sd = imp.signed_distance(p, 0);
    EXPECT_EQ(sd < 0, slice < 0);
    EXPECT_LE(std::abs(sd), std::abs(slice) + 1e-12);  // the plane's distance bounds it
    // The periodic images of the surface are sampled by going past the ends.
    const double bf =
        sampled_side_distance(imp, profile, p, p.z() - 6.5 * kMm, p.z() + 6.5 * kMm, dz);
    EXPECT_LE(std::abs(sd), bf + 1e-9) << p.transpose();
    EXPECT_LE(bf - std::abs(sd), bound) << p.transpose();
  }
}

// Outside a stack of discs the distance to their union is the least distance to any one disc;
// a disc is the profile extruded over [z0, z1], whose exact distance combines the plane's and z's.
double prism_distance(const Impeller& imp, const AxialPiece& piece, const Eigen::Vector3d& p,
                      double shift) {
  const double d2 = imp.profile().signed_distance(
      rotate(Vec2(p.x(), p.y()) - imp.axis(), -(piece.phase0_rad + imp.phase_offset_rad())));
  const double dz = std::max(piece.z0_m + shift - p.z(), p.z() - piece.z1_m - shift);
  return std::hypot(std::max(d2, 0.0), std::max(dz, 0.0)) + std::min(std::max(d2, dz), 0.0);
}

void expect_discs_match_prisms(const scene::Scene& s) {
  const ExtruderGeometry g(s);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-1, 1), uz(0, g.length_m());
  for (int i = 0; i < 2; ++i) {
    const Impeller& imp = g.impeller(i);
    int tested = 0;
    while (tested < 300) {
      const Eigen::Vector3d p(imp.axis().x() + 27 * kMm * u(rng), 27 * kMm * u(rng), uz(rng));
      double exact = 1e300;
      for (const AxialPiece& piece : imp.layout().pieces()) {
        for (int image = -1; image <= 1; ++image) {
          exact = std::min(exact, prism_distance(imp, piece, p, image * g.length_m()));
        }
      }
      if (exact <= 0) continue;  // inside: the union is not the least of the prisms there
      ++tested;
      ASSERT_NEAR(imp.signed_distance(p, 0), exact, 1e-12) << p.transpose();
    }
  }
}

TEST(ImpellerSignedDistance, KneadingBlockIsTheUnionOfItsDiscs) {
  expect_discs_match_prisms(paper("kneading", 1.5));
  expect_discs_match_prisms(
      resolved({{"geometry", {{"element", "kneading"}, {"stagger_deg", -30}}}}));
  expect_discs_match_prisms(
      resolved({{"geometry", {{"element", "kneading"}, {"stagger_deg", 90}}}}));
}

// At the join of the Figure 2 impeller's first screw and its kneading block: the least of the
// distances to the sampled screw side (with its end face, which the first disc continues) and to
// the first disc.
TEST(ImpellerSignedDistance, CombinedImpellerAtAScrewKneadingJoin) {
  const ExtruderGeometry g(paper("combined", 1.5));
  const Impeller& imp = g.impeller(1);
  const AxialPiece& screw = imp.layout().pieces()[0];
  const AxialPiece& disc = imp.layout().pieces()[1];
  ASSERT_NE(screw.twist_rad_m, 0);
  ASSERT_EQ(disc.twist_rad_m, 0);
  const double join = screw.z1_m;
  const double ds = 0.05 * kMm, dz = 0.015 * kMm;
  const auto profile = profile_samples(imp.profile(), ds);
  const double bound = 0.5 * (ds + dz * std::hypot(1.0, screw.twist_rad_m * 25 * kMm));
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  int tested = 0;
  while (tested < 40) {
    const Eigen::Vector3d p(imp.axis().x() + 27 * kMm * u(rng), 27 * kMm * u(rng),
                            join + 4 * kMm * u(rng));
    const double to_disc = prism_distance(imp, disc, p, 0);
    if (to_disc <= 0 || imp.slice_signed_distance(Vec2(p.x(), p.y()), p.z(), 0) <= 0) continue;
    if (imp.signed_distance(p, 0) > 4 * kMm) continue;
    ++tested;
    // The screw's end face at the join lies inside the disc's start face: the disc covers it.
    const double to_screw = sampled_side_distance(imp, profile, p, join - 10 * kMm, join, dz);
    const double bf = std::min(to_disc, to_screw);
    const double sd = imp.signed_distance(p, 0);
    EXPECT_LE(sd, bf + 1e-9) << p.transpose();
    EXPECT_LE(bf - sd, bound) << p.transpose();
  }
}

// At time t the impeller stands turned by its motion's angle (the spin-up of sph::RigidMotion).
TEST(ImpellerSignedDistance, TurnsRigidlyWithTheImpeller) {
  const ExtruderGeometry g(paper("screw", 1.5));
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> u(-1, 1), uz(0, g.length_m());
  const double t = 1.3;  // after the default spin-up of 1 s
  for (int i = 0; i < 2; ++i) {
    const Impeller& imp = g.impeller(i);
    for (int n = 0; n < 50; ++n) {
      const Eigen::Vector3d p(imp.axis().x() + 27 * kMm * u(rng), 27 * kMm * u(rng), uz(rng));
      const Vec2 back = imp.axis() + rotate(Vec2(p.x(), p.y()) - imp.axis(), -imp.turn_angle_rad(t));
      EXPECT_NEAR(imp.signed_distance(p, t), imp.signed_distance({back.x(), back.y(), p.z()}, 0),
                  1e-12);
    }
  }
}

TEST(ExtruderSignedDistance, IsTheNearestWallOfAnyBody) {
  const ExtruderGeometry g(paper("combined", 1.5));
  std::mt19937 rng(19);
  std::uniform_real_distribution<double> ux(-50 * kMm, 50 * kMm), uy(-30 * kMm, 30 * kMm),
      uz(0, g.length_m());
  for (int n = 0; n < 300; ++n) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    double expected = 1e300;
    for (int b = 0; b < kBodyCount; ++b)
      expected = std::min(expected, g.body_signed_distance(b, p, 0.4));
    EXPECT_NEAR(g.signed_distance(p, 0.4), expected, 1e-12);
  }
}

// Inside one impeller and no nearer to its own surface than to the other's (the intermeshing
// region; the two impellers' discs share their face planes, so a point beside a face is often as
// far from both): the depth is the exact one, not a bound cut short by the other impeller's
// distance (which once gave 0.77 dp for a point 0.13 dp inside the rim of a disc's face).
TEST(ExtruderSignedDistance, IsExactInsideAnImpellerBesideTheOther) {
  const ExtruderGeometry g(paper("kneading", 1.5));
  std::mt19937 rng(23);
  std::uniform_real_distribution<double> ux(-4 * kMm, 4 * kMm), uy(-12 * kMm, 12 * kMm),
      uz(0, g.length_m()), ut(0, 3);
  int inside_beside_the_other = 0;
  for (int n = 0; n < 2000; ++n) {
    const Eigen::Vector3d p(ux(rng), uy(rng), uz(rng));
    const double t = ut(rng);
    double expected = 1e300, second = 1e300;
    for (int b = 0; b < kBodyCount; ++b) {
      const double d = g.body_signed_distance(b, p, t);
      if (d < expected) second = expected, expected = d;
      else second = std::min(second, d);
    }
    inside_beside_the_other += expected < 0 && second <= -expected + 1e-12;
    EXPECT_NEAR(g.signed_distance(p, t), expected, 1e-12) << p.transpose() << " t " << t;
  }
  EXPECT_GT(inside_beside_the_other, 10);  // the case is sampled, not missed
}

}  // namespace
}  // namespace twinmix::geometry
