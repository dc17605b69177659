#include <algorithm>
#include <stdexcept>

#include "app/commands.h"

namespace twinmix::app {

bool has_flag(const Args& args, const std::string& flag) {
  return std::find(args.begin(), args.end(), flag) != args.end();
}

std::string flag_value(const Args& args, const std::string& flag, const std::string& fallback) {
  auto it = std::find(args.begin(), args.end(), flag);
  if (it == args.end()) return fallback;
  if (it + 1 == args.end()) throw std::invalid_argument(flag + " needs a value");
  return *(it + 1);
}

}  // namespace twinmix::app
