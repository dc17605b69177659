#include "orchestrator/run/run_directory.h"

#include <fstream>
#include <stdexcept>

namespace twinmix::orchestrator {

void RunDirectory::prepare(const nlohmann::json& scene) const {
  std::filesystem::create_directories(dir_);
  const auto tmp = dir_ / "scene.json.tmp";
  {
    std::ofstream out(tmp, std::ios::trunc);
    out << scene.dump(2) << "\n";
    out.flush();
    if (!out) throw std::runtime_error("cannot write " + tmp.string() + " (disk full?)");
  }
  std::filesystem::rename(tmp, scene_file());
  std::filesystem::remove(result_file());
}

std::filesystem::path default_runs_root(const std::string& db_path) {
  return std::filesystem::path(db_path + ".runs");
}

}  // namespace twinmix::orchestrator
