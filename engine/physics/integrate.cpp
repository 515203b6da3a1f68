// Time integration (velocity Verlet, see step.hpp) and the per-step sums
// that need v(t + dt): the Eq. 17 integrand, impact counts and the Eq. 19
// impact weights.
#include "physics/integrate.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "physics/neighbors.hpp"
#include "physics/simd.hpp"

namespace bedload {

double static_speed_limit_now(const Params& p, const Pebbles& b) {
  double vmax = 0;
  for (int i = 0; i < b.n; ++i) vmax = std::max(vmax, b.speed[i]);
  return static_speed_limit(p, vmax);
}

// x(t+dt) = x + dt v + dt^2/2 a; v_half = v + dt/2 a; predicted v = v + dt a.
// With kEndPrevious, v is still the previous step's half-step velocity and its
// final kick (v += dt/2 a, the same force) comes first, in the same pass.
// Raw restrict pointers let the compiler vectorise across the arrays.
namespace {
template <bool kEndPrevious>
void kick_drift_pass(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const double dt = m.p.dt, h = 0.5 * dt;
  const double hm = h * m.inv_mass, hi = h * m.inv_inertia;
  const double reach_per_speed = kReachPerSpeed * dt;
  const int n = b.n;
  double* __restrict x = b.x.data();
  double* __restrict y = b.y.data();
  double* __restrict z = b.z.data();
  double* __restrict vx = b.vx.data();
  double* __restrict vy = b.vy.data();
  double* __restrict vz = b.vz.data();
  double* __restrict px = b.px.data();
  double* __restrict py = b.py.data();
  double* __restrict pz = b.pz.data();
  const double* __restrict fx = b.fx.data();
  const double* __restrict fy = b.fy.data();
  const double* __restrict fz = b.fz.data();
  double* __restrict speed = b.speed.data();
  double* __restrict room = s.nl.near_room.data();
  const double band_lo = s.phi_band_lo, band_hi = s.phi_band_hi;
  double vmax2 = 0, zpath = 0, zband = 0, room_min = 1e300;
  // a max does not depend on the order it is taken in: the pragma lets it
  // vectorise; the sums only decide when phi is recomputed, never its value
#pragma omp simd reduction(max : vmax2) reduction(+ : zpath, zband) reduction(min : room_min)
  for (int i = 0; i < n; ++i) {
    const double dvx = hm * fx[i], dvy = hm * fy[i], dvz = hm * fz[i];
    const double ex = kEndPrevious ? vx[i] + dvx : vx[i];  // v at the start of this step
    const double ey = kEndPrevious ? vy[i] + dvy : vy[i];
    const double ez = kEndPrevious ? vz[i] + dvz : vz[i];
    const double ux = ex + dvx, uy = ey + dvy, uz = ez + dvz;
    vx[i] = ux;
    vy[i] = uy;
    vz[i] = uz;
    x[i] += dt * ux;
    y[i] += dt * uy;
    z[i] += dt * uz;
    const double qx = ux + dvx, qy = uy + dvy, qz = uz + dvz;
    px[i] = qx;
    py[i] = qy;
    pz[i] = qz;
    const double sp = std::sqrt(qx * qx + qy * qy + qz * qz);
    speed[i] = sp;
    const double u2 = ux * ux + uy * uy + uz * uz;
    vmax2 = std::max(vmax2, u2);
    zpath += std::fabs(uz);
    const double zn = z[i];
    zband += zn > band_lo && zn < band_hi ? std::fabs(uz)
                                          : 0.0;       // at the new height (set_mask_validity)
    const double left = room[i] - dt * std::sqrt(u2);  // less the path travelled this step
    room[i] = left;
    room_min =
        std::min(room_min, left - reach_per_speed * sp);  // and the contact reach of its speed
  }
  double* __restrict wx = b.wx.data();
  double* __restrict wy = b.wy.data();
  double* __restrict wz = b.wz.data();
  double* __restrict qx = b.pwx.data();
  double* __restrict qy = b.pwy.data();
  double* __restrict qz = b.pwz.data();
  const double* __restrict tx = b.tx.data();
  const double* __restrict ty = b.ty.data();
  const double* __restrict tz = b.tz.data();
#pragma omp simd  // distinct arrays: no dependence between iterations
  for (int i = 0; i < n; ++i) {
    const double dwx = hi * tx[i], dwy = hi * ty[i], dwz = hi * tz[i];
    const double ex = kEndPrevious ? wx[i] + dwx : wx[i];
    const double ey = kEndPrevious ? wy[i] + dwy : wy[i];
    const double ez = kEndPrevious ? wz[i] + dwz : wz[i];
    const double ux = ex + dwx, uy = ey + dwy, uz = ez + dwz;
    wx[i] = ux;
    wy[i] = uy;
    wz[i] = uz;
    qx[i] = ux + dwx;
    qy[i] = uy + dwy;
    qz[i] = uz + dwz;
  }
  const double drift = dt * std::sqrt(vmax2);
  s.nl.drift_bound += drift;
  s.nl.near_room_min = room_min;
  s.phi_drift += drift;
  s.phi_path += dt * zpath;
  s.phi_band_path += dt * zband;
}
}  // namespace

void kick_drift(const Model& m, State& s) { kick_drift_pass<false>(m, s); }

namespace {

// Eq. 17 integrand sum_i v_x(i) in eight partial sums (lane k adds pebbles k,
// k + 8, ...) joined in a fixed order: the same bits at every vector width,
// without one long chain of dependent adds. vx_of(i) gives v_x(t + dt).
template <class VxOf>
double momentum_sum(int n, VxOf vx_of) {
  double part[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  int i8 = 0;
  for (; i8 + 8 <= n; i8 += 8)
    for (int k = 0; k < 8; ++k) part[k] += vx_of(i8 + k);
  for (int k = 0; i8 < n; ++i8, ++k) part[k] += vx_of(i8);
  return ((part[0] + part[1]) + (part[2] + part[3])) + ((part[4] + part[5]) + (part[6] + part[7]));
}

// Eq. 19 read as impacts of mobile pebbles (ImpactEnergy::MobileImpacts):
// the weight of each pebble's bedrock damping work for the next step. A
// contact that began this step keeps the weight its pebble had at the step
// before (mobile or not by the Eq. 18 rule as it approached); it counts for
// impact_duration bedrock collision times, or as long as it lasts. A pebble
// off the bedrock gets the weight its mobility has now. Called before the
// contact flags are rolled over (on = this step, was = the step before).
void weigh_bed_contacts(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const int n = b.n;
  const double limit = static_speed_limit_now(m.p, b);
  // the steps of impact_duration collision times, plus the step in which the contact ends
  const long long span = m.p.impact_duration > 0
                             ? static_cast<long long>(std::ceil(
                                   m.p.impact_duration * m.d.pebble_plane.duration / m.p.dt)) +
                                   1
                             : -1;
  for (int i = 0; i < n; ++i) {
    if (b.on_bed[i]) {
      if (!b.was_on_bed[i]) {
        b.bed_since[i] = s.step;
        b.bed_counts[i] = b.bed_weight[i] > 0;
      }
      const bool live = span < 0 || s.step + 1 - b.bed_since[i] < span;
      b.bed_weight[i] = b.bed_counts[i] && live ? 1.0 : 0.0;
    } else {
      b.bed_weight[i] = b.speed[i] >= limit ? 1.0 : 0.0;
    }
  }
}

// The step's sums that need v(t + dt) and the contact flags; then the clock.
void close_step(const Model& m, State& s, double sum_vx) {
  Pebbles& b = s.peb;
  if (m.p.impact_energy == ImpactEnergy::MobileImpacts)
    weigh_bed_contacts(m, s);  // before the roll-over
  long long impacts = 0;
  std::uint8_t* __restrict on = b.on_bed.data();
  std::uint8_t* __restrict was = b.was_on_bed.data();
  const int n = b.n;  // a local: the byte stores below could otherwise alias b.n
  for (int i = 0; i < n; ++i) {
    impacts += on[i] & (was[i] ^ 1);
    was[i] = on[i];
  }
  s.acc.momentum_x_dt += m.d.mass * sum_vx * m.p.dt;  // Eq. 17 integrand
  s.acc.bed_impacts += impacts;
  ++s.step;
  s.time = s.step * m.p.dt;
}

}  // namespace

void final_kick(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const double h = 0.5 * m.p.dt, hm = h * m.inv_mass, hi = h * m.inv_inertia;
  const int n = b.n;
  double* __restrict vx = b.vx.data();
  double* __restrict vy = b.vy.data();
  double* __restrict vz = b.vz.data();
  double* __restrict wx = b.wx.data();
  double* __restrict wy = b.wy.data();
  double* __restrict wz = b.wz.data();
  const double* __restrict fx = b.fx.data();
  const double* __restrict fy = b.fy.data();
  const double* __restrict fz = b.fz.data();
  const double* __restrict tx = b.tx.data();
  const double* __restrict ty = b.ty.data();
  const double* __restrict tz = b.tz.data();
#pragma omp simd  // distinct arrays: no dependence between iterations
  for (int i = 0; i < n; ++i) {
    vx[i] += hm * fx[i];
    vy[i] += hm * fy[i];
    vz[i] += hm * fz[i];
    wx[i] += hi * tx[i];
    wy[i] += hi * ty[i];
    wz[i] += hi * tz[i];
  }
  close_step(m, s, momentum_sum(n, [&](int i) { return vx[i]; }));
}

// The final half kick of one step and the kick-drift of the next in one pass
// over the arrays (the same operations as final_kick then kick_drift: the
// same bits, with the forces read and v, w written once instead of twice).
void kick_across_steps(const Model& m, State& s) {
  const Pebbles& b = s.peb;
  const double hm = 0.5 * m.p.dt * m.inv_mass;
  const double* __restrict vx = b.vx.data();
  const double* __restrict fx = b.fx.data();
  // v(t + dt) = v_half + dt/2 a, as final_kick computes it
  close_step(m, s, momentum_sum(b.n, [&](int i) { return vx[i] + hm * fx[i]; }));
  kick_drift_pass<true>(m, s);
}

}  // namespace bedload
