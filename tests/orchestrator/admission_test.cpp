// Admission control (orchestrator/study/admission.h): the estimate of a run before anything is built,
// against the particles the set-up builds; an impossible study refused with its estimate, nothing
// stored; a large study needs allow_large.
#include "orchestrator/study/admission.h"

#include <gtest/gtest.h>

#include "solver/run/estimate.h"
#include "solver/run/run.h"
#include "solver/sph/constants.h"
#include "solver/sph/stages.h"
#include "tests/orchestrator/http_support.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

scene::Scene resolved(const json& user) {
  const scene::Resolution r = run::validate_scene(user);
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  return r.scene;
}

// The estimate is within 10 % of the built fluid count and 35 % of the wall count (the walls'
// rims and layers are counted on a grid of the cross-section), set before it was first run.
TEST(Admission, TheEstimateIsCloseToTheParticlesTheSetUpBuilds) {
  for (const json& user :
       {json{{"geometry", {{"element", "kneading"}}}, {"resolution", {{"dp_mm", 3.0}}}},
        json{{"geometry", {{"element", "screw"}}}, {"resolution", {{"dp_mm", 2.5}}}},
        json{{"geometry", {{"element", "screw"}}}, {"resolution", {{"dp_mm", 3.0}}},
             {"fluid", {{"fill_fraction", 0.5}}}},
        json{{"geometry", {{"element", "channel"}}}, {"resolution", {{"dp_mm", 0.1}}}}}) {
    const scene::Scene scene = resolved(user);
    const run::RunEstimate e = run::estimate(scene);
    geometry::StartOptions lattice;
    lattice.relax = false;
    sph::Setup setup = run::build_setup(scene, lattice);
    setup.particles.finalise();
    const double fluid = double(setup.particles.n_fluid), wall = double(setup.particles.n_wall());
    EXPECT_NEAR(e.fluid_particles / fluid, 1, 0.10) << user.dump() << ": " << e.fluid_particles
                                                    << " vs " << fluid;
    EXPECT_NEAR(e.wall_particles / wall, 1, 0.35) << user.dump() << ": " << e.wall_particles
                                                  << " vs " << wall;
    EXPECT_DOUBLE_EQ(e.memory_bytes, run::kRunBaseBytes + run::kRunBytesPerParticle * e.particles());
    // The time step is the run's first (eq. 7 at the start's smallest density, which is rho0 up
    // to the hydrostatic compression, below 1 %, of a viscous term below 1 % of c): within 1e-3.
    const double first_step = sph::stable_time_step(setup.particles, sph::derive_constants(scene, setup));
    EXPECT_NEAR(e.time_step_s / first_step, 1, 1e-3) << user.dump();
    // The steps from t = 0 to the end, and before it the settled start of a free surface.
    const double settle_s = scene.fluid.fill_fraction < 1 ? scene.resolution.settle_s : 0;
    EXPECT_EQ(e.steps, std::ceil((scene.time.end_s + settle_s) / e.time_step_s));
  }
}

// A run of the paper's resolution (dp 0.75 mm, the kneading block, 60 s: issue 19 counts 27 548
// steps and 6.6 h on 2 threads) is refused against a limit of one core-hour, naming its steps and
// cost; the default limits (a week of the machine's cores) admit it.
TEST(Admission, ARunBeyondTheCoreSecondsLimitIsRefusedWithItsEstimate) {
  const ExpandedStudy paper = expand_study(json::parse(R"({"name": "paper-60s",
      "base": {"geometry": {"element": "kneading"}, "resolution": {"dp_mm": 0.75},
               "time": {"end_s": 60}},
      "axes": {"geometry.stagger_deg": [30]}})"), "");
  ASSERT_TRUE(paper.ok()) << format_study_errors(paper.errors);
  const run::RunEstimate e = run::estimate(resolved(paper.points[0].scene));
  EXPECT_NEAR(e.steps / 27548, 1, 0.02) << e.steps;
  AdmissionLimits limits;
  limits.max_core_seconds = 3600;
  const auto errors = admit(paper, limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_EQ(errors[0].scene_path, "time.end_s");
  for (const char* needle : {"steps of", "to t = 60 s", "core-hours, beyond the 1 core-hours"})
    EXPECT_NE(errors[0].reason.find(needle), std::string::npos) << needle << ": " << errors[0].reason;
  EXPECT_TRUE(admit(paper, default_admission_limits()).empty());
}

TEST(Admission, ARunsDefaultMemoryLimitFollowsItsEstimate) {
  const json scene = {{"geometry", {{"element", "kneading"}}}, {"resolution", {{"dp_mm", 3.0}}}};
  const run::RunEstimate e = run::estimate(resolved(scene));
  EXPECT_DOUBLE_EQ(run_memory_limit_bytes(e, 4),
                   2 * e.memory_bytes + kRunAddressSpaceBaseBytes + 4 * kRunAddressSpacePerThreadBytes);
  // What a launch gets: that limit, none under AddressSanitizer, none without an estimate.
  EXPECT_DOUBLE_EQ(run_memory_limit_bytes(scene, 4), kDefaultRunMemoryLimits ? run_memory_limit_bytes(e, 4) : 0);
  EXPECT_EQ(run_memory_limit_bytes(json{{"geometry", {{"element", "no such"}}}}, 1), 0);
}

TEST(Admission, AStudyBeyondTheMachineIsRefusedWithItsEstimate) {
  const ExpandedStudy study = expand_study(json::parse(R"({"name": "tiny-dp",
      "base": {"geometry": {"element": "kneading"}, "resolution": {"dp_mm": 0.001}},
      "axes": {"geometry.stagger_deg": [30, 60]}})"), "");
  ASSERT_TRUE(study.ok()) << format_study_errors(study.errors);
  AdmissionLimits limits;
  limits.max_memory_bytes = 8.0 * (1 << 30);
  const std::vector<StudyError> errors = admit(study, limits);
  ASSERT_EQ(errors.size(), 2u);
  EXPECT_EQ(errors[0].points, std::vector<std::size_t>{0});
  EXPECT_EQ(errors[0].scene_path, "resolution.dp_mm");
  for (const char* needle : {"run ", "fluid", "MiB of memory", "beyond the 8192 MiB"}) {
    EXPECT_NE(errors[0].reason.find(needle), std::string::npos) << needle << ": " << errors[0].reason;
  }
  EXPECT_NE(errors[0].reason.find(study.points[0].run_id.substr(0, 16)), std::string::npos);
  // The paper's resolution fits 8 GiB.
  const ExpandedStudy paper = expand_study(json::parse(R"({"name": "paper-dp",
      "base": {"geometry": {"element": "kneading"}, "resolution": {"dp_mm": 0.75}},
      "axes": {"geometry.stagger_deg": [30]}})"), "");
  EXPECT_TRUE(admit(paper, limits).empty());
}

TEST(Admission, ALargeStudyNeedsAllowLarge) {
  const ExpandedStudy study = expand_study(json::parse(R"({"name": "many",
      "base": {"geometry": {"element": "channel"}, "resolution": {"dp_mm": 0.1}},
      "axes": {"fluid.viscosity_pa_s": [0.001, 0.002, 0.003, 0.004, 0.005]}})"), "");
  ASSERT_TRUE(study.ok());
  AdmissionLimits limits;
  limits.max_runs = 4;
  const auto errors = admit(study, limits);
  ASSERT_EQ(errors.size(), 1u);
  EXPECT_NE(errors[0].reason.find("5 points, more than the limit of 4"), std::string::npos);
  limits.allow_large = true;
  EXPECT_TRUE(admit(study, limits).empty());
}

TEST(Admission, TheServiceAnswers400NamingTheRunAndStoresNothing) {
  HttpOptions options;
  options.admission.max_memory_bytes = 8.0 * (1 << 30);
  options.admission.max_runs = 2;
  testing::ServiceFixture f(options);
  auto c = f.client();
  const json tiny = json::parse(R"({"name": "tiny-dp",
      "base": {"geometry": {"element": "kneading"}, "resolution": {"dp_mm": 0.001}},
      "axes": {"geometry.stagger_deg": [30]}})");
  auto r = c.Post("/api/studies", json{{"study", tiny}}.dump(), "application/json");
  ASSERT_TRUE(r);
  EXPECT_EQ(r->status, 400);
  const json body = testing::body_json(r);
  EXPECT_NE(body["error"]["details"][0]["reason"].get<std::string>().find("MiB of memory"),
            std::string::npos) << r->body;
  EXPECT_TRUE(testing::body_json(c.Get("/api/studies"))["studies"].empty());
  // Three runs against a limit of two: refused, then accepted with allow_large.
  json three = testing::channel_grid_study();
  three["axes"] = {{"fluid.viscosity_pa_s", {0.001, 0.002, 0.003}}};
  r = c.Post("/api/studies", json{{"study", three}}.dump(), "application/json");
  EXPECT_EQ(r->status, 400) << r->body;
  r = c.Post("/api/studies?allow_large=true", json{{"study", three}}.dump(), "application/json");
  EXPECT_EQ(r->status, 201) << r->body;
}

}  // namespace
}  // namespace twinmix::orchestrator
