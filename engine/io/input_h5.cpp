// HDF5 reader (see input_h5.hpp).
#include "io/input_h5.hpp"

#include <hdf5.h>
#include <sys/stat.h>

#include <utility>

namespace bedload {

namespace {

struct Id {
  hid_t id;
  herr_t (*close)(hid_t);
  ~Id() {
    if (id >= 0) close(id);
  }
};

Id open_run(const std::string& path) {
  H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);  // we report errors ourselves
  struct stat st;
  if (::stat(path.c_str(), &st) != 0) throw InputError(path + ": no such file");
  if (H5Fis_hdf5(path.c_str()) <= 0) throw InputError(path + ": not an HDF5 file");
  const hid_t f = H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  if (f < 0) throw InputError(path + ": cannot open it as HDF5 (truncated or damaged)");
  Id file{f, H5Fclose};
  if (H5Lexists(f, "summary", H5P_DEFAULT) <= 0 || H5Lexists(f, "particles", H5P_DEFAULT) <= 0)
    throw InputError(path + ": an HDF5 file, but not a bedload run (no /summary or /particles)");
  return Id{std::exchange(file.id, -1), H5Fclose};
}

Id open_dataset(hid_t file, const std::string& path, const std::string& name) {
  // each level must exist before H5Dopen is asked (it would fail either way, less clearly)
  std::string at;
  for (size_t i = 1; i <= name.size(); ++i)
    if (i == name.size() || name[i] == '/') {
      at = name.substr(0, i);
      if (H5Lexists(file, at.c_str(), H5P_DEFAULT) <= 0) throw InputError(path + ": has no " + at);
    }
  const hid_t d = H5Dopen2(file, name.c_str(), H5P_DEFAULT);
  if (d < 0) throw InputError(path + ": cannot open " + name + " (damaged file)");
  return Id{d, H5Dclose};
}

std::vector<hsize_t> dims_of(hid_t set) {
  Id space{H5Dget_space(set), H5Sclose};
  const int rank = H5Sget_simple_extent_ndims(space.id);
  std::vector<hsize_t> d(rank > 0 ? rank : 0);
  if (rank > 0) H5Sget_simple_extent_dims(space.id, d.data(), nullptr);
  return d;
}

std::vector<double> read_doubles(hid_t file, const std::string& path, const std::string& name,
                                 std::vector<hsize_t>& dims) {
  Id set = open_dataset(file, path, name);
  dims = dims_of(set.id);
  hsize_t n = 1;
  for (auto d : dims) n *= d;
  std::vector<double> v(n);
  if (n && H5Dread(set.id, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0)
    throw InputError(path + ": cannot read " + name + " (damaged file)");
  return v;
}

}  // namespace

std::string read_h5_text(const std::string& path, const std::string& dataset) {
  Id file = open_run(path);
  Id set = open_dataset(file.id, path, dataset);
  Id type{H5Dget_type(set.id), H5Tclose};
  if (H5Tget_class(type.id) != H5T_STRING || H5Tis_variable_str(type.id) > 0)
    throw InputError(path + ": " + dataset + " is not a fixed-length string");
  std::string s(H5Tget_size(type.id), '\0');
  if (H5Dread(set.id, type.id, H5S_ALL, H5S_ALL, H5P_DEFAULT, s.data()) < 0)
    throw InputError(path + ": cannot read " + dataset + " (damaged file)");
  s.resize(s.find('\0') == std::string::npos ? s.size() : s.find('\0'));
  return s;
}

Frame read_h5_frame(const std::string& path, long long index) {
  Id file = open_run(path);
  Frame f;
  std::vector<hsize_t> dims;
  const std::string base = "/particles/pebbles/";
  const std::vector<double> t = read_doubles(file.id, path, base + "position/time", dims);
  f.frames = static_cast<int>(t.size());
  const long long k = index < 0 ? f.frames + index : index;
  if (f.frames == 0 || k < 0 || k >= f.frames)
    throw InputError(path + ": frame " + std::to_string(index) + " out of range; the file holds " +
                     std::to_string(f.frames) + " frames (0.." + std::to_string(f.frames - 1) +
                     ", or -1 for the last)");
  f.time = t[k];
  std::vector<hsize_t> sd;
  Id steps = open_dataset(file.id, path, base + "position/step");
  std::vector<long long> st(t.size());
  if (H5Dread(steps.id, H5T_NATIVE_LLONG, H5S_ALL, H5S_ALL, H5P_DEFAULT, st.data()) < 0)
    throw InputError(path + ": cannot read the snapshot steps (damaged file)");
  f.step = st[k];
  for (auto [name, out] : {std::pair{"position", &f.position}, std::pair{"velocity", &f.velocity},
                           std::pair{"angular_velocity", &f.angular_velocity}}) {
    const std::vector<double> all = read_doubles(file.id, path, base + name + "/value", dims);
    if (dims.size() != 3 || dims[0] != t.size() || dims[2] != 3)
      throw InputError(path + ": " + base + name + "/value has an unexpected shape");
    const size_t per = dims[1] * 3;
    out->assign(all.begin() + k * per, all.begin() + (k + 1) * per);
  }
  return f;
}

std::vector<double> read_h5_bedrock(const std::string& path) {
  Id file = open_run(path);
  std::vector<hsize_t> dims;
  std::vector<double> v = read_doubles(file.id, path, "/particles/bedrock/position", dims);
  if (!v.empty() && (dims.size() != 2 || dims[1] != 3))
    throw InputError(path + ": /particles/bedrock/position has an unexpected shape");
  return v;
}

}  // namespace bedload
