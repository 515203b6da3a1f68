// The reference scenes: short runs whose fingerprints stand for what the
// engine does. reference_data/physics_fingerprints.txt stores them, the
// determinism test holds the engine to them, and the physics stamp
// (setup/physics_stamp.hpp) is their hash with the key table's: so a change
// that keeps every bit keeps the stamp, and a change of the physics moves it.
// The scenes cover both fluid models, every key the recorded campaign sets
// (the standard preset's time step, Theta, sigma, chi, h_b, seed, no snapshots)
// and every mode the studies and readings choose (damping, impact energy, log
// origin, phi shape, starts, the fluid's inertia and phi_m, adaptive runs).
#pragma once

#include <cstdint>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/state.hpp"

namespace bedload {

struct ReferenceScene {
  std::string name;
  nlohmann::json manifest;
};

const std::vector<ReferenceScene>& reference_scenes();

// FNV-1a over the bits of the pebbles' positions and velocities and the fluid column.
std::uint64_t state_fingerprint(const State& s);
// FNV-1a over the bits of the summary's means and errors of Q_s, Phi_E and C.
std::uint64_t summary_fingerprint(const nlohmann::json& summary);

// Runs every scene (with the given overrides, "key=value") and returns the
// fingerprints as the file holds them: "NAME HEX" and "NAME.summary HEX" lines.
std::string fingerprints_now(const std::vector<std::string>& overrides = {});

}  // namespace bedload
