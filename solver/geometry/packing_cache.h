// The cache of packed starts (particle_packing.h): a packing depends on the geometry, the
// resolution and the walls only (the free space is packed whole and a partial fill cut from it),
// so every run of a study over fill, speed or viscosity shares one. One file per key in a
// directory, written atomically; the key (canonical JSON, like a run id's) is stored in the file
// and compared on reading, so a hash collision or a stale file is a miss, never a wrong start.
#pragma once

#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "solver/scene/scene.h"

namespace twinmix::geometry {

// The version of the packing algorithm: part of every key.
constexpr const char* kPackingVersion = "packing-2";

// The canonical JSON of what a packing depends on: the resolved geometry, dp and h / dp, the wall
// model and layers, kPackingVersion and the build's model version and commit (so that a cache
// kept across builds never hands a run the packing of other code).
std::string packing_key(const scene::Scene& scene);

// The cache directory of the environment, TWINMIX_PACKING_CACHE ("" when unset): the default of
// every build of a setup that names none (tests, twinmix geometry, twinmix run).
std::string environment_packing_cache();

// The positions stored under `key` in `dir`, if a valid file holds them.
std::optional<std::vector<Eigen::Vector3d>> load_packing(const std::string& dir, const std::string& key);

// Stores positions under `key` in `dir` (created if needed) unless a file holds the key already;
// a failure to write is not an error of the run (the cache is only a saving): returns false.
bool store_packing(const std::string& dir, const std::string& key,
                   const std::vector<Eigen::Vector3d>& positions);

}  // namespace twinmix::geometry
