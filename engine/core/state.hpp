// Everything that changes during a run, as structures of arrays.
// Positions are wrapped into the periodic box only when the neighbour list is
// rebuilt, so the image shift stored with each pair stays valid in between.
#pragma once

#include <cstdint>
#include <vector>

#include "core/fluid.hpp"
#include "core/fluid_column.hpp"

namespace bedload {

struct Pebbles {
  int n = 0;
  std::vector<double> x, y, z;        // (n) m, centre
  std::vector<double> vx, vy, vz;     // (n) m/s: full step at step start, half step after kick
  std::vector<double> px, py, pz;     // (n) m/s, velocity predicted at the new time (forces use it)
  std::vector<double> wx, wy, wz;     // (n) rad/s, angular velocity (same staging as v)
  std::vector<double> pwx, pwy, pwz;  // (n) rad/s, predicted angular velocity
  std::vector<double> speed;  // (n) m/s, |predicted velocity|: bounds each contact's approach speed
  std::vector<double> fx, fy, fz;  // (n) N, total force at the current positions
  std::vector<double> tx, ty, tz;  // (n) N m, total torque
  std::vector<double> drag_x;      // (n) N, the x drag of every step since the last flush, summed
                                   // (times dt: the momentum the flow gave the pebble)
  std::vector<double> drag_c;  // (n) kg/s, the drag factor c (F = c U) of the same steps, summed
  std::vector<std::uint8_t> on_bed;      // (n) touching the bedrock this step (impact counting)
  std::vector<std::uint8_t> was_on_bed;  // (n) ... and the step before
  // Eq. 19 reading (Params::impact_energy): the weight (1 or 0) of this
  // pebble's bedrock damping work in Phi_E this step, and its current bedrock
  // contact's first step and weight
  std::vector<double> bed_weight;        // (n)
  std::vector<long long> bed_since;      // (n) step the current bedrock contact began
  std::vector<std::uint8_t> bed_counts;  // (n) that contact counts (began while mobile)

  void resize(int count);
};

// Roughness spheres glued to the plane z = 0; they never move.
struct Bedrock {
  int n = 0;
  std::vector<double> x, y, z;  // (n) m
};

// Pair lists valid until any pebble has moved skin/2 (neighbors.cpp).
struct NeighborList {
  std::vector<int> pi, pj;       // pebble-pebble pairs, i < j
  std::vector<double> psx, psy;  // image shift added to r_j - r_i, m
  std::vector<int> bi, bk;       // pebble - roughness-sphere pairs
  std::vector<double> bsx, bsy;  // image shift added to r_k - r_i, m
  double drift_bound = 0;        // upper bound of any displacement since the build, m
  long long builds = 0;
  // Near lists: copies of the entries of the lists above within 2R + a_i + a_j
  // (each pebble's allowance, neighbors.cpp) at their own (cheap, frequent)
  // build, in list order; the per-step contact scans read only these, front to back.
  std::vector<int> near_pi, near_pj;
  std::vector<double> near_psx, near_psy;
  std::vector<int> near_bi, near_bk;
  std::vector<double> near_bsx, near_bsy;
  std::vector<int> near_plane;  // pebbles within R + 25 dt + a_i of the plane z = 0, increasing
  // Each pebble i has its own allowance a_i at the near build (neighbors.cpp);
  // near_room[i] is a_i less the path i has travelled since. The near lists
  // hold every pair that can come within reach while every room is >= 0.
  std::vector<double> near_room;  // (pebbles) m
  double near_room_min = 0;       // m, the smallest near_room (set by the kicks)
  long long near_builds = 0;
};

// Running sums of the observables over the current window (observables.cpp).
struct Accumulators {
  double momentum_x_dt = 0;       // sum over steps of sum_i m v_x dt, kg m
  double bed_damping_work = 0;    // J, Eq. 19: Gamma delta_dot^2 dt on pebble-bedrock contacts
  double bed_friction_work = 0;   // J, tangential work on the bedrock (reported apart)
  double pair_damping_work = 0;   // J, pebble-pebble normal damping (reported apart)
  double pair_friction_work = 0;  // J
  long long bed_impacts = 0;      // contacts with the bedrock that began in this window
  double drag_impulse = 0;        // N s, x drag impulse the pebbles received (the momentum budget)
  double max_overlap = 0;         // m, largest overlap seen in the window
};

// Scratch for the neighbour build plus the static roughness grid.
struct NeighborGrid {
  double cutoff = 0;     // 2R + skin, m
  double skin = 0;       // m
  double margin = 0;     // m, contacts are evaluated from this far before touching (contact.hpp)
  double near_skin = 0;  // m, 0: no near list
  int nx = 0, ny = 0;
  double cell_x = 0, cell_y = 0;
  std::vector<int> bed_start, bed_index;  // roughness spheres, (nx*ny + 1) CSR, built once
  std::vector<int> cell_start, cell_index, cell_of;  // pebble grid, reused between builds
};

// Turbulent fluctuations (flow.fluctuations, physics/flow_extras.cpp): the
// eddy velocity each pebble feels now and the time its eddy ends.
struct Eddies {
  std::vector<double> ux, uy, uz;  // (n) m/s
  std::vector<double> until;       // (n) s
  std::uint64_t rng = 0;           // state of the draws' own stream (core/rng.hpp)
};

struct State {
  Pebbles peb;
  Bedrock bed;
  NeighborList nl;
  Accumulators acc;
  NeighborGrid grid;
  FlowProfile flow;               // V_f(z) table with the current feedback mask
  FluidColumn column;             // the momentum-balance fluid (flow.feedback = momentum_balance)
  Eddies eddies;                  // turbulent fluctuations (empty unless flow.fluctuations)
  std::vector<double> phi;        // (slices) solid fraction, slice k = [k h, (k+1) h), at the
                                  // last exact update (the mask is always exact; step.cpp)
  std::vector<double> phi_fixed;  // (slices) roughness-sphere part (static)
  std::vector<std::uint8_t> flowing;  // (slices) 1 where phi < phi_b
  std::vector<std::int64_t>
      phi_moments;  // (4 moments x bins) fixed-point scratch of the moment method (step.cpp)
  int mask_lo = 0, mask_hi = -1;  // slices that held pebbles at the last update
  double phi_drift = 0;           // m, displacement bound of any pebble since that update
  double phi_path = 0;            // m, sum of the pebbles' vertical paths since that update
  double phi_valid_drift = 0;     // m, no mask can flip while phi_drift stays below (0: update now)
  double phi_valid_path = 0;      // m, ... or while phi_path does, for the slices outside the band
  // The band: the slices with the smallest margins, as heights [band_lo,
  // band_hi] widened by R and the pad. Its slices are bounded by
  // phi_band_path (the vertical paths of the pebbles inside it), the other
  // slices by phi_path (everyone's) (step.cpp, set_mask_validity).
  double phi_band_lo = 1, phi_band_hi = 0;  // m (empty band: lo > hi)
  double phi_band_path = 0;          // m, vertical paths of pebbles in the band since that update
  double phi_valid_band_path = 0;    // m
  long long phi_updates = 0;         // exact updates so far
  std::vector<int> phi_reach_count;  // (slices + 1) scratch: pebbles within reach of each slab
  long long step = 0;
  double time = 0;  // s
};

}  // namespace bedload
