// Contact forces (Eqs. 8-10): pebble pairs, pebble - roughness sphere and
// pebble - plane, evaluated in batches.
#include "physics/contacts.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "physics/neighbors.hpp"
#include "physics/simd.hpp"

namespace bedload {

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
  int entry[kBatch + kSlack];    // pebble i
  int partner[kBatch + kSlack];  // pebble j (pair contacts)
  double dx[kBatch + kSlack], dy[kBatch + kSlack],
      dz[kBatch + kSlack];  // partner centre - pebble centre, m
  double vx[kBatch], vy[kBatch],
      vz[kBatch];  // predicted velocity of i relative to the partner, m/s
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
    c.fx[t] = cf.fx;
    c.fy[t] = cf.fy;
    c.fz[t] = cf.fz;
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
void gather_approaching(const ApproachFilter& approach, double r, const Pebbles& b,
                        ContactBatch& c) {
  const double* __restrict px = b.px.data();
  const double* __restrict py = b.py.data();
  const double* __restrict pz = b.pz.data();
  const double* __restrict qx = b.pwx.data();
  const double* __restrict qy = b.pwy.data();
  const double* __restrict qz = b.pwz.data();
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
      const __m512d dx = _mm512_loadu_pd(c.dx + t), dy = _mm512_loadu_pd(c.dy + t),
                    dz = _mm512_loadu_pd(c.dz + t);
      __m512d own[3];
      load8_increasing<32>(velocity, ti, n_pebbles, own);
      __m512d vx = own[0], vy = own[1], vz = own[2];
      if constexpr (kPair) {
        vx = _mm512_sub_pd(vx, load8(px, tj));
        vy = _mm512_sub_pd(vy, load8(py, tj));
        vz = _mm512_sub_pd(vz, load8(pz, tj));
      }
      const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                       _mm512_mul_pd(dz, dz));
      const __m512d dist = _mm512_maskz_sqrt_pd(0xFF, d2);
      const __m512d vd = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(vx, dx), _mm512_mul_pd(vy, dy)),
                                       _mm512_mul_pd(vz, dz));
      const __m512d gap = _mm512_mul_pd(_mm512_sub_pd(dist, two_r8), dist);
      const __m512d bound = _mm512_add_pd(_mm512_mul_pd(per_speed8, _mm512_andnot_pd(sign, vd)),
                                          _mm512_mul_pd(floor8, dist));
      const __mmask8 in = _mm512_cmp_pd_mask(gap, bound, _CMP_NGE_UQ);  // NaN: kept
      if constexpr (kPair) {
        const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(tj));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.partner + kept),
                            _mm256_maskz_compress_epi32(in, vj));
      }
      const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ti));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.entry + kept),
                          _mm256_maskz_compress_epi32(in, vi));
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
    const double vx = kPair ? px[i] - px[j] : px[i], vy = kPair ? py[i] - py[j] : py[i],
                 vz = kPair ? pz[i] - pz[j] : pz[i];
    const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double vd = vx * dx + vy * dy + vz * dz;
    const double gap = (dist - two_r) * dist;
    const double bound = per_speed * std::fabs(vd) + floor * dist;
    c.entry[kept] = i;
    if (kPair) c.partner[kept] = j;
    c.dx[kept] = dx;
    c.dy[kept] = dy;
    c.dz[kept] = dz;
    c.vx[kept] = vx;
    c.vy[kept] = vy;
    c.vz[kept] = vz;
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
      sx = _mm512_add_pd(sx, load8(qx, tj));
      sy = _mm512_add_pd(sy, load8(qy, tj));
      sz = _mm512_add_pd(sz, load8(qz, tj));
    }
    _mm512_storeu_pd(c.sx + u, sx);
    _mm512_storeu_pd(c.sy + u, sy);
    _mm512_storeu_pd(c.sz + u, sz);
  }
#endif
  for (; u < kept; ++u) {
    const int i = c.entry[u], j = kPair ? c.partner[u] : 0;
    c.sx[u] = kPair ? qx[i] + qx[j] : qx[i];
    c.sy[u] = kPair ? qy[i] + qy[j] : qy[i];
    c.sz[u] = kPair ? qz[i] + qz[j] : qz[i];
  }
  c.n = kept;
  // padding to whole vectors for the law: two spheres just touching, at rest
  // (finite results, never added to a pebble)
  for (u = kept; u < ((kept + 7) & ~7); ++u) {
    c.dx[u] = two_r;
    c.dy[u] = 0;
    c.dz[u] = 0;
    c.vx[u] = 0;
    c.vy[u] = 0;
    c.vz[u] = 0;
    c.sx[u] = 0;
    c.sy[u] = 0;
    c.sz[u] = 0;
  }
}

[[gnu::noinline]] void flush_pairs(const ContactLaw& law, const ApproachFilter& approach, double r,
                                   Pebbles& b, ContactBatch& c, ContactSums& sums) {
  gather_approaching<true>(approach, r, b, c);
  evaluate_batch(law, r, c);
  // the sums in locals: in `sums` (which the pebble arrays might alias, for
  // all the compiler knows) each add would be a store and a load
  double damping = sums.damping, friction = sums.friction, max_overlap = sums.max_overlap;
  double* __restrict fx = b.fx.data();
  double* __restrict fy = b.fy.data();
  double* __restrict fz = b.fz.data();
  double* __restrict tx = b.tx.data();
  double* __restrict ty = b.ty.data();
  double* __restrict tz = b.tz.data();
  for (int t = 0; t < c.n; ++t) {
    const int i = c.entry[t], j = c.partner[t];
    fx[i] += c.fx[t];
    fy[i] += c.fy[t];
    fz[i] += c.fz[t];
    fx[j] -= c.fx[t];
    fy[j] -= c.fy[t];
    fz[j] -= c.fz[t];
    tx[i] += c.qx[t];
    ty[i] += c.qy[t];
    tz[i] += c.qz[t];
    tx[j] += c.qx[t];
    ty[j] += c.qy[t];
    tz[j] += c.qz[t];
    damping += c.damping[t];
    friction += c.friction[t];
    max_overlap = std::max(max_overlap, c.delta[t]);
  }
  sums = {damping, friction, max_overlap};
}

[[gnu::noinline]] void flush_spheres(const ContactLaw& law, const ApproachFilter& approach,
                                     double r, Pebbles& b, ContactBatch& c, ContactSums& sums) {
  gather_approaching<false>(approach, r, b, c);  // the sphere is at rest
  evaluate_batch(law, r, c);
  double damping = sums.damping, friction = sums.friction,
         max_overlap = sums.max_overlap;  // as in flush_pairs
  for (int t = 0; t < c.n; ++t) {
    const int i = c.entry[t];
    b.fx[i] += c.fx[t];
    b.fy[i] += c.fy[t];
    b.fz[i] += c.fz[t];
    b.tx[i] += c.qx[t];
    b.ty[i] += c.qy[t];
    b.tz[i] += c.qz[t];
    damping += c.damping[t] * b.bed_weight[i];  // 1 unless the Eq. 19 reading drops it
    friction += c.friction[t];
    max_overlap = std::max(max_overlap, c.delta[t]);
    b.on_bed[i] |= c.delta[t] > 0;
  }
  sums = {damping, friction, max_overlap};
}

// Plane contacts of a batch (n = -e_z, delta = R - z in dx): g = v + w x (-R e_z).
[[gnu::noinline]] void flush_plane(const ContactLaw& law, double r, Pebbles& b, ContactBatch& c,
                                   ContactSums& sums) {
  for (int t = 0; t < c.n; ++t) {
    const int i = c.entry[t];
    c.vx[t] = b.px[i] - r * b.pwy[i];
    c.vy[t] = b.py[i] + r * b.pwx[i];
    c.vz[t] = b.pz[i];
  }
  const int n = c.n;
  for (int t = 0; t < n; ++t) {
    const ContactForce cf = contact_force(law, 0, 0, -1, c.dx[t], c.vx[t], c.vy[t], c.vz[t]);
    c.fx[t] = cf.fx;
    c.fy[t] = cf.fy;
    c.fz[t] = cf.fz;
    c.damping[t] = cf.damping_power;
    c.friction[t] = cf.friction_power;
  }
  double damping = sums.damping, friction = sums.friction,
         max_overlap = sums.max_overlap;  // as in flush_pairs
  for (int t = 0; t < n; ++t) {
    const int i = c.entry[t];
    b.fx[i] += c.fx[t];
    b.fy[i] += c.fy[t];
    b.fz[i] += c.fz[t];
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
    c.entry[e] = c.entry[kBatch + e];
    c.partner[e] = c.partner[kBatch + e];
    c.dx[e] = c.dx[kBatch + e];
    c.dy[e] = c.dy[kBatch + e];
    c.dz[e] = c.dz[kBatch + e];
  }
  kept = extra;
}

// The window's sums of one kind of contact (the flushes add them per contact).
void add_sums(double& damping_work, double& friction_work, double dt, const ContactSums& sums,
              Accumulators& acc) {
  damping_work += sums.damping * dt;
  friction_work += sums.friction * dt;
  acc.max_overlap = sums.max_overlap;
}

}  // namespace

// Contacts with the plane z = 0 (a sphere of infinite radius and mass): a
// scan of the pebbles near the plane, the law over each batch.
void plane_forces(const Model& m, State& s) {
  Pebbles& b = s.peb;
  const double r = m.p.radius;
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
      __m512d own[4];  // x, y, z, speed of the i (most groups of eight lie within 16 pebbles at
                       // sigma = 4)
      load8_increasing<16>(position_speed, ti, n_pebbles, own);
      const __m512d dx =
          _mm512_add_pd(_mm512_sub_pd(load8(x, tj), own[0]), _mm512_loadu_pd(psx + t));
      const __m512d dy =
          _mm512_add_pd(_mm512_sub_pd(load8(y, tj), own[1]), _mm512_loadu_pd(psy + t));
      const __m512d dz = _mm512_sub_pd(load8(z, tj), own[2]);
      const __m512d speed_sum = _mm512_add_pd(own[3], load8(speed, tj));
      const __m512d moving =
          _mm512_add_pd(_mm512_mul_pd(per_speed, speed_sum), floor);  // contact_margin
      const __m512d margin =
          _mm512_mask_blend_pd(_mm512_cmp_pd_mask(moving, cap, _CMP_LT_OQ), cap, moving);
      const __m512d reach = _mm512_add_pd(two_r, margin);
      const __m512d d2 = _mm512_add_pd(_mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)),
                                       _mm512_mul_pd(dz, dz));
      const __mmask8 in = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(reach, reach), _CMP_LT_OQ);
      // full-width stores at `kept` < kBatch: the slack takes the overhang
      const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(tj));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.entry + kept),
                          _mm256_maskz_compress_epi32(in, vi));
      _mm256_storeu_si256(reinterpret_cast<__m256i*>(c.partner + kept),
                          _mm256_maskz_compress_epi32(in, vj));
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
    c.dx[kept] = dx;
    c.dy[kept] = dy;
    c.dz[kept] = dz;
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
    c.dx[kept] = dx;
    c.dy[kept] = dy;
    c.dz[kept] = dz;
    kept += dx * dx + dy * dy + dz * dz < reach * reach;
    if (kept == kBatch) hand_over(c, kept, flush);
  }
  hand_over(c, kept, flush);
  add_sums(s.acc.bed_damping_work, s.acc.bed_friction_work, dt, sums, s.acc);
}

}  // namespace bedload
