// The HDF5 writer: one file per run, laid out in the spirit of H5MD
// (see README, "Output layout"). Written under a temporary name, then renamed,
// so a crash never leaves a truncated file under the final name.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "run/run.hpp"

namespace bedload {

struct OutputMeta {
  std::string manifest_text;  // the input file as given
  nlohmann::json resolved;    // every key, defaults filled in
  nlohmann::json provenance;  // version, git describe, host, seed, wall time...
};

// Same manifest, seed and build give the same bytes except in the datasets
// under /provenance/timing (wall-clock fields, fixed size): HDF5's object
// times are off and the summary and provenance texts leave those fields out.
void write_run_h5(const std::string& path, const RunResult& r, const OutputMeta& meta);

// The wall-clock keys (summary and provenance) and a copy of j without them.
const std::vector<std::string>& timing_keys();
nlohmann::json without_timing(nlohmann::json j);

}  // namespace bedload
