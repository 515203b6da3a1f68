// An XDMF (2.0) description of a run's HDF5 file, for ParaView (File > Open,
// "XDMF Reader"; its XDMF 3 readers skip hyperslabs): the snapshots as a temporal collection of
// point clouds with radius, velocity and angular velocity, and the bedrock spheres as a static
// point cloud with radius. The data stay in the HDF5 file; the XDMF file only points into it (by
// the HDF5 file's name, relative to the XDMF's folder, so the pair can be moved together).
#pragma once

#include <string>

#include "run/run.hpp"

namespace bedload {

// The XML text for RUN.h5 (h5_name: the HDF5 file's name as the XDMF refers to it).
std::string xdmf_text(const RunResult& r, const std::string& h5_name);

// Writes it whole (atomic_file.hpp).
void write_run_xdmf(const std::string& path, const RunResult& r, const std::string& h5_name);

}  // namespace bedload
