#include "solver/io/checkpoint.h"

#include <hdf5.h>

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <type_traits>
#include <vector>

namespace twinmix::io {
namespace {

constexpr const char* kFormat = "twinmix checkpoint 1";

template <class T>
hid_t memory_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_NATIVE_UINT32;
  if constexpr (std::is_same_v<T, std::uint16_t>) return H5T_NATIVE_UINT16;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
}

template <class T>
hid_t file_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_IEEE_F64LE;
  if constexpr (std::is_same_v<T, std::uint32_t>) return H5T_STD_U32LE;
  if constexpr (std::is_same_v<T, std::uint16_t>) return H5T_STD_U16LE;
  if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_STD_U8LE;
}

template <class T>
void write_array(hid_t group, const std::string& name, const std::vector<T>& values) {
  const hsize_t n = values.size();
  const hid_t space = H5Screate_simple(1, &n, nullptr);
  const hid_t set = H5Dcreate2(group, name.c_str(), file_type<T>(), space, H5P_DEFAULT,
                               H5P_DEFAULT, H5P_DEFAULT);
  herr_t status = -1;
  if (set >= 0) {
    status = H5Dwrite(set, memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                      values.empty() ? nullptr : values.data());
    if (H5Dclose(set) < 0) status = -1;
  }
  H5Sclose(space);
  if (status < 0) throw std::runtime_error("HDF5: cannot write " + name + " (disk full?)");
}

// Reads a 1-D dataset whose stored type has the class and size of T (no silent conversion).
template <class T>
std::vector<T> read_array(hid_t group, const std::string& name) {
  const hid_t set = H5Dopen2(group, name.c_str(), H5P_DEFAULT);
  if (set < 0) throw std::runtime_error("no dataset " + name);
  const hid_t type = H5Dget_type(set), space = H5Dget_space(set);
  const bool same_type = H5Tequal(type, file_type<T>()) > 0;
  hsize_t n = 0;
  const bool one_d = H5Sget_simple_extent_ndims(space) == 1 &&
                     H5Sget_simple_extent_dims(space, &n, nullptr) == 1;
  std::vector<T> values(one_d ? n : 0);
  herr_t status = -1;
  if (same_type && one_d) {
    status = H5Dread(set, memory_type<T>(), H5S_ALL, H5S_ALL, H5P_DEFAULT,
                     values.empty() ? nullptr : values.data());
  }
  H5Tclose(type), H5Sclose(space), H5Dclose(set);
  if (!same_type) throw std::runtime_error("dataset " + name + " has the wrong type");
  if (!one_d) throw std::runtime_error("dataset " + name + " is not one-dimensional");
  if (status < 0) throw std::runtime_error("cannot read dataset " + name);
  return values;
}

// Closes the HDF5 file (and its group) on every path out; close() reports whether it worked.
struct File {
  hid_t file = -1, group = -1;
  bool close() {
    bool ok = true;
    if (group >= 0) ok = H5Gclose(group) >= 0 && ok;
    if (file >= 0) ok = H5Fclose(file) >= 0 && ok;
    group = file = -1;
    return ok;
  }
  ~File() { close(); }
};

}  // namespace

void write_checkpoint(const std::string& path, const sph::Particles& particles,
                      const nlohmann::json& state) {
  const std::string tmp = path + ".tmp";
  {
    File f;
    f.file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, H5P_DEFAULT);
    if (f.file < 0) throw std::runtime_error("HDF5: cannot create " + tmp);
    f.group = H5Gcreate2(f.file, "particles", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT);
    if (f.group < 0) throw std::runtime_error("HDF5: cannot create group particles in " + tmp);
    sph::Particles::for_each_array(particles, [&](const char* name, const auto& values) {
      write_array(f.group, name, values);
    });
    write_array(f.file, "n_fluid", std::vector<std::uint32_t>{std::uint32_t(particles.n_fluid)});
    const std::string format = kFormat;
    write_array(f.file, "format", std::vector<std::uint8_t>(format.begin(), format.end()));
    write_array(f.file, "state", nlohmann::json::to_cbor(state));
    if (!f.close()) throw std::runtime_error("HDF5: cannot close " + tmp + " (disk full?)");
  }
  std::filesystem::rename(tmp, path);
}

Checkpoint read_checkpoint(const std::string& path) {
  if (!std::filesystem::exists(path)) throw std::runtime_error(path + ": no such checkpoint");
  Checkpoint out;
  File f;
  // HDF5 prints its own error stack on failure; the exception says it once.
  H5E_auto2_t handler;
  void* data;
  H5Eget_auto2(H5E_DEFAULT, &handler, &data);
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  try {
    f.file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
    if (f.file < 0) throw std::runtime_error("not an HDF5 file (truncated?)");
    const std::vector<std::uint8_t> format = read_array<std::uint8_t>(f.file, "format");
    if (std::string(format.begin(), format.end()) != kFormat) {
      throw std::runtime_error("not a " + std::string(kFormat) + " file");
    }
    f.group = H5Gopen2(f.file, "particles", H5P_DEFAULT);
    if (f.group < 0) throw std::runtime_error("no group particles");
    sph::Particles::for_each_array(out.particles, [&](const char* name, auto& values) {
      using T = typename std::decay_t<decltype(values)>::value_type;
      values = read_array<T>(f.group, name);
    });
    const std::vector<std::uint32_t> n_fluid = read_array<std::uint32_t>(f.file, "n_fluid");
    if (n_fluid.size() != 1 || n_fluid[0] > out.particles.size()) {
      throw std::runtime_error("bad n_fluid");
    }
    out.particles.n_fluid = n_fluid[0];
    out.state = nlohmann::json::from_cbor(read_array<std::uint8_t>(f.file, "state"));
  } catch (const std::exception& e) {
    H5Eset_auto2(H5E_DEFAULT, handler, data);
    throw std::runtime_error("checkpoint " + path + ": " + e.what());
  }
  H5Eset_auto2(H5E_DEFAULT, handler, data);
  return out;
}

}  // namespace twinmix::io
