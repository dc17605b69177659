// The mixing measure of eq. (8), read with unit colour-ratio vectors (docs/paper-notes.md).
#include "solver/analysis/mixing_measure.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numeric>

#include "tests/analysis/lattice.h"

using namespace twinmix;
using analysis::ColourField;

namespace {

constexpr double kDp = 1e-3;
constexpr double kH = 1.5 * kDp;  // the paper's h = 1.5 dp
constexpr double kL = 2 * kH;     // and L = 2h

std::vector<std::uint32_t> all_of(std::size_t n) {
  std::vector<std::uint32_t> at(n);
  std::iota(at.begin(), at.end(), 0u);
  return at;
}

std::vector<std::uint32_t> with_colour(const ColourField& f, int colour) {
  std::vector<std::uint32_t> at;
  for (std::size_t i = 0; i < f.colour.size(); ++i) {
    if (f.colour[i] == colour) at.push_back(static_cast<std::uint32_t>(i));
  }
  return at;
}

// Colour 1 for x < half the box (the tracked volume), 0 for the rest.
ColourField half_slab(const sph::Particles& ps, double half_m) {
  ColourField f{std::vector<std::uint16_t>(ps.size()), 2};
  for (std::size_t i = 0; i < ps.size(); ++i) f.colour[i] = ps.x[i] < half_m;
  return f;
}

}  // namespace

TEST(MixingMeasure, UnitRatioFormulas) {
  // 50/50: s_g = (1, 1)/sqrt 2 and M_min = 1/sqrt 2, where eq. (8) literally has s_g . s_g = 1/2 =
  // M_min and divides by zero.
  const std::vector<double> s_g = analysis::unit_ratio({5, 5});
  const double m_min = analysis::mixing_minimum(s_g);
  EXPECT_NEAR(m_min, 1 / std::sqrt(2.0), 1e-15);
  EXPECT_NEAR(analysis::mixing_value({7, 0}, s_g, m_min), 0, 1e-15);  // one colour: unmixed
  EXPECT_NEAR(analysis::mixing_value({0, 7}, s_g, m_min), 0, 1e-15);
  EXPECT_NEAR(analysis::mixing_value({3, 3}, s_g, m_min), 1, 1e-15);  // the global ratio
  // 10/90: a pure region of the minority colour is 0, one of the majority colour is not
  // (it is at the minimum only for the colour with the smallest global share).
  const std::vector<double> g = analysis::unit_ratio({1, 9});
  const double g_min = analysis::mixing_minimum(g);
  EXPECT_NEAR(analysis::mixing_value({4, 0}, g, g_min), 0, 1e-15);
  EXPECT_NEAR(analysis::mixing_value({2, 18}, g, g_min), 1, 1e-15);
}

TEST(MixingMeasure, MatchesBruteForceWithPeriodicImages) {
  // Every particle against every other by minimum image: the grid finds the same sub-regions.
  test_lattice::Lattice l = test_lattice::cube(12, kDp, {true, true, false}, 0.3);
  const sph::Particles& ps = l.particles;
  const ColourField f = half_slab(ps, 6 * kDp);
  const std::vector<std::uint32_t> at = with_colour(f, 1);
  sph::NeighbourGrid grid;
  grid.build(ps, l.domain, analysis::mixing_search_radius(kL));
  const std::vector<double> m = analysis::local_mixing(ps, grid, f, at);

  double n1 = 0;
  for (auto c : f.colour) n1 += c;
  const double n0 = ps.size() - n1, norm = std::hypot(n0, n1);
  const double g0 = n0 / norm, g1 = n1 / norm, m_min = std::min(g0, g1);
  for (std::size_t k = 0; k < at.size(); ++k) {
    const std::size_t i = at[k];
    double c0 = 0, c1 = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double dx = l.domain.wrap_delta(0, ps.x[i] - ps.x[j]);
      const double dy = l.domain.wrap_delta(1, ps.y[i] - ps.y[j]);
      const double dz = l.domain.wrap_delta(2, ps.z[i] - ps.z[j]);
      if (std::sqrt(dx * dx + dy * dy + dz * dz) <= kL) (f.colour[j] ? c1 : c0) += 1;
    }
    const double expected = ((c0 * g0 + c1 * g1) / std::hypot(c0, c1) - m_min) / (1 - m_min);
    ASSERT_NEAR(m[k], expected, 1e-12) << "particle " << i;
  }
}

// <M> on a lattice with L = 3 dp, where 30 of every particle's 122 neighbours sit exactly at L:
// ties count half, so <M> does not depend on how their positions round, and lies between the
// values of counting them all in and all out (0.125 against 0.112 for the paper's Volume One at
// dp 3 mm, issue 21).
double brute_force_mean(const test_lattice::Lattice& l, const ColourField& f,
                        const std::vector<std::uint32_t>& at, double tie_weight) {
  const sph::Particles& ps = l.particles;
  double n1 = 0;
  for (auto c : f.colour) n1 += c;
  const double norm = std::hypot(ps.size() - n1, n1);
  const double g0 = (ps.size() - n1) / norm, g1 = n1 / norm, m_min = std::min(g0, g1);
  double sum = 0;
  for (std::uint32_t i : at) {
    double c0 = 0, c1 = 0;
    for (std::size_t j = 0; j < ps.size(); ++j) {
      const double dx = l.domain.wrap_delta(0, ps.x[i] - ps.x[j]);
      const double dy = l.domain.wrap_delta(1, ps.y[i] - ps.y[j]);
      const double dz = l.domain.wrap_delta(2, ps.z[i] - ps.z[j]);
      const double r = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double w = r < kL * (1 - 1e-9) ? 1.0 : r <= kL * (1 + 1e-9) ? tie_weight : 0.0;
      (f.colour[j] ? c1 : c0) += w;
    }
    sum += ((c0 * g0 + c1 * g1) / std::hypot(c0, c1) - m_min) / (1 - m_min);
  }
  return sum / double(at.size());
}

TEST(MixingMeasure, TiesAtLCountHalfWhateverTheirRounding) {
  ASSERT_NEAR(kL, 3 * kDp, 1e-15);
  test_lattice::Lattice l = test_lattice::cube(12, kDp, {true, true, true});
  const ColourField f = half_slab(l.particles, 6 * kDp);
  const std::vector<std::uint32_t> at = with_colour(f, 1);
  const double exact = analysis::mean_mixing(l.particles, l.domain, f, at, kL);
  // Every position moved by up to 1e-9 dp: the ties round either way, <M> does not move.
  test_lattice::Lattice rounded = test_lattice::cube(12, kDp, {true, true, true}, 1e-9);
  EXPECT_NEAR(analysis::mean_mixing(rounded.particles, rounded.domain, f, at, kL), exact, 1e-12);
  EXPECT_NEAR(exact, brute_force_mean(l, f, at, 0.5), 1e-12);
  const double in = brute_force_mean(l, f, at, 1.0), out = brute_force_mean(l, f, at, 0.0);
  EXPECT_GT(std::abs(in - out), 0.005) << "ties matter on this lattice";
  EXPECT_GT(exact, std::min(in, out));
  EXPECT_LT(exact, std::max(in, out));
}

TEST(MixingMeasure, SegregatedLatticeIsSmallAndOnlyNearTheInterface) {
  // Colour 1 is x < 30 dp of a 60 dp periodic box: interfaces at x = 0 and x = 30 dp.
  const int n = 60;
  test_lattice::Lattice l = test_lattice::cube(n, kDp, {true, true, true});
  const ColourField f = half_slab(l.particles, 30 * kDp);
  const std::vector<std::uint32_t> at = with_colour(f, 1);
  const double mean = analysis::mean_mixing(l.particles, l.domain, f, at, kL);

  // Only particles within L of an interface see the other colour, and each sees less of it than
  // of its own, so each contributes M < 1: <M> is below their share.
  std::size_t near = 0;
  for (std::uint32_t i : at) {
    const double x = l.particles.x[i];
    near += std::min(x, 30 * kDp - x) < kL;
  }
  const double share_near = double(near) / double(at.size());
  EXPECT_NEAR(share_near, 0.2, 1e-12);  // 3 lattice planes on each side of 30
  EXPECT_GT(mean, 0);
  EXPECT_LT(mean, share_near);
}

TEST(MixingMeasure, RandomFieldAtTheGlobalRatioIsMixed) {
  // Each particle coloured at random with the global ratio. The local ratio of the ~123
  // particles within L fluctuates binomially, which lowers <M> below 1 by about
  // Var(p) / (2 (p^2 + q^2)^2 (1 - M_min)) = 0.014 for p = 1/2 and 0.0006 for p = 1/10.
  test_lattice::Lattice l = test_lattice::cube(40, kDp, {true, true, true});
  for (double p : {0.5, 0.1}) {
    std::mt19937 rng(3);
    ColourField f{std::vector<std::uint16_t>(l.particles.size()), 2};
    for (auto& c : f.colour) c = test_lattice::coin(rng, p);
    const double mean = analysis::mean_mixing(l.particles, l.domain, f, with_colour(f, 1), kL);
    EXPECT_NEAR(mean, 1, 0.02) << "p = " << p;
  }
}

TEST(MixingMeasure, UnchangedUnderTranslationWrapAndReordering) {
  test_lattice::Lattice l = test_lattice::cube(24, kDp, {true, true, true}, 0.25);
  std::mt19937 rng(5);
  ColourField f{std::vector<std::uint16_t>(l.particles.size()), 2};
  // A blob of colour 1 mixed with random colour 1 particles: a non-trivial field.
  for (std::size_t i = 0; i < f.colour.size(); ++i) {
    const double x = l.particles.x[i], y = l.particles.y[i];
    f.colour[i] = (x < 9 * kDp && y < 13 * kDp) || test_lattice::coin(rng, 0.1);
  }
  const std::vector<std::uint32_t> at = with_colour(f, 1);
  const double reference = analysis::mean_mixing(l.particles, l.domain, f, at, kL);
  ASSERT_GT(reference, 0.05);
  ASSERT_LT(reference, 0.95);

  // Translate by a vector that carries many particles across every periodic boundary.
  sph::Particles moved = l.particles;
  const double shift[3] = {7.37 * kDp, -15.21 * kDp, 30.9 * kDp};
  for (std::size_t i = 0; i < moved.size(); ++i) {
    moved.x[i] = l.domain.wrap_position(0, moved.x[i] + shift[0]);
    moved.y[i] = l.domain.wrap_position(1, moved.y[i] + shift[1]);
    moved.z[i] = l.domain.wrap_position(2, moved.z[i] + shift[2]);
  }
  EXPECT_NEAR(analysis::mean_mixing(moved, l.domain, f, at, kL), reference, 1e-12);

  // Reorder the particles (as the SPH core does when it sorts the fluid by cell).
  std::vector<std::uint32_t> perm = all_of(moved.size());
  std::shuffle(perm.begin(), perm.end(), rng);
  sph::Particles shuffled = moved;
  ColourField g = f;
  std::vector<std::uint32_t> new_index(perm.size());
  for (std::size_t k = 0; k < perm.size(); ++k) {
    shuffled.x[k] = moved.x[perm[k]], shuffled.y[k] = moved.y[perm[k]],
    shuffled.z[k] = moved.z[perm[k]];
    g.colour[k] = f.colour[perm[k]];
    new_index[perm[k]] = static_cast<std::uint32_t>(k);
  }
  std::vector<std::uint32_t> at_shuffled;
  for (std::uint32_t i : at) at_shuffled.push_back(new_index[i]);
  EXPECT_NEAR(analysis::mean_mixing(shuffled, l.domain, g, at_shuffled, kL), reference, 1e-12);
}

TEST(MixingMeasure, ThreeColours) {
  test_lattice::Lattice l = test_lattice::cube(36, kDp, {true, true, true});
  const std::size_t n = l.particles.size();
  // Three slabs along x (12 dp each): unmixed.
  ColourField slabs{std::vector<std::uint16_t>(n), 3};
  for (std::size_t i = 0; i < n; ++i)
    slabs.colour[i] = static_cast<std::uint16_t>(l.particles.x[i] / (12 * kDp));
  const std::vector<double> s_g = analysis::global_unit_ratio(slabs);
  EXPECT_NEAR(analysis::mixing_minimum(s_g), 1 / std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(analysis::mixing_value({5, 0, 0}, s_g, analysis::mixing_minimum(s_g)), 0, 1e-15);
  EXPECT_NEAR(analysis::mixing_value({2, 2, 2}, s_g, analysis::mixing_minimum(s_g)), 1, 1e-15);
  for (int c = 0; c < 3; ++c) {
    const std::vector<std::uint32_t> at = with_colour(slabs, c);
    const double mean = analysis::mean_mixing(l.particles, l.domain, slabs, at, kL);
    EXPECT_GT(mean, 0);
    EXPECT_LT(mean, 0.5) << "colour " << c;  // 6 of its 12 planes lie within L of an interface
  }
  // Random three colours at shares 1/2, 3/10, 1/5: mixed.
  std::mt19937 rng(9);
  ColourField random{std::vector<std::uint16_t>(n), 3};
  for (auto& c : random.colour) {
    const double u = rng() / double(std::mt19937::max());
    c = u < 0.5 ? 0 : (u < 0.8 ? 1 : 2);
  }
  for (int c = 0; c < 3; ++c) {
    const double mean =
        analysis::mean_mixing(l.particles, l.domain, random, with_colour(random, c), kL);
    EXPECT_NEAR(mean, 1, 0.02) << "colour " << c;
  }
}

TEST(MixingMeasure, SeveralVolumesInOnePassEqualOneAtATime) {
  test_lattice::Lattice l = test_lattice::cube(20, kDp, {true, true, true}, 0.2);
  const std::size_t n = l.particles.size();
  std::mt19937 rng(13);
  std::vector<std::uint8_t> member(n);
  ColourField one{std::vector<std::uint16_t>(n), 2}, two{std::vector<std::uint16_t>(n), 2};
  for (std::size_t i = 0; i < n; ++i) {
    one.colour[i] = l.particles.x[i] < 10 * kDp;
    two.colour[i] = l.particles.z[i] > 13 * kDp || test_lattice::coin(rng, 0.2);
    member[i] = static_cast<std::uint8_t>(one.colour[i] | (two.colour[i] << 1));
  }
  sph::NeighbourGrid grid;
  grid.build(l.particles, l.domain, analysis::mixing_search_radius(kL));
  const auto both = analysis::local_mixing_volumes(l.particles, grid, member, 2);
  ASSERT_EQ(both.size(), 2u);
  const ColourField* fields[2] = {&one, &two};
  for (int k = 0; k < 2; ++k) {
    const std::vector<std::uint32_t> at = with_colour(*fields[k], 1);
    EXPECT_EQ(both[k].at, at);
    EXPECT_EQ(both[k].m, analysis::local_mixing(l.particles, grid, *fields[k], at));
  }
}
