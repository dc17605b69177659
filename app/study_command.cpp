#include <iostream>

#include "app/commands.h"

namespace twinmix::app {

// Placeholder until its issue lands; replaced by the owner of the command.
int study_command(const Args&) {
  std::cerr << "twinmix study: not built yet\n";
  return 2;
}

}  // namespace twinmix::app
