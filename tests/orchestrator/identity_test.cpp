// Canonical JSON and run ids: one form per value, a hash that changes only when the run does.
#include <gtest/gtest.h>

#include <fstream>

#include "orchestrator/study/canonical_json.h"
#include "orchestrator/study/run_identity.h"
#include "orchestrator/study/sha256.h"
#include "orchestrator/study/study.h"
#include "solver/scene/scene.h"

namespace twinmix::orchestrator {
namespace {

using nlohmann::json;

TEST(CanonicalJson, NumbersHaveOneForm) {
  EXPECT_EQ(canonical_json(json::parse("3")), "3");
  EXPECT_EQ(canonical_json(json::parse("3.0")), "3");
  EXPECT_EQ(canonical_json(json::parse("3e0")), "3");
  EXPECT_EQ(canonical_json(json::parse("-0.0")), "0");
  EXPECT_EQ(canonical_json(json::parse("0.1")), "0.1");
  EXPECT_EQ(canonical_json(json(0.1 + 0.2)), "0.30000000000000004");
  EXPECT_EQ(canonical_json(json::parse("2.5e-5")), canonical_json(json::parse("0.000025")));
  EXPECT_EQ(canonical_json(json::parse("1e300")), "1e+300");
  // Every canonical number reads back to the same double.
  for (double v : {0.1, 1.0 / 3, 5e-324, 1.7976931348623157e308, -2.5e-5, 123456789.125}) {
    EXPECT_EQ(json::parse(canonical_number(v)).get<double>(), v) << canonical_number(v);
  }
}

TEST(CanonicalJson, KeysSortedNoWhitespaceAsciiStrings) {
  const json a = json::parse(R"({"b": [1, 2.0, {"y": 1, "x": "é"}], "a": true, "c": null})");
  EXPECT_EQ(canonical_json(a), R"({"a":true,"b":[1,2,{"x":"\u00e9","y":1}],"c":null})");
}

TEST(Sha256, MatchesTheStandardTestVector) {
  EXPECT_EQ(sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");
}

json resolved(const json& user) {
  const scene::Resolution r = scene::resolve(user);
  EXPECT_TRUE(r.ok()) << scene::format_errors(r.errors);
  return r.scene.resolved;
}

TEST(RunId, SameResolvedSceneSameIdHoweverWritten) {
  const json terse = {{"geometry", {{"element", "kneading"}}}};
  // The same scene with defaults spelled out, integers as floats and keys in another order.
  const json verbose = json::parse(R"({"fluid": {"fill_fraction": 1.0, "density_kg_m3": 1e3},
      "geometry": {"stagger_deg": 30.0, "element": "kneading", "length_mm": 75}})");
  EXPECT_EQ(run_id(resolved(terse)), run_id(resolved(verbose)));
  EXPECT_EQ(run_id(resolved(terse)).size(), 64u);
}

TEST(RunId, ChangesWithAnyValueAndWithTheModelVersion) {
  const json base = resolved({{"geometry", {{"element", "kneading"}}}});
  json other = base;
  other["geometry"]["stagger_deg"] = 60.0;
  EXPECT_NE(run_id(base), run_id(other));
  EXPECT_NE(run_id(base, "model-a"), run_id(base, "model-b"));
  EXPECT_EQ(run_id(base), sha256_hex(canonical_json(identity_document(base))));
  EXPECT_EQ(identity_document(base)["model_version"], TWINMIX_MODEL_VERSION);
}

// Ids of shipped studies. The resolved scenes are pinned through their run ids under the model
// version before issue 23's restructuring (twinmix-sph-3; `twinmix study FILE --dry-run` of
// commit 344fe97): a refactoring that changes no run changes none of them. The study and run ids
// of this build are pinned too: they changed with the model version twinmix-sph-4 (the viscous
// bound on the sound speed, docs/physics.md), again with twinmix-sph-5 (the dummy layers under
// covered rims) and with twinmix-sph-6 (the single-layer wall's multiple normals at sharp edges,
// session 12; the adami walls' results unchanged), and a change of them without a change of
// model version is a defect. The one exception: a new scene parameter is part of every resolved scene, so the scene's
// wall.background_pressure_over_b (2026-12-22, default 0: the same results, the goldens' fields
// unchanged) changed every run id here, the twinmix-sph-3 ones too, and no study id; so did
// resolution.settle_s (session 6, default 1 s: it changes the partial fills' results, and their
// run ids with them), and wall.background_pressure_faded (session 14, default false: the same
// results).
TEST(RunId, IdsOfShippedStudiesAreUnchangedByRefactoring) {
  struct Known {
    const char* file;
    const char* tier;
    const char* study_id;                           // this model version
    std::vector<const char*> run_id_prefixes;       // this model version
    std::vector<const char*> sph3_run_id_prefixes;  // the same scenes under twinmix-sph-3
  };
  const Known known[] = {
      // fig09's study id changed on 2026-12-22 with its file (the tier fine_30s added, push-out
      // in the fine tiers; then the wall background pressure and V = 3 omega R_t in place of the
      // push-out, and the tier fine_10s; then the reduced tier's one set of settings, session 6:
      // a study's id covers its whole file); its smoke runs changed in session 6, when the smoke
      // tier took the full fills' settings (the wall background pressure, V = 3 omega R_t); the
      // study id again in session 8 (the paper_window tier took the fine tiers' two settings)
      // and in session 12 (the tier paper_wall added).
      {"studies/fig09.json", "smoke", "f2869a2afff76c90", {"ae5a0b4aec5b982d", "cd818adc8b233e96"},
       {"2dec9c43facbf702", "d76dbcaa4b798f77"}},
      // fig15's id changed in session 6 (a list design, the full point with its own settings).
      {"studies/fig15.json", "", "b1d926ba8a7abbb9", {"96d6182265ec81c8", "9200b9e2b7fe6426"},
       {"94c7c171b93052ed", "46945692864fe081"}},
      {"studies/demo.json", "", "2566c9eb5dd87dfa", {"0ec2c9b9e78e2532", "3ea1b2337c02a713"},
       {"4c53f1cd5bc15eb8", "fc76f12b924b0c35"}}};
  ASSERT_STREQ(TWINMIX_MODEL_VERSION, "twinmix-sph-6") << "a new model version pins new ids here";
  for (const Known& k : known) {
    std::ifstream in(std::string(TWINMIX_SOURCE_DIR) + "/" + k.file);
    const ExpandedStudy study = expand_study(json::parse(in), k.tier);
    ASSERT_TRUE(study.ok()) << k.file << ": " << format_study_errors(study.errors);
    EXPECT_EQ(study.study_id, k.study_id) << k.file;
    for (std::size_t i = 0; i < k.run_id_prefixes.size(); ++i) {
      const StudyPoint& point = study.points.at(i);
      EXPECT_EQ(point.run_id.substr(0, 16), k.run_id_prefixes[i]) << k.file << " point " << i;
      EXPECT_EQ(run_id(point.scene, "twinmix-sph-3").substr(0, 16), k.sph3_run_id_prefixes[i])
          << k.file << " point " << i << ": its resolved scene changed";
    }
  }
}

}  // namespace
}  // namespace twinmix::orchestrator
