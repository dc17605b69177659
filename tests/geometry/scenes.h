// Scenes for the geometry tests: the paper's base geometry with a few keys changed.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "solver/scene/scene.h"

namespace twinmix::geometry::testing {

// Resolves a user scene (defaults: the paper's base case) and fails the test on errors.
inline scene::Scene resolved(const nlohmann::json& user) {
  const scene::Resolution r = scene::resolve(user);
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  return r.scene;
}

inline scene::Scene paper(const std::string& element, double dp_mm,
                          const std::string& wall_model = "monaghan") {
  return resolved({{"geometry", {{"element", element}}},
                   {"resolution", {{"dp_mm", dp_mm}}},
                   {"wall", {{"model", wall_model}}}});
}

}  // namespace twinmix::geometry::testing
