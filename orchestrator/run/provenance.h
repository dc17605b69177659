// Provenance of one attempt of a run, stored beside it and outside its run id: code version and
// build, library versions, machine, threads, times and the command. The child's own record (the
// "provenance" of its result.json: it is the process that computed) wins over the orchestrator's
// for the build and machine fields; the orchestrator adds what only it knows (the exact command,
// the SQLite and cpp-httplib versions, when the attempt started and ended).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace twinmix::orchestrator {

// This process: run::process_provenance() plus the libraries only the orchestrator links.
const nlohmann::json& orchestrator_provenance();

struct AttemptContext {
  int attempt = 0;
  std::string command;
  int threads = 0;
  std::string backend;
  std::string job;  // pid, or a cluster job id
  std::string started_at, finished_at;
  double wall_seconds = 0;
};

// The provenance document of an attempt: flat fields (git_commit, git_dirty, build_type,
// build_flags, compiler, versions{eigen, hdf5, nlohmann_json, sqlite, cpp_httplib}, host,
// cpu_model, threads, started_at, finished_at, wall_seconds, command, backend, job, attempt)
// plus the two records it was made from under "child" and "orchestrator".
nlohmann::json attempt_provenance(const AttemptContext& context, const nlohmann::json& child);

}  // namespace twinmix::orchestrator
