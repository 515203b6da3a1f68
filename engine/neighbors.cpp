// Neighbour-list construction (see neighbors.hpp).
#include "neighbors.hpp"

#include <algorithm>
#include <cmath>

namespace bedload {

NeighborGrid make_neighbor_grid(const Params& p, const Bedrock& bed) {
  NeighborGrid g;
  g.skin = p.skin_over_radius * p.radius;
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
    const int cx = std::min(g.nx - 1, static_cast<int>(bed.x[k] / g.cell_x));
    const int cy = std::min(g.ny - 1, static_cast<int>(bed.y[k] / g.cell_y));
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
    b.x[i] -= lx * std::floor(b.x[i] / lx);
    b.y[i] -= ly * std::floor(b.y[i] / ly);
    if (b.x[i] >= lx) b.x[i] = 0;  // floor rounding at the upper edge
    if (b.y[i] >= ly) b.y[i] = 0;
    zmin = std::min(zmin, b.z[i]);
    zmax = std::max(zmax, b.z[i]);
  }
  nl.pi.clear(); nl.pj.clear(); nl.psx.clear(); nl.psy.clear();
  nl.bi.clear(); nl.bk.clear(); nl.bsx.clear(); nl.bsy.clear();
  nl.drift_bound = 0;
  ++nl.builds;
  if (b.n == 0) return;

  // pebble grid over the occupied height only
  const int nz = std::max(1, static_cast<int>((zmax - zmin) / g.cutoff) + 1);
  const int cells = g.nx * g.ny * nz;
  g.cell_start.assign(cells + 1, 0);
  g.cell_of.resize(b.n);
  for (int i = 0; i < b.n; ++i) {
    const int cx = std::min(g.nx - 1, static_cast<int>(b.x[i] / g.cell_x));
    const int cy = std::min(g.ny - 1, static_cast<int>(b.y[i] / g.cell_y));
    const int cz = std::min(nz - 1, static_cast<int>((b.z[i] - zmin) / g.cutoff));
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
              nl.pi.push_back(i); nl.pj.push_back(j);
              nl.psx.push_back(sx); nl.psy.push_back(sy);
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
    const int cx = std::min(g.nx - 1, static_cast<int>(b.x[i] / g.cell_x));
    const int cy = std::min(g.ny - 1, static_cast<int>(b.y[i] / g.cell_y));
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
            nl.bi.push_back(i); nl.bk.push_back(k);
            nl.bsx.push_back(sx); nl.bsy.push_back(sy);
          }
        }
      }
  }
}

}  // namespace bedload
