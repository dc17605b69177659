// Checkpoints: the whole particle state and the run's other state in one HDF5 file, so that a
// killed run resumes and ends bit for bit as a run that was never interrupted (docs/reliability.md,
// "Checkpoints").
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "solver/sph/particles.h"

namespace twinmix::io {

// The checkpoint of a run, in its output directory; removed when the run ends completed or
// unstable, kept when it fails (a retry resumes from it).
constexpr const char* kCheckpointFile = "checkpoint.h5";

struct Checkpoint {
  sph::Particles particles;
  nlohmann::json state;  // time, step, analyses' state, ...: whatever the writer put there
};

// Writes every particle array (/particles/<name>, exact: float64, uint32, uint16) and `state`
// (/state, CBOR bytes: doubles round-trip exactly) to path.tmp, then renames it over path, so
// that a kill during the write leaves the previous checkpoint intact. Throws std::runtime_error.
void write_checkpoint(const std::string& path, const sph::Particles& particles,
                      const nlohmann::json& state);

// Reads a checkpoint back. Throws std::runtime_error when the file is missing, truncated or not
// a checkpoint (a missing dataset, a wrong type or length).
Checkpoint read_checkpoint(const std::string& path);

}  // namespace twinmix::io
