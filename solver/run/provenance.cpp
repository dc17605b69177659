#include "solver/run/provenance.h"

#include <H5public.h>
#include <omp.h>
#include <unistd.h>

#include <Eigen/Core>
#include <ctime>
#include <fstream>

#include "twinmix_build_info.h"

namespace twinmix::run {
namespace {

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  std::string line;
  while (std::getline(in, line)) {
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  }
  return "unknown";
}

std::string host_name() {
  char buffer[256] = {};
  return gethostname(buffer, sizeof buffer - 1) == 0 ? buffer : "unknown";
}

template <class... T>
std::string dotted(T... parts) {
  std::string out;
  ((out += (out.empty() ? "" : ".") + std::to_string(parts)), ...);
  return out;
}

}  // namespace

std::string utc_now() {
  const std::time_t now = std::time(nullptr);
  std::tm tm{};
  gmtime_r(&now, &tm);
  char buffer[32];
  std::strftime(buffer, sizeof buffer, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buffer;
}

nlohmann::json process_provenance() {
  return {
      {"git_commit", TWINMIX_GIT_COMMIT},
      {"git_dirty", TWINMIX_GIT_DIRTY},
      {"build_type", TWINMIX_BUILD_TYPE},
      {"build_flags", TWINMIX_CXX_FLAGS},
      {"compiler", std::string("g++ ") + __VERSION__},
      {"model_version", TWINMIX_MODEL_VERSION},
      {"versions",
       {{"eigen", dotted(EIGEN_WORLD_VERSION, EIGEN_MAJOR_VERSION, EIGEN_MINOR_VERSION)},
        {"hdf5", dotted(H5_VERS_MAJOR, H5_VERS_MINOR, H5_VERS_RELEASE)},
        {"nlohmann_json", dotted(NLOHMANN_JSON_VERSION_MAJOR, NLOHMANN_JSON_VERSION_MINOR,
                                 NLOHMANN_JSON_VERSION_PATCH)}}},
      {"host", host_name()},
      {"cpu_model", cpu_model()},
      {"threads", omp_get_max_threads()},
  };
}

}  // namespace twinmix::run
