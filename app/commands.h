// The subcommands of the twinmix program; each takes the arguments after its name.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "orchestrator/study/admission.h"

namespace twinmix::orchestrator {
class Backend;
}

namespace twinmix::app {

using Args = std::vector<std::string>;

int validate_command(const Args& args);  // validate_command.cpp
int scene_command(const Args& args);     // scene_command.cpp
int run_command(const Args& args);       // run_command.cpp
int geometry_command(const Args& args);  // geometry_command.cpp
int study_command(const Args& args);     // study_command.cpp
int export_command(const Args& args);    // export_command.cpp
int trends_command(const Args& args);    // trends_command.cpp
int serve_command(const Args& args);     // serve_command.cpp
int bench_command(const Args& args);     // bench_command.cpp

// Small argument helpers shared by the commands.

// The options a command accepts: those followed by a value, and switches.
struct OptionSet {
  std::vector<std::string> with_value, switches;
};
// Refuses an argument that starts with "--" and is not in `known`, naming it and the options
// `command` accepts, so that a misspelt option is not silently ignored; the argument after an
// option that takes a value is that value and is not checked.
void refuse_unknown_options(const Args& args, const std::string& command, const OptionSet& known);
// `own` and the options of make_backend and admission_flags, for study and serve.
OptionSet with_backend_options(OptionSet own);

bool has_flag(const Args& args, const std::string& flag);
// The value after `flag`, or `fallback` when the flag is absent. Throws if the value is missing.
std::string flag_value(const Args& args, const std::string& flag, const std::string& fallback);
// The integer after `flag` (or `fallback`), whole and within [low, high]; throws naming the flag.
int int_flag(const Args& args, const std::string& flag, int fallback, int low, int high);
// --threads N: N in [1, 1024] when given (0 and negative numbers are refused), 0 (every core)
// when absent.
int threads_flag(const Args& args);
// The finite number after `flag` (or `fallback`), within [low, high]; throws naming the flag.
double number_flag(const Args& args, const std::string& flag, double fallback, double low,
                   double high);

// The backend that --backend local|slurm and its options choose (backend_choice.cpp), and a
// line for the user about it ("2 workers x 1 threads").
struct BackendChoice {
  std::unique_ptr<orchestrator::Backend> backend;
  std::string description;
};
BackendChoice make_backend(const Args& args, int threads);

// --max-run-memory-mb MB (default: half the machine's memory), --max-study-runs N (default
// 1000) and --allow-large-study: what a submitted study may ask (orchestrator/study/admission.h).
orchestrator::AdmissionLimits admission_flags(const Args& args);

}  // namespace twinmix::app
