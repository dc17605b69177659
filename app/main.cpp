// twinmix: SPH of twin-screw extruders, and the parameter-study service around it.
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "app/commands.h"
#include "orchestrator/run/provenance.h"
#include "orchestrator/study/run_identity.h"

namespace {

constexpr const char* kUsage = R"(usage: twinmix COMMAND [ARGS]    (twinmix --version: the build)

commands:
  validate CASE [--dp MM] [--wall adami|monaghan|both] [--json] [--threads N] [--with JSON]
                          analytic flows: poiseuille, couette, taylor-couette, annulus, spin-up
  run SCENE.json --out DIR [--threads N] [--progress bar|jsonl] [--checkpoint-every-s S]
                          one SPH run; writes DIR/result.json (and DIR/checkpoint.h5 every
                          S wall seconds, default 600; a run started again resumes from it)
      [--packing-cache DIR]  where packed starts are shared between runs (docs/physics.md)
  geometry SCENE.json [--json] [--svg FILE] [--export FILE]
                          the extruder geometry report, a cross-section picture, particles to HDF5
  study SPEC.json --db FILE [--tier NAME] [--workers N] [--threads-per-run M] [--dry-run]
        [--backend local|slurm] [--partition P] [--account A] [--runs-dir DIR]
                          expand a study into runs, run them (local workers or a SLURM job
                          array, docs/cluster.md), store the results in SQLite
  study explain RUN_ID --db FILE
                          what went into a run id
  export --db FILE --study ID --format csv|json
  trends --db FILE [--tier T] [--json]
                          the paper's published trends, claim by claim, on the stored results
  serve --db FILE [--host H] [--port P] [--workers N] [--token T] [--web DIR]
        [--backend local|slurm] [--partition P] [--account A] [--runs-dir DIR]
                          the HTTP API and dashboard, with local workers or SLURM
  bench [--scene FILE] [--dp MM,MM,...] [--steps N] [--repeats R] [--threads N] [--json]
                          throughput of the SPH step (default: the kneading block at 3, 1.5, 0.75 mm)
  scene --doc             the scene parameter table (Markdown)
  scene --check FILE      validate a scene file and print it with every default filled in
)";

}  // namespace

int main(int argc, char** argv) {
  using namespace twinmix::app;
  const std::map<std::string, int (*)(const Args&)> commands = {
      {"validate", validate_command},
      {"scene", scene_command},
      {"run", run_command},
      {"geometry", geometry_command},
      {"study", study_command},
      {"export", export_command},
      {"trends", trends_command},
      {"serve", serve_command},
      {"bench", bench_command},
  };
  if (argc >= 2 && std::string(argv[1]) == "--version") {
    // The build's provenance, as every result records it (git commit, build flags, compiler,
    // library versions, model version).
    nlohmann::json version = twinmix::orchestrator::orchestrator_provenance();
    version["model_version"] = twinmix::orchestrator::model_version();
    std::cout << "twinmix " << version.value("git_commit", std::string("unknown")).substr(0, 12)
              << (version.value("git_dirty", false) ? "-dirty" : "") << " ("
              << version["model_version"].get<std::string>() << ")\n"
              << version.dump(2) << "\n";
    return 0;
  }
  if (argc < 2 || commands.find(argv[1]) == commands.end()) {
    const std::string word = argc < 2 ? "" : argv[1];
    if (word == "--help") {
      std::cerr << kUsage;
      return 0;
    }
    if (!word.empty()) std::cerr << "twinmix: unknown command '" << word << "'\n";
    std::cerr << kUsage;
    return 2;
  }
  const Args args(argv + 2, argv + argc);
  try {
    return commands.at(argv[1])(args);
  } catch (const std::exception& e) {
    std::cerr << "twinmix " << argv[1] << ": " << e.what() << "\n";
    return 1;
  }
}
