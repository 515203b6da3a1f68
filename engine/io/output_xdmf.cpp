// XDMF description of a run file (see output_xdmf.hpp).
#include "io/output_xdmf.hpp"

#include <sstream>

#include "core/atomic_file.hpp"

namespace bedload {

namespace {

// frame k of a (frames x n x 3) dataset, as an XDMF hyperslab
void slab(std::ostringstream& o, const std::string& h5, const std::string& path, size_t k,
          size_t frames, size_t n) {
  o << "          <DataItem ItemType=\"HyperSlab\" Dimensions=\"" << n
    << " 3\" Type=\"HyperSlab\">\n"
    << "            <DataItem Dimensions=\"3 3\" Format=\"XML\">" << k << " 0 0  1 1 1  1 " << n
    << " 3</DataItem>\n"
    << "            <DataItem Dimensions=\"" << frames << " " << n
    << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5 << ":" << path
    << "</DataItem>\n"
    << "          </DataItem>\n";
}

}  // namespace

std::string xdmf_text(const RunResult& r, const std::string& h5) {
  const size_t frames = r.snapshots.step.size();
  const size_t n = static_cast<size_t>(r.state.peb.n);
  const size_t nb = static_cast<size_t>(r.state.bed.n);
  std::ostringstream o;
  o << "<?xml version=\"1.0\" ?>\n"
    << "<!-- written by bedload beside " << h5
    << ": open this file in ParaView with its \"XDMF Reader\" -->\n"
    << "<Xdmf Version=\"2.0\" xmlns:xi=\"http://www.w3.org/2001/XInclude\">\n"
    << "  <Domain>\n";
  o << "    <Grid Name=\"pebbles\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
  for (size_t k = 0; k < frames; ++k) {
    o << "      <Grid Name=\"pebbles_" << k << "\" GridType=\"Uniform\">\n"
      << "        <Time Value=\"" << r.snapshots.time[k] << "\"/>\n"
      << "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << n
      << "\" NodesPerElement=\"1\"/>\n"
      << "        <Geometry GeometryType=\"XYZ\">\n";
    slab(o, h5, "/particles/pebbles/position/value", k, frames, n);
    o << "        </Geometry>\n";
    for (const char* a : {"velocity", "angular_velocity"}) {
      o << "        <Attribute Name=\"" << a << "\" AttributeType=\"Vector\" Center=\"Node\">\n";
      slab(o, h5, std::string("/particles/pebbles/") + a + "/value", k, frames, n);
      o << "        </Attribute>\n";
    }
    o << "        <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
      << "          <DataItem Dimensions=\"" << n
      << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
      << ":/particles/pebbles/radius</DataItem>\n"
      << "        </Attribute>\n"
      << "      </Grid>\n";
  }
  o << "    </Grid>\n";
  o << "    <Grid Name=\"bedrock\" GridType=\"Uniform\">\n"
    << "      <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" << nb
    << "\" NodesPerElement=\"1\"/>\n"
    << "      <Geometry GeometryType=\"XYZ\">\n"
    << "        <DataItem Dimensions=\"" << nb
    << " 3\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
    << ":/particles/bedrock/position</DataItem>\n"
    << "      </Geometry>\n"
    << "      <Attribute Name=\"radius\" AttributeType=\"Scalar\" Center=\"Node\">\n"
    << "        <DataItem Dimensions=\"" << nb
    << "\" NumberType=\"Float\" Precision=\"8\" Format=\"HDF\">" << h5
    << ":/particles/bedrock/radius</DataItem>\n"
    << "      </Attribute>\n"
    << "    </Grid>\n"
    << "  </Domain>\n"
    << "</Xdmf>\n";
  return o.str();
}

void write_run_xdmf(const std::string& path, const RunResult& r, const std::string& h5_name) {
  write_file_atomic(path, xdmf_text(r, h5_name));
}

}  // namespace bedload
