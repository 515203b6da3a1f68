// The tabulated flow profile. Each slice owns per_slice + 1 nodes so that
// interpolation never blends a flowing slice with a stopped one.
#include "core/fluid.hpp"

namespace bedload {

void FlowProfile::set_origin(double zd, const std::vector<std::uint8_t>& flowing) {
  origin = zd;
  const double dz = slice / kNodes;
  const long slices = nodes / (kNodes + 1);
  for (long k = 0; k < slices; ++k) {
    const bool on = k < static_cast<long>(flowing.size()) ? flowing[k] != 0 : true;
    for (int j = 0; j <= kNodes; ++j) {
      const long a = k * (kNodes + 1) + j;
      log_speed[a] = log_profile(k * slice + j * dz - zd, u_star, kappa, z0);
      speed[a] = on ? log_speed[a] : 0.0;
    }
  }
  log_speed[nodes] = log_speed[nodes + 1] = log_speed[nodes - 1];
  speed[nodes] = speed[nodes + 1] = speed[nodes - 1];
}

void FlowProfile::setup(double height, double slice_height, double shear_velocity,
                        double von_karman, double roughness) {
  u_star = shear_velocity;
  kappa = von_karman;
  z0 = roughness;
  slice = slice_height;
  inv_dz = kNodes / slice;
  const long slices = static_cast<long>(std::ceil(height / slice)) + 1;
  nodes = slices * (kNodes + 1);
  log_speed.assign(nodes + 2, 0.0);
  speed.assign(nodes + 2, 0.0);
  // node i = floor(z / dz) is interpolated towards node i + 1 while i + i / kNodes + 1
  // is a table node; from the first i where it is not, V_f is the last node's
  long i_max = 0;
  while ((i_max + 1) + ((i_max + 1) >> kShift) + 1 <= nodes - 1) ++i_max;
  s_limit = static_cast<double>(i_max + 1);
  set_origin(0.0, {});  // the log law from z = 0, every slice flowing
}

}  // namespace bedload
