// The contact law (Eqs. 8-10) as a pure kernel on plain values.
//
// Geometry: n is the unit vector from pebble i to its partner, delta > 0 the
// overlap. (gx, gy, gz) is the velocity of i's contact point relative to the
// partner's. Normal force on i (Eq. 8, dissipative sign, not clipped):
//   N = -(k delta + Gamma delta_dot) n,   delta_dot = g . n
// Tangential force on i (Eq. 10, history-free regularised Coulomb):
//   T = -min(G |v_s|, mu |N|) v_s / |v_s|,  v_s = g - (g . n) n; zero if v_s = 0.
// The partner receives -N - T. Both bodies receive the torque R n x T (the
// lever of the partner is -R n and its force -T).
#pragma once

#include <cmath>

namespace bedload {

struct ContactForce {
  double fx, fy, fz;  // force on i, N
  double damping_power;  // Gamma delta_dot^2 >= 0, W (Eq. 19 integrand)
  double friction_power;  // |T . v_s| >= 0, W
};

struct ContactLaw {
  double k;      // N/m
  double gamma;  // kg/s
  double mu;     // -
  double g_t;    // G, kg/s
};

inline ContactForce contact_force(const ContactLaw& law, double nx, double ny, double nz,
                                  double delta, double gx, double gy, double gz) {
  const double delta_dot = gx * nx + gy * ny + gz * nz;
  const double normal = law.k * delta + law.gamma * delta_dot;  // magnitude along -n
  double fx = -normal * nx, fy = -normal * ny, fz = -normal * nz;
  // sliding velocity
  const double sx = gx - delta_dot * nx, sy = gy - delta_dot * ny, sz = gz - delta_dot * nz;
  const double s2 = sx * sx + sy * sy + sz * sz;
  double friction_power = 0;
  if (s2 > 0) {
    const double s = std::sqrt(s2);
    const double t = std::fmin(law.g_t * s, law.mu * std::fabs(normal));
    const double scale = t / s;
    fx -= scale * sx;
    fy -= scale * sy;
    fz -= scale * sz;
    friction_power = t * s;
  }
  return {fx, fy, fz, law.gamma * delta_dot * delta_dot, friction_power};
}

}  // namespace bedload
