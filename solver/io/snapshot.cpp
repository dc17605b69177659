#include "solver/io/snapshot.h"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace twinmix::io {
namespace {

// A string attribute on an HDF5 object.
herr_t write_text_attribute(hid_t object, const char* name, const std::string& text) {
  const hid_t type = H5Tcopy(H5T_C_S1);
  H5Tset_size(type, std::max<std::size_t>(1, text.size()));
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, type, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = attr >= 0 ? H5Awrite(attr, type, text.c_str()) : -1;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  H5Tclose(type);
  return status;
}

herr_t write_number_attribute(hid_t object, const char* name, double value) {
  const hid_t space = H5Screate(H5S_SCALAR);
  const hid_t attr = H5Acreate2(object, name, H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT);
  const herr_t status = attr >= 0 ? H5Awrite(attr, H5T_NATIVE_DOUBLE, &value) : -1;
  if (attr >= 0) H5Aclose(attr);
  H5Sclose(space);
  return status;
}

template <class T>
void write_dataset(hid_t file, const std::string& name, const std::vector<T>& values,
                   std::size_t rows, int columns, const std::string& unit, hid_t file_type,
                   hid_t memory_type) {
  hsize_t dims[2] = {rows, static_cast<hsize_t>(columns)};
  const hid_t space = H5Screate_simple(columns == 1 ? 1 : 2, dims, nullptr);
  const hid_t set = H5Dcreate2(file, name.c_str(), file_type, space, H5P_DEFAULT, H5P_DEFAULT,
                               H5P_DEFAULT);
  herr_t status = -1;
  if (set >= 0) {
    status = H5Dwrite(set, memory_type, H5S_ALL, H5S_ALL, H5P_DEFAULT,
                      values.empty() ? nullptr : values.data());
    if (status >= 0) status = write_text_attribute(set, "units", unit);
    H5Dclose(set);
  }
  H5Sclose(space);
  if (status < 0) throw std::runtime_error("HDF5: cannot write dataset " + name);
}

void write_dataset(hid_t file, const std::string& name, const std::vector<double>& values,
                   std::size_t rows, int columns, const std::string& unit) {
  write_dataset(file, name, values, rows, columns, unit, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE);
}

std::vector<double> interleave(const std::vector<double>& a, const std::vector<double>& b,
                               const std::vector<double>& c) {
  std::vector<double> out(3 * a.size());
  for (std::size_t i = 0; i < a.size(); ++i) out[3 * i] = a[i], out[3 * i + 1] = b[i], out[3 * i + 2] = c[i];
  return out;
}

}  // namespace

SnapshotSeries::SnapshotSeries(std::string dir, std::string name)
    : dir_(std::move(dir)), name_(std::move(name)) {
  std::filesystem::create_directories(dir_);
}

std::string SnapshotSeries::xdmf_path() const { return dir_ + "/" + name_ + ".xdmf"; }

std::string SnapshotSeries::add(double time_s, const sph::Particles& ps, const std::vector<Field>& extra) {
  char file_name[64];
  std::snprintf(file_name, sizeof file_name, "%s_%05zu.h5", name_.c_str(), entries_.size());
  const std::string path = dir_ + "/" + file_name;
  const std::size_t n = ps.size();
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("HDF5: cannot create " + path);
  Entry entry{time_s, file_name, n, {}};
  try {
    if (write_number_attribute(file, "time_s", time_s) < 0)
      throw std::runtime_error("HDF5: cannot write the time of " + path);
    write_dataset(file, "position", interleave(ps.x, ps.y, ps.z), n, 3, "m");
    write_dataset(file, "velocity", interleave(ps.vx, ps.vy, ps.vz), n, 3, "m/s");
    write_dataset(file, "density", ps.rho, n, 1, "kg/m^3");
    write_dataset(file, "pressure", ps.p, n, 1, "Pa");
    std::vector<double> kind(n), id(n);
    for (std::size_t i = 0; i < n; ++i) kind[i] = ps.is_fluid(i) ? 0 : 1, id[i] = ps.id[i];
    write_dataset(file, "kind", kind, n, 1, "1");
    write_dataset(file, "id", id, n, 1, "1");
    std::vector<std::int64_t> connectivity(n);
    for (std::size_t i = 0; i < n; ++i) connectivity[i] = std::int64_t(i);
    write_dataset(file, "connectivity", connectivity, n, 1, "1", H5T_STD_I64LE, H5T_NATIVE_INT64);
    entry.fields = {{"velocity", 3}, {"density", 1}, {"pressure", 1}, {"kind", 1}, {"id", 1}};
    for (const Field& f : extra) {
      if (f.values.size() != n * f.components) throw std::invalid_argument("field " + f.name + ": wrong length");
      write_dataset(file, f.name, f.values, n, f.components, f.unit);
      entry.fields.emplace_back(f.name, f.components);
    }
  } catch (...) {
    H5Fclose(file);
    throw;
  }
  if (H5Fclose(file) < 0) throw std::runtime_error("HDF5: cannot close " + path);
  entries_.push_back(entry);
  write_index();
  return path;
}

void SnapshotSeries::write_index() const {
  const std::string tmp = xdmf_path() + ".tmp";
  {
    std::ofstream x(tmp);
    x << "<?xml version=\"1.0\" ?>\n<Xdmf Version=\"3.0\">\n<Domain>\n"
      << "<Grid Name=\"particles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
    for (const Entry& e : entries_) {
      x << "<Grid Name=\"t\" GridType=\"Uniform\">\n<Time Value=\"" << e.time_s << "\"/>\n"
        << "<Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << e.n
        << "\" NodesPerElement=\"1\"><DataItem Dimensions=\"" << e.n
        << "\" NumberType=\"Int\" Precision=\"8\" Format=\"HDF\">" << e.file
        << ":/connectivity</DataItem></Topology>\n"
        << "<Geometry GeometryType=\"XYZ\"><DataItem Dimensions=\"" << e.n
        << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << e.file
        << ":/position</DataItem></Geometry>\n";
      for (const auto& [name, components] : e.fields) {
        x << "<Attribute Name=\"" << name << "\" AttributeType=\""
          << (components == 3 ? "Vector" : "Scalar") << "\" Center=\"Node\"><DataItem Dimensions=\""
          << e.n << (components == 3 ? " 3" : "") << "\" NumberType=\"Float\" Precision=\"8\" "
          << "Format=\"HDF\">" << e.file << ":/" << name << "</DataItem></Attribute>\n";
      }
      x << "</Grid>\n";
    }
    x << "</Grid>\n</Domain>\n</Xdmf>\n";
    if (!x) throw std::runtime_error("cannot write " + tmp);
  }
  std::filesystem::rename(tmp, xdmf_path());
}

std::vector<double> read_dataset(const std::string& h5_path, const std::string& dataset,
                                 std::size_t& rows, std::size_t& columns) {
  const hid_t file = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("HDF5: cannot open " + h5_path);
  const hid_t set = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  if (set < 0) {
    H5Fclose(file);
    throw std::runtime_error("HDF5: no dataset " + dataset + " in " + h5_path);
  }
  const hid_t space = H5Dget_space(set);
  hsize_t dims[2] = {0, 1};
  const int rank = H5Sget_simple_extent_dims(space, dims, nullptr);
  rows = dims[0];
  columns = rank == 2 ? dims[1] : 1;
  std::vector<double> values(rows * columns);
  const herr_t status = H5Dread(set, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, values.data());
  H5Sclose(space), H5Dclose(set), H5Fclose(file);
  if (status < 0) throw std::runtime_error("HDF5: cannot read " + dataset);
  return values;
}

nlohmann::json SnapshotSeries::index() const {
  nlohmann::json out = nlohmann::json::array();
  for (const Entry& e : entries_) {
    out.push_back({{"t_s", e.time_s}, {"file", e.file}, {"n", e.n}, {"fields", e.fields}});
  }
  return out;
}

void SnapshotSeries::restore_index(const nlohmann::json& index) {
  entries_.clear();
  for (const auto& e : index) {
    entries_.push_back({e.at("t_s").get<double>(), e.at("file").get<std::string>(),
                        e.at("n").get<std::size_t>(),
                        e.at("fields").get<std::vector<std::pair<std::string, int>>>()});
  }
  write_index();
}

std::string read_units(const std::string& h5_path, const std::string& dataset) {
  const hid_t file = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("HDF5: cannot open " + h5_path);
  const hid_t set = H5Dopen2(file, dataset.c_str(), H5P_DEFAULT);
  const hid_t attr = set >= 0 ? H5Aopen(set, "units", H5P_DEFAULT) : -1;
  std::string text;
  if (attr >= 0) {
    const hid_t type = H5Aget_type(attr);
    text.resize(H5Tget_size(type));
    H5Aread(attr, type, text.data());
    H5Tclose(type);
    H5Aclose(attr);
  }
  if (set >= 0) H5Dclose(set);
  H5Fclose(file);
  if (attr < 0) throw std::runtime_error("HDF5: no units on " + h5_path + ":/" + dataset);
  return text;
}

double read_time_s(const std::string& h5_path) {
  const hid_t file = H5Fopen(h5_path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("HDF5: cannot open " + h5_path);
  const hid_t attr = H5Aopen(file, "time_s", H5P_DEFAULT);
  double t = 0;
  const herr_t status = attr >= 0 ? H5Aread(attr, H5T_NATIVE_DOUBLE, &t) : -1;
  if (attr >= 0) H5Aclose(attr);
  H5Fclose(file);
  if (status < 0) throw std::runtime_error("HDF5: no time_s in " + h5_path);
  return t;
}

}  // namespace twinmix::io
