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

void FlowProfile::apply_mask(const std::vector<unsigned char>& flowing) {
  const int stride = kNodes + 1;
  const int slices = static_cast<int>(log_speed.size()) / stride;
  for (int k = 0; k < slices; ++k) {
    const bool on = k < static_cast<int>(flowing.size()) ? flowing[k] != 0 : true;
    for (int j = 0; j < stride; ++j) speed[k * stride + j] = on ? log_speed[k * stride + j] : 0.0;
  }
}

}  // namespace bedload
