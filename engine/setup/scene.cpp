// Scene construction (doc/model.md, Scene).
#include "setup/scene.hpp"

#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace bedload {

void Pebbles::resize(int count) {
  n = count;
  // the arrays start 64 B apart modulo 4 KiB: the kick and force loops touch
  // many arrays at one index, and equal low address bits make the CPU's
  // store-to-load check stall on false matches (measured: 3 % at sigma = 4)
  int k = 0;
  for (auto* a : {&x,   &y,   &z,   &vx, &vy, &vz, &px, &py, &pz, &wx,     &wy,    &wz,
                  &pwx, &pwy, &pwz, &fx, &fy, &fz, &tx, &ty, &tz, &drag_x, &drag_c}) {
    std::vector<double> fresh;
    fresh.reserve(count + 8 * (k++ % 8) + 8);
    fresh.assign(count, 0.0);
    a->swap(fresh);
  }
  speed.assign(count, std::numeric_limits<double>::infinity());  // no bound until a step sets it
  on_bed.assign(count, 0);
  was_on_bed.assign(count, 0);
  bed_weight.assign(count, 1.0);
  bed_since.assign(count, 0);
  bed_counts.assign(count, 1);
}

namespace {
// squared periodic distance in the horizontal plane
double periodic_dist2(double ax, double ay, double bx, double by, double lx, double ly) {
  double dx = bx - ax, dy = by - ay;
  dx -= lx * std::round(dx / lx);
  dy -= ly * std::round(dy / ly);
  return dx * dx + dy * dy;
}
}  // namespace

Bedrock place_bedrock(const Params& p, const Derived& d, Rng& rng) {
  Bedrock b;
  b.n = d.n_bedrock;
  const double min2 = 4 * p.radius * p.radius;
  // a coarse grid of cell side 2R makes each test O(1)
  const int gx = std::max(1, static_cast<int>(p.box_x / (2 * p.radius)));
  const int gy = std::max(1, static_cast<int>(p.box_y / (2 * p.radius)));
  std::vector<std::vector<int>> grid(static_cast<size_t>(gx) * gy);
  const long long max_attempts = 2000LL * std::max(1, d.n_bedrock) + 100000;
  long long attempts = 0;
  while (static_cast<int>(b.x.size()) < d.n_bedrock) {
    if (++attempts > max_attempts)
      throw std::runtime_error(
          "bedrock.chi = " + std::to_string(p.chi) + ": random sequential addition placed only " +
          std::to_string(b.x.size()) + " of " + std::to_string(d.n_bedrock) + " roughness spheres");
    const double x = rng.uniform() * p.box_x, y = rng.uniform() * p.box_y;
    const int cx = std::min(gx - 1, static_cast<int>(x / p.box_x * gx));
    const int cy = std::min(gy - 1, static_cast<int>(y / p.box_y * gy));
    bool ok = true;
    for (int ox = -1; ox <= 1 && ok; ++ox)
      for (int oy = -1; oy <= 1 && ok; ++oy) {
        const int nx = (cx + ox + gx) % gx, ny = (cy + oy + gy) % gy;
        for (int k : grid[nx * gy + ny])
          if (periodic_dist2(x, y, b.x[k], b.y[k], p.box_x, p.box_y) < min2) {
            ok = false;
            break;
          }
      }
    if (!ok) continue;
    grid[cx * gy + cy].push_back(static_cast<int>(b.x.size()));
    b.x.push_back(x);
    b.y.push_back(y);
    b.z.push_back(d.z_roughness);
  }
  return b;
}

namespace {
// Random sequential addition in a slab from the lattice's first height up, of
// solid fraction 0.2 (loose enough for RSA to finish): no two pebbles and no
// pebble and roughness sphere closer than 2.02 R; they fall from rest.
Pebbles rain_pebbles(const Params& p, const Derived& d, const Bedrock& bed, Rng& rng) {
  Pebbles peb;
  peb.resize(d.n_pebbles);
  const double r = p.radius, clear2 = (2.02 * r) * (2.02 * r), z_first = 1.6 * r;
  const double volume = 4.0 / 3.0 * 3.14159265358979323846 * r * r * r;
  const double thickness = std::max(2.02 * r, d.n_pebbles * volume / (0.2 * p.box_x * p.box_y));
  if (z_first + thickness + r > p.box_z)
    throw std::runtime_error("a rained start of " + std::to_string(d.n_pebbles) +
                             " pebbles needs a layer up to z = " +
                             std::to_string(z_first + thickness + r) + " m; raise box.height_z");
  const long long max_attempts = 20000LL * std::max(1, d.n_pebbles) + 100000;
  long long attempts = 0;
  for (int placed = 0; placed < d.n_pebbles;) {
    if (++attempts > max_attempts)
      throw std::runtime_error("a rained start placed only " + std::to_string(placed) + " pebbles");
    const double x = rng.uniform() * p.box_x, y = rng.uniform() * p.box_y,
                 z = z_first + rng.uniform() * thickness;
    bool ok = true;
    for (int k = 0; k < placed && ok; ++k) {
      const double dz = z - peb.z[k];
      ok = dz * dz >= clear2 ||
           periodic_dist2(x, y, peb.x[k], peb.y[k], p.box_x, p.box_y) + dz * dz >= clear2;
    }
    for (int k = 0; k < bed.n && ok; ++k) {
      const double dz = z - bed.z[k];
      ok = periodic_dist2(x, y, bed.x[k], bed.y[k], p.box_x, p.box_y) + dz * dz >= clear2;
    }
    if (!ok) continue;
    peb.x[placed] = x, peb.y[placed] = y, peb.z[placed] = z;
    ++placed;
  }
  return peb;
}
}  // namespace

Pebbles place_pebbles(const Params& p, const Derived& d, const Bedrock& bed, Rng& rng) {
  Pebbles peb;
  peb.resize(d.n_pebbles);
  const double a = 2.02 * p.radius;  // lattice spacing, slightly above 2R
  const int nx = static_cast<int>(std::floor(p.box_x / a));
  const int ny = static_cast<int>(std::floor(p.box_y / a));
  const double z_first = 1.6 * p.radius;  // 8 cm for R = 5 cm (paper Sect. 2.5)
  const double clear2 = (2.02 * p.radius) * (2.02 * p.radius);
  int placed = 0;
  for (int layer = 0; placed < d.n_pebbles; ++layer) {
    const double z = z_first + layer * a;
    if (z + p.radius > p.box_z)
      throw std::runtime_error("the box holds only " + std::to_string(placed) + " of " +
                               std::to_string(d.n_pebbles) +
                               " pebbles on the initial lattice; raise box.height_z");
    // the layer's free sites, in order (i along x, then j along y)
    std::vector<std::pair<double, double>> sites;
    for (int i = 0; i < nx; ++i)
      for (int j = 0; j < ny; ++j) {
        // staggered: odd layers over the pockets of the layer below (wrapped into the box)
        const double shift = p.staggered_lattice && layer % 2 == 1 ? 0.5 : 0.0;
        const double x = std::fmod((i + 0.5 + shift) * p.box_x / nx, p.box_x);
        const double y = std::fmod((j + 0.5 + shift) * p.box_y / ny, p.box_y);
        bool touches = false;
        if (z - d.z_roughness < 2.02 * p.radius)
          for (int k = 0; k < bed.n && !touches; ++k) {
            const double dz = z - bed.z[k];
            touches = periodic_dist2(x, y, bed.x[k], bed.y[k], p.box_x, p.box_y) + dz * dz < clear2;
          }
        if (!touches) sites.emplace_back(x, y);
      }
    const size_t wanted = static_cast<size_t>(d.n_pebbles - placed);
    if (p.scattered_layer &&
        wanted < sites.size())  // a partial layer: a random subset (Fisher-Yates)
      for (size_t q = 0; q < wanted; ++q) {
        const size_t pick = q + static_cast<size_t>(rng.uniform() * (sites.size() - q));
        std::swap(sites[q], sites[std::min(pick, sites.size() - 1)]);
      }
    for (size_t q = 0; q < sites.size() && placed < d.n_pebbles; ++q) {
      peb.x[placed] = sites[q].first;
      peb.y[placed] = sites[q].second;
      peb.z[placed] = z;
      ++placed;
    }
  }
  return peb;
}

State make_initial_state(const Params& p, const Derived& d) {
  State s;
  Rng rng(p.seed);
  s.bed = place_bedrock(p, d, rng);
  s.peb = p.rained_start ? rain_pebbles(p, d, s.bed, rng) : place_pebbles(p, d, s.bed, rng);
  return s;
}

}  // namespace bedload
