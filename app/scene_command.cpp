#include <fstream>
#include <iostream>
#include <sstream>
#include <stdexcept>

#include "app/commands.h"
#include "solver/run/run.h"
#include "solver/scene/parameter.h"

namespace twinmix::app {

int scene_command(const Args& args) {
  refuse_unknown_options(args, "twinmix scene", {{"--check"}, {"--doc"}});
  if (has_flag(args, "--doc")) {
    std::cout << scene::parameters_markdown();
    return 0;
  }
  const std::string file = flag_value(args, "--check", "");
  if (file.empty()) {
    std::cerr << "usage: twinmix scene --doc | --check FILE\n";
    return 2;
  }
  std::ifstream in(file);
  if (!in) throw std::runtime_error("cannot read " + file);
  std::stringstream text;
  text << in.rdbuf();
  // The checks of the geometry too (periodicity, radii): a scene that --check passes must run.
  scene::Resolution r = scene::resolve_text(text.str());
  if (r.ok()) r = run::validate_scene(r.scene.resolved);
  if (!r.ok()) {
    std::cerr << scene::format_errors(r.errors);
    return 1;
  }
  for (const auto& w : r.warnings) std::cerr << "warning: " << w << "\n";
  std::cout << r.scene.resolved.dump(2) << "\n";
  return 0;
}

}  // namespace twinmix::app
