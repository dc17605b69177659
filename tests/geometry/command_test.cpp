// `twinmix geometry` on the paper's Figure 2 impeller: the report, the picture and the export,
// read back through HDF5.
#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "solver/io/snapshot.h"

namespace twinmix::geometry {
namespace {

namespace fs = std::filesystem;

std::string run(const std::string& command, int& status) {
  std::string out;
  FILE* pipe = popen(command.c_str(), "r");
  if (pipe == nullptr) return out;
  char buffer[4096];
  while (std::fgets(buffer, sizeof buffer, pipe) != nullptr) out += buffer;
  status = pclose(pipe);
  return out;
}

std::string read(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::size_t count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (auto at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class GeometryCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("twinmix_geometry_" + std::to_string(::getpid()));
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(GeometryCommand, Figure2ImpellerBuildsRendersAndExports) {
  ASSERT_TRUE(fs::exists(TWINMIX_BINARY)) << "build the twinmix target first: " << TWINMIX_BINARY;
  const fs::path scene = dir_ / "figure2.json";
  std::ofstream(scene) << R"({"geometry": {"element": "combined"}, "resolution": {"dp_mm": 2.5}})";
  int status = -1;
  const std::string out =
      run(std::string(TWINMIX_BINARY) + " geometry " + scene.string() + " --json --svg " +
              (dir_ / "section.svg").string() + " --z-mm 130 --export " +
              (dir_ / "particles.xdmf").string() + " 2>/dev/null",
          status);
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json report = nlohmann::json::parse(out);
  EXPECT_NEAR(report["periodic_length_mm"].get<double>(), 66.67 + 137.53 + 66.67, 1e-9);
  EXPECT_NEAR(report["tip_angle_deg"].get<double>(), 11.61, 0.01);
  ASSERT_EQ(report["sections"].size(), 3u);
  EXPECT_EQ(report["sections"][1]["discs"], 11);

  const std::string svg = read(dir_ / "section.svg");
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_GE(count(svg, "<path"), 4u);                       // barrel wall, fluid, two impellers
  EXPECT_GT(count(svg, "<circle"), 100u);                   // particles in the plane
  EXPECT_NE(svg.find("kneading disc"), std::string::npos);  // z = 130 mm is in the block

  const std::string xdmf = read(dir_ / "particles.xdmf");
  EXPECT_NE(xdmf.find("particles_00000.h5:/position"), std::string::npos);
  std::size_t rows = 0, columns = 0;
  const auto position =
      io::read_dataset((dir_ / "particles_00000.h5").string(), "position", rows, columns);
  const std::size_t fluid = report["fluid_particles"], wall = report["wall_particles"];
  ASSERT_EQ(rows, fluid + wall);
  ASSERT_EQ(columns, 3u);
  const auto kind = io::read_dataset((dir_ / "particles_00000.h5").string(), "kind", rows, columns);
  const auto body = io::read_dataset((dir_ / "particles_00000.h5").string(), "body", rows, columns);
  std::size_t fluid_read = 0, right_impeller = 0;
  const double L = report["periodic_length_mm"].get<double>() * 1e-3;
  for (std::size_t i = 0; i < rows; ++i) {
    fluid_read += kind[i] == 0;
    right_impeller += body[i] == 2;
    ASSERT_GE(position[3 * i + 2], 0);
    ASSERT_LT(position[3 * i + 2], L);
    ASSERT_LT(std::hypot(position[3 * i], position[3 * i + 1]), 0.06);
  }
  EXPECT_EQ(fluid_read, fluid);
  EXPECT_EQ(right_impeller, report["wall_particles_by_body"]["right_impeller"].get<std::size_t>());
}

TEST_F(GeometryCommand, RefusesANonPeriodicSceneWithThePath) {
  ASSERT_TRUE(fs::exists(TWINMIX_BINARY)) << TWINMIX_BINARY;
  const fs::path scene = dir_ / "bad.json";
  std::ofstream(scene) << R"({"geometry": {"element": "kneading", "stagger_deg": 45}})";
  int status = -1;
  const std::string out =
      run(std::string(TWINMIX_BINARY) + " geometry " + scene.string() + " 2>&1", status);
  EXPECT_NE(status, 0);
  EXPECT_NE(out.find("geometry.stagger_deg"), std::string::npos) << out;
  EXPECT_NE(out.find("50 mm and 100 mm"), std::string::npos) << out;
}

}  // namespace
}  // namespace twinmix::geometry
