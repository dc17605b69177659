#include "orchestrator/run/provenance.h"

#include <httplib.h>
#include <sqlite3.h>

#include "solver/run/provenance.h"

namespace twinmix::orchestrator {

using nlohmann::json;

const json& orchestrator_provenance() {
  static const json record = [] {
    json p = run::process_provenance();
    p["versions"]["sqlite"] = sqlite3_libversion();
    p["versions"]["cpp_httplib"] = CPPHTTPLIB_VERSION;
    return p;
  }();
  return record;
}

json attempt_provenance(const AttemptContext& context, const json& child) {
  const json& self = orchestrator_provenance();
  json doc = json::object();
  for (const char* key : {"git_commit", "git_dirty", "build_type", "build_flags", "compiler",
                          "model_version", "host", "cpu_model"}) {
    if (child.is_object() && child.contains(key)) {
      doc[key] = child[key];
    } else if (self.contains(key)) {
      doc[key] = self[key];
    }
  }
  doc["versions"] = self.value("versions", json::object());
  if (child.is_object() && child.contains("versions") && child["versions"].is_object()) {
    for (const auto& [name, version] : child["versions"].items()) doc["versions"][name] = version;
  }
  doc["threads"] = context.threads;
  doc["attempt"] = context.attempt;
  doc["command"] = context.command;
  doc["backend"] = context.backend;
  doc["job"] = context.job;
  doc["started_at"] = context.started_at;
  doc["finished_at"] = context.finished_at;
  doc["wall_seconds"] = context.wall_seconds;
  doc["child"] = child.is_object() ? child : json::object();
  doc["orchestrator"] = self;
  return doc;
}

}  // namespace twinmix::orchestrator
