// Fluid laws (Eqs. 11-16) as pure functions, and the per-step flow profile.
//
// Drag (Eqs. 14-15) with C_D = 24/Re_p + 0.4 and Re_p = 2 rho_w |U| R / eta_w
// expands to F = 6 pi eta_w R U + 0.2 rho_w pi R^2 |U| U: a Stokes and a
// Newton part, finite as |U| -> 0 (no division by Re_p).
#pragma once

#include <cmath>
#include <cstdint>
#include <vector>

namespace bedload {

struct DragLaw {
  double stokes;  // 6 pi eta_w R, kg/s
  double newton;  // 0.2 rho_w pi R^2, kg/m
};

// Drag force factor: F = drag_factor * U (vector U), kg/s.
inline double drag_factor(const DragLaw& law, double ux, double uy, double uz) {
  return law.stokes + law.newton * std::sqrt(ux * ux + uy * uy + uz * uz);
}

// Eq. 11: V_f = (U*/kappa) ln(z/z0) above z0, 0 below (clamp).
inline double log_profile(double z, double u_star, double kappa, double z0) {
  return z > z0 ? u_star / kappa * std::log(z / z0) : 0.0;
}

// Volume of a sphere of radius r centred at c lying below the plane z = h.
inline double sphere_volume_below(double h, double c, double r) {
  const double t = h - (c - r);  // height of the cap above the sphere's bottom
  if (t <= 0) return 0.0;
  if (t >= 2 * r) return 4.1887902047863905 * r * r * r;
  return 1.0471975511965976 * t * t * (3 * r - t);  // pi t^2 (3r - t) / 3
}

// Adds the volume of a sphere to slices [k h, (k+1) h), k = 0..size-1 (parts
// below z = 0 or above the top are dropped).
inline void deposit_sphere(std::vector<double>& volume, double slice, double c, double r) {
  const int n = static_cast<int>(volume.size());
  int k0 = static_cast<int>(std::floor((c - r) / slice));
  int k1 = static_cast<int>(std::floor((c + r) / slice));
  if (k0 < 0) k0 = 0;
  if (k1 > n - 1) k1 = n - 1;
  double below = sphere_volume_below(k0 * slice, c, r);
  for (int k = k0; k <= k1; ++k) {
    const double next = sphere_volume_below((k + 1) * slice, c, r);
    volume[k] += next - below;
    below = next;
  }
}

// V_f(z) tabulated on a fine grid: the log is evaluated once per node at
// setup, the feedback mask (slice flowing or not) per step. Each slice owns
// kNodes + 1 nodes so that interpolation never blends a flowing slice with a
// stopped one; kNodes = 64 keeps the relative error of the log law < 1e-5.
struct FlowProfile {
  static constexpr int kShift = 6, kNodes = 1 << kShift;
  double inv_dz = 0;              // 1 / table spacing, 1/m
  long nodes = 0;                 // slices * (kNodes + 1) table nodes; two pad nodes follow
  std::vector<double> log_speed;  // (nodes + 2) (U*/kappa) ln(z/z0), 0 below z0, m/s
  std::vector<double> speed;      // same, with the feedback mask applied, m/s
  double s_limit = 0;             // table coordinate z / dz from which V_f is the last node's

  double origin = 0;  // m, where the log law's z starts (Params::log_origin)
  double u_star = 0, kappa = 0, z0 = 0, slice = 0;

  void setup(double height, double slice, double u_star, double kappa, double z0);
  // moves the log law's origin to z = zd and reapplies the mask (flowing[k]: slice k on)
  void set_origin(double zd, const std::vector<std::uint8_t>& flowing);
  // speed[] of slice k = log_speed[] if on, else 0 (the mask flickers near
  // phi_b: only the slices that change are touched)
  void set_slice(int k, bool on) {
    const long a = static_cast<long>(k) * (kNodes + 1);
    if (a + kNodes >= nodes) return;
    for (int j = 0; j <= kNodes; ++j) speed[a + j] = on ? log_speed[a + j] : 0.0;
    if (a + kNodes == nodes - 1)
      speed[nodes] = speed[nodes + 1] = speed[nodes - 1];  // the pad follows
  }
  // V_f at z by linear interpolation within a slice
  double at(double z) const { return lookup().at(z); }

  // The table as a plain view for loops over pebbles. No branches and no
  // select after a load, so the loop vectorises: z <= 0 (or NaN) reads node
  // 0, which is 0; from s_limit up (above the box) the pad, whose two nodes
  // equal the last one, so the interpolation returns it exactly.
  struct Lookup {
    const double* speed;
    double s_limit;
    long pad;  // index of the first pad node
    double inv_dz;
    double at(double z) const {
      const double s = z > 0 ? z * inv_dz : 0.0;
      const bool inside = s < s_limit;
      const double s_in = inside ? s : 0.0;
      const long i = static_cast<long>(s_in);
      const long idx =
          inside ? i + (i >> kShift) : pad;  // slice k = i / kNodes owns nodes k (kNodes + 1) ...
      const double f = s_in - static_cast<double>(i);
      return speed[idx] + f * (speed[idx + 1] - speed[idx]);
    }
  };
  Lookup lookup() const { return {speed.data(), s_limit, nodes, inv_dz}; }
};

}  // namespace bedload
