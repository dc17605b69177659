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
                          const std::string& wall_model = "monaghan", bool packed_start = true) {
  return resolved({{"geometry", {{"element", element}}},
                   {"resolution", {{"dp_mm", dp_mm}, {"packed_start", packed_start}}},
                   {"wall", {{"model", wall_model}}}});
}

// The same on the lattice start (resolution.packed_start false), whose sites keep dp/2 from every
// wall: for the tests of the lattice and of the walls beside it (the packed start has its own,
// packed_start_test.cpp).
inline scene::Scene on_lattice(nlohmann::json user) {
  user["resolution"]["packed_start"] = false;
  return resolved(user);
}

}  // namespace twinmix::geometry::testing
