// The contact law (Eqs. 8-10) as a pure kernel on plain values.
//
// Geometry: n is the unit vector from pebble i to its partner, delta > 0 the
// overlap. (gx, gy, gz) is the velocity of i's contact point relative to the
// partner's. Normal force on i (Eq. 8, dissipative sign, not clipped):
//   N = -(k delta + Gamma delta_dot) n,   delta_dot = g . n
// Tangential force on i (Eq. 10, history-free regularised Coulomb):
//   T = -min(G |v_s|, mu |N|) v_s / |v_s|,  v_s = g - (g . n) n; zero if v_s = 0.
// Contact edges: the damping term jumps from 0 to Gamma delta_dot when a
// contact starts and back when it ends, and a step-sampled force turns that
// jump into an O(dt) error of the impulse whose sign depends on where the
// event falls within the step (about 1 % of e at dt = 1e-6; doc/numerics.md).
// With edge_dt = dt the damping term is weighted by the fraction of the
// kick's window [t - dt/2, t + dt/2] spent in contact, estimated from the
// current overlap and approach speed: w = clamp(1/2 + delta / (|delta_dot| dt), 0, 1).
// The law stays history-free and w -> 1 as dt -> 0; callers evaluate pairs
// down to delta > -edge_margin so the half step before a contact is seen too.
// The partner receives -N - T. Both bodies receive the torque R n x T (the
// lever of the partner is -R n and its force -T).
#pragma once

#include <cmath>

namespace bedload {

struct ContactForce {
  double fx, fy, fz;      // force on i, N
  double damping_power;   // Gamma delta_dot^2 >= 0, W (Eq. 19 integrand)
  double friction_power;  // |T . v_s| >= 0, W
};

struct ContactLaw {
  double k;            // N/m
  double gamma;        // kg/s
  double mu;           // -
  double g_t;          // G, kg/s
  double edge_dt = 0;  // time step for the edge weighting (0: plain step-sampled law)
};

// Callers evaluate the law for overlaps above -edge_margin(dt): 25 m/s of
// approach speed covered in half a step.
inline double edge_margin(double dt) { return 25.0 * dt; }

// How far below touching (delta > -margin) a contact can carry force this
// step, for the sum of the two bodies' predicted speeds (one speed against a
// roughness sphere or the plane). The edge weight (above) is zero unless
// delta > -|delta_dot| dt / 2, and |delta_dot| <= that sum (the spin part of
// the contact-point velocity is normal to n), so bodies farther apart add
// exact zeros: leaving them out changes no result. The 1 % and the floor
// cover rounding; the fixed edge_margin (25 m/s of approach) stays the upper
// bound, the one the Verlet skin is sized for. A non-finite speed gives it.
// The batches then apply the same bound with the normal approach |v . n| in
// place of the sum of speeds (ApproachFilter below).
constexpr double kReachPerSpeed = 0.505;  // margin per unit speed, in steps
constexpr double kReachFloor = 1e-6;      // floor, in edge margins

// The margin as per_speed * speed + floor, at most cap. Model::approach holds
// it for the normal approach speed: contacts whose overlap is at most
// -margin(|v . n|) carry no force this step and are not evaluated
// (step.cpp, gather_approaching). Both zero without the edge correction
// (delta <= 0). Tests set per_speed to infinity to evaluate every contact the
// scans keep.
struct ApproachFilter {
  double per_speed = 0;  // s: 0.505 edge dt, half a step of normal approach and 1 % for rounding
  double floor = 0;      // m: the reach floor, 1e-6 edge margins
  double margin(double speed, double cap) const {
    const double moving = per_speed * speed + floor;
    return moving < cap ? moving : cap;
  }
};

inline double contact_margin(double edge_margin, double dt, double speed_sum) {
  return ApproachFilter{kReachPerSpeed * dt, kReachFloor * edge_margin}.margin(speed_sum,
                                                                               edge_margin);
}

// Written with selects instead of branches so that a batch of contacts
// vectorises (step.cpp); each select picks exactly the value the branchy form
// would compute, so results are bit-identical to it.
inline ContactForce contact_force(const ContactLaw& law, double nx, double ny, double nz,
                                  double delta, double gx, double gy, double gz) {
  const double delta_dot = gx * nx + gy * ny + gz * nz;
  // edge weight, used only within half a step of an edge (delta < half_travel)
  const double half_travel = 0.5 * std::fabs(delta_dot) * law.edge_dt;
  const double ramp =
      0.5 + 0.5 * delta / half_travel;  // inf or NaN when half_travel = 0: not selected then
  double w = half_travel > 0 ? ramp : (delta > 0 ? 1.0 : 0.0);
  w = w < 0.0 ? 0.0 : (w > 1.0 ? 1.0 : w);  // ternaries: std::fmin is a libm call here
  w = delta < half_travel ? w : 1.0;
  const double damping = (law.gamma * delta_dot) * w;
  const double k_delta =
      law.k * delta;  // computed before the select: a select of two values vectorises
  const double spring = delta > 0 ? k_delta : 0.0;
  const double normal = spring + damping;  // magnitude along -n
  // sliding velocity
  const double sx = gx - delta_dot * nx, sy = gy - delta_dot * ny, sz = gz - delta_dot * nz;
  const double s2 = sx * sx + sy * sy + sz * sz;
  const double s = std::sqrt(s2);
  const double cap = law.mu * std::fabs(normal), viscous = law.g_t * s;
  const double t = viscous < cap ? viscous : cap;
  const double t_over_s = t / s, t_times_s = t * s;
  const double scale = s2 > 0 ? t_over_s : 0.0;  // no sliding: no friction
  return {-normal * nx - scale * sx, -normal * ny - scale * sy, -normal * nz - scale * sz,
          w * law.gamma * delta_dot * delta_dot, s2 > 0 ? t_times_s : 0.0};
}

}  // namespace bedload
