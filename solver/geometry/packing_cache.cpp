#include "solver/geometry/packing_cache.h"

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>

#include <unistd.h>

#include "twinmix_build_info.h"

namespace twinmix::geometry {
namespace {

constexpr char kMagic[] = "twinmix-packing\n";

std::string file_for(const std::string& dir, const std::string& key) {
  std::ostringstream name;
  name << std::hex << std::hash<std::string>{}(key);
  return dir + "/" + name.str() + ".packing";
}

}  // namespace

std::string environment_packing_cache() {
  const char* dir = std::getenv("TWINMIX_PACKING_CACHE");
  return dir ? dir : "";
}

std::string packing_key(const scene::Scene& scene) {
  const nlohmann::json& r = scene.resolved;
  const nlohmann::json key = {
      {"version", kPackingVersion},
      {"model_version", TWINMIX_MODEL_VERSION},
      {"code", TWINMIX_GIT_COMMIT},
      {"geometry", r.at("geometry")},
      {"resolution", {{"dp_mm", scene.resolution.dp_mm}, {"h_over_dp", scene.resolution.h_over_dp}}},
      {"wall", {{"model", scene.wall.model}, {"layers", scene.wall.layers}}}};
  return key.dump();  // nlohmann's objects are ordered by key: canonical
}

std::optional<std::vector<Eigen::Vector3d>> load_packing(const std::string& dir, const std::string& key) {
  if (dir.empty()) return std::nullopt;
  std::ifstream in(file_for(dir, key), std::ios::binary);
  if (!in) return std::nullopt;
  std::string magic(sizeof kMagic - 1, '\0');
  std::uint64_t key_size = 0, count = 0;
  in.read(magic.data(), std::streamsize(magic.size()));
  in.read(reinterpret_cast<char*>(&key_size), sizeof key_size);
  if (!in || magic != kMagic || key_size != key.size()) return std::nullopt;
  std::string stored(key_size, '\0');
  in.read(stored.data(), std::streamsize(key_size));
  in.read(reinterpret_cast<char*>(&count), sizeof count);
  if (!in || stored != key || count > (std::uint64_t(1) << 32)) return std::nullopt;
  std::vector<double> xyz(3 * count);
  in.read(reinterpret_cast<char*>(xyz.data()), std::streamsize(xyz.size() * sizeof(double)));
  if (!in || in.peek() != std::char_traits<char>::eof()) return std::nullopt;
  std::vector<Eigen::Vector3d> out(count);
  for (std::size_t i = 0; i < count; ++i) out[i] = {xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]};
  return out;
}

bool store_packing(const std::string& dir, const std::string& key,
                   const std::vector<Eigen::Vector3d>& positions) {
  if (dir.empty()) return false;
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string path = file_for(dir, key);
  if (std::filesystem::exists(path, ec)) return true;  // written before (packings are deterministic)
  // A name of this process's own, so that two runs packing the same key at once do not interleave.
  const std::string tmp = path + ".tmp." + std::to_string(::getpid());
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    const std::uint64_t key_size = key.size(), count = positions.size();
    out.write(kMagic, sizeof kMagic - 1);
    out.write(reinterpret_cast<const char*>(&key_size), sizeof key_size);
    out.write(key.data(), std::streamsize(key.size()));
    out.write(reinterpret_cast<const char*>(&count), sizeof count);
    for (const Eigen::Vector3d& p : positions) out.write(reinterpret_cast<const char*>(p.data()), 3 * sizeof(double));
    out.flush();
    if (!out) {
      std::filesystem::remove(tmp, ec);
      return false;
    }
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) std::filesystem::remove(tmp, ec);
  return !ec;
}

}  // namespace twinmix::geometry
