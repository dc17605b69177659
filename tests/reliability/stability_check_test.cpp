// The instability detector of every run (solver/run/stability.cpp, docs/physics.md "Stability
// checks"): a healthy state passes; each bound, broken by one particle of a resting channel
// between two walls, stops the run with that bound's reason, the particle's id and its position.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <optional>

#include "solver/run/run.h"
#include "solver/run/stability.h"
#include "solver/sph/simulation.h"
#include "solver/sph/stages.h"

namespace twinmix::run {
namespace {

// A channel of height 1 mm (walls at y = 0 and y = H, three adami layers behind each), dp 0.1 mm,
// at rest: c = 10 x 1 mm/s.
scene::Scene channel_scene() {
  auto r = scene::resolve({{"geometry", {{"element", "channel"}}},
                           {"resolution", {{"dp_mm", 0.1}}},
                           {"drive", {{"wall_speed_m_s", 1e-3}}}});
  EXPECT_TRUE(r.ok());
  return r.scene;
}

class StabilityCheck : public ::testing::Test {
 protected:
  StabilityCheck()
      : scene_(channel_scene()), sim_(scene_, build_setup(scene_)), rest_(sim_.particles()) {}

  // The check of the resting state with fluid particle `i` (storage index) changed by `edit`.
  template <class Edit>
  std::optional<Instability> check_with(std::size_t i, Edit edit) {
    sph::Particles state = rest_;
    edit(state, i);
    sim_.restore(state, 0.25, 7, sim_.last_dt());
    return check_stability(sim_, scene_.stability);
  }

  double dp() const { return sim_.constants().dp_m; }
  double height() const { return sim_.domain().hi[1]; }

  scene::Scene scene_;
  sph::Simulation sim_;
  const sph::Particles rest_;
};

// A particle in the middle of the channel's height, away from both walls.
std::size_t middle_particle(const sph::Particles& ps, double height_m) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < ps.n_fluid; ++i)
    if (std::abs(ps.y[i] - height_m / 2) < std::abs(ps.y[best] - height_m / 2)) best = i;
  return best;
}

TEST_F(StabilityCheck, ARestingChannelPasses) {
  EXPECT_FALSE(check_stability(sim_, scene_.stability).has_value());
}

TEST_F(StabilityCheck, NonFiniteDensityStopsTheRunAndSaysWhenAndWho) {
  const std::size_t i = middle_particle(sim_.particles(), height());
  const auto bad = check_with(i, [](sph::Particles& ps, std::size_t k) {
    ps.rho[k] = std::numeric_limits<double>::quiet_NaN();
  });
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->what.find("non-finite"), std::string::npos) << bad->what;
  EXPECT_EQ(bad->t_s, 0.25);
  EXPECT_EQ(bad->step, 7u);
  EXPECT_EQ(bad->particle, sim_.particles().id[i]);
  EXPECT_EQ(bad->y_m, sim_.particles().y[i]);
}

TEST_F(StabilityCheck, DensityDeviationBeyondTheBound) {
  const double bound = scene_.stability.max_density_deviation;
  const std::size_t i = middle_particle(sim_.particles(), height());
  const auto bad = check_with(i, [&](sph::Particles& ps, std::size_t k) {
    ps.rho[k] *= 1 + 1.5 * bound;
  });
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->what.find("density deviation"), std::string::npos) << bad->what;
  // Just inside the bound passes.
  EXPECT_FALSE(check_with(i, [&](sph::Particles& ps, std::size_t k) {
    ps.rho[k] *= 1 + 0.5 * bound;
  }).has_value());
}

TEST_F(StabilityCheck, ASpeedAboveTheSpeedOfSound) {
  const double c = sim_.constants().c_m_s;
  const std::size_t i = middle_particle(sim_.particles(), height());
  const auto bad = check_with(i, [&](sph::Particles& ps, std::size_t k) { ps.vz[k] = 1.01 * c; });
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->what.find("exceeds the speed of sound"), std::string::npos) << bad->what;
}

TEST_F(StabilityCheck, AParticleMoreThanTheBoundBehindAWallSurface) {
  const double bound_dp = scene_.stability.max_wall_penetration_dp;
  const std::size_t i = middle_particle(sim_.particles(), height());
  // The lower wall's surface is y = 0; its layers lie at -0.5, -1.5, -2.5 dp.
  const auto bad = check_with(i, [&](sph::Particles& ps, std::size_t k) {
    ps.y[k] = -(bound_dp + 0.3) * dp();
  });
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->what.find("inside a solid"), std::string::npos) << bad->what;
  // Less deep than the bound passes.
  EXPECT_FALSE(check_with(i, [&](sph::Particles& ps, std::size_t k) {
    ps.y[k] = -(bound_dp - 0.3) * dp();
  }).has_value());
}

TEST_F(StabilityCheck, AParticleOutsideTheWallsHasEscaped) {
  const std::size_t i = middle_particle(sim_.particles(), height());
  const auto bad = check_with(i, [&](sph::Particles& ps, std::size_t k) {
    ps.y[k] = height() + 10 * dp();  // beyond the upper wall's deepest layer
  });
  ASSERT_TRUE(bad.has_value());
  EXPECT_NE(bad->what.find("escaped"), std::string::npos) << bad->what;
}

TEST_F(StabilityCheck, TheLowestIndexOfSeveralIsReported) {
  const std::size_t n = sim_.particles().n_fluid;
  const auto bad = check_with(n - 1, [&](sph::Particles& ps, std::size_t) {
    ps.rho[n - 1] = std::numeric_limits<double>::infinity();
    ps.rho[n / 2] = std::numeric_limits<double>::infinity();
  });
  ASSERT_TRUE(bad.has_value());
  EXPECT_EQ(bad->particle, sim_.particles().id[n / 2]);
}

// A particle flung far between two checks: the next step stops in the neighbour grid, before
// allocating cells for the whole box it spans (sph::ParticlesSpreadTooFar), and the report names
// that particle (run_scene records it as unstable). Its speed takes it about 120 m above the
// channel (periodic in x and z) in one step of the time step of its state, at dp 0.1 mm (cells
// of 2h) about 4e5 cells along y, 1e7 in all.
TEST_F(StabilityCheck, AParticleFlungFarStopsTheStepAndIsReported) {
  const std::size_t i = middle_particle(sim_.particles(), height());
  sph::Particles state = rest_;
  state.vy[i] = 120 / sph::stable_time_step(state, sim_.constants());
  sim_.restore(state, 0.25, 7, sim_.last_dt());
  try {
    sim_.step(1.0);
    FAIL() << "the step went on with a particle 100 m away";
  } catch (const sph::ParticlesSpreadTooFar& e) {
    const Instability bad = spread_too_far(sim_, e.what());
    EXPECT_EQ(bad.particle, rest_.id[i]);
    EXPECT_GT(bad.y_m, 99.0);
    EXPECT_NE(bad.what.find("escaped far from the walls"), std::string::npos) << bad.what;
    EXPECT_NE(bad.what.find("cells for"), std::string::npos) << bad.what << " (y = " << bad.y_m << " m)";
  }
}

// Particles whose velocity became NaN between two checks: their positions are NaN after the next
// drift, and the grid stops the step (before 2026-12-22 they all fell into cell 0, whose lists
// grew as their count squared: a run that went NaN at dp 1 mm took 24 GB and was killed). The
// report names the first non-finite particle.
TEST_F(StabilityCheck, NonFinitePositionsStopTheStepAndAreReported) {
  const std::size_t n = sim_.particles().n_fluid;
  sph::Particles state = rest_;
  for (std::size_t i = n / 2; i < n; ++i) state.vx[i] = std::numeric_limits<double>::quiet_NaN();
  sim_.restore(state, 0.25, 7, sim_.last_dt());
  try {
    sim_.step(1.0);
    FAIL() << "the step went on with non-finite positions";
  } catch (const sph::ParticlesSpreadTooFar& e) {
    EXPECT_NE(std::string(e.what()).find("not finite"), std::string::npos) << e.what();
    const Instability bad = spread_too_far(sim_, e.what());
    EXPECT_EQ(bad.particle, rest_.id[n / 2]);
  }
}

// A collapse: 300 fluid particles within a tenth of a spacing of one point, eleven times the
// crowd of a cell of the uniform fluid (27 at h = 1.5 dp). The grid stops before the lists are
// built (sph::ParticlesCrowded), and the report names a particle of that cell.
TEST_F(StabilityCheck, ACollapseStopsTheGridAndIsReported) {
  sph::Particles state = rest_;
  const std::size_t centre = middle_particle(state, height());
  const double dp = sim_.constants().dp_m;
  ASSERT_GT(state.n_fluid, 400u);
  std::vector<std::size_t> crowd;
  for (std::size_t i = 0; crowd.size() < 300 && i < state.n_fluid; ++i) {
    if (i == centre) continue;
    state.x[i] = state.x[centre] + 1e-3 * dp * double(crowd.size() % 10);
    state.y[i] = state.y[centre] + 1e-3 * dp * double(crowd.size() / 10 % 10);
    state.z[i] = state.z[centre] + 1e-3 * dp * double(crowd.size() / 100);
    crowd.push_back(i);
  }
  try {
    sim_.restore(state, 0.25, 7, sim_.last_dt());
    FAIL() << "the grid took 300 particles in one cell";
  } catch (const sph::ParticlesCrowded& e) {
    const Instability bad = crowded(sim_, e);
    EXPECT_NE(bad.what.find("crowded"), std::string::npos) << bad.what;
    EXPECT_NEAR(bad.x_m, state.x[centre], 0.5 * dp);
    EXPECT_NEAR(bad.y_m, state.y[centre], 0.5 * dp);
  }
}

}  // namespace
}  // namespace twinmix::run
