// The coarsest level of each validation case against its analytic solution, with the default
// wall model (Adami et al. 2012). The thresholds are those of issue 2; docs/validation.md holds
// the full ladders for both wall models and the command that made them.
#include <gtest/gtest.h>

#include "solver/validation/cases.h"

using twinmix::validation::run_case;

namespace {

using twinmix::validation::Case;

struct Limit {
  Case flow;
  double l2_limit;
};

class Validation : public ::testing::TestWithParam<Limit> {};

TEST_P(Validation, CoarsestLevelMeetsThreshold) {
  const Limit c = GetParam();
  const double dp = twinmix::validation::default_ladder(c.flow).front();
  const auto r = run_case(c.flow, dp, twinmix::scene::WallModel::Adami2012);
  RecordProperty("l2_error", std::to_string(r.l2_error));
  EXPECT_LT(r.l2_error, c.l2_limit) << twinmix::scene::word(c.flow) << " at dp = " << dp << " mm";
  // c = 10 V promises density deviations below 1 %.
  EXPECT_LT(r.max_density_deviation, 0.01);
  // No fluid behind a wall surface at any check: the error is that of a run that holds its walls.
  EXPECT_EQ(r.most_inside_walls, 0u);
  EXPECT_FALSE(r.beyond_bound_at_s.has_value());
}

INSTANTIATE_TEST_SUITE_P(Cases, Validation,
                         ::testing::Values(Limit{Case::Couette, 0.01}, Limit{Case::Poiseuille, 0.02},
                                           Limit{Case::TaylorCouette, 0.03}, Limit{Case::Annulus, 0.03}),
                         [](const auto& info) {
                           std::string n = twinmix::scene::word(info.param.flow);
                           for (auto& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace

// --with: a merge patch of the case's scene is applied and recorded; a bad value is refused with
// the field's name, as a scene's would be.
TEST(Validation, WithPatchesTheSceneRecordsItAndRefusesBadValues) {
  const nlohmann::json patch = {{"physics", {{"density_diffusion_delta", 0.0}}}};
  const auto plain = run_case(Case::Couette, 0.1, twinmix::scene::WallModel::Adami2012);
  const auto patched = run_case(Case::Couette, 0.1, twinmix::scene::WallModel::Adami2012, patch);
  EXPECT_EQ(patched.with, patch);
  EXPECT_EQ(patched.to_json().at("with"), patch);
  EXPECT_NE(patched.l2_error, plain.l2_error);  // the term is off: another flow
  ASSERT_EQ(patched.profile.size(), 10u);
  for (const auto& bin : patched.profile) EXPECT_GT(bin.particles, 0u);
  try {
    run_case(Case::Couette, 0.1, twinmix::scene::WallModel::Adami2012,
             {{"wall", {{"background_pressure_over_b", 5.0}}}});
    FAIL() << "a value out of range was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("wall.background_pressure_over_b"), std::string::npos) << e.what();
  }
}
