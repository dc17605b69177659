// The coarsest level of each validation case against its analytic solution, with the default
// wall model (Adami et al. 2012). The thresholds are those of issue 2; docs/validation.md holds
// the full ladders for both wall models and the command that made them.
#include <gtest/gtest.h>

#include "solver/validation/cases.h"

using twinmix::validation::run_case;

namespace {

struct Case {
  const char* name;
  double l2_limit;
};

class Validation : public ::testing::TestWithParam<Case> {};

TEST_P(Validation, CoarsestLevelMeetsThreshold) {
  const Case c = GetParam();
  const double dp = twinmix::validation::default_ladder(c.name).front();
  const auto r = run_case(c.name, dp, "adami");
  RecordProperty("l2_error", std::to_string(r.l2_error));
  EXPECT_LT(r.l2_error, c.l2_limit) << c.name << " at dp = " << dp << " mm";
  // c = 10 V promises density deviations below 1 %.
  EXPECT_LT(r.max_density_deviation, 0.01);
}

INSTANTIATE_TEST_SUITE_P(Cases, Validation,
                         ::testing::Values(Case{"couette", 0.01}, Case{"poiseuille", 0.02},
                                           Case{"taylor-couette", 0.03}, Case{"annulus", 0.03}),
                         [](const auto& info) {
                           std::string n = info.param.name;
                           for (auto& ch : n) ch = ch == '-' ? '_' : ch;
                           return n;
                         });

}  // namespace
