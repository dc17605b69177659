#include <iostream>

#include "app/commands.h"

namespace twinmix::app {

// Placeholder until its issue lands; replaced by the owner of the command.
int export_command(const Args&) {
  std::cerr << "twinmix export: not built yet\n";
  return 2;
}

}  // namespace twinmix::app
