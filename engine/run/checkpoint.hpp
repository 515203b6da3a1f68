// Checkpoints: the whole state of a run in progress (pebbles, neighbour and
// solid-fraction caches, flow table, window accumulators, time series,
// snapshots), so that a resumed run gives the same bits as an uninterrupted one.
//
// File: magic, format version, the run's identity (physics version and a hash
// of the resolved manifest), the payload, and an FNV-1a 64 checksum of all
// that. Written as PATH.tmp, flushed to disk, then renamed over PATH after the
// previous PATH became PATH.prev: at every instant PATH or PATH.prev is a
// whole checkpoint.
#pragma once

#include <stdexcept>
#include <string>

#include "core/state.hpp"
#include "core/text_hash.hpp"  // text_hash: the manifest part of a RunIdentity
#include "run/observables.hpp"
#include "run/run_identity.hpp"

namespace bedload {

struct CheckpointError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

struct CheckpointData {
  State* state;
  Recorder* recorder;
  Snapshots* snapshots;
  double wall_seconds = 0;  // wall time spent before this checkpoint
};

// die_halfway: fault injection for the kill-and-resume test (SIGKILL itself
// after half the bytes).
void write_checkpoint(const std::string& path, const RunIdentity& id, const CheckpointData& d,
                      bool die_halfway = false);

// Loads PATH, or PATH.prev when PATH is missing or damaged. Returns false when
// neither exists; throws CheckpointError (saying why) when one exists but
// belongs to another run or is damaged.
bool read_checkpoint(const std::string& path, const RunIdentity& id, CheckpointData& d);

// Removes PATH, PATH.prev and PATH.tmp.
void remove_checkpoint(const std::string& path);

}  // namespace bedload
