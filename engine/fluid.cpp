// The tabulated flow profile. Each slice owns per_slice + 1 nodes so that
// interpolation never blends a flowing slice with a stopped one.
#include "fluid.hpp"

namespace bedload {

void FlowProfile::setup(double height, double slice, int per_slice, double u_star, double kappa,
                        double z0) {
  nodes_per_slice = per_slice;
  dz = slice / per_slice;
  const int slices = static_cast<int>(std::ceil(height / slice)) + 1;
  log_speed.assign(static_cast<size_t>(slices) * (per_slice + 1), 0.0);
  for (int k = 0; k < slices; ++k)
    for (int j = 0; j <= per_slice; ++j)
      log_speed[k * (per_slice + 1) + j] =
          log_profile(k * slice + j * dz, u_star, kappa, z0);
  speed = log_speed;
}

void FlowProfile::apply_mask(const std::vector<unsigned char>& flowing) {
  const int stride = nodes_per_slice + 1;
  const int slices = static_cast<int>(log_speed.size()) / stride;
  for (int k = 0; k < slices; ++k) {
    const bool on = k < static_cast<int>(flowing.size()) ? flowing[k] != 0 : true;
    for (int j = 0; j < stride; ++j)
      speed[k * stride + j] = on ? log_speed[k * stride + j] : 0.0;
  }
}

double FlowProfile::at(double z) const {
  if (z <= 0) return 0.0;
  const double s = z / dz;
  const long i = static_cast<long>(s);
  const long k = i / nodes_per_slice;
  const long j = i - k * nodes_per_slice;
  const long idx = k * (nodes_per_slice + 1) + j;
  if (idx + 1 >= static_cast<long>(speed.size())) return speed.back();  // above the box top
  const double f = s - static_cast<double>(i);
  return speed[idx] + f * (speed[idx + 1] - speed[idx]);
}

}  // namespace bedload
