// What the orchestrator reads from a child: progress lines on stderr and its result.json. Bad
// output is an error value, never an exception.
#include <gtest/gtest.h>

#include "orchestrator/run/progress_line.h"
#include "orchestrator/store/result_file.h"
#include "solver/run/result.h"
#include "tests/orchestrator/support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

TEST(ProgressLine, ReadsTheContractAndIgnoresEverythingElse) {
  const auto p = parse_progress_line(
      R"({"event":"progress","t_s":1.5,"end_s":6,"step":120,"wall_s":3.25,"eta_s":9.75})");
  ASSERT_TRUE(p);
  EXPECT_EQ(p->sim_time_s, 1.5);
  EXPECT_EQ(p->end_time_s, 6);
  EXPECT_EQ(p->step, 120);
  EXPECT_EQ(p->elapsed_s, 3.25);
  EXPECT_EQ(p->eta_s, 9.75);
  for (const char* line : {"", "warning: gap below dp", "{", R"({"event":"warning","t_s":1})",
                           "[1, 2]", "{\"event\":\"progress\""}) {
    EXPECT_FALSE(parse_progress_line(line)) << line;
  }
  const auto odd = parse_progress_line(R"({"event":"progress","t_s":"soon","end_s":6})");
  ASSERT_TRUE(odd);  // a field of the wrong type reads as 0, never throws
  EXPECT_EQ(odd->sim_time_s, 0);
  EXPECT_EQ(odd->end_time_s, 6);
}

TEST(ResultFile, ReadsTheContract) {
  const ResultRead read = parse_result(testing::awkward_result());
  ASSERT_TRUE(read.result) << read.error;
  EXPECT_EQ(read.result->status, run::result::Status::Completed);
  EXPECT_EQ(read.result->curves.t_s.size(), 5u);
  EXPECT_FALSE(read.result->curves.volume_two[2].has_value());  // null
  ASSERT_TRUE(read.result->particles);
  EXPECT_EQ(read.result->particles->wall, 600);
  EXPECT_EQ(read.result->provenance["host"], "fake-host");
}

TEST(ResultFile, MalformedResultsAreErrorsNotCrashes) {
  json r = testing::awkward_result();
  r["curves"]["volume_one"].push_back(1.0);  // one value more than t_s
  EXPECT_NE(parse_result(r).error.find("volume_one"), std::string::npos);
  r = testing::awkward_result();
  r["status"] = "finished";
  EXPECT_FALSE(parse_result(r).result);
  EXPECT_FALSE(parse_result(json::array()).result);
  r = testing::awkward_result();
  r["curves"]["t_s"][1] = "x";
  EXPECT_FALSE(parse_result(r).result);
  testing::TempDir dir;
  testing::write_text(dir / "result.json", "{\"status\": \"compl");  // cut short
  EXPECT_NE(read_result_file(dir / "result.json").error.find("malformed"), std::string::npos);
  EXPECT_NE(read_result_file(dir / "none.json").error.find("no none.json"), std::string::npos);
  // A validation scene has no curves, or only t_s.
  r = testing::awkward_result();
  r["curves"] = {{"t_s", {0, 1}}};
  ASSERT_TRUE(parse_result(r).result);
  EXPECT_TRUE(parse_result(r).result->curves.volume_one.empty());
  r.erase("curves");
  EXPECT_TRUE(parse_result(r).result);
  // Another version of the file is refused with both versions named; this one is read.
  r = testing::awkward_result();
  r[run::result::kResultVersion] = run::result::kVersion + 1;
  EXPECT_NE(parse_result(r).error.find("version 2, this twinmix reads 1"), std::string::npos)
      << parse_result(r).error;
  r[run::result::kResultVersion] = run::result::kVersion;
  EXPECT_TRUE(parse_result(r).result);
}

}  // namespace
}  // namespace twinmix::orchestrator
