// Neighbour-list construction (see neighbors.hpp).
#include "physics/neighbors.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "core/contact.hpp"
#include "core/errors.hpp"
#include "physics/simd.hpp"

namespace bedload {

namespace {
// cell of coordinate v in [0, n * cell), clamped in floating point first so
// that a wild value (a blowing-up run) cannot index out of the grid
int cell_of_coord(double v, double cell, int n) {
  return static_cast<int>(std::clamp(v / cell, 0.0, n - 1.0));
}
}  // namespace

NeighborGrid make_neighbor_grid(const Params& p, const Bedrock& bed) {
  NeighborGrid g;
  g.skin = p.skin_over_radius * p.radius;
  g.margin = p.edge_correction ? edge_margin(p.dt) : 0.0;
  // a near skin no wider than the Verlet skin, and wide enough to last a step
  const double near = p.near_skin_over_radius * p.radius;
  g.near_skin = near > g.margin && near < g.skin ? near : 0.0;
  g.cutoff = 2 * p.radius + g.skin;
  g.nx = std::max(3, static_cast<int>(p.box_x / g.cutoff));
  g.ny = std::max(3, static_cast<int>(p.box_y / g.cutoff));
  g.cell_x = p.box_x / g.nx;
  g.cell_y = p.box_y / g.ny;
  // roughness spheres: counting sort into the 2-D grid
  const int cells = g.nx * g.ny;
  g.bed_start.assign(cells + 1, 0);
  std::vector<int> cell(bed.n);
  for (int k = 0; k < bed.n; ++k) {
    const int cx = cell_of_coord(bed.x[k], g.cell_x, g.nx);
    const int cy = cell_of_coord(bed.y[k], g.cell_y, g.ny);
    cell[k] = cx * g.ny + cy;
    ++g.bed_start[cell[k] + 1];
  }
  for (int c = 0; c < cells; ++c) g.bed_start[c + 1] += g.bed_start[c];
  g.bed_index.assign(bed.n, 0);
  std::vector<int> fill(g.bed_start.begin(), g.bed_start.end() - 1);
  for (int k = 0; k < bed.n; ++k) g.bed_index[fill[cell[k]]++] = k;
  return g;
}

void build_neighbors(const Params& p, State& s) {
  NeighborGrid& g = s.grid;
  Pebbles& b = s.peb;
  NeighborList& nl = s.nl;
  const double lx = p.box_x, ly = p.box_y;
  // wrap positions; the lists below store image shifts for this wrapping
  double zmin = 1e300, zmax = -1e300;
  for (int i = 0; i < b.n; ++i) {
    if (!std::isfinite(b.x[i]) || !std::isfinite(b.y[i]) || !std::isfinite(b.z[i]))
      throw NumericalError("numerical blow-up at step " + std::to_string(s.step) + ": pebble " +
                           std::to_string(i) + " has a non-finite position; lower time.dt");
    b.x[i] -= lx * std::floor(b.x[i] / lx);
    b.y[i] -= ly * std::floor(b.y[i] / ly);
    if (b.x[i] >= lx) b.x[i] = 0;  // floor rounding at the upper edge
    if (b.y[i] >= ly) b.y[i] = 0;
    zmin = std::min(zmin, b.z[i]);
    zmax = std::max(zmax, b.z[i]);
  }
  nl.pi.clear();
  nl.pj.clear();
  nl.psx.clear();
  nl.psy.clear();
  nl.bi.clear();
  nl.bk.clear();
  nl.bsx.clear();
  nl.bsy.clear();
  nl.drift_bound = 0;
  ++nl.builds;
  if (b.n == 0) {
    build_near_lists(p, s);
    return;
  }

  // pebble grid over the occupied height only
  // layers of cells over the occupied height; a pebble flung far away must
  // not blow the grid up, so the count is capped (far pebbles share the top layer)
  const double layers = std::min((zmax - zmin) / g.cutoff + 1.0, 2.0 * b.n + 1.0);
  const int nz = std::max(1, static_cast<int>(layers));
  const int cells = g.nx * g.ny * nz;
  g.cell_start.assign(cells + 1, 0);
  g.cell_of.resize(b.n);
  for (int i = 0; i < b.n; ++i) {
    const int cx = cell_of_coord(b.x[i], g.cell_x, g.nx);
    const int cy = cell_of_coord(b.y[i], g.cell_y, g.ny);
    const int cz = cell_of_coord(b.z[i] - zmin, g.cutoff, nz);
    g.cell_of[i] = (cx * g.ny + cy) * nz + cz;
    ++g.cell_start[g.cell_of[i] + 1];
  }
  for (int c = 0; c < cells; ++c) g.cell_start[c + 1] += g.cell_start[c];
  g.cell_index.resize(b.n);
  {
    // stable fill: pebbles keep increasing index order within a cell
    std::vector<int>& start = g.cell_start;
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int i = 0; i < b.n; ++i) g.cell_index[fill[g.cell_of[i]]++] = i;
  }
  const double cut2 = g.cutoff * g.cutoff;
  for (int i = 0; i < b.n; ++i) {
    const int c = g.cell_of[i];
    const int cz = c % nz, cxy = c / nz, cy = cxy % g.ny, cx = cxy / g.ny;
    for (int ox = -1; ox <= 1; ++ox) {
      const int jx = (cx + ox + g.nx) % g.nx;
      for (int oy = -1; oy <= 1; ++oy) {
        const int jy = (cy + oy + g.ny) % g.ny;
        for (int oz = -1; oz <= 1; ++oz) {
          const int jz = cz + oz;
          if (jz < 0 || jz >= nz) continue;
          const int cell = (jx * g.ny + jy) * nz + jz;
          for (int q = g.cell_start[cell]; q < g.cell_start[cell + 1]; ++q) {
            const int j = g.cell_index[q];
            if (j <= i) continue;
            double dx = b.x[j] - b.x[i], dy = b.y[j] - b.y[i];
            const double sx = dx > 0.5 * lx ? -lx : (dx < -0.5 * lx ? lx : 0.0);
            const double sy = dy > 0.5 * ly ? -ly : (dy < -0.5 * ly ? ly : 0.0);
            dx += sx;
            dy += sy;
            const double dz = b.z[j] - b.z[i];
            if (dx * dx + dy * dy + dz * dz < cut2) {
              nl.pi.push_back(i);
              nl.pj.push_back(j);
              nl.psx.push_back(sx);
              nl.psy.push_back(sy);
            }
          }
        }
      }
    }
  }
  // pebble - roughness pairs, only for pebbles low enough to reach one
  const double z_reach = s.bed.n ? s.bed.z[0] + g.cutoff : -1e300;
  for (int i = 0; i < b.n; ++i) {
    if (b.z[i] >= z_reach) continue;
    const int cx = cell_of_coord(b.x[i], g.cell_x, g.nx);
    const int cy = cell_of_coord(b.y[i], g.cell_y, g.ny);
    for (int ox = -1; ox <= 1; ++ox)
      for (int oy = -1; oy <= 1; ++oy) {
        const int cell = ((cx + ox + g.nx) % g.nx) * g.ny + (cy + oy + g.ny) % g.ny;
        for (int q = g.bed_start[cell]; q < g.bed_start[cell + 1]; ++q) {
          const int k = g.bed_index[q];
          double dx = s.bed.x[k] - b.x[i], dy = s.bed.y[k] - b.y[i];
          const double sx = dx > 0.5 * lx ? -lx : (dx < -0.5 * lx ? lx : 0.0);
          const double sy = dy > 0.5 * ly ? -ly : (dy < -0.5 * ly ? ly : 0.0);
          dx += sx;
          dy += sy;
          const double dz = s.bed.z[k] - b.z[i];
          if (dx * dx + dy * dy + dz * dz < cut2) {
            nl.bi.push_back(i);
            nl.bk.push_back(k);
            nl.bsx.push_back(sx);
            nl.bsy.push_back(sy);
          }
        }
      }
  }
  build_near_lists(p, s);  // the near lists are drawn from the lists just built
}

void build_near_lists(const Params& p, State& s) {
  NeighborList& nl = s.nl;
  const Pebbles& b = s.peb;
  const bool all = s.grid.near_skin <= 0;  // no near list: every entry, every step
  // Allowances: pebble i may travel a_i - (its contact reach, 0.505 dt |v_i|)
  // before the lists are redrawn; a_i = floor + (horizon + 0.505) dt |v_i|,
  // at most near skin / 2 but never below this step's reach. A resting
  // pebble's pairs then stay out unless they (nearly) touch, a moving pebble's
  // lists last about `horizon` steps. The choice changes when the lists are
  // redrawn, never a result (doc/numerics.md).
  constexpr double kFloorOverRadius = 1e-4, kHorizonSteps = 20;
  nl.near_room.resize(b.n);
  double room_min = 1e300;
  const double cap = 0.5 * s.grid.near_skin;
  const double floor = std::min(cap, kFloorOverRadius * p.radius);
  const double per_speed = (kHorizonSteps + kReachPerSpeed) * p.dt;
  for (int i = 0; i < b.n; ++i) {
    const double a = floor + per_speed * b.speed[i];
    const double capped = a < cap ? a : cap;
    const double now = kReachPerSpeed * p.dt * b.speed[i];  // at least this step's reach
    nl.near_room[i] = now > capped ? now : capped;          // an infinite speed keeps every pair
    room_min = std::min(room_min, nl.near_room[i]);
  }
  nl.near_room_min = room_min;  // unused without a near skin (near_lists_stale)
  // a pair is kept when its bodies' allowances could close the gap to 2R + margin;
  // the slack covers the rounding of positions and of the travelled paths
  const double slack = 1e-9;
  const double reach = 2 * p.radius + kReachFloor * s.grid.margin + slack;
  const double* room = nl.near_room.data();
  // the entries q of a list (pebble own[q], partner other[q] at (px, py, pz)[other[q]] + shift,
  // with allowance other_room(other[q])) within reach, copied in order
  auto draw = [&](const std::vector<int>& own, const std::vector<int>& other,
                  const std::vector<double>& sx, const std::vector<double>& sy,
                  const std::vector<double>& px, const std::vector<double>& py,
                  const std::vector<double>& pz, const double* other_room,
                  std::vector<int>& out_own, std::vector<int>& out_other,
                  std::vector<double>& out_sx, std::vector<double>& out_sy) {
    const int count = static_cast<int>(own.size());
    out_own.resize(count);
    out_other.resize(count);
    out_sx.resize(count);
    out_sy.resize(count);
    int n = 0, q = 0;
#ifdef BEDLOAD_AVX512
    // eight entries at a time, lane by lane the loop below, the kept ones
    // compressed to the front of the output in order
    if (!all) {
      const double* const mine_of[4] = {b.x.data(), b.y.data(), b.z.data(), room};
      const __m512d reach8 = _mm512_set1_pd(reach);
      for (; q + 8 <= count; q += 8) {
        const int* ti = own.data() + q;
        const int* tj = other.data() + q;
        __m512d mine[4];  // x, y, z, room of the own pebbles
        load8_increasing<16>(mine_of, ti, b.n, mine);
        const __m512d dx = _mm512_add_pd(_mm512_sub_pd(load8(px.data(), tj), mine[0]),
                                         _mm512_loadu_pd(sx.data() + q));
        const __m512d dy = _mm512_add_pd(_mm512_sub_pd(load8(py.data(), tj), mine[1]),
                                         _mm512_loadu_pd(sy.data() + q));
        const __m512d dz = _mm512_sub_pd(load8(pz.data(), tj), mine[2]);
        const __m512d theirs = other_room ? load8(other_room, tj) : _mm512_setzero_pd();
        const __m512d d = _mm512_add_pd(_mm512_add_pd(reach8, mine[3]), theirs);
        const __m512d d2 = _mm512_add_pd(
            _mm512_add_pd(_mm512_mul_pd(dx, dx), _mm512_mul_pd(dy, dy)), _mm512_mul_pd(dz, dz));
        const __mmask8 in = _mm512_cmp_pd_mask(d2, _mm512_mul_pd(d, d), _CMP_LT_OQ);
        const __m256i vi = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(ti));
        const __m256i vj = _mm256_loadu_si256(reinterpret_cast<const __m256i*>(tj));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out_own.data() + n),
                            _mm256_maskz_compress_epi32(in, vi));
        _mm256_storeu_si256(reinterpret_cast<__m256i*>(out_other.data() + n),
                            _mm256_maskz_compress_epi32(in, vj));
        _mm512_storeu_pd(out_sx.data() + n,
                         _mm512_maskz_compress_pd(in, _mm512_loadu_pd(sx.data() + q)));
        _mm512_storeu_pd(out_sy.data() + n,
                         _mm512_maskz_compress_pd(in, _mm512_loadu_pd(sy.data() + q)));
        n += __builtin_popcount(in);
      }
    }
#endif
    for (; q < count; ++q) {
      const int i = own[q], j = other[q];
      const double dx = px[j] - b.x[i] + sx[q], dy = py[j] - b.y[i] + sy[q], dz = pz[j] - b.z[i];
      const double d = reach + room[i] + (other_room ? other_room[j] : 0.0);
      out_own[n] = i;
      out_other[n] = j;
      out_sx[n] = sx[q];
      out_sy[n] = sy[q];
      n += all || dx * dx + dy * dy + dz * dz < d * d;
    }
    out_own.resize(n);
    out_other.resize(n);
    out_sx.resize(n);
    out_sy.resize(n);
  };
  draw(nl.pi, nl.pj, nl.psx, nl.psy, b.x, b.y, b.z, room, nl.near_pi, nl.near_pj, nl.near_psx,
       nl.near_psy);
  draw(nl.bi, nl.bk, nl.bsx, nl.bsy, s.bed.x, s.bed.y, s.bed.z, nullptr, nl.near_bi, nl.near_bk,
       nl.near_bsx, nl.near_bsy);
  const double plane_reach = p.radius + kReachFloor * s.grid.margin + slack;
  nl.near_plane.resize(b.n);
  int n = 0;
  for (int i = 0; i < b.n; ++i) {
    nl.near_plane[n] = i;
    n += all || b.z[i] < plane_reach + room[i];
  }
  nl.near_plane.resize(n);
  ++nl.near_builds;
}

}  // namespace bedload
