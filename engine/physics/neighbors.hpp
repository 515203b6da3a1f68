// Verlet lists with a skin, rebuilt when any pebble may have moved skin/2.
//
// The build bins pebbles into a cell grid that spans the periodic box in x, y
// but only the occupied height in z, so a 2 m tall box with a thin bed costs
// nothing above the bed. Roughness spheres sit in a static 2-D grid built once.
#pragma once

#include <vector>

#include "core/params.hpp"
#include "core/state.hpp"

namespace bedload {

NeighborGrid make_neighbor_grid(const Params& p, const Bedrock& bed);

// Wraps positions into the box, rebuilds both pair lists and their near
// lists, resets drift_bound.
void build_neighbors(const Params& p, State& s);

// True when the list may miss a pair within reach of the law: two pebbles
// farther apart than 2R + skin at the build come within 2R + margin only
// after 2 * drift_bound >= skin - margin.
inline bool neighbors_stale(const State& s) {
  return 2.0 * s.nl.drift_bound >= s.grid.skin - s.grid.margin;
}

// The near lists are stale once a pair outside them may have come within
// 2R + margin: once some pebble has travelled farther than its allowance.
// Without a near skin they are the whole lists, valid until the next full build.
inline bool near_lists_stale(const State& s) {
  return s.grid.near_skin > 0 && !(s.nl.near_room_min >= 0);
}

// Rebuilds the near lists from the Verlet lists (no grid, no wrapping).
void build_near_lists(const Params& p, State& s);

}  // namespace bedload
