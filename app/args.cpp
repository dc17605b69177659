#include <algorithm>
#include <sstream>
#include <stdexcept>

#include "app/commands.h"

namespace twinmix::app {

void refuse_unknown_options(const Args& args, const std::string& command, const OptionSet& known) {
  auto in = [](const std::vector<std::string>& list, const std::string& a) {
    return std::find(list.begin(), list.end(), a) != list.end();
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) continue;
    if (in(known.with_value, a)) {
      ++i;  // its value
      continue;
    }
    if (in(known.switches, a)) continue;
    std::ostringstream list;
    for (const auto* group : {&known.with_value, &known.switches}) {
      for (const auto& option : *group) list << " " << option;
    }
    throw std::invalid_argument("unknown option " + a + " (" + command + " accepts:" + list.str() +
                                ")");
  }
}

OptionSet with_backend_options(OptionSet own) {
  for (const char* option : {"--backend", "--workers", "--memory-limit-mb", "--partition", "--account",
                             "--slurm-poll-s", "--max-run-memory-mb", "--max-run-core-hours",
                             "--max-study-runs"}) {
    own.with_value.push_back(option);
  }
  own.switches.push_back("--allow-large-study");
  return own;
}

bool has_flag(const Args& args, const std::string& flag) {
  return std::find(args.begin(), args.end(), flag) != args.end();
}

std::string flag_value(const Args& args, const std::string& flag, const std::string& fallback) {
  auto it = std::find(args.begin(), args.end(), flag);
  if (it == args.end()) return fallback;
  if (it + 1 == args.end()) throw std::invalid_argument(flag + " needs a value");
  return *(it + 1);
}

int int_flag(const Args& args, const std::string& flag, int fallback, int low, int high) {
  const std::string text = flag_value(args, flag, std::to_string(fallback));
  std::size_t used = 0;
  long value = 0;
  try {
    value = std::stol(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || value < low || value > high)
    throw std::invalid_argument(flag + " needs an integer in [" + std::to_string(low) + ", " +
                                std::to_string(high) + "]");
  return int(value);
}

int threads_flag(const Args& args) {
  constexpr int kMaxThreads = 1024;
  return has_flag(args, "--threads") ? int_flag(args, "--threads", 1, 1, kMaxThreads) : 0;
}

double number_flag(const Args& args, const std::string& flag, double fallback, double low,
                   double high) {
  const std::string text = flag_value(args, flag, "");
  if (text.empty()) return fallback;
  std::size_t used = 0;
  double value = 0;
  try {
    value = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used != text.size() || !(value >= low && value <= high)) {
    std::ostringstream range;
    range << "[" << low << ", " << high << "]";
    throw std::invalid_argument(flag + " needs a number in " + range.str());
  }
  return value;
}

}  // namespace twinmix::app
