// HDF5 through its C API, with small RAII handles: the primitives the run
// writer (output_h5.cpp) is made of, and a file of named arrays for the
// analysis tools. No engine type appears here: bedload-fit links it without
// the engine (library bedload_io).
#pragma once

#include <hdf5.h>

#include <string>
#include <utility>
#include <vector>

namespace bedload {

// A small HDF5 file of named arrays with a unit each and text attributes on
// the root (e.g. bedload-fit's incision table); written under a temporary
// name, then renamed.
struct H5Array {
  std::string name;
  std::vector<unsigned long long> dims;
  std::vector<double> data;
  std::string unit;
};
void write_arrays_h5(const std::string& path, const std::vector<H5Array>& arrays,
                     const std::vector<std::pair<std::string, std::string>>& attributes);

namespace h5 {

struct Handle {
  hid_t id;
  herr_t (*close)(hid_t);
  Handle(hid_t i, herr_t (*c)(hid_t), const std::string& what);
  ~Handle() {
    if (id >= 0) close(id);
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  Handle(Handle&& o) noexcept : id(o.id), close(o.close) { o.id = -1; }
  operator hid_t() const { return id; }
};

// HDF5 stamps every object with its creation time unless told not to; a file
// must be a function of the manifest, the seed and the build only
Handle untimed(hid_t list_class);
Handle group(hid_t parent, const std::string& name);
void check(herr_t e, const std::string& what);
void dataset(hid_t parent, const std::string& name, const std::vector<hsize_t>& dims,
             hid_t mem_type, hid_t file_type, const void* data);
void doubles(hid_t parent, const std::string& name, const std::vector<double>& v,
             std::vector<hsize_t> dims = {});
void int64s(hid_t parent, const std::string& name, const std::vector<long long>& v);
Handle string_type(size_t n);
void text(hid_t parent, const std::string& name, const std::string& s);
// a fixed-size string dataset: its bytes sit at the same place in every file
void fixed_text(hid_t parent, const std::string& name, std::string s, size_t size);
void attr_string(hid_t obj, const std::string& name, const std::string& s);
void attr_doubles(hid_t obj, const std::string& name, const std::vector<double>& v);
void attr_ints(hid_t obj, const std::string& name, const std::vector<int>& v);

}  // namespace h5
}  // namespace bedload
