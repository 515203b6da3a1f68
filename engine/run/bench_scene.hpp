// Whole-run timing on a settled scene, and its export to LAMMPS, so that both
// engines start from the same state (make bench).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "core/params.hpp"
#include "core/state.hpp"
#include "physics/step.hpp"

namespace bedload {

struct BenchOptions {
  double settle = 1.0;      // s simulated before timing
  double settle_dt = 5e-6;  // time step while settling (the timed steps use the manifest's)
  long long steps = 20000;  // timed steps
  int tile = 1;             // time a tile x tile periodic copy of the settled box
  std::string lammps_dir;   // write state.data and params.in here ("" = no export)
};

// Settles, times `steps` steps (median of 3 repeats of steps/3 each), returns
// ns per mobile particle-step, the bytes of state per pebble and what it
// measured. With tile > 1 the settled box is copied tile x tile times into a
// larger periodic box (bedrock included), which is then timed: a settled
// scene of any size for the cost of settling the small one.
nlohmann::json bench_scene(const Params& p, const BenchOptions& opt);

// Contact entries per pebble: pebble pairs in the Verlet and near lists,
// within reach of the contact law this step (contact_margin), passing the
// approach filter and touching; roughness spheres and the plane likewise.
nlohmann::json pair_counts(const Model& m, const State& s);

// Heap bytes held by the run's state (every array the step reads or writes).
double state_bytes(const State& s);

}  // namespace bedload
