// The identity of a run: SHA-256 of the canonical JSON of {"model_version", "scene"} where the
// scene is fully resolved (every default filled in). The same scene under the same model is the
// same run; anything else about a run (machine, build, times) is provenance, outside the hash.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace twinmix::orchestrator {

// The solver's model version compiled into this program (TWINMIX_MODEL_VERSION).
const std::string& model_version();

// The document that is hashed: {"model_version": ..., "scene": resolved_scene}.
nlohmann::json identity_document(const nlohmann::json& resolved_scene,
                                 const std::string& model = model_version());

// 64 hex digits.
std::string run_id(const nlohmann::json& resolved_scene,
                   const std::string& model = model_version());

}  // namespace twinmix::orchestrator
