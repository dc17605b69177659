#include "orchestrator/study/run_identity.h"

#include "orchestrator/study/canonical_json.h"
#include "orchestrator/study/sha256.h"

namespace twinmix::orchestrator {

const std::string& model_version() {
  static const std::string version = TWINMIX_MODEL_VERSION;
  return version;
}

nlohmann::json identity_document(const nlohmann::json& resolved_scene, const std::string& model) {
  return {{"model_version", model}, {"scene", resolved_scene}};
}

std::string run_id(const nlohmann::json& resolved_scene, const std::string& model) {
  return sha256_hex(canonical_json(identity_document(resolved_scene, model)));
}

}  // namespace twinmix::orchestrator
