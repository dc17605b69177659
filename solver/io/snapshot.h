// Particle snapshots as HDF5 files indexed by one XDMF file, which ParaView opens directly.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "solver/sph/particles.h"

namespace twinmix::io {

// An extra per-particle field (scalar, or vector when components = 3), length n * components.
struct Field {
  std::string name;
  int components = 1;
  std::vector<double> values;
  std::string unit = "1";  // the dataset's "units" attribute ("1": dimensionless)
};

// Writes particles to `dir`: one HDF5 file per snapshot (datasets position, velocity, density,
// pressure, kind (0 fluid, 1 wall), id, the extra fields, and connectivity 0 .. n-1; each dataset
// with a "units" attribute, the file with "time_s") and `<name>.xdmf` indexing them all as a time
// series of Polyvertex grids, one vertex cell per particle with its connectivity given, which
// ParaView's default XDMF 3 reader needs to show any cell (docs/analysis.md, "Snapshots"). Each
// add() rewrites the XDMF index, so a series cut short stays readable.
class SnapshotSeries {
 public:
  SnapshotSeries(std::string dir, std::string name);
  // Returns the path of the HDF5 file written.
  std::string add(double time_s, const sph::Particles& particles, const std::vector<Field>& extra = {});
  std::string xdmf_path() const;
  // The files written so far, for checkpoints; restore_index() continues a series (the next add()
  // writes the next file and the index lists all of them).
  nlohmann::json index() const;
  void restore_index(const nlohmann::json& index);

 private:
  struct Entry {
    double time_s;
    std::string file;  // relative to dir
    std::size_t n;
    std::vector<std::pair<std::string, int>> fields;  // name, components
  };
  void write_index() const;

  std::string dir_;
  std::string name_;
  std::vector<Entry> entries_;
};

// Reads one dataset of a snapshot back (for tests and tools): returns its values row-major and
// sets rows and columns.
std::vector<double> read_dataset(const std::string& h5_path, const std::string& dataset,
                                 std::size_t& rows, std::size_t& columns);
// A dataset's "units" attribute, and the file's "time_s" (for tests and tools).
std::string read_units(const std::string& h5_path, const std::string& dataset);
double read_time_s(const std::string& h5_path);

}  // namespace twinmix::io
