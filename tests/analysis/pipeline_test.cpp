// The analyses of a short run driven as the run loop drives them: curves, diagnostics, error
// indicators, section files, and a snapshot series read back through its XDMF index and HDF5.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "solver/analysis/analysis.h"
#include "solver/io/snapshot.h"
#include "solver/scene/scene.h"
#include "solver/sph/simulation.h"
#include "tests/analysis/flow_box.h"

using namespace twinmix;
using nlohmann::json;

namespace {

constexpr double kDp = 0.75e-3;
constexpr int kN = 16;  // 12 mm periodic box
constexpr double kSpeed = 0.025;

sph::Setup flow_box() { return test_lattice::flow_box(kN, kDp, kSpeed); }

scene::Scene scene_with(const json& analysis, const std::string& element = "kneading") {
  const auto r = scene::resolve({{"geometry", {{"element", element}}},
                                 {"fluid", {{"viscosity_pa_s", 1e-3}}},
                                 {"resolution", {{"dp_mm", kDp * 1e3}}},
                                 {"time", {{"end_s", 0.04}, {"output_every_s", 0.01}}},
                                 {"analysis", analysis}});
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  return r.scene;
}

std::string read_text(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Drives the analyses like solver/run/run.cpp: at t = 0, at every output, then finish.
// construct_with_dir false: make_analyses gets no out_dir (snapshots wait in memory for finish).
json run(const scene::Scene& sc, const std::string& out_dir, std::vector<double>& x0_by_id,
         bool construct_with_dir = true) {
  sph::Setup setup = flow_box();
  x0_by_id = setup.particles.x;  // identity = index at creation
  sph::Simulation sim(sc, std::move(setup));
  auto analyses = analysis::make_analyses(sc, sim, construct_with_dir ? out_dir : std::string());
  for (auto& a : analyses) a->at_output(sim);
  for (int k = 1; k * sc.time.output_every_s <= sc.time.end_s + 1e-12; ++k) {
    const double t = k * sc.time.output_every_s;
    while (sim.time() < t) sim.step(t);
    for (auto& a : analyses) a->at_output(sim);
  }
  twinmix::io::RunResult result;
  for (auto& a : analyses) a->finish(sim, result, out_dir);
  return result;  // as result.json has it
}

}  // namespace

TEST(Pipeline, NoAnalysisAskedMeansOnlyTheErrorIndicators) {
  sph::Simulation sim(scene_with(json::object(), "channel"), flow_box());
  EXPECT_EQ(analysis::make_analyses(scene_with(json::object(), "channel"), sim).size(), 1u);
  EXPECT_EQ(
      analysis::make_analyses(scene_with({{"mixing", false}, {"clearances", false}}), sim).size(),
      1u);
  // An extruder's defaults: + mixing and the clearances.
  EXPECT_EQ(analysis::make_analyses(scene_with(json::object()), sim).size(), 3u);
}

TEST(Pipeline, MixingLengthInMillimetresOverridesTheMultipleOfH) {
  std::vector<double> x0;
  const std::string out = ::testing::TempDir() + "twinmix_analysis_length";
  std::filesystem::create_directories(out);
  const json fixed = run(scene_with({{"mixing_length_mm", 3.0}}), out, x0);
  EXPECT_DOUBLE_EQ(fixed.at("diagnostics").at("mixing").at("length_m").get<double>(), 3e-3);
  const json by_h = run(scene_with(json::object()), out, x0);
  EXPECT_DOUBLE_EQ(by_h["diagnostics"]["mixing"]["length_m"].get<double>(), 2 * 1.5 * kDp);
  EXPECT_NE(fixed["curves"]["volume_one"][0], by_h["curves"]["volume_one"][0]);
}

TEST(Pipeline, ShortRunWritesCurvesDiagnosticsSectionsAndSnapshots) {
  const std::string out = ::testing::TempDir() + "twinmix_analysis_pipeline";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  const scene::Scene sc = scene_with({{"ftle_window_s", 0.02},
                                      {"sections_z_mm", {36.0}},
                                      {"fill_profile_bins", 4},
                                      {"snapshot_times_s", {0.0, 0.03}}});
  std::vector<double> x0_by_id;
  const json result = run(sc, out, x0_by_id);

  // Curves at t = 0 and each of the four outputs.
  const json& curves = result.at("curves");
  ASSERT_EQ(curves.at("t_s").size(), 5u);
  for (const char* volume : {"volume_one", "volume_two"}) {
    ASSERT_EQ(curves.at(volume).size(), 5u);
    for (const json& m : curves.at(volume)) {
      EXPECT_GE(m.get<double>(), 0);
      EXPECT_LE(m.get<double>(), 1);
    }
  }
  // Volume One is half of the box: at t = 0 only the particles near its two faces contribute.
  EXPECT_LT(curves["volume_one"][0].get<double>(), 0.5 * 6.0 / 8.0);

  const json& e = result.at("error_indicators");
  EXPECT_EQ(e.at("max_particles_inside_solid"), 0);
  EXPECT_EQ(e.at("mass_relative_change"), 0.0);
  EXPECT_LT(e.at("max_density_deviation").get<double>(), 0.05);

  const json& d = result.at("diagnostics");
  ASSERT_EQ(d.at("ftle").at("windows").size(), 2u);
  EXPECT_GT(d["ftle"]["windows"][0].at("fitted_particles").get<int>(), 4000);
  ASSERT_EQ(d.at("sections").size(), 1u);
  const json& section = d["sections"][0];
  EXPECT_GT(section.at("peak_in_plane_speed_mm_s").get<double>(), 0);
  EXPECT_LT(section.at("peak_in_plane_speed_mm_s").get<double>(), std::sqrt(2.0) * kSpeed * 1e3);
  // The paper's eq. (11) beside the standard FTLE: |eigenvalue| <= largest singular value at
  // every particle, and the plane samples both with the same weights.
  ASSERT_TRUE(section.at("ftle_eq11_max_1_s").is_number());
  EXPECT_LE(section["ftle_eq11_max_1_s"].get<double>(), section.at("ftle_max_1_s").get<double>() + 1e-12);
  EXPECT_LE(section.at("p01_axial_velocity_mm_s").get<double>(),
            section.at("mean_axial_velocity_mm_s").get<double>());
  EXPECT_LE(section["mean_axial_velocity_mm_s"].get<double>(),
            section.at("p99_axial_velocity_mm_s").get<double>());
  EXPECT_GE(section.at("std_axial_velocity_mm_s").get<double>(), 0);
  for (const json& f : section.at("files")) {
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f.get<std::string>())) << f;
  }
  // The box is full at every output; the fill profile says so.
  for (const json& row : d.at("fill_profile").at("fraction")) {
    for (const json& f : row) EXPECT_NEAR(f.get<double>(), 1, 0.02);
  }

  // Two snapshots, at t = 0 and 0.03 s (both output times).
  const json& snaps = d.at("snapshots");
  ASSERT_EQ(snaps.at("written").size(), 2u);
  EXPECT_NEAR(snaps["written"][1].at("t_s").get<double>(), 0.03, 1e-12);
  const std::string xdmf = read_text(out + "/" + snaps.at("xdmf").get<std::string>());
  for (const char* needle :
       {"CollectionType=\"Temporal\"", "particles_00000.h5:/position",
        "particles_00001.h5:/volume_one", "/ftle<", "/mixing_volume_two<", "Time Value=\"0.03\""}) {
    EXPECT_NE(xdmf.find(needle), std::string::npos) << needle;
  }
  const std::string h5 = out + "/" + snaps["written"][1].at("file").get<std::string>();
  // Units on every dataset and the time on the file, for a reader without this documentation.
  EXPECT_EQ(io::read_units(h5, "position"), "m");
  EXPECT_EQ(io::read_units(h5, "velocity"), "m/s");
  EXPECT_EQ(io::read_units(h5, "pressure"), "Pa");
  EXPECT_EQ(io::read_units(h5, "ftle"), "1/s");
  EXPECT_NEAR(io::read_time_s(h5), 0.03, 1e-12);
  // One vertex cell per particle, with its connectivity, for ParaView's default XDMF 3 reader.
  EXPECT_NE(xdmf.find("NodesPerElement=\"1\""), std::string::npos);
  EXPECT_NE(xdmf.find("particles_00001.h5:/connectivity"), std::string::npos);
  std::size_t rows = 0, cols = 0;
  const std::vector<double> position = io::read_dataset(h5, "position", rows, cols);
  EXPECT_EQ(rows, std::size_t(kN * kN * kN));
  EXPECT_EQ(cols, 3u);
  const std::vector<double> id = io::read_dataset(h5, "id", rows, cols);
  const std::vector<double> one = io::read_dataset(h5, "volume_one", rows, cols);
  const std::vector<double> ftle = io::read_dataset(h5, "ftle", rows, cols);
  ASSERT_EQ(one.size(), id.size());
  std::size_t finite_ftle = 0;
  for (std::size_t i = 0; i < id.size(); ++i) {
    ASSERT_EQ(one[i], x0_by_id[std::size_t(id[i])] < 0 ? 1.0 : 0.0) << "row " << i;
    finite_ftle += std::isfinite(ftle[i]);
  }
  EXPECT_EQ(finite_ftle, id.size());  // a full periodic box: every fit succeeds
}

TEST(Pipeline, SnapshotsWaitForFinishWithoutAnOutputDirectory) {
  const std::string out = ::testing::TempDir() + "twinmix_analysis_pipeline_late";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  std::vector<double> x0_by_id;
  const json result = run(scene_with({{"snapshot_times_s", {0.0, 0.02}}}), out, x0_by_id, false);
  const json& written = result.at("diagnostics").at("snapshots").at("written");
  ASSERT_EQ(written.size(), 2u);
  std::size_t rows = 0, cols = 0;
  const std::string h5 = out + "/" + written[1].at("file").get<std::string>();
  EXPECT_EQ(io::read_dataset(h5, "volume_two", rows, cols).size(), std::size_t(kN * kN * kN));
  const std::string xdmf = read_text(out + "/snapshots/particles.xdmf");
  EXPECT_NE(xdmf.find("Time Value=\"0.02\""), std::string::npos);
}

// ParaView's default reader for .xdmf shows the particles as cells (issue 22: before, 14 565
// points and 0 cells, so Points and Surface views were empty). Needs pvpython (Debian's
// python3-paraview); skipped, saying so, where it is not installed.
TEST(Pipeline, ParaViewsDefaultXdmfReaderSeesOneCellPerParticle) {
  if (std::system("command -v pvpython > /dev/null 2>&1") != 0) {
    GTEST_SKIP() << "pvpython is not installed (apt-get install python3-paraview to run this test)";
  }
  const std::string out = ::testing::TempDir() + "twinmix_analysis_paraview";
  std::filesystem::remove_all(out);
  std::filesystem::create_directories(out);
  std::vector<double> x0;
  run(scene_with({{"snapshot_times_s", {0.0, 0.02}}}), out, x0);
  const std::string script = std::string(TWINMIX_SOURCE_DIR) + "/tests/analysis/paraview_check.py";
  const std::string command = "pvpython " + script + " " + out + "/snapshots/particles.xdmf 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  ASSERT_NE(pipe, nullptr);
  std::string text;
  char buffer[256];
  while (std::fgets(buffer, sizeof buffer, pipe)) text += buffer;
  ASSERT_EQ(::pclose(pipe), 0) << text;
  const std::string expected = "points " + std::to_string(kN * kN * kN) + " cells " +
                               std::to_string(kN * kN * kN);
  EXPECT_NE(text.find(expected), std::string::npos) << text;
}


// The error indicators' history (diagnostics.error_history): one sample at t = 0 and at every
// output, whose largest values are the indicators' maxima and whose last is the final state; the
// positions are those of particles in the box; and a run resumed from the analyses' state at an
// output (as from a checkpoint) ends with the same history, to the bit, as one that never stopped.
TEST(Pipeline, ErrorHistoryHasEveryOutputAndSurvivesAResume) {
  const scene::Scene sc = scene_with({{"mixing", false}, {"clearances", false}});
  std::vector<double> x0;
  const json whole = run(sc, std::string(), x0);
  const json& h = whole.at("diagnostics").at("error_history");
  const json& e = whole.at("error_indicators");
  ASSERT_EQ(h.at("t_s").size(), 5u);
  for (const char* key : {"density_deviation", "densest_at_mm", "max_speed_m_s", "fastest_at_mm",
                          "particles_inside_solid"}) {
    ASSERT_EQ(h.at(key).size(), 5u) << key;
  }
  double largest_deviation = 0, largest_speed = 0;
  for (std::size_t k = 0; k < 5; ++k) {
    EXPECT_NEAR(h["t_s"][k].get<double>(), 0.01 * k, 1e-12);
    largest_deviation = std::max(largest_deviation, h["density_deviation"][k].get<double>());
    largest_speed = std::max(largest_speed, h["max_speed_m_s"][k].get<double>());
    EXPECT_EQ(h["particles_inside_solid"][k], 0);
    const double lo_mm[3] = {-6, -6, 30}, side_mm = kN * kDp * 1e3;  // the periodic box
    for (const char* at : {"densest_at_mm", "fastest_at_mm"}) {
      ASSERT_EQ(h[at][k].size(), 3u);
      for (int axis = 0; axis < 3; ++axis) {
        EXPECT_GE(h[at][k][axis].get<double>(), lo_mm[axis] - 1e-9) << at;
        EXPECT_LE(h[at][k][axis].get<double>(), lo_mm[axis] + side_mm + 1e-9) << at;
      }
    }
  }
  EXPECT_GT(largest_deviation, 0);
  EXPECT_EQ(largest_deviation, e.at("max_density_deviation").get<double>());
  EXPECT_EQ(largest_speed, e.at("max_speed_m_s").get<double>());
  EXPECT_EQ(h["density_deviation"][4].get<double>(), e.at("final_density_deviation").get<double>());
  EXPECT_EQ(h["max_speed_m_s"][4].get<double>(), e.at("final_max_speed_m_s").get<double>());

  // Stopped after the second output: the analyses' state, then new analyses restored from it.
  sph::Simulation sim(sc, flow_box());
  auto first = analysis::make_analyses(sc, sim);
  for (auto& a : first) a->at_output(sim);
  for (int k = 1; k <= 2; ++k) {
    while (sim.time() < 0.01 * k) sim.step(0.01 * k);
    for (auto& a : first) a->at_output(sim);
  }
  auto resumed = analysis::make_analyses(sc, sim);
  ASSERT_EQ(resumed.size(), first.size());
  for (std::size_t a = 0; a < first.size(); ++a) resumed[a]->restore(first[a]->state());
  for (int k = 3; k <= 4; ++k) {
    while (sim.time() < 0.01 * k) sim.step(0.01 * k);
    for (auto& a : resumed) a->at_output(sim);
  }
  twinmix::io::RunResult result;
  for (auto& a : resumed) a->finish(sim, result, std::string());
  EXPECT_EQ(json(result).at("diagnostics").at("error_history"), h);
}
