// The verdict of a claim (docs/trends.md, "Rules"), declared once: "inconclusive": the runs exist
// but cannot decide (shorter than the claim's minimum window, a level of <M> at another L than
// the paper's, an ordering within its slack, or <M> never reached the threshold the claim is
// about); "not run": a study or run is missing, unfinished, failed or unstable, or the runs lack
// the figure the claim reads. In JSON (the API, the CLI's tables) as the words below.
#pragma once

#include <nlohmann/json.hpp>
#include <ostream>
#include <string>

namespace twinmix::orchestrator {

enum class Verdict { Holds, Fails, Inconclusive, NotRun };

NLOHMANN_JSON_SERIALIZE_ENUM(Verdict, {{Verdict::Holds, "holds"},
                                       {Verdict::Fails, "fails"},
                                       {Verdict::Inconclusive, "inconclusive"},
                                       {Verdict::NotRun, "not run"}})

inline std::string to_string(Verdict v) { return nlohmann::json(v).get<std::string>(); }
inline std::ostream& operator<<(std::ostream& out, Verdict v) { return out << to_string(v); }

}  // namespace twinmix::orchestrator
