// The cost model (orchestrator/study/cost_model.h) prices a run with the constants of its own wall
// model: the single layer's step was benchmarked apart (docs/performance.md, "Cost model"), and
// with the Adami constants a single-layer kneading block at dp 3 mm was under-predicted by 47 %.
#include "orchestrator/study/cost_model.h"

#include <gtest/gtest.h>

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

json kneading_with(const char* wall_model) {
  return {{"geometry", {{"element", "kneading"}}},
          {"resolution", {{"dp_mm", 3.0}}},
          {"time", {{"end_s", 1.0}}},
          {"wall", {{"model", wall_model}}}};
}

TEST(CostModel, ARunIsPricedWithTheConstantsOfItsWallModel) {
  for (const auto& [name, model] : {std::pair{"adami", scene::WallModel::Adami2012},
                                    std::pair{"monaghan", scene::WallModel::Monaghan2003}}) {
    const CostEstimate e = estimate_cost(kneading_with(name));
    ASSERT_TRUE(e.error.empty()) << e.error;
    EXPECT_DOUBLE_EQ(e.core_seconds, estimate_core_seconds(e.particles_fluid, e.particles_wall,
                                                           e.steps, model))
        << name;
  }
  // The single layer's counts priced as Adami walls would be at least a fifth cheaper than its
  // own constants say: the difference is one the bench measured, not rounding.
  const CostEstimate single = estimate_cost(kneading_with("monaghan"));
  const double as_adami = estimate_core_seconds(single.particles_fluid, single.particles_wall,
                                                single.steps, scene::WallModel::Adami2012);
  EXPECT_LT(as_adami, 0.8 * single.core_seconds);
}

}  // namespace
}  // namespace twinmix::orchestrator
