// The subcommands of the twinmix program; each takes the arguments after its name.
#pragma once

#include <string>
#include <vector>

namespace twinmix::app {

using Args = std::vector<std::string>;

int validate_command(const Args& args);
int scene_command(const Args& args);

// Small argument helpers shared by the commands.
bool has_flag(const Args& args, const std::string& flag);
// The value after `flag`, or `fallback` when the flag is absent. Throws if the value is missing.
std::string flag_value(const Args& args, const std::string& flag, const std::string& fallback);

}  // namespace twinmix::app
