// Reading a run's HDF5 file back (summaries, snapshots, the bedrock), with a
// clear error for a missing, truncated or foreign file.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace bedload {

struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A scalar string dataset, e.g. "/summary/json".
std::string read_h5_text(const std::string& path, const std::string& dataset);

// One snapshot: frame index (negative counts from the end) of the pebbles'
// position, velocity and angular velocity, (n x 3) each.
struct Frame {
  long long step = 0;
  double time = 0;
  int frames = 0;  // how many the file holds
  std::vector<double> position, velocity, angular_velocity;
};
Frame read_h5_frame(const std::string& path, long long index);

// The roughness spheres' centres, (n x 3).
std::vector<double> read_h5_bedrock(const std::string& path);

}  // namespace bedload
