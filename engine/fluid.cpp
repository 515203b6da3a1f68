// The tabulated flow profile. Each slice owns per_slice + 1 nodes so that
// interpolation never blends a flowing slice with a stopped one.
#include "fluid.hpp"

namespace bedload {

void FlowProfile::setup(double height, double slice, double u_star, double kappa, double z0) {
  const double dz = slice / kNodes;
  inv_dz = 1.0 / dz;
  const int slices = static_cast<int>(std::ceil(height / slice)) + 1;
  log_speed.assign(static_cast<size_t>(slices) * (kNodes + 1), 0.0);
  for (int k = 0; k < slices; ++k)
    for (int j = 0; j <= kNodes; ++j)
      log_speed[k * (kNodes + 1) + j] = log_profile(k * slice + j * dz, u_star, kappa, z0);
  speed = log_speed;
}

}  // namespace bedload
