// Test helper: what a test asks of a run's HDF5 file through the C API (a path's existence, a
// dataset's shape), for the tests that read files back (test_output_contents, test_reliability).
#pragma once

#include <hdf5.h>

#include <string>
#include <vector>

namespace bedload::test {

inline bool exists(hid_t f, const std::string& path) {
  // every parent must exist before H5Lexists may look at a child
  for (size_t at = path.find('/', 1);; at = path.find('/', at + 1)) {
    const std::string part = path.substr(0, at);
    if (H5Lexists(f, part.c_str(), H5P_DEFAULT) <= 0) return false;
    if (at == std::string::npos) return true;
  }
}

// the dataset's dimensions; empty when the path holds no dataset
inline std::vector<hsize_t> dims_of(hid_t f, const std::string& path) {
  std::vector<hsize_t> d;
  if (!exists(f, path)) return d;
  const hid_t set = H5Dopen2(f, path.c_str(), H5P_DEFAULT);
  if (set < 0) return d;
  const hid_t sp = H5Dget_space(set);
  d.resize(H5Sget_simple_extent_ndims(sp));
  H5Sget_simple_extent_dims(sp, d.data(), nullptr);
  H5Sclose(sp);
  H5Dclose(set);
  return d;
}

}  // namespace bedload::test
