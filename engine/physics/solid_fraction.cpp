// The solid fraction of slices and the flow it leaves (Sect. 2.3).
#include "physics/solid_fraction.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>

#include "physics/neighbors.hpp"
#include "physics/simd.hpp"

namespace bedload {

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
      cum += (3 * r - D) * D * D * mom(0, j) + (3 * D - 6 * r) * D * mom(1, j) +
             3 * (r - D) * mom(2, j) + mom(3, j);
    }
    if (k > k_first) phi[k - 1] += (cum - prev) * scale;
    prev = cum;
    below_all += mom(0, k);  // bin k (bottoms below (k + 1 - span) h) is fully below boundary k + 1
  }
  s.mask_lo = std::max(0, k_first);
  s.mask_hi = std::min(ns - 1, k_last);
}

// kColumn: each pebble's volume spread evenly over its height 2R (a column of
// its cross-section 2/3 pi R^2) instead of its exact caps (Params::phi_shape)
template <bool kColumn>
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
    // volume below height t above the bottom, in units of pi/3: t^2 (3r - t) for caps, 2 r^2 t for
    // a column
    auto below_t = [r](double t) { return kColumn ? 2 * r * r * t : t * t * (3 * r - t); };
    double below = bottom >= 0 ? 0.0
                   : kColumn   ? below_t(-bottom)
                               : sphere_volume_below(0.0, b.z[i], r) / 1.0471975511965976;
    double t = (k0 + 1) * h - bottom;  // height above the bottom of the next boundary
    for (int k = k0; k < k1; ++k, t += h) {
      const double next = below_t(t);  // inner boundary: 0 < t < 2r
      phi[k] += (next - below) * scale;
      below = next;
    }
    // the rest of the sphere, or only up to the table's top where it sticks out
    const double rest = k_top < ns ? 4 * r * r * r : below_t(t);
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
  s.phi_valid_drift = s.phi_valid_path = s.phi_valid_band_path =
      0;                                        // update every step unless set below
  s.phi_band_lo = 1, s.phi_band_hi = 0;         // no band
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
  const int old_lo = s.mask_lo, old_hi = s.mask_hi;
  if (m.p.phi_shape == PhiShape::Column)
    solid_fraction_by_sweep<true>(m, s);
  else if (m.slices_per_diameter > 0)
    solid_fraction_by_moments(m, s);
  else
    solid_fraction_by_sweep<false>(m, s);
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
      if (!s.flowing[k]) {
        top = k;
        break;
      }
    const double zd = std::max(0.0, (top + 1) * m.d.slice - m.p.log_origin_depth * m.p.radius);
    if (top < 0 ? s.flow.origin != 0.0 : zd != s.flow.origin)
      s.flow.set_origin(top < 0 ? 0.0 : zd, s.flowing);
  }
  set_mask_validity(m, s);
  ++s.phi_updates;
}

void update_solid_fraction(const Model& m, State& s) {
  // no mask can have flipped (set_mask_validity)
  const double pad = m.d.slice;
  if (s.phi_drift < s.phi_valid_drift || (s.phi_drift <= pad && s.phi_path < s.phi_valid_path &&
                                          s.phi_band_path < s.phi_valid_band_path))
    return;
  compute_solid_fraction(m, s);
}

}  // namespace bedload
