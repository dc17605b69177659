// The bad inputs of docs/reliability.md: scenes, studies and HTTP requests that must be refused,
// each with the JSON path and the part of the reason its error must give. Large inputs (deep
// nesting, enormous arrays) are built here rather than stored.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace twinmix::reliability {

enum class Kind { Scene, Study, Http };

inline std::string to_string(Kind k) {
  switch (k) {
    case Kind::Scene: return "scene";
    case Kind::Study: return "study";
    case Kind::Http: return "HTTP";
  }
  return "";
}

struct BadInput {
  Kind kind = Kind::Scene;
  std::string what;   // the row's description
  std::string input;  // the file (scene, study) or the request body (HTTP)
  std::string path;   // the JSON path the error names; "" for an HTTP error about no JSON value
  std::string reason; // a part of the reason the error gives
  std::string outcome;  // "exit 1", "HTTP 400", ...
  std::string shown;    // the input as the table shows it; "" = the input itself
  std::string tier;     // study: --tier
  // HTTP only
  std::string method = "POST";
  std::string target = "/api/studies";
  std::string content_type = "application/json";
  bool authorised = true;
  std::string file = "case.json";
};

namespace detail {

using nlohmann::json;

inline std::string nested(std::size_t levels) {
  return std::string(levels, '[') + std::string(levels, ']');
}

inline std::string zeros(std::size_t n) {
  std::string out = "[0";
  for (std::size_t i = 1; i < n; ++i) out += ",0";
  return out + "]";
}

inline BadInput scene(std::string what, std::string input, std::string path, std::string reason,
                      std::string shown = "") {
  BadInput c;
  c.kind = Kind::Scene;
  c.what = std::move(what);
  c.input = std::move(input);
  c.path = std::move(path);
  c.reason = std::move(reason);
  c.outcome = "exit 1";
  c.shown = std::move(shown);
  return c;
}

inline BadInput study(std::string what, std::string input, std::string path, std::string reason,
                      std::string shown = "") {
  BadInput c = scene(std::move(what), std::move(input), std::move(path), std::move(reason),
                     std::move(shown));
  c.kind = Kind::Study;
  c.outcome = "exit 2";
  return c;
}

inline BadInput http(std::string what, std::string body, int status, std::string path,
                     std::string reason) {
  BadInput c;
  c.kind = Kind::Http;
  c.what = std::move(what);
  c.input = std::move(body);
  c.path = std::move(path);
  c.reason = std::move(reason);
  c.outcome = "HTTP " + std::to_string(status);
  return c;
}

inline BadInput get(std::string what, std::string target, int status, std::string reason) {
  BadInput c = http(std::move(what), "", status, "", std::move(reason));
  c.method = "GET";
  c.target = std::move(target);
  c.shown = "GET " + c.target.substr(0, 60) + (c.target.size() > 60 ? "..." : "");
  return c;
}

// A small channel study that is valid; the cases break one thing in it.
inline json good_study() {
  return json::parse(R"({"name": "bad-input", "base": {"geometry": {"element": "channel"},
    "resolution": {"dp_mm": 0.1}, "time": {"end_s": 0.05}},
    "axes": {"fluid.viscosity_pa_s": [1e-3, 2e-3]}, "tiers": {"smoke": {"time.end_s": 0.01}}})");
}

inline std::string with(const std::string& key, const json& value) {
  json s = good_study();
  s[key] = value;
  return s.dump();
}

inline std::string with_axes(const json& axes) { return with("axes", axes); }

inline std::string with_base(const std::string& group, const json& body) {
  json s = good_study();
  s["base"][group] = body;
  return s.dump();
}

}  // namespace detail

inline std::vector<BadInput> bad_inputs() {
  using namespace detail;
  const std::string deep = nested(100000);
  const std::string deep_shown = "[[[[ ... 100000 levels ... ]]]]";
  const std::string big = zeros(20000);
  const std::string big_shown = "[0, 0, ... 20000 numbers]";
  std::string sections = "[";
  for (int i = 0; i < 101; ++i) sections += std::string(i ? "," : "") + R"({"element":"screw","length_mm":25})";
  sections += "]";

  std::vector<BadInput> cases = {
      // --- scenes: twinmix scene --check FILE
      scene("malformed JSON", R"({"geometry": {"element": "screw",}})", "(scene)",
            "malformed JSON: "),
      scene("empty file", "", "(scene)", "malformed JSON: "),
      scene("not an object", "[1, 2, 3]", "(scene)", "a scene must be a JSON object, got array"),
      scene("invalid UTF-8", "{\"wall\": {\"model\": \"\xff\"}}", "(scene)", "invalid string",
            R"({"wall": {"model": "\xff"}})"),
      scene("wrong type: string for a number", R"({"fluid": {"viscosity_pa_s": "thick"}})",
            "fluid.viscosity_pa_s", "expected a number, got string"),
      scene("wrong type: list for a group", R"({"fluid": [1]})", "fluid",
            "expected an object, got array"),
      scene("wrong type: fraction for an integer", R"({"wall": {"layers": 2.5}})", "wall.layers",
            "expected an integer, got number"),
      scene("wrong type: string for a boolean", R"({"geometry": {"accept_seam": "yes"}})",
            "geometry.accept_seam", "expected true or false, got string"),
      scene("not one of the choices", R"({"wall": {"model": "sph"}})", "wall.model",
            "\"sph\" is not one of adami, monaghan"),
      scene("huge number", R"({"fluid": {"density_kg_m3": 1e308}})", "fluid.density_kg_m3",
            "1e+308 is out of range [1, 100000] kg/m^3"),
      scene("number beyond double range", R"({"time": {"end_s": 1e400}})", "(scene)",
            "number overflow"),
      scene("huge integer", R"({"wall": {"layers": 99999999999999999999}})", "wall.layers",
            "expected an integer"),
      scene("NaN", R"({"fluid": {"viscosity_pa_s": NaN}})", "(scene)", "malformed JSON: "),
      scene("Infinity", R"({"fluid": {"viscosity_pa_s": -Infinity}})", "(scene)",
            "malformed JSON: "),
      scene("deep nesting", R"({"analysis": {"sections_z_mm": )" + deep + "}}",
            "(scene)", "JSON nested deeper than 64 levels",
            R"({"analysis": {"sections_z_mm": )" + deep_shown + "}}"),
      scene("deep nesting, top level", deep, "(scene)", "JSON nested deeper than 64 levels",
            deep_shown),
      scene("enormous array", R"({"analysis": {"snapshot_times_s": )" + big + "}}",
            "analysis.snapshot_times_s", "more than 10000 items",
            R"({"analysis": {"snapshot_times_s": )" + big_shown + "}}"),
      scene("enormous list of sections",
            R"({"geometry": {"element": "combined", "sections": )" + sections + "}}",
            "geometry.sections", "more than 100 sections",
            R"({"geometry": {"element": "combined", "sections": [101 screw sections]}})"),
      scene("unknown group", R"({"rheology": {"model": "carreau"}})", "rheology", "unknown group"),
      scene("unknown field", R"({"geometry": {"pitch_mm": 50}})", "geometry.pitch_mm",
            "unknown key"),
      scene("unknown field in a section",
            R"({"geometry": {"element": "combined", "sections": [{"element": "screw", "length_mm": 50, "colour": "red"}]}})",
            "geometry.sections[0].colour", "unknown key"),
      scene("section without its element",
            R"({"geometry": {"element": "combined", "sections": [{"length_mm": 50}]}})",
            "geometry.sections[0].element", "required: \"screw\" or \"kneading\""),
      scene("non-periodic kneading block", R"({"geometry": {"element": "kneading", "stagger_deg": 45}})",
            "geometry.stagger_deg", "non-periodic"),
      scene("non-periodic screw", R"({"geometry": {"element": "screw", "length_mm": 60, "lead_mm": 50}})",
            "geometry.length_mm", "not a multiple of 180 deg"),
      scene("kneading block of a part disc", R"({"geometry": {"element": "kneading", "length_mm": 80}})",
            "geometry.length_mm", "not a whole number of"),
      scene("negative gap", R"({"geometry": {"gap_mm": -1}})", "geometry.gap_mm",
            "-1 is out of range [-1e-09, 50] mm"),
      scene("gap too wide for the barrel", R"({"geometry": {"gap_mm": 40}})", "geometry.gap_mm",
            "or the two bores do not meet"),
      scene("barrel inside the tips", R"({"geometry": {"barrel_radius_mm": 20}})",
            "geometry.barrel_radius_mm", "must exceed the tip radius"),
      scene("annulus inside out",
            R"({"geometry": {"element": "annulus", "inner_radius_mm": 3, "outer_radius_mm": 2}})",
            "geometry.outer_radius_mm", "must exceed geometry.inner_radius_mm"),
      scene("fill 0", R"({"fluid": {"fill_fraction": 0}})", "fluid.fill_fraction",
            "0 is out of range [0.01, 1]"),
      scene("fill above 1", R"({"fluid": {"fill_fraction": 1.5}})", "fluid.fill_fraction",
            "1.5 is out of range [0.01, 1]"),
      scene("negative time", R"({"time": {"end_s": -1}})", "time.end_s",
            "-1 is out of range [0, 1e+06] s"),

      // --- studies: twinmix study FILE --dry-run
      study("malformed JSON", R"({"name": "s", "axes": {)", "(study)", "malformed JSON: "),
      study("not an object", R"("a study")", "(study)",
            "a study must be a JSON object, got string"),
      study("no name", R"({"axes": {"fluid.viscosity_pa_s": [0.001]}})", "name",
            "required: a name for the study"),
      study("wrong type: number for the name", with("name", 7), "name",
            "expected a non-empty string"),
      study("unknown field", with("sweep", json::object()), "sweep", "unknown key of a study"),
      study("unknown scene path", with_axes({{"fluid.colour", {1}}}),
            "axes[\"fluid.colour\"] (scene fluid.colour)", "unknown scene parameter"),
      study("wrong type in an axis", with_axes({{"fluid.viscosity_pa_s", {"thick"}}}),
            "axes[\"fluid.viscosity_pa_s\"][0] (scene fluid.viscosity_pa_s) [point 0]",
            "expected a number, got string"),
      study("fill 0 and above 1 in an axis", with_axes({{"fluid.fill_fraction", {0, 0.5, 1.2}}}),
            "axes[\"fluid.fill_fraction\"][2] (scene fluid.fill_fraction) [point 2]",
            "1.2 is out of range [0.01, 1]"),
      study("negative gap in the base",
            with_base("geometry", {{"element", "kneading"}, {"gap_mm", -1}}),
            "base.geometry.gap_mm (scene geometry.gap_mm) [points 0, 1]",
            "-1 is out of range [-1e-09, 50] mm"),
      study("non-periodic point",
            [] {
              json s = good_study();
              s["base"] = {{"geometry", {{"element", "kneading"}}}};
              s["axes"] = {{"geometry.stagger_deg", {30, 45}}};
              return s.dump();
            }(),
            "axes[\"geometry.stagger_deg\"][1] (scene geometry.stagger_deg) [point 1]",
            "non-periodic"),
      study("huge number", with_axes({{"fluid.viscosity_pa_s", {1e308}}}),
            "axes[\"fluid.viscosity_pa_s\"][0] (scene fluid.viscosity_pa_s) [point 0]",
            "1e+308 is out of range [0, 1e+06] Pa s"),
      study("number beyond double range",
            R"({"name": "s", "axes": {"fluid.viscosity_pa_s": [1e400]}})", "(study)",
            "number overflow"),
      study("NaN", R"({"name": "s", "axes": {"fluid.viscosity_pa_s": [NaN]}})", "(study)",
            "malformed JSON: "),
      study("range with a string", with_axes({{"fluid.viscosity_pa_s", {{"start", "low"}, {"stop", 1}, {"count", 3}}}}),
            "axes[\"fluid.viscosity_pa_s\"].start", "required: a finite number"),
      study("range of a million values",
            with_axes({{"fluid.viscosity_pa_s", {{"start", 0}, {"stop", 1}, {"count", 1000000}}}}),
            "axes[\"fluid.viscosity_pa_s\"].count", "required: an integer in [1, 10000]"),
      study("enormous array", R"({"name": "s", "axes": {"fluid.viscosity_pa_s": )" + big + "}}",
            "axes[\"fluid.viscosity_pa_s\"]", "more than 10000 values",
            R"({"name": "s", "axes": {"fluid.viscosity_pa_s": )" + big_shown + "}}"),
      study("grid beyond 10000 runs",
            with_axes({{"fluid.viscosity_pa_s", {{"start", 0}, {"stop", 1}, {"count", 100}}},
                       {"drive.wall_speed_m_s", {{"start", 0}, {"stop", 1}, {"count", 100}}},
                       {"time.end_s", {{"start", 0.01}, {"stop", 1}, {"count", 2}}}}),
            "axes", "the grid has more than 10000 points"),
      study("zip of unequal axes",
            [] {
              json s = good_study();
              s["design"] = "zip";
              s["axes"]["drive.wall_speed_m_s"] = {0.001};
              return s.dump();
            }(),
            "axes", "a zip design needs axes of one length"),
      study("unknown design", with("design", "random"), "design",
            "\"random\" is not one of grid, zip, list"),
      study("deep nesting in the base",
            R"({"name": "s", "base": {"analysis": {"sections_z_mm": )" + deep +
                R"(}}, "axes": {"fluid.viscosity_pa_s": [0.001]}})",
            "(study)", "JSON nested deeper than 64 levels",
            R"({"name": "s", "base": {"analysis": {"sections_z_mm": )" + deep_shown +
                R"(}}, "axes": {"fluid.viscosity_pa_s": [0.001]}})"),
      study("tier that overrides an axis",
            [] {
              json s = good_study();
              s["tiers"]["smoke"]["fluid.viscosity_pa_s"] = 0.5;
              return s.dump();
            }(),
            "tiers[\"smoke\"][\"fluid.viscosity_pa_s\"] (scene fluid.viscosity_pa_s) [point 1]",
            "the tier overrides a value the study varies"),
  };
  cases.back().tier = "smoke";
  BadInput no_tier = study("unknown tier (--tier paper)", good_study().dump(), "tiers",
                           "no tier \"paper\" in the study (it has: smoke)");
  no_tier.tier = "paper";
  cases.push_back(no_tier);

  // --- HTTP: a running `twinmix serve --token T --max-body-bytes 4096 --max-run-memory-mb 8192`
  const std::string good = json{{"study", good_study()}}.dump();
  BadInput oversize = http("oversize body (over --max-body-bytes)",
                           json{{"study", good_study()}, {"pad", std::string(5000, 'x')}}.dump(),
                           413, "", "request body too large");
  oversize.shown = R"({"study": {...}, "pad": "xxxx ... 5000 bytes"})";
  cases.push_back(oversize);
  BadInput text = http("bad content type", good, 415, "", "Content-Type must be application/json");
  text.content_type = "text/plain";
  text.shown = "Content-Type: text/plain, a valid study";
  cases.push_back(text);
  BadInput form = http("form content type", "study=x", 415, "",
                       "Content-Type must be application/json");
  form.content_type = "application/x-www-form-urlencoded";
  form.shown = "Content-Type: application/x-www-form-urlencoded";
  cases.push_back(form);
  BadInput anonymous = http("no bearer token", good, 401, "", "unauthorized");
  anonymous.authorised = false;
  anonymous.shown = "a valid study without Authorization";
  cases.push_back(anonymous);
  cases.push_back(http("empty body", "", 400, "(body)", "the request body is empty"));
  cases.push_back(http("malformed JSON", R"({"study": {"name": )", 400, "(body)",
                       "malformed JSON: "));
  cases.push_back(http("NaN in JSON", R"({"study": {"name": "s", "axes": {"fluid.viscosity_pa_s": [NaN]}}})",
                       400, "(body)", "malformed JSON: "));
  BadInput deep_body = http("deep nesting", nested(1000), 400, "(body)",
                            "JSON nested deeper than 64 levels");
  deep_body.shown = "[[[[ ... 1000 levels ... ]]]]";
  cases.push_back(deep_body);
  cases.push_back(http("not an object", "[1, 2]", 400, "", "the body must be a JSON object"));
  cases.push_back(http("unknown field beside the study",
                       json{{"study", good_study()}, {"priority", 1}}.dump(), 400, "",
                       "unknown key priority beside \"study\""));
  cases.push_back(http("wrong type: number for the tier",
                       json{{"study", good_study()}, {"tier", 3}}.dump(), 400, "",
                       "\"tier\" must be a string"));
  cases.push_back(http("a bad study",
                       json{{"study", json::parse(with_axes({{"fluid.fill_fraction", {0}}}))}}.dump(),
                       400, "axes[\"fluid.fill_fraction\"][0]", "0 is out of range [0.01, 1]"));
  cases.push_back(http("a study beyond the machine (dp 0.001 mm)",
                       json{{"study", json::parse(R"({"name": "tiny-dp", "base": {"geometry":
                             {"element": "kneading"}, "resolution": {"dp_mm": 0.001}},
                             "axes": {"geometry.stagger_deg": [30]}})")}}.dump(),
                       400, "points[0]", "would need about 1.59e+14 fluid"));
  cases.push_back(get("unknown study id", "/api/studies/no-such-study", 404, "no study no-such-study"));
  cases.push_back(get("bad run id (not hex)", "/api/runs/XYZ!", 404, "no run XYZ!"));
  cases.push_back(get("over-long run id", "/api/runs/" + std::string(300, 'a'), 404, "no run aaaa"));
  cases.push_back(get("curves in an unknown format", "/api/runs/abc/curves?format=xml", 400,
                      "format must be json or csv"));
  cases.push_back(get("unknown endpoint", "/api/nothing", 404, "no endpoint /api/nothing"));
  cases.push_back(get("path traversal", "/../../etc/passwd", 404, "no such file"));
  BadInput cancel = http("cancel of an unknown study", "", 404, "", "no study no-such-study");
  cancel.target = "/api/studies/no-such-study/cancel";
  cancel.shown = "POST " + cancel.target;
  cases.push_back(cancel);
  return cases;
}

}  // namespace twinmix::reliability
