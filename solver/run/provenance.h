// Where a result came from: code version, build, machine and times. Stored beside the result,
// outside the run id.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

namespace twinmix::run {

// Code version, build and machine of this process: git commit and dirty flag, build type and
// flags, compiler, model version, Eigen, HDF5 and nlohmann-json versions, host name, CPU model,
// thread count.
nlohmann::json process_provenance();

// UTC time as ISO 8601, e.g. 2026-12-12T22:38:13Z.
std::string utc_now();

}  // namespace twinmix::run
