// A whole run: scene, time loop, health checks, progress, summary.
#pragma once

#include <atomic>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "physics/step.hpp"
#include "run/observables.hpp"
#include "run/run_identity.hpp"

namespace bedload {

struct RunResult {
  Model model;
  State state;
  Recorder recorder;
  Snapshots snapshots;
  std::string status;                // "completed", "interrupted" or "failed: ..."
  long long resumed_from_step = -1;  // the checkpoint's step when the run was resumed
  int checkpoints_written = 0;
  double wall_seconds = 0;
  double ns_per_particle_step = 0;
  nlohmann::json summary;
};

struct RunOptions {
  // set by a signal handler in main; the loop stops at the next window and
  // the run is written with status "interrupted"
  const std::atomic<bool>* stop = nullptr;
  // checkpoints (checkpoint.hpp): written to checkpoint_path every
  // checkpoint_interval simulated seconds (rounded to whole windows; 0: only
  // when stopped by a signal); "" writes none
  std::string checkpoint_path;
  double checkpoint_interval = 0;
  RunIdentity identity;
  bool resume = false;  // continue from checkpoint_path when it holds this run's checkpoint
  int kill_in_checkpoint =
      0;  // fault injection: SIGKILL halfway through writing checkpoint k (1-based)
};

RunResult run_simulation(const Params& p, const RunOptions& opt);

// Health check: throws NumericalError if any pebble is non-finite.
void check_finite(const State& s);

// Derived quantities as JSON (bedload info, /parameters/derived, summary).
nlohmann::json derived_json(const Params& p, const Derived& d);

}  // namespace bedload
