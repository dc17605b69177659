// Golden results, as LAMMPS keeps them: the result.json of a few small runs, stored in
// tests/golden/cases/, compared field by field with a fresh run of the same scene. A change that
// is meant to change results regenerates them with one command (docs/validation.md, "Golden
// results"), and its commit says so:
//
//   TWINMIX_REGENERATE_GOLDEN=1 build/tests/golden_tests
//
// Tolerance. The solver gives the same bits for the same build on any thread count (its
// determinism tests), so on the machines that run these tests the comparison is exact in practice.
// The tolerance admits only last-bit differences from another compiler's or libm's code for the
// same source, grown over a few hundred steps: relative 1e-9 with an absolute floor of 1e-12
// (numbers near zero, like the fill of an empty clearance). A changed term, neighbour order or
// default moves these fields by 1e-6 and more. Integers, strings and the shape (keys, list
// lengths) must match exactly.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>
#include <cctype>

#include "solver/run/run.h"

namespace twinmix {
namespace {

using nlohmann::json;
namespace fs = std::filesystem;

constexpr double kRelativeTolerance = 1e-9;
constexpr double kAbsoluteTolerance = 1e-12;

// What a result.json holds that depends on the machine, the clock or the command line, not on
// the scene and the code: left out of the golden files.
const char* const kVolatileKeys[] = {"started_at", "finished_at", "wall_seconds", "provenance",
                                     "checkpoints"};

fs::path cases_dir() { return fs::path(TWINMIX_SOURCE_DIR) / "tests/golden/cases"; }

json read_json(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return json::parse(text.str());
}

json without_volatile_keys(json result) {
  for (const char* key : kVolatileKeys) result.erase(key);
  return result;
}

bool numbers_agree(const json& expected, const json& actual) {
  if (expected.is_number_integer() != actual.is_number_integer()) return false;  // 3 is not 3.0
  if (expected.is_number_integer())
    return expected.get<std::int64_t>() == actual.get<std::int64_t>();
  const double a = expected.get<double>(), b = actual.get<double>();
  return std::abs(a - b) <= kRelativeTolerance * std::max(std::abs(a), std::abs(b)) + kAbsoluteTolerance;
}

// Every difference between two result trees, one line each, named by its JSON path.
void compare(const json& expected, const json& actual, const std::string& path,
             std::vector<std::string>& differences) {
  const auto differ = [&](const std::string& what) {
    differences.push_back((path.empty() ? "(root)" : path) + ": " + what);
  };
  if (expected.is_number() && actual.is_number()) {
    if (!numbers_agree(expected, actual))
      differ("expected " + expected.dump() + ", got " + actual.dump());
    return;
  }
  if (expected.type() != actual.type()) {
    differ("expected " + std::string(expected.type_name()) + " " + expected.dump().substr(0, 80) +
           ", got " + actual.type_name() + " " + actual.dump().substr(0, 80));
    return;
  }
  if (expected.is_object()) {
    for (const auto& [key, value] : expected.items()) {
      if (!actual.contains(key)) {
        differences.push_back(path + "." + key + ": missing");
      } else {
        compare(value, actual[key], path + "." + key, differences);
      }
    }
    for (const auto& [key, value] : actual.items()) {
      if (!expected.contains(key)) differences.push_back(path + "." + key + ": not in the golden file");
    }
  } else if (expected.is_array()) {
    if (expected.size() != actual.size()) {
      differ("expected " + std::to_string(expected.size()) + " items, got " +
             std::to_string(actual.size()));
      return;
    }
    for (std::size_t i = 0; i < expected.size(); ++i)
      compare(expected[i], actual[i], path + "[" + std::to_string(i) + "]", differences);
  } else if (expected != actual) {
    differ("expected " + expected.dump() + ", got " + actual.dump());
  }
}

class Golden : public ::testing::TestWithParam<std::string> {};

TEST_P(Golden, ResultJsonMatchesTheStoredOneFieldByField) {
  const std::string name = GetParam();
  const scene::Resolution resolution = run::validate_scene(read_json(cases_dir() / (name + ".scene.json")));
  ASSERT_TRUE(resolution.ok()) << scene::format_errors(resolution.errors);
  run::Options options;
  options.out_dir = (fs::temp_directory_path() / ("twinmix-golden-" + name + "-" +
                                                  std::to_string(::getpid())))
                        .string();
  const json actual = without_volatile_keys(run::run_scene(resolution.scene, options));
  fs::remove_all(options.out_dir);

  const fs::path golden_path = cases_dir() / (name + ".result.json");
  if (const char* regenerate = std::getenv("TWINMIX_REGENERATE_GOLDEN");
      regenerate && std::string(regenerate) == "1") {
    std::ofstream(golden_path) << actual.dump(1) << "\n";
    GTEST_SKIP() << "regenerated " << golden_path;
  }
  ASSERT_TRUE(fs::exists(golden_path)) << golden_path << " is missing; regenerate the golden files";
  std::vector<std::string> differences;
  compare(read_json(golden_path), actual, "", differences);
  std::string report;
  for (std::size_t i = 0; i < differences.size() && i < 20; ++i) report += differences[i] + "\n";
  EXPECT_TRUE(differences.empty()) << differences.size() << " fields differ from " << golden_path
                                   << ":\n" << report;
}

// A kneading block and a screw at dp 3 mm for 1 s, a half-filled screw (free surface, gravity)
// for 0.25 s, and the Poiseuille validation flow with the paper's wall model (monaghan).
INSTANTIATE_TEST_SUITE_P(SmallRuns, Golden,
                         ::testing::Values("kneading_dp3_1s", "screw_dp3_1s", "screw_fill50_dp3",
                                           "poiseuille_dp0.1_monaghan"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n)
                             if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
                           return n;
                         });

// The comparison itself: a field moved by more than the tolerance is reported with its path.
TEST(GoldenComparison, ReportsAMovedNumberAMissingKeyAndAChangedLength) {
  const json golden = {{"a", {{"b", 1.0}, {"c", {1, 2}}}}, {"s", "x"}};
  std::vector<std::string> d;
  compare(golden, golden, "", d);
  EXPECT_TRUE(d.empty());
  compare(golden, {{"a", {{"b", 1.0 + 1e-12}, {"c", {1, 2}}}}, {"s", "x"}}, "", d);
  EXPECT_TRUE(d.empty()) << "a last-bit difference is within the tolerance";
  compare(golden, {{"a", {{"b", 1.000001}, {"c", {1, 2, 3}}}}, {"t", "x"}}, "", d);
  compare(json{{"n", 3}}, json{{"n", 3.0}}, "", d);
  ASSERT_EQ(d.size(), 5u);
  EXPECT_EQ(d[0], ".a.b: expected 1.0, got 1.000001");
  EXPECT_EQ(d[1], ".a.c: expected 2 items, got 3");
  EXPECT_EQ(d[2], ".s: missing");
  EXPECT_EQ(d[3], ".t: not in the golden file");
  EXPECT_EQ(d[4], ".n: expected 3, got 3.0");
}

}  // namespace
}  // namespace twinmix
