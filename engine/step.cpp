// The time step (see step.hpp). Hot loops run over plain arrays; each block
// names the equation it implements.
#include "step.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "neighbors.hpp"
#include "simd.hpp"

namespace bedload {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

Model make_model(const Params& p) {
  Model m;
  m.p = p;
  m.d = derive(p);
  const double edge = p.edge_correction ? p.dt : 0.0;
  m.pair_law = {p.stiffness, m.d.pebble_pebble.gamma, p.friction, p.tangential_damping, edge};
  m.sphere_law = {p.stiffness, m.d.pebble_sphere.gamma, p.friction, p.tangential_damping, edge};
  m.plane_law = {p.stiffness, m.d.pebble_plane.gamma, p.friction, p.tangential_damping, edge};
  m.edge_margin = p.edge_correction ? edge_margin(p.dt) : 0.0;
  m.approach = {kReachPerSpeed * edge, kReachFloor * m.edge_margin};
  const double span = 2.0 / p.slice_over_radius;  // slices per diameter
  m.slices_per_diameter =
      std::fabs(span - std::round(span)) < 1e-9 && p.solid_fraction_moments ? static_cast<int>(std::round(span)) : 0;
  m.drag = {6 * kPi * p.viscosity * p.radius, 0.2 * p.density_fluid * kPi * p.radius * p.radius};
  m.rot_drag = 8 * kPi * p.viscosity * p.radius * p.radius * p.radius;
  m.inv_mass = 1.0 / m.d.mass;
  m.inv_inertia = 1.0 / m.d.inertia;
  return m;
}

void prepare_state(const Model& m, State& s) {
  const Params& p = m.p;
  s.grid = make_neighbor_grid(p, s.bed);
  const int slices = static_cast<int>(std::ceil(p.box_z / m.d.slice)) + 1;
  s.phi.assign(slices, 0.0);
  s.phi_fixed.assign(slices, 0.0);
  s.flowing.assign(slices, 1);
  s.mask_lo = 0;  // the first update evaluates every slice
  s.mask_hi = slices - 1;

  // roughness spheres never move: their share of phi is computed once
  for (int k = 0; k < s.bed.n; ++k) deposit_sphere(s.phi_fixed, m.d.slice, s.bed.z[k], p.radius);
  const double slab = p.box_x * p.box_y * m.d.slice;
  for (double& v : s.phi_fixed) v /= slab;
  s.flow.setup(p.box_z, m.d.slice, m.d.u_star, p.kappa, m.d.z0);
  // forces at t = 0 use predicted = current velocities; the near lists size
  // each pebble's allowance from its speed
  Pebbles& b = s.peb;
  b.px = b.vx; b.py = b.vy; b.pz = b.vz;
  b.pwx = b.wx; b.pwy = b.wy; b.pwz = b.wz;
  for (int i = 0; i < b.n; ++i) b.speed[i] = std::sqrt(b.px[i] * b.px[i] + b.py[i] * b.py[i] + b.pz[i] * b.pz[i]);
  build_neighbors(p, s);
  compute_solid_fraction(m, s);
  body_forces(m, s);
  pair_forces(m, s);
  bedrock_forces(m, s);
  b.was_on_bed = b.on_bed;
  if (p.impact_energy == ImpactEnergy::MobileImpacts) {
    // contacts present at the start count only if their pebble is mobile now
    double vmax = 0;
    for (int i = 0; i < b.n; ++i) vmax = std::max(vmax, b.speed[i]);
    const double limit = static_speed_limit(p, vmax);
    for (int i = 0; i < b.n; ++i) {
      b.bed_weight[i] = b.speed[i] >= limit ? 1.0 : 0.0;
      b.bed_counts[i] = b.bed_weight[i] > 0;
      b.bed_since[i] = 0;
    }
  }
  s.acc = Accumulators{};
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
  double* __restrict x = b.x.data(); double* __restrict y = b.y.data(); double* __restrict z = b.z.data();
  double* __restrict vx = b.vx.data(); double* __restrict vy = b.vy.data(); double* __restrict vz = b.vz.data();
  double* __restrict px = b.px.data(); double* __restrict py = b.py.data(); double* __restrict pz = b.pz.data();
  const double* __restrict fx = b.fx.data(); const double* __restrict fy = b.fy.data(); const double* __restrict fz = b.fz.data();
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
    vx[i] = ux; vy[i] = uy; vz[i] = uz;
    x[i] += dt * ux; y[i] += dt * uy; z[i] += dt * uz;
    const double qx = ux + dvx, qy = uy + dvy, qz = uz + dvz;
    px[i] = qx; py[i] = qy; pz[i] = qz;
    const double sp = std::sqrt(qx * qx + qy * qy + qz * qz);
    speed[i] = sp;
    const double u2 = ux * ux + uy * uy + uz * uz;
    vmax2 = std::max(vmax2, u2);
    zpath += std::fabs(uz);
    const double zn = z[i];
    zband += zn > band_lo && zn < band_hi ? std::fabs(uz) : 0.0;  // at the new height (set_mask_validity)
    const double left = room[i] - dt * std::sqrt(u2);  // less the path travelled this step
    room[i] = left;
    room_min = std::min(room_min, left - reach_per_speed * sp);  // and the contact reach of its speed
  }
  double* __restrict wx = b.wx.data(); double* __restrict wy = b.wy.data(); double* __restrict wz = b.wz.data();
  double* __restrict qx = b.pwx.data(); double* __restrict qy = b.pwy.data(); double* __restrict qz = b.pwz.data();
  const double* __restrict tx = b.tx.data(); const double* __restrict ty = b.ty.data(); const double* __restrict tz = b.tz.data();
#pragma omp simd  // distinct arrays: no dependence between iterations
  for (int i = 0; i < n; ++i) {
    const double dwx = hi * tx[i], dwy = hi * ty[i], dwz = hi * tz[i];
    const double ex = kEndPrevious ? wx[i] + dwx : wx[i];
    const double ey = kEndPrevious ? wy[i] + dwy : wy[i];
    const double ez = kEndPrevious ? wz[i] + dwz : wz[i];
    const double ux = ex + dwx, uy = ey + dwy, uz = ez + dwz;
    wx[i] = ux; wy[i] = uy; wz[i] = uz;
    qx[i] = ux + dwx; qy[i] = uy + dwy; qz[i] = uz + dwz;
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

// Solid fraction of slices (Sect. 2.3): exact slab-sphere volumes.
//
// The cumulative volume of a sphere below a plane at height t above its
// bottom is (pi/3) t^2 (3r - t). When the diameter spans a whole number of
// slices (2R = 7 slices for the paper's R/3.5), every pebble whose bottom lies
// in slice j contributes to the boundary k slices above a cubic in its offset
// u within slice j, so four moments of u per slice (sum 1, u, u^2, u^3) give
// the exact volumes: O(N) adds plus O(slices) work, instead of a sweep over
// 8 slices per pebble. Otherwise each pebble is swept slice by slice.
namespace {

void solid_fraction_by_moments(const Model& m, State& s) {
  const Pebbles& b = s.peb;
  const double r = m.p.radius, h = m.d.slice, inv_h = 1.0 / h;
  const int span = m.slices_per_diameter;  // 2r / h, whole
  const int ns = static_cast<int>(s.phi.size());
  const int nb = ns + span;  // bins j = slice + span, so bottoms down to -2r fit
  // The moments are sums of U^k, U = u / h in [0, 1), in fixed point with
  // `bits` fractional bits (int64, room for n pebbles in one bin): integer
  // sums are exact, so they do not depend on the order pebbles are added in.
  // Resolution 2^-bits of a slice: 2e-16 (n < 1024) to 3e-14 (n = 10^5).
  int bits = 62;
  for (long long count = b.n; count > 0; count >>= 1) --bits;
  bits = std::min(bits, 52);
  const double one = std::ldexp(1.0, bits);
  std::vector<std::int64_t>& hist = s.phi_moments;  // moment k of bin j at k nb + j
  hist.assign(4 * static_cast<size_t>(nb), 0);
  std::int64_t* __restrict h0 = hist.data();
  int j_lo = nb, j_hi = -1;
  for (int i = 0; i < b.n; ++i) {
    const double q = (b.z[i] - r) * inv_h + span;  // bin coordinate of the bottom
    // fully below z = 0, above the table, or non-finite (the health check reports it)
    if (!(q >= 0) || !(q < nb)) continue;
    const int j = static_cast<int>(q);
    const double u = q - j;
    h0[j] += 1;
    h0[nb + j] += static_cast<std::int64_t>(u * one);
    h0[2 * nb + j] += static_cast<std::int64_t>(u * u * one);
    h0[3 * nb + j] += static_cast<std::int64_t>(u * u * u * one);
    j_lo = j < j_lo ? j : j_lo;
    j_hi = j > j_hi ? j : j_hi;
  }
  // moment k of bin j in metres^k
  const double hk[4] = {1.0, h / one, h * h / one, h * h * h / one};
  auto mom = [&](int k, int j) { return static_cast<double>(h0[k * nb + j]) * hk[k]; };
  std::vector<double>& phi = s.phi;
  if (m.p.feedback_counts_fixed)
    std::copy(s.phi_fixed.begin(), s.phi_fixed.end(), phi.begin());
  else
    std::fill(phi.begin(), phi.end(), 0.0);
  if (j_hi < 0) {
    s.mask_lo = 0, s.mask_hi = -1;
    return;
  }
  // cumulative volume (over pi/3) below boundary k (height k h), for the
  // boundaries that see any pebble: k from the lowest bin to the highest + span
  const int k_first = std::max(0, j_lo - span), k_last = std::min(ns, j_hi + 1);
  const double full = 4 * r * r * r;
  double below_all = 0;  // pebbles entirely below the current boundary (none below bin j_lo)
  double prev = 0;
  const double scale = 1.0471975511965976 / (m.p.box_x * m.p.box_y * h);
  for (int k = k_first; k <= k_last; ++k) {
    // bins j = k .. k + span - 1 (slices k - span .. k - 1) hold partial spheres
    double cum = full * below_all;
    for (int d = 1; d <= span; ++d) {
      const int j = k + span - d;
      if (j < j_lo || j > j_hi) continue;
      const double D = d * h;
      // V(D - u) = (3r D^2 - D^3) + (3 D^2 - 6 r D) u + (3r - 3D) u^2 + u^3
      cum += (3 * r - D) * D * D * mom(0, j) + (3 * D - 6 * r) * D * mom(1, j) + 3 * (r - D) * mom(2, j) + mom(3, j);
    }
    if (k > k_first) phi[k - 1] += (cum - prev) * scale;
    prev = cum;
    below_all += mom(0, k);  // bin k (bottoms below (k + 1 - span) h) is fully below boundary k + 1
  }
  s.mask_lo = std::max(0, k_first);
  s.mask_hi = std::min(ns - 1, k_last);
}

void solid_fraction_by_sweep(const Model& m, State& s) {
  const Pebbles& b = s.peb;
  const double r = m.p.radius, h = m.d.slice, inv_h = 1.0 / h;
  std::vector<double>& phi = s.phi;
  const int ns = static_cast<int>(phi.size());
  if (m.p.feedback_counts_fixed)
    std::copy(s.phi_fixed.begin(), s.phi_fixed.end(), phi.begin());
  else
    std::fill(phi.begin(), phi.end(), 0.0);
  const double scale = 1.0471975511965976 / (m.p.box_x * m.p.box_y * h);  // (pi/3) / slab volume
  int k_lo = ns, k_hi = -1;
  for (int i = 0; i < b.n; ++i) {
    const double bottom = b.z[i] - r;
    const double kb = bottom * inv_h;
    if (!(bottom > -2 * r) || !(kb < ns)) continue;
    const int k0 = kb > 0 ? static_cast<int>(kb) : 0;  // truncation is floor here
    const double k_top = (bottom + 2 * r) * inv_h;
    const int k1 = static_cast<int>(std::min(ns - 1.0, k_top));
    double below = bottom >= 0 ? 0.0 : sphere_volume_below(0.0, b.z[i], r) / 1.0471975511965976;
    double t = (k0 + 1) * h - bottom;  // cap height at the next boundary
    for (int k = k0; k < k1; ++k, t += h) {
      const double next = t * t * (3 * r - t);  // inner boundary: 0 < t < 2r
      phi[k] += (next - below) * scale;
      below = next;
    }
    // the rest of the sphere, or only up to the table's top where it sticks out
    const double rest = k_top < ns ? 4 * r * r * r : t * t * (3 * r - t);
    phi[k1] += (rest - below) * scale;
    k_lo = std::min(k_lo, k0);
    k_hi = std::max(k_hi, k1);
  }
  s.mask_lo = k_lo;
  s.mask_hi = k_hi;
}

}  // namespace

namespace {

// When the mask could next flip. A pebble displaced by dz changes the volume
// it puts in a slab by at most pi R^2 |dz| (the slab volume's derivative is
// the difference of two cross-sections), so slice k's phi has moved by at most
//   c n_k D   and by at most   c Z,   c = pi R^2 / (A h),
// while no pebble has moved more than D (n_k: pebbles within reach of slab k,
// its height widened by the pad P on each side, valid while D <= P) and the
// pebbles' vertical paths add up to Z. While either bound stays below
// |phi_k - phi_b| - slack for every slice within reach, no mask can flip and
// the next exact update would give the same mask: skipping it changes no
// result. The slack (1e-9) covers the rounding of phi and of the bounds.
void set_mask_validity(const Model& m, State& s) {
  const Pebbles& b = s.peb;
  const double r = m.p.radius, h = m.d.slice, pad = h;
  const int ns = static_cast<int>(s.phi.size());
  s.phi_drift = s.phi_path = s.phi_band_path = 0;
  s.phi_valid_drift = s.phi_valid_path = s.phi_valid_band_path = 0;  // update every step unless set below
  s.phi_band_lo = 1, s.phi_band_hi = 0;  // no band
  std::vector<int>& count = s.phi_reach_count;  // difference array, then counts
  count.assign(ns + 1, 0);
  for (int i = 0; i < b.n; ++i) {
    const double lo = (b.z[i] - r - pad) / h, hi = (b.z[i] + r + pad) / h;
    if (!(lo < ns) || !(hi >= 0)) {
      if (!std::isfinite(b.z[i])) return;  // no bound: the health check will stop the run
      continue;
    }
    ++count[lo > 0 ? static_cast<int>(lo) : 0];
    --count[hi < ns - 1 ? static_cast<int>(hi) + 1 : ns];
  }
  const double c = 3.14159265358979323846 * r * r / (m.p.box_x * m.p.box_y * h);
  const double slack = 1e-9;
  auto margin_of = [&](int k) { return std::fabs(s.phi[k] - m.p.phi_b) - slack; };
  double drift = pad, margin_min = 1e300;
  int n_k = 0;
  for (int k = 0; k < ns; ++k) {
    n_k += count[k];
    count[k] = n_k;  // counts from here on
    if (n_k == 0) continue;
    const double margin = margin_of(k);
    if (!(margin > 0)) return;
    drift = std::min(drift, margin / (n_k * c));
    margin_min = std::min(margin_min, margin);
  }
  // The path bound in two parts: the band (the hull of the slices whose
  // margin is below kBandFactor times the smallest) is bounded by the paths of
  // the pebbles inside it, the other slices within reach by everyone's paths.
  // A pebble changes a slab's volume only while it overlaps the slab, and
  // while no pebble has moved more than the pad it cannot enter the band
  // widened by R + pad unseen, so the kicks count |dz| of the pebbles whose
  // new height lies inside that widened band.
  constexpr double kBandFactor = 2;
  int band_first = ns, band_last = -1;
  for (int k = 0; k < ns; ++k)
    if (count[k] > 0 && margin_of(k) < kBandFactor * margin_min) {
      band_first = std::min(band_first, k);
      band_last = k;
    }
  double rest_min = 1e300;
  for (int k = 0; k < ns; ++k)
    if (count[k] > 0 && (k < band_first || k > band_last))
      rest_min = std::min(rest_min, margin_of(k));
  s.phi_band_lo = band_first * h - r - pad;
  s.phi_band_hi = (band_last + 1) * h + r + pad;
  s.phi_valid_drift = drift;
  s.phi_valid_path = rest_min / c;
  s.phi_valid_band_path = margin_min / c;
}

}  // namespace

void compute_solid_fraction(const Model& m, State& s) {
  if (!m.p.feedback) return;  // the profile stays logarithmic everywhere
  const int old_lo = s.mask_lo, old_hi = s.mask_hi;
  if (m.slices_per_diameter > 0)
    solid_fraction_by_moments(m, s);
  else
    solid_fraction_by_sweep(m, s);
  // the mask can change only where pebbles are now or were at the last update
  const int ns = static_cast<int>(s.phi.size());
  const int lo = std::max(0, std::min(old_lo, s.mask_lo));
  const int hi = std::min(ns - 1, std::max(old_hi, s.mask_hi));
  const double phi_b = m.p.phi_b;
  for (int k = lo; k <= hi; ++k) {
    const unsigned char f = s.phi[k] < phi_b ? 1 : 0;
    if (f != s.flowing[k]) {
      s.flowing[k] = f;
      s.flow.set_slice(k, f);
    }
  }
  if (m.p.log_origin == LogOrigin::BedSurface) {
    // the top of the highest slice that does not flow, less the depth
    int top = -1;
    for (int k = ns - 1; k >= 0; --k)
      if (!s.flowing[k]) { top = k; break; }
    const double zd = std::max(0.0, (top + 1) * m.d.slice - m.p.log_origin_depth * m.p.radius);
    if (top < 0 ? s.flow.origin != 0.0 : zd != s.flow.origin) s.flow.set_origin(top < 0 ? 0.0 : zd, s.flowing);
  }
  set_mask_validity(m, s);
  ++s.phi_updates;
}

void update_solid_fraction(const Model& m, State& s) {
  // no mask can have flipped (set_mask_validity)
  const double pad = m.d.slice;
  if (s.phi_drift < s.phi_valid_drift ||
      (s.phi_drift <= pad && s.phi_path < s.phi_valid_path && s.phi_band_path < s.phi_valid_band_path))
    return;
  compute_solid_fraction(m, s);
}

// Contacts are evaluated in batches: a scan of the list keeps the entries
// within reach (branch-free: most list entries do not touch, and a branch per
// entry mispredicts about once in three), then the contact law runs over the
// batch as plain arrays (independent contacts, no stores into pebble arrays,
// so the compiler vectorises it and the sqrt/div chains overlap), then the
// results are added to the pebbles in list order, so every sum is the one a
// single loop over the list gives.
namespace {

// 128 scanned entries: the approach filter passes about 70 % of them to the
// law (sigma = 4: 2.5 % faster than 64, 192 and 256 no faster; equal at sigma <= 1)
constexpr int kBatch = 128;
constexpr int kSlack = 8;  // room for a vector scan's last store past a full batch

struct ContactBatch {
  int n = 0;
  int entry[kBatch + kSlack];                 // pebble i
  int partner[kBatch + kSlack];               // pebble j (pair contacts)
  double dx[kBatch + kSlack], dy[kBatch + kSlack], dz[kBatch + kSlack];  // partner centre - pebble centre, m
  double vx[kBatch], vy[kBatch], vz[kBatch];  // predicted velocity of i relative to the partner, m/s
  double sx[kBatch], sy[kBatch], sz[kBatch];  // w_i + w_partner (w_i for a fixed sphere), rad/s
  // results
  double fx[kBatch], fy[kBatch], fz[kBatch];  // force on i, N
  double qx[kBatch], qy[kBatch], qz[kBatch];  // torque R n x T, N m (on both bodies)
  double delta[kBatch], damping[kBatch], friction[kBatch];
};

// Eqs. 8-10 for two spheres of radius r, contact point halfway: n = d/|d|,
// g = v + r s x n.
// The batch is padded to whole vectors (gather_approaching): no scalar tail.
void evaluate_batch(const ContactLaw& law, double r, ContactBatch& c) {
  const int n = (c.n + 7) & ~7;
  if (n % 8 != 0) __builtin_unreachable();
  for (int t = 0; t < n; ++t) {
    const double dist = std::sqrt(c.dx[t] * c.dx[t] + c.dy[t] * c.dy[t] + c.dz[t] * c.dz[t]);
    const double inv = 1.0 / dist;
    const double nx = c.dx[t] * inv, ny = c.dy[t] * inv, nz = c.dz[t] * inv;
    const double sx = c.sx[t], sy = c.sy[t], sz = c.sz[t];
    const double gx = c.vx[t] + r * (sy * nz - sz * ny);
    const double gy = c.vy[t] + r * (sz * nx - sx * nz);
    const double gz = c.vz[t] + r * (sx * ny - sy * nx);
    const double delta = 2 * r - dist;
    const ContactForce cf = contact_force(law, nx, ny, nz, delta, gx, gy, gz);
    // tangential part of the force for the torque: T = f - (f.n) n
    const double fn = cf.fx * nx + cf.fy * ny + cf.fz * nz;
    const double tnx = cf.fx - fn * nx, tny = cf.fy - fn * ny, tnz = cf.fz - fn * nz;
    c.fx[t] = cf.fx; c.fy[t] = cf.fy; c.fz[t] = cf.fz;
    c.qx[t] = r * (ny * tnz - nz * tny);
    c.qy[t] = r * (nz * tnx - nx * tnz);
    c.qz[t] = r * (nx * tny - ny * tnx);
    c.delta[t] = delta;
    c.damping[t] = cf.damping_power;
    c.friction[t] = cf.friction_power;
  }
}

struct ContactSums {
  double damping = 0, friction = 0, max_overlap = 0;
};

// The approach filter (Model::approach): the edge weight is zero unless
// delta > -|delta_dot| dt / 2, and delta_dot = v . n exactly up to rounding
// (the spin part of g is normal to n), so a contact with
// delta <= -(approach.per_speed |v . n| + approach.floor) adds exact zeros
// and is dropped before the law: 30 % of the pairs the scan keeps at
// sigma = 4 (9 % of the bedrock contacts). Without the division, dropped when
// (|d| - 2R)|d| >= per_speed |v . d| + floor |d|.
// This fills the batch's velocities (predicted v_i - v_j, or v_i against a
// roughness sphere at rest) and spins and compresses it to the contacts kept.
template <bool kPair>
void gather_approaching(const ApproachFilter& approach, double r, const Pebbles& b, ContactBatch& c) {
  const double* __restrict px = b.px.data(); const double* __restrict py = b.py.data(); const double* __restrict pz = b.pz.data();
  const double* __restrict qx = b.pwx.data(); const double* __restrict qy = b.pwy.data(); const double* __restrict qz = b.pwz.data();
  const double two_r = 2 * r, per_speed = approach.per_speed, floor = approach.floor;
  const int n = c.n;
  int kept = 0, t = 0;
#ifdef BEDLOAD_AVX512
  const double* const velocity[3] = {px, py, pz};
  const double* const spin[3] = {qx, qy, qz};
  const int n_pebbles = b.n;
  // lane by lane the loop below; kept <= t, so the compressed stores land on
  // entries already loaded
  {
    const __m512d two_r8 = _mm512_set1_pd(two_r), per_speed8 = _mm512_set1_pd(per_speed),
                  floor8 = _mm512_set1_pd(floor), sign = _mm512_set1_pd(-0.0);
    for (; t + 8 <= n; t += 8) {
      const int* ti = c.entry + t;
      const int* tj = c.partner + t;
      const __m512d dx = _mm512_loadu_pd(c.dx + t), dy = _mm512_loadu_pd(c.dy + t), dz = _mm512_loadu_pd(c.dz + t);
      __m512d own[3];
      load8_increasing<32>(velocity, ti, n_pebbles, own);
      __m512d vx = own[0], vy = own[1], vz = own[2];
      if constexpr (kPair) {
        vx = _mm512_sub_pd(vx, load8(px, tj)); vy = _mm512_sub_pd(vy, load8(py, tj)); vz = _mm512_sub_pd(vz, load8(pz, tj));
      }
      const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
      const __m512d dist = _mm512_maskz_sqrt_pd(0xFF, d2);
      const __m512d vd = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(vx, dx), _mm512_mul_pd(vy, dy)), _mm512_mul_pd(vz, dz));
      const __m512d gap = _mm512_mul_pd(_mm512_sub_pd(dist, two_r8), dist);
      const __m512d bound = _mm512_add_pd(_mm512_mul_pd(per_speed8, _mm512_andnot_pd(sign, vd)), _mm512_mul_pd(floor8, dist));
      const __mmask8 in = _mm512_cmp_pd_mask(gap, bound, _CMP_NGE_UQ);  // NaN: kept
      if constexpr (kPair) {
        const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(tj));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.partner + kept), _mm256_maskz_compress_epi32(in, vj));
      }
      const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ti));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.entry + kept), _mm256_maskz_compress_epi32(in, vi));
      _mm512_storeu_pd(c.dx + kept, _mm512_maskz_compress_pd(in, dx));
      _mm512_storeu_pd(c.dy + kept, _mm512_maskz_compress_pd(in, dy));
      _mm512_storeu_pd(c.dz + kept, _mm512_maskz_compress_pd(in, dz));
      _mm512_storeu_pd(c.vx + kept, _mm512_maskz_compress_pd(in, vx));
      _mm512_storeu_pd(c.vy + kept, _mm512_maskz_compress_pd(in, vy));
      _mm512_storeu_pd(c.vz + kept, _mm512_maskz_compress_pd(in, vz));
      kept += __builtin_popcount(in);
    }
  }
#endif
  // the rest (all of it without AVX-512)
  for (; t < n; ++t) {
    const int i = c.entry[t], j = kPair ? c.partner[t] : 0;
    const double dx = c.dx[t], dy = c.dy[t], dz = c.dz[t];
    const double vx = kPair ? px[i] - px[j] : px[i], vy = kPair ? py[i] - py[j] : py[i], vz = kPair ? pz[i] - pz[j] : pz[i];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double vd = vx * dx + vy * dy + vz * dz;
    const double gap = (dist - two_r) * dist;
    const double bound = per_speed * std::fabs(vd) + floor * dist;
    c.entry[kept] = i;
    if (kPair) c.partner[kept] = j;
    c.dx[kept] = dx; c.dy[kept] = dy; c.dz[kept] = dz;
    c.vx[kept] = vx; c.vy[kept] = vy; c.vz[kept] = vz;
    kept += !(gap >= bound);  // NaN: kept
  }
  // the spins of the kept contacts only
  int u = 0;
#ifdef BEDLOAD_AVX512
  for (; u + 8 <= kept; u += 8) {
    const int* ti = c.entry + u;
    const int* tj = c.partner + u;
    __m512d own[3];
    load8_increasing<32>(spin, ti, n_pebbles, own);
    __m512d sx = own[0], sy = own[1], sz = own[2];
    if constexpr (kPair) {
      sx = _mm512_add_pd(sx, load8(qx, tj)); sy = _mm512_add_pd(sy, load8(qy, tj)); sz = _mm512_add_pd(sz, load8(qz, tj));
    }
    _mm512_storeu_pd(c.sx + u, sx); _mm512_storeu_pd(c.sy + u, sy); _mm512_storeu_pd(c.sz + u, sz);
  }
#endif
  for (; u < kept; ++u) {
    const int i = c.entry[u], j = kPair ? c.partner[u] : 0;
    c.sx[u] = kPair ? qx[i] + qx[j] : qx[i]; c.sy[u] = kPair ? qy[i] + qy[j] : qy[i];
    c.sz[u] = kPair ? qz[i] + qz[j] : qz[i];
  }
  c.n = kept;
  // padding to whole vectors for the law: two spheres just touching, at rest
  // (finite results, never added to a pebble)
  for (u = kept; u < ((kept + 7) & ~7); ++u) {
    c.dx[u] = two_r; c.dy[u] = 0; c.dz[u] = 0;
    c.vx[u] = 0; c.vy[u] = 0; c.vz[u] = 0;
    c.sx[u] = 0; c.sy[u] = 0; c.sz[u] = 0;
  }
}

[[gnu::noinline]] void flush_pairs(const ContactLaw& law, const ApproachFilter& approach, double r, Pebbles& b,
                                   ContactBatch& c, ContactSums& sums) {
  gather_approaching<true>(approach, r, b, c);
  evaluate_batch(law, r, c);
  // the sums in locals: in `sums` (which the pebble arrays might alias, for
  // all the compiler knows) each add would be a store and a load
  double damping = sums.damping, friction = sums.friction, max_overlap = sums.max_overlap;
  double* __restrict fx = b.fx.data(); double* __restrict fy = b.fy.data(); double* __restrict fz = b.fz.data();
  double* __restrict tx = b.tx.data(); double* __restrict ty = b.ty.data(); double* __restrict tz = b.tz.data();
  for (int t = 0; t < c.n; ++t) {
    const int i = c.entry[t], j = c.partner[t];
    fx[i] += c.fx[t]; fy[i] += c.fy[t]; fz[i] += c.fz[t];
    fx[j] -= c.fx[t]; fy[j] -= c.fy[t]; fz[j] -= c.fz[t];
    tx[i] += c.qx[t]; ty[i] += c.qy[t]; tz[i] += c.qz[t];
    tx[j] += c.qx[t]; ty[j] += c.qy[t]; tz[j] += c.qz[t];
    damping += c.damping[t];
    friction += c.friction[t];
    max_overlap = std::max(max_overlap, c.delta[t]);
  }
  sums = {damping, friction, max_overlap};
}

[[gnu::noinline]] void flush_spheres(const ContactLaw& law, const ApproachFilter& approach, double r, Pebbles& b,
                                     ContactBatch& c, ContactSums& sums) {
  gather_approaching<false>(approach, r, b, c);  // the sphere is at rest
  evaluate_batch(law, r, c);
  double damping = sums.damping, friction = sums.friction, max_overlap = sums.max_overlap;  // as in flush_pairs
  for (int t = 0; t < c.n; ++t) {
    const int i = c.entry[t];
    b.fx[i] += c.fx[t]; b.fy[i] += c.fy[t]; b.fz[i] += c.fz[t];
    b.tx[i] += c.qx[t]; b.ty[i] += c.qy[t]; b.tz[i] += c.qz[t];
    damping += c.damping[t] * b.bed_weight[i];  // 1 unless the Eq. 19 reading drops it
    friction += c.friction[t];
    max_overlap = std::max(max_overlap, c.delta[t]);
    b.on_bed[i] |= c.delta[t] > 0;
  }
  sums = {damping, friction, max_overlap};
}

// Plane contacts of a batch (n = -e_z, delta = R - z in dx): g = v + w x (-R e_z).
[[gnu::noinline]] void flush_plane(const ContactLaw& law, double r, Pebbles& b, ContactBatch& c, ContactSums& sums) {
  for (int t = 0; t < c.n; ++t) {
    const int i = c.entry[t];
    c.vx[t] = b.px[i] - r * b.pwy[i]; c.vy[t] = b.py[i] + r * b.pwx[i]; c.vz[t] = b.pz[i];
  }
  const int n = c.n;
  for (int t = 0; t < n; ++t) {
    const ContactForce cf = contact_force(law, 0, 0, -1, c.dx[t], c.vx[t], c.vy[t], c.vz[t]);
    c.fx[t] = cf.fx; c.fy[t] = cf.fy; c.fz[t] = cf.fz;
    c.damping[t] = cf.damping_power;
    c.friction[t] = cf.friction_power;
  }
  double damping = sums.damping, friction = sums.friction, max_overlap = sums.max_overlap;  // as in flush_pairs
  for (int t = 0; t < n; ++t) {
    const int i = c.entry[t];
    b.fx[i] += c.fx[t]; b.fy[i] += c.fy[t]; b.fz[i] += c.fz[t];
    // torque R n x T with n = -e_z, T = tangential part (x, y of the force)
    b.tx[i] += r * c.fy[t];
    b.ty[i] -= r * c.fx[t];
    damping += c.damping[t] * b.bed_weight[i];  // as in flush_spheres
    friction += c.friction[t];
    max_overlap = std::max(max_overlap, c.dx[t]);
    b.on_bed[i] = c.dx[t] > 0;
  }
  sums = {damping, friction, max_overlap};
}

// The scans count kept entries in a local, not in c.n: across the (not
// inlined) flush call c.n would live in memory, a store-load round trip per
// list entry. This hands the batch over and starts the next one.
template <class Flush>
void hand_over(ContactBatch& c, int& kept, Flush flush) {
  c.n = kept;
  flush();
  kept = 0;
}

// A vector scan may overfill the batch by up to kSlack - 1 entries: the
// first kBatch are handed over (whole vectors in the law), the rest start the
// next batch, in order.
template <class Flush>
void hand_over_full(ContactBatch& c, int& kept, Flush flush) {
  c.n = kBatch;
  flush();
  const int extra = kept - kBatch;
  for (int e = 0; e < extra; ++e) {
    c.entry[e] = c.entry[kBatch + e]; c.partner[e] = c.partner[kBatch + e];
    c.dx[e] = c.dx[kBatch + e]; c.dy[e] = c.dy[kBatch + e]; c.dz[e] = c.dz[kBatch + e];
  }
  kept = extra;
}


// The window's sums of one kind of contact (the flushes add them per contact).
void add_sums(double& damping_work, double& friction_work, double dt, const ContactSums& sums, Accumulators& acc) {
  damping_work += sums.damping * dt;
  friction_work += sums.friction * dt;
  acc.max_overlap = sums.max_overlap;
}

}  // namespace

// Immersed weight (Eq. 6), drag (Eqs. 14-15), viscous torque (Eq. 16) and
// contacts with the plane z = 0 (a sphere of infinite radius and mass).
// The fluid loop has no branches (it vectorises); the plane contacts are
// batched like the pair contacts below.
void body_forces(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const int n = b.n;
  const double r = m.p.radius, w = m.d.weight, rot = m.rot_drag;
  const DragLaw drag = m.drag;
  const FlowProfile::Lookup flow = s.flow.lookup();
  {
    const double* __restrict z = b.z.data();
    const double* __restrict px = b.px.data(); const double* __restrict py = b.py.data(); const double* __restrict pz = b.pz.data();
    const double* __restrict qx = b.pwx.data(); const double* __restrict qy = b.pwy.data(); const double* __restrict qz = b.pwz.data();
    double* __restrict fx = b.fx.data(); double* __restrict fy = b.fy.data(); double* __restrict fz = b.fz.data();
    double* __restrict tx = b.tx.data(); double* __restrict ty = b.ty.data(); double* __restrict tz = b.tz.data();
    std::uint8_t* __restrict on = b.on_bed.data();
    int i0 = 0;
#ifdef BEDLOAD_AVX512
    // by hand, for the table lookup: the compiler's version gathers, which on
    // this Zen 5 is slow (see load8); lane by lane the plain loop's arithmetic
    {
      const __m512d zero = _mm512_setzero_pd(), inv_dz = _mm512_set1_pd(flow.inv_dz),
                    s_limit = _mm512_set1_pd(flow.s_limit), stokes = _mm512_set1_pd(drag.stokes),
                    newton = _mm512_set1_pd(drag.newton), weight = _mm512_set1_pd(w),
                    minus_rot = _mm512_set1_pd(-rot), sign = _mm512_set1_pd(-0.0);
      const __m512i pad = _mm512_set1_epi64(flow.pad);
      const __m512i pick_a = _mm512_setr_epi64(0, 2, 4, 6, 8, 10, 12, 14), pick_b = _mm512_setr_epi64(1, 3, 5, 7, 9, 11, 13, 15);
      alignas(64) long long node[8];
      for (; i0 + 8 <= n; i0 += 8) {
        const int i = i0;
        // FlowProfile::Lookup::at, lane by lane
        const __m512d zi = _mm512_loadu_pd(z + i);
        const __m512d sc = _mm512_maskz_mov_pd(_mm512_cmp_pd_mask(zi, zero, _CMP_GT_OQ), _mm512_mul_pd(zi, inv_dz));
        const __mmask8 inside = _mm512_cmp_pd_mask(sc, s_limit, _CMP_LT_OQ);
        const __m512d s_in = _mm512_maskz_mov_pd(inside, sc);
        const __m512i k = _mm512_cvttpd_epi64(s_in);
        const __m512i idx = _mm512_mask_blend_epi64(inside, pad, _mm512_add_epi64(k, _mm512_maskz_srai_epi64(0xFF, k, FlowProfile::kShift)));
        const __m512d frac = _mm512_sub_pd(s_in, _mm512_cvtepi64_pd(k));
        _mm512_store_si512(node, idx);
        // nodes idx and idx + 1 are adjacent: one 16-byte load per pebble
        const double* tab = flow.speed;
        const __m256d q0 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[0])), _mm_loadu_pd(tab + node[1]), 1);
        const __m256d q1 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[2])), _mm_loadu_pd(tab + node[3]), 1);
        const __m256d q2 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[4])), _mm_loadu_pd(tab + node[5]), 1);
        const __m256d q3 = _mm256_insertf128_pd(_mm256_castpd128_pd256(_mm_loadu_pd(tab + node[6])), _mm_loadu_pd(tab + node[7]), 1);
        const __m512d lo = _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(q0), q1, 1);
        const __m512d hi = _mm512_maskz_insertf64x4(0xFF, _mm512_castpd256_pd512(q2), q3, 1);
        const __m512d a = _mm512_permutex2var_pd(lo, pick_a, hi), bn = _mm512_permutex2var_pd(lo, pick_b, hi);
        const __m512d vf = _mm512_add_pd(a, _mm512_mul_pd(frac, _mm512_sub_pd(bn, a)));
        // drag_factor and the loads
        const __m512d ux = _mm512_sub_pd(vf, _mm512_loadu_pd(px + i));
        const __m512d uy = _mm512_xor_pd(_mm512_loadu_pd(py + i), sign), uz = _mm512_xor_pd(_mm512_loadu_pd(pz + i), sign);
        const __m512d u2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(ux, ux), _mm512_mul_pd(uy, uy)), _mm512_mul_pd(uz, uz));
        const __m512d c = _mm512_add_pd(stokes, _mm512_mul_pd(newton, _mm512_maskz_sqrt_pd(0xFF, u2)));
        _mm512_storeu_pd(fx + i, _mm512_mul_pd(c, ux));
        _mm512_storeu_pd(fy + i, _mm512_mul_pd(c, uy));
        _mm512_storeu_pd(fz + i, _mm512_sub_pd(_mm512_mul_pd(c, uz), weight));
        _mm512_storeu_pd(tx + i, _mm512_mul_pd(minus_rot, _mm512_loadu_pd(qx + i)));
        _mm512_storeu_pd(ty + i, _mm512_mul_pd(minus_rot, _mm512_loadu_pd(qy + i)));
        _mm512_storeu_pd(tz + i, _mm512_mul_pd(minus_rot, _mm512_loadu_pd(qz + i)));
        std::memset(on + i, 0, 8);
      }
    }
#endif
    // the rest (all of it without AVX-512)
#pragma omp simd  // distinct arrays: no dependence between iterations
    for (int i = i0; i < n; ++i) {
      const double ux = flow.at(z[i]) - px[i], uy = -py[i], uz = -pz[i];
      const double c = drag_factor(drag, ux, uy, uz);
      fx[i] = c * ux; fy[i] = c * uy; fz[i] = c * uz - w;
      tx[i] = -rot * qx[i]; ty[i] = -rot * qy[i]; tz[i] = -rot * qz[i];
      on[i] = 0;
    }
  }
  // plane contacts: a scan of the pebbles near the plane, the law over each batch
  const double em = m.edge_margin, dt = m.p.dt;
  ContactSums sums{0, 0, s.acc.max_overlap};
  ContactBatch c;
  const double* __restrict z = b.z.data();
  const double* __restrict pz = b.pz.data();
  const ApproachFilter approach = m.approach;
  const int* __restrict near = s.nl.near_plane.data();
  const int nn = static_cast<int>(s.nl.near_plane.size());
  auto flush = [&] { flush_plane(m.plane_law, r, b, c, sums); };
  int kept = 0;
  for (int t = 0; t < nn; ++t) {
    const int i = near[t];
    const double delta = r - z[i];
    // the approach filter at the scan: the approach speed is |v_z| exactly
    // (n = -e_z, the spin part of g is horizontal); at most the edge margin
    if (!(delta > -approach.margin(std::fabs(pz[i]), em))) continue;
    c.entry[kept] = i;
    c.dx[kept] = delta;
    if (++kept == kBatch) hand_over(c, kept, flush);
  }
  hand_over(c, kept, flush);
  add_sums(s.acc.bed_damping_work, s.acc.bed_friction_work, dt, sums, s.acc);
}

void pair_forces(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const NeighborList& nl = s.nl;
  const double r = m.p.radius, em = m.edge_margin, dt = m.p.dt;
  ContactSums sums{0, 0, s.acc.max_overlap};
  ContactBatch c;
  const int nn = static_cast<int>(nl.near_pi.size());
  const int* __restrict pi = nl.near_pi.data();
  const int* __restrict pj = nl.near_pj.data();
  const double* __restrict psx = nl.near_psx.data();
  const double* __restrict psy = nl.near_psy.data();
  const double* __restrict x = b.x.data();
  const double* __restrict y = b.y.data();
  const double* __restrict z = b.z.data();
  const double* __restrict speed = b.speed.data();
  auto flush = [&] { flush_pairs(m.pair_law, m.approach, r, b, c, sums); };
  int kept = 0;
  int t = 0;
#ifdef BEDLOAD_AVX512
  // eight entries at a time, lane by lane the scalar loop's arithmetic (no
  // fused multiply-adds: the same bits); the kept entries are compressed to
  // the front of each vector, so the batch holds them in list order
  {
    const double* const position_speed[4] = {x, y, z, speed};
    const int n_pebbles = b.n;
    const __m512d two_r = _mm512_set1_pd(2 * r), per_speed = _mm512_set1_pd(kReachPerSpeed * dt),
                  floor = _mm512_set1_pd(kReachFloor * em), cap = _mm512_set1_pd(em);
    for (; t + 8 <= nn; t += 8) {
      const int* ti = pi + t;
      const int* tj = pj + t;
      const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ti));
      __m512d own[4];  // x, y, z, speed of the i (most groups of eight lie within 16 pebbles at sigma = 4)
      load8_increasing<16>(position_speed, ti, n_pebbles, own);
      const __m512d dx = _mm512_add_pd(_mm512_sub_pd(load8(x, tj), own[0]), _mm512_loadu_pd(psx + t));
      const __m512d dy = _mm512_add_pd(_mm512_sub_pd(load8(y, tj), own[1]), _mm512_loadu_pd(psy + t));
      const __m512d dz = _mm512_sub_pd(load8(z, tj), own[2]);
      const __m512d speed_sum = _mm512_add_pd(own[3], load8(speed, tj));
      const __m512d moving = _mm512_add_pd(_mm512_mul_pd(per_speed, speed_sum), floor);  // contact_margin
      const __m512d margin = _mm512_mask_blend_pd(_mm512_cmp_pd_mask(moving, cap, _CMP_LT_OQ), cap, moving);
      const __m512d reach = _mm512_add_pd(two_r, margin);
      const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
      const __mmask8 in = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(reach, reach), _CMP_LT_OQ);
      // full-width stores at `kept` < kBatch: the slack takes the overhang
      const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(tj));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.entry + kept), _mm256_maskz_compress_epi32(in, vi));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.partner + kept), _mm256_maskz_compress_epi32(in, vj));
      _mm512_storeu_pd(c.dx + kept, _mm512_maskz_compress_pd(in, dx));
      _mm512_storeu_pd(c.dy + kept, _mm512_maskz_compress_pd(in, dy));
      _mm512_storeu_pd(c.dz + kept, _mm512_maskz_compress_pd(in, dz));
      kept += __builtin_popcount(in);
      if (kept >= kBatch) hand_over_full(c, kept, flush);
    }
  }
#endif
  // the rest (all of it without AVX-512)
  for (; t < nn; ++t) {
    const int i = pi[t], j = pj[t];
    const double dx = x[j] - x[i] + psx[t], dy = y[j] - y[i] + psy[t], dz = z[j] - z[i];
    const double reach = 2 * r + contact_margin(em, dt, speed[i] + speed[j]);
    c.entry[kept] = i;
    c.partner[kept] = j;
    c.dx[kept] = dx; c.dy[kept] = dy; c.dz[kept] = dz;
    kept += dx * dx + dy * dy + dz * dz < reach * reach;  // keep the slot only when within reach
    if (kept == kBatch) hand_over(c, kept, flush);
  }
  hand_over(c, kept, flush);
  add_sums(s.acc.pair_damping_work, s.acc.pair_friction_work, dt, sums, s.acc);
}

void bedrock_forces(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const NeighborList& nl = s.nl;
  const Bedrock& bed = s.bed;
  const double r = m.p.radius, em = m.edge_margin, dt = m.p.dt;
  ContactSums sums{0, 0, s.acc.max_overlap};
  ContactBatch c;
  const int nn = static_cast<int>(nl.near_bi.size());
  auto flush = [&] { flush_spheres(m.sphere_law, m.approach, r, b, c, sums); };
  int kept = 0;
  for (int t = 0; t < nn; ++t) {
    const int i = nl.near_bi[t], k = nl.near_bk[t];
    const double dx = bed.x[k] - b.x[i] + nl.near_bsx[t], dy = bed.y[k] - b.y[i] + nl.near_bsy[t],
                 dz = bed.z[k] - b.z[i];
    const double reach = 2 * r + contact_margin(em, dt, b.speed[i]);  // the sphere is at rest
    c.entry[kept] = i;
    c.dx[kept] = dx; c.dy[kept] = dy; c.dz[kept] = dz;
    kept += dx * dx + dy * dy + dz * dz < reach * reach;
    if (kept == kBatch) hand_over(c, kept, flush);
  }
  hand_over(c, kept, flush);
  add_sums(s.acc.bed_damping_work, s.acc.bed_friction_work, dt, sums, s.acc);
}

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
  double vmax = 0;
  for (int i = 0; i < n; ++i) vmax = std::max(vmax, b.speed[i]);
  const double limit = static_speed_limit(m.p, vmax);
  // the steps of impact_duration collision times, plus the step in which the contact ends
  const long long span =
      m.p.impact_duration > 0
          ? static_cast<long long>(std::ceil(m.p.impact_duration * m.d.pebble_plane.duration / m.p.dt)) + 1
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
  if (m.p.impact_energy == ImpactEnergy::MobileImpacts) weigh_bed_contacts(m, s);  // before the roll-over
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

// Neighbours, solid fraction and flow, and every force at the new positions.
void forces(const Model& m, State& s) {
  if (neighbors_stale(s))
    build_neighbors(m.p, s);  // near lists included
  else if (near_lists_stale(s))
    build_near_lists(m.p, s);
  update_solid_fraction(m, s);
  body_forces(m, s);
  pair_forces(m, s);
  bedrock_forces(m, s);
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

}  // namespace

void final_kick(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const double h = 0.5 * m.p.dt, hm = h * m.inv_mass, hi = h * m.inv_inertia;
  const int n = b.n;
  double* __restrict vx = b.vx.data(); double* __restrict vy = b.vy.data(); double* __restrict vz = b.vz.data();
  double* __restrict wx = b.wx.data(); double* __restrict wy = b.wy.data(); double* __restrict wz = b.wz.data();
  const double* __restrict fx = b.fx.data(); const double* __restrict fy = b.fy.data(); const double* __restrict fz = b.fz.data();
  const double* __restrict tx = b.tx.data(); const double* __restrict ty = b.ty.data(); const double* __restrict tz = b.tz.data();
#pragma omp simd  // distinct arrays: no dependence between iterations
  for (int i = 0; i < n; ++i) {
    vx[i] += hm * fx[i]; vy[i] += hm * fy[i]; vz[i] += hm * fz[i];
    wx[i] += hi * tx[i]; wy[i] += hi * ty[i]; wz[i] += hi * tz[i];
  }
  close_step(m, s, momentum_sum(n, [&](int i) { return vx[i]; }));
}

void advance(const Model& m, State& s, long long count) {
  if (count <= 0) return;
  kick_drift(m, s);
  for (long long k = 1; k < count; ++k) {
    forces(m, s);
    kick_across_steps(m, s);
  }
  forces(m, s);
  final_kick(m, s);
}

void step(const Model& m, State& s) { advance(m, s, 1); }

}  // namespace bedload
