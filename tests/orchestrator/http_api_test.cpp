// The HTTP API against a real server on a loopback port, with fake `twinmix run` children:
// submit, resubmit, list, status, runs, run detail, curves as JSON and CSV, cancel, trends,
// health, and every error case (400 with the validation errors, 404 JSON for unknown ids).
#include <gtest/gtest.h>

#include "orchestrator/http/http_trends.h"
#include "tests/orchestrator/http_support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;
using namespace std::chrono_literals;
using testing::body_json;
using testing::ServiceFixture;

constexpr const char* kJson = "application/json";

json study_body(const std::string& name = "api") {
  return {{"study", testing::channel_grid_study(name)}, {"tier", ""}};
}

void expect_json_error(const httplib::Result& r, int status, const std::string& fragment = "") {
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, status) << r->body;
  EXPECT_EQ(r->get_header_value("Content-Type"), kJson);
  const json body = body_json(r);
  ASSERT_TRUE(body.is_object()) << r->body;
  EXPECT_EQ(body["error"]["status"], status) << r->body;
  EXPECT_NE(body["error"]["message"].get<std::string>().find(fragment), std::string::npos)
      << r->body;
}

bool settled(httplib::Client& c, const std::string& study_id) {
  const json s = body_json(c.Get(("/api/studies/" + study_id).c_str()));
  return s.is_object() && s["counts"]["queued"] == 0 && s["counts"]["running"] == 0;
}

TEST(HttpApi, SubmitRunsTheStudyAndEveryReadEndpointShowsIt) {
  ServiceFixture f;
  auto c = f.client();
  const auto r = c.Post("/api/studies", study_body().dump(), kJson);
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 201) << r->body;
  const json created = body_json(r);
  const std::string id = created["study_id"];
  EXPECT_EQ(id, expand_study(testing::channel_grid_study("api"), "").study_id);
  EXPECT_EQ(r->get_header_value("Location"), "/api/studies/" + id);
  EXPECT_EQ(created["runs"].size(), 6u);
  EXPECT_EQ(created["submitted"]["queued"], 6);
  EXPECT_EQ(created["study"]["counts"]["total"], 6);

  ASSERT_TRUE(testing::wait_for([&] { return settled(c, id); }, 30s));
  const json status = body_json(c.Get(("/api/studies/" + id).c_str()));
  EXPECT_EQ(status["state"], "completed");
  EXPECT_EQ(status["counts"]["completed"], 6);
  EXPECT_DOUBLE_EQ(status["progress"].get<double>(), 1.0);
  EXPECT_EQ(status["spec"]["name"], "api");
  // By name as well as by id.
  EXPECT_EQ(body_json(c.Get("/api/studies/api"))["study_id"], id);

  const json list = body_json(c.Get("/api/studies"));
  ASSERT_EQ(list["studies"].size(), 1u);
  EXPECT_EQ(list["studies"][0]["study_id"], id);

  const json runs = body_json(c.Get(("/api/studies/" + id + "/runs").c_str()));
  ASSERT_EQ(runs["runs"].size(), 6u);
  EXPECT_EQ(runs["parameter_names"],
            json::array({"drive.wall_speed_m_s", "fluid.viscosity_pa_s"}));
  const json first = runs["runs"][0];
  EXPECT_EQ(first["status"], "completed");
  EXPECT_EQ(first["progress"], 1.0);
  EXPECT_EQ(first["wall_seconds"], 0.25);
  EXPECT_TRUE(first["parameters"].contains("fluid.viscosity_pa_s"));

  const std::string run_id = first["run_id"];
  const json run = body_json(c.Get(("/api/runs/" + run_id).c_str()));
  EXPECT_EQ(run["run_id"], run_id);
  EXPECT_EQ(run["status"], "completed");
  EXPECT_EQ(run["scene"]["geometry"]["element"], "channel");  // the resolved scene
  EXPECT_EQ(run["error_indicators"]["couette_l2"], 0.012);
  EXPECT_EQ(run["metrics"]["diagnostics.max_density_deviation"], 0.0031);
  ASSERT_EQ(run["provenance"].size(), 1u);
  EXPECT_EQ(run["provenance"][0]["attempt"], 1);
  EXPECT_EQ(run["studies"][0]["study_id"], id);

  // Curves carry every number exactly, null where the run recorded none.
  const json curves = body_json(c.Get(("/api/runs/" + run_id + "/curves").c_str()));
  const json expected = testing::awkward_result()["curves"];
  EXPECT_EQ(curves["t_s"], expected["t_s"]);
  EXPECT_EQ(curves["volume_one"], expected["volume_one"]);
  EXPECT_EQ(curves["volume_two"], expected["volume_two"]);
  const auto csv = c.Get(("/api/runs/" + run_id + "/curves?format=csv").c_str());
  ASSERT_TRUE(csv);
  EXPECT_EQ(csv->status, 200);
  EXPECT_EQ(csv->get_header_value("Content-Type"), "text/csv; charset=utf-8");
  EXPECT_EQ(csv->body.substr(0, csv->body.find('\n')), "t_s,volume_one,volume_two");
  EXPECT_NE(csv->body.find("\n0.25,0.30000000000000004,0.12345678901234568\n"), std::string::npos)
      << csv->body;
  EXPECT_NE(csv->body.find("\n0.5,0.79999999999999993,\n"), std::string::npos) << csv->body;
}

TEST(HttpApi, TheStudyListIsLatestFirst) {
  ServiceFixture f;
  auto c = f.client();
  for (const char* name : {"first", "second", "third"}) {
    const json body = {{"study", testing::channel_grid_study(name)}};
    ASSERT_EQ(c.Post("/api/studies", body.dump(), kJson)->status, 201);
  }
  const json list = body_json(c.Get("/api/studies"))["studies"];
  ASSERT_EQ(list.size(), 3u);
  EXPECT_EQ(list[0]["name"], "third");
  EXPECT_EQ(list[2]["name"], "first");
  // Pages of the list and of a study's runs, with the total beside them.
  const json page = body_json(c.Get("/api/studies?limit=2&offset=1"));
  ASSERT_EQ(page["studies"].size(), 2u);
  EXPECT_EQ(page["studies"][0]["name"], "second");
  EXPECT_EQ(page["total"], 3);
  EXPECT_EQ(page["offset"], 1);
  const json runs = body_json(c.Get("/api/studies/first/runs?limit=4&offset=4"));
  EXPECT_EQ(runs["runs"].size(), 2u);  // 6 runs: the last two
  EXPECT_EQ(runs["total"], 6);
  EXPECT_EQ(runs["runs"][0]["point"], 4);
  for (const char* bad : {"/api/studies?limit=0", "/api/studies?limit=abc", "/api/studies?offset=-1",
                          "/api/studies/first/runs?limit=100000"}) {
    const auto r = c.Get(bad);
    EXPECT_EQ(r->status, 400) << bad;
    EXPECT_NE(body_json(r)["error"]["message"].get<std::string>().find("must be an integer"),
              std::string::npos) << bad;
  }
}

TEST(HttpApi, IdenticalResubmissionReturnsTheExistingStudy) {
  ServiceFixture f;
  auto c = f.client();
  const auto first = c.Post("/api/studies", study_body().dump(), kJson);
  ASSERT_EQ(first->status, 201);
  ASSERT_TRUE(testing::wait_for([&] { return settled(c, body_json(first)["study_id"]); }, 30s));
  // The bare study file with ?tier= is the same study.
  const auto again =
      c.Post("/api/studies?tier=", testing::channel_grid_study("api").dump(), kJson);
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 200) << again->body;
  const json body = body_json(again);
  EXPECT_EQ(body["study_id"], body_json(first)["study_id"]);
  EXPECT_TRUE(body["submitted"]["existed"]);
  EXPECT_EQ(body["submitted"]["reused"], 6);
  EXPECT_EQ(body["submitted"]["queued"], 0);
  EXPECT_EQ(body_json(c.Get("/api/studies"))["studies"].size(), 1u);
}

TEST(HttpApi, InvalidStudiesAreRefusedWithEveryErrorAndNothingIsStored) {
  ServiceFixture f;
  auto c = f.client();
  json spec = testing::channel_grid_study("bad");
  spec["axes"]["fluid.viscosity_pa_s"] = {1e-3, -1.0};
  spec["axes"]["geometry.no_such_key"] = {1};
  const auto r = c.Post("/api/studies", json{{"study", spec}}.dump(), kJson);
  expect_json_error(r, 400, "refused (2 errors)");
  const json details = body_json(r)["error"]["details"];
  ASSERT_EQ(details.size(), 2u) << details.dump();
  std::set<std::string> paths;
  for (const auto& d : details) {
    paths.insert(d["study_path"].get<std::string>());
    EXPECT_FALSE(d["reason"].get<std::string>().empty());
  }
  EXPECT_TRUE(paths.count(R"(axes["geometry.no_such_key"])")) << details.dump();
  EXPECT_TRUE(paths.count(R"(axes["fluid.viscosity_pa_s"][1])")) << details.dump();

  expect_json_error(c.Post("/api/studies", R"({"study": {"name": )", kJson), 400,
                    "malformed JSON");
  expect_json_error(c.Post("/api/studies", "", kJson), 400, "empty");
  expect_json_error(c.Post("/api/studies", "[1, 2]", kJson), 400, "JSON object");
  expect_json_error(c.Post("/api/studies", R"({"study": {}, "tier": 3})", kJson), 400, "tier");
  expect_json_error(c.Post("/api/studies", R"({"study": {}, "extra": 1})", kJson), 400, "extra");
  expect_json_error(c.Post("/api/studies", R"({"study": "text"})", kJson), 400, "refused");
  expect_json_error(c.Post("/api/studies", "\"\xff\xfe\"", kJson), 400, "malformed");
  expect_json_error(c.Post("/api/studies",
                           std::string(10000, '[') + std::string(10000, ']'), kJson),
                    400, "nested deeper");
  // A tier the study does not have.
  expect_json_error(c.Post("/api/studies",
                           json{{"study", testing::channel_grid_study()}, {"tier", "nope"}}.dump(),
                           kJson),
                    400, "refused");
  EXPECT_TRUE(body_json(c.Get("/api/studies"))["studies"].empty());
  EXPECT_TRUE(body_json(c.Get("/api/health"))["status"] == "ok");  // still serving
}

TEST(HttpApi, UnknownIdsAndPathsGive404Json) {
  ServiceFixture f;
  auto c = f.client();
  expect_json_error(c.Get("/api/studies/0123456789abcdef"), 404, "no study");
  expect_json_error(c.Get("/api/studies/nope/runs"), 404, "no study");
  expect_json_error(c.Get("/api/studies/nope/trends"), 404, "no study");
  expect_json_error(c.Post("/api/studies/nope/cancel", "", kJson), 404, "no study");
  expect_json_error(c.Get(("/api/runs/" + std::string(64, 'a')).c_str()), 404, "no run");
  expect_json_error(c.Get("/api/runs/not-hex';DROP TABLE runs;--"), 404, "no run");
  expect_json_error(c.Get(("/api/runs/" + std::string(64, 'b') + "/curves").c_str()), 404,
                    "no run");
  expect_json_error(c.Get("/api/nothing-here"), 404, "no endpoint");
  expect_json_error(c.Post("/api/nothing-here", "{}", kJson), 404, "no endpoint");
  expect_json_error(c.Get(("/api/studies/" + std::string(5000, 'x')).c_str()), 404, "no study");
}

TEST(HttpApi, CurvesInAnUnknownFormatAre400) {
  ServiceFixture f;
  auto c = f.client();
  const auto r = c.Post("/api/studies", study_body().dump(), kJson);
  const std::string run_id = body_json(r)["runs"][0]["run_id"];
  expect_json_error(c.Get(("/api/runs/" + run_id + "/curves?format=xml").c_str()), 400, "format");
}

// A run's cross-section: the SVG of its extruder (run::cross_section_svg), 404 for a channel.
TEST(HttpApi, ARunsCrossSectionIsItsExtrudersSvgAndAChannelHasNone) {
  ServiceFixture f;
  auto c = f.client();
  json kneading = testing::channel_grid_study("section");
  kneading["base"] = {{"geometry", {{"element", "kneading"}}}, {"resolution", {{"dp_mm", 4.0}}}};
  kneading["axes"] = {{"geometry.stagger_deg", {30}}};
  const auto made = c.Post("/api/studies", json{{"study", kneading}}.dump(), kJson);
  ASSERT_EQ(made->status, 201) << made->body;
  const std::string run_id = body_json(made)["runs"][0]["run_id"];
  const auto svg = c.Get(("/api/runs/" + run_id + "/section.svg").c_str());
  ASSERT_TRUE(svg);
  EXPECT_EQ(svg->status, 200);
  EXPECT_EQ(svg->get_header_value("Content-Type"), "image/svg+xml");
  EXPECT_EQ(svg->body.rfind("<svg", 0), 0u) << svg->body.substr(0, 80);
  EXPECT_NE(svg->body.find("kneading"), std::string::npos);
  const auto channel = c.Post("/api/studies", study_body().dump(), kJson);
  const std::string channel_run = body_json(channel)["runs"][0]["run_id"];
  expect_json_error(c.Get(("/api/runs/" + channel_run + "/section.svg").c_str()), 404,
                    "no extruder cross-section");
  expect_json_error(c.Get(("/api/runs/" + std::string(64, 'c') + "/section.svg").c_str()), 404, "no run");
}

// The children sleep 20 s, so two are running and four queued whenever the cancel comes. (The
// variable was once unset right after the fixture was built, before any launch: the children then
// ran in milliseconds and the counts depended on when the poll below saw two running.)
TEST(HttpApi, CancelStopsTheStudysUnfinishedRuns) {
  const testing::ScopedEnv slow("FAKE_SLEEP_S", "20");  // outlives the fixture's scheduler
  ServiceFixture f;
  auto c = f.client();
  const auto r = c.Post("/api/studies", study_body("slow").dump(), kJson);
  ASSERT_EQ(r->status, 201);
  const std::string id = body_json(r)["study_id"];
  ASSERT_TRUE(testing::wait_for(
      [&] { return body_json(c.Get(("/api/studies/" + id).c_str()))["counts"]["running"] == 2; },
      10s));
  const auto cancel = c.Post(("/api/studies/" + id + "/cancel").c_str(), "", kJson);
  ASSERT_TRUE(cancel);
  ASSERT_EQ(cancel->status, 200) << cancel->body;
  EXPECT_EQ(body_json(cancel)["cancelled_queued"], 4);
  EXPECT_EQ(body_json(cancel)["cancelled_running"].size(), 2u);
  ASSERT_TRUE(testing::wait_for([&] { return settled(c, id); }, 15s));
  const json status = body_json(c.Get(("/api/studies/" + id).c_str()));
  EXPECT_EQ(status["counts"]["cancelled"], 6);
  EXPECT_EQ(status["state"], "cancelled");
}

std::size_t runs_in(httplib::Client& c, const std::string& study_path, const std::string& status) {
  std::size_t n = 0;
  const json runs = body_json(c.Get((study_path + "/runs").c_str()));
  for (const auto& run : runs["runs"]) n += run["status"] == status;
  return n;
}

// The status answers are kept while the database is unchanged; a commit by any other
// connection (here one that is neither the service's nor its scheduler's, as `twinmix study
// cancel` in another process would be) is seen by the next request.
TEST(HttpApi, StatusAnswersFollowACommitOfAnotherConnection) {
  const testing::ScopedEnv slow("FAKE_SLEEP_S", "20");  // outlives the fixture's scheduler
  ServiceFixture f;
  auto c = f.client();
  const std::string id = body_json(c.Post("/api/studies", study_body("seen").dump(), kJson))["study_id"];
  const std::string path = "/api/studies/" + id;
  ASSERT_TRUE(testing::wait_for(
      [&] { return body_json(c.Get(path.c_str()))["counts"]["running"] == 2; }, 10s));
  for (int i = 0; i < 8; ++i) {  // every read connection has the answer now
    EXPECT_EQ(body_json(c.Get(path.c_str()))["counts"]["queued"], 4);
    EXPECT_EQ(body_json(c.Get("/api/studies"))["studies"][0]["counts"]["queued"], 4);
    EXPECT_EQ(runs_in(c, path, "running"), 2u);
  }
  Store other(f.dir / "service.db");
  EXPECT_EQ(other.cancel_study(id).cancelled_queued, 4u);
  for (int i = 0; i < 8; ++i) {
    const json status = body_json(c.Get(path.c_str()));
    EXPECT_EQ(status["counts"]["queued"], 0);
    EXPECT_EQ(status["counts"]["cancelled"], 6);
    EXPECT_EQ(body_json(c.Get("/api/studies"))["studies"][0]["counts"]["cancelled"], 6);
    EXPECT_EQ(runs_in(c, path, "cancelled"), 6u);
  }
}

TEST(AnswerCache, AnAnswerIsFoundOnlyAtTheVersionItWasKeptAt) {
  AnswerCache cache;
  EXPECT_FALSE(cache.find("/a", 1));
  cache.keep("/a", 1, "one");
  cache.keep("/b", 1, "bee");
  EXPECT_EQ(cache.find("/a", 1), "one");
  EXPECT_EQ(cache.find("/b", 1), "bee");
  EXPECT_FALSE(cache.find("/a", 2));
  cache.keep("/a", 2, "two");  // a new version drops the answers of the old one
  EXPECT_EQ(cache.find("/a", 2), "two");
  EXPECT_FALSE(cache.find("/b", 2));
  EXPECT_FALSE(cache.find("/a", 1));
  cache.keep("/a", 1, "late");  // a slow thread's answer at the old version: misses, never stale
  EXPECT_FALSE(cache.find("/a", 2));
  EXPECT_EQ(cache.find("/a", 1), "late");
}

TEST(HttpApi, TrendsAnswer501UntilTheCheckerIsWiredAndItsResultWhenItIs) {
  {
    ServiceFixture f;
    auto c = f.client();
    const std::string id = body_json(c.Post("/api/studies", study_body().dump(), kJson))["study_id"];
    expect_json_error(c.Get(("/api/studies/" + id + "/trends").c_str()), 501, "trend checker");
  }
  HttpOptions options;
  options.trends = [](const StoreReader&, const StudyRecord& study) {
    return json{{"study", study.study_id}, {"claims", json::array()}};
  };
  ServiceFixture f(options);
  auto c = f.client();
  const std::string id = body_json(c.Post("/api/studies", study_body().dump(), kJson))["study_id"];
  const auto r = c.Get(("/api/studies/" + id + "/trends").c_str());
  ASSERT_EQ(r->status, 200);
  EXPECT_EQ(body_json(r)["study"], id);
}

TEST(HttpApi, TrendsOfAStudyAreTheCheckersClaimsAboutIt) {
  HttpOptions options;
  options.trends = trends_for_study;
  ServiceFixture f(options);
  auto c = f.client();
  const std::string id = body_json(c.Post("/api/studies", study_body().dump(), kJson))["study_id"];
  const auto r = c.Get(("/api/studies/" + id + "/trends").c_str());
  ASSERT_TRUE(r);
  ASSERT_EQ(r->status, 200) << r->body;
  const json body = body_json(r);
  EXPECT_EQ(body["study_id"], id);
  EXPECT_TRUE(body["claims"].is_array());
  EXPECT_TRUE(body["claims"].empty());  // a channel study is none of the paper's
  EXPECT_FALSE(body.contains("convergence"));
}

TEST(HttpApi, HealthReportsTheSchema) {
  ServiceFixture f;
  auto c = f.client();
  const auto r = c.Get("/api/health");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(body_json(r)["status"], "ok");
  EXPECT_EQ(body_json(r)["schema_version"], f.store->schema_version());
}

}  // namespace
}  // namespace twinmix::orchestrator
