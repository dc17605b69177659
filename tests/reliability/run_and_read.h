// A scene through the real run (run::run_scene) into a temporary folder, and its result.json read
// back: for the reliability tests that check what a user's run writes.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>

#include "solver/run/run.h"

namespace twinmix::testing {

inline nlohmann::json run_and_read(const nlohmann::json& user, const std::string& name) {
  const scene::Resolution r = run::validate_scene(user);
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  const std::filesystem::path out = std::filesystem::temp_directory_path() /
                                    ("twinmix-" + name + "-" + std::to_string(::getpid()));
  run::Options options;
  options.out_dir = out.string();
  run::run_scene(r.scene, options);
  std::ifstream in(out / "result.json");
  const nlohmann::json result = nlohmann::json::parse(in);
  std::filesystem::remove_all(out);
  return result;
}

}  // namespace twinmix::testing
