// HDF5 primitives and the array file (h5_file.hpp).
#include "io/h5_file.hpp"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace bedload {
namespace h5 {

Handle::Handle(hid_t i, herr_t (*c)(hid_t), const std::string& what) : id(i), close(c) {
  if (id < 0) throw std::runtime_error("HDF5: cannot create " + what);
}

Handle untimed(hid_t list_class) {
  Handle p(H5Pcreate(list_class), H5Pclose, "property list");
  if (H5Pset_obj_track_times(p, 0) < 0)
    throw std::runtime_error("HDF5: cannot turn off object times");
  return p;
}

Handle group(hid_t parent, const std::string& name) {
  Handle gcpl = untimed(H5P_GROUP_CREATE);
  return Handle(H5Gcreate2(parent, name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose,
                "group " + name);
}

void check(herr_t e, const std::string& what) {
  if (e < 0) throw std::runtime_error("HDF5: cannot write " + what);
}

void dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims,
             hid_t mem_type, hid_t file_type, const void* data) {
  Handle space(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), nullptr), H5Sclose,
               "dataspace " + name);
  Handle dcpl = untimed(H5P_DATASET_CREATE);
  Handle set(H5Dcreate2(parent, name.c_str(), file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT),
             H5Dclose, "dataset " + name);
  hsize_t total = 1;
  for (auto d : dims) total *= d;
  if (total > 0) check(H5Dwrite(set, mem_type, H5S_ALL, H5S_ALL, H5P_DEFAULT, data), name);
}

void doubles(hid_t parent, const std::string& name, const std::vector<double>& v,
             std::vector<hsize_t> dims) {
  if (dims.empty()) dims = {v.size()};
  dataset(parent, name, dims, H5T_NATIVE_DOUBLE, H5T_IEEE_F64LE, v.data());
}

void int64s(hid_t parent, const std::string& name, const std::vector<long long>& v) {
  dataset(parent, name, {v.size()}, H5T_NATIVE_LLONG, H5T_STD_I64LE, v.data());
}

Handle string_type(size_t n) {
  Handle t(H5Tcopy(H5T_C_S1), H5Tclose, "string type");
  H5Tset_size(t, n > 0 ? n : 1);
  H5Tset_strpad(t, H5T_STR_NULLTERM);
  H5Tset_cset(t, H5T_CSET_UTF8);
  return t;
}

void text(hid_t parent, const std::string& name, const std::string& s) {
  Handle t = string_type(s.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  Handle dcpl = untimed(H5P_DATASET_CREATE);
  Handle set(H5Dcreate2(parent, name.c_str(), t, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
             "dataset " + name);
  check(H5Dwrite(set, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.c_str()), name);
}

void fixed_text(hid_t parent, const std::string& name, std::string s, size_t size) {
  s.resize(size - 1, ' ');
  text(parent, name, s);
}

void attr_string(hid_t obj, const std::string& name, const std::string& s) {
  Handle t = string_type(s.size() + 1);
  Handle space(H5Screate(H5S_SCALAR), H5Sclose, "scalar space");
  Handle a(H5Acreate2(obj, name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "attribute " + name);
  check(H5Awrite(a, t, s.c_str()), name);
}

void attr_doubles(hid_t obj, const std::string& name, const std::vector<double>& v) {
  hsize_t n = v.size();
  Handle space(n == 1 ? H5Screate(H5S_SCALAR) : H5Screate_simple(1, &n, nullptr), H5Sclose,
               "attribute space");
  Handle a(H5Acreate2(obj, name.c_str(), H5T_IEEE_F64LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "attribute " + name);
  check(H5Awrite(a, H5T_NATIVE_DOUBLE, v.data()), name);
}

void attr_ints(hid_t obj, const std::string& name, const std::vector<int>& v) {
  hsize_t n = v.size();
  Handle space(H5Screate_simple(1, &n, nullptr), H5Sclose, "attribute space");
  Handle a(H5Acreate2(obj, name.c_str(), H5T_STD_I32LE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
           "attribute " + name);
  check(H5Awrite(a, H5T_NATIVE_INT, v.data()), name);
}

}  // namespace h5

using namespace h5;

void write_arrays_h5(const std::string& path, const std::vector<H5Array>& arrays,
                     const std::vector<std::pair<std::string, std::string>>& attributes) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  const std::string tmp = path + ".tmp." + std::to_string(getpid());
  Handle fcpl = untimed(H5P_FILE_CREATE);
  const hid_t file = H5Fcreate(tmp.c_str(), H5F_ACC_TRUNC, fcpl, H5P_DEFAULT);
  if (file < 0) throw std::runtime_error("cannot write " + path + ": HDF5 cannot create " + tmp);
  try {
    for (const auto& [name, value] : attributes) attr_string(file, name, value);
    for (const H5Array& a : arrays) {
      std::vector<hsize_t> dims(a.dims.begin(), a.dims.end());
      doubles(file, a.name, a.data, dims);
      Handle set(H5Dopen2(file, a.name.c_str(), H5P_DEFAULT), H5Dclose, "dataset " + a.name);
      attr_string(set, "unit", a.unit);
    }
  } catch (const std::exception& e) {
    H5Fclose(file);
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path + ": " + e.what());
  }
  if (H5Fclose(file) < 0 || std::rename(tmp.c_str(), path.c_str()) != 0) {
    std::remove(tmp.c_str());
    throw std::runtime_error("cannot write " + path);
  }
}

}  // namespace bedload
