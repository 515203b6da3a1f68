// Initial state: roughness spheres by random sequential addition from the
// seed, pebbles at rest on a lattice (doc/model.md, Scene).
#pragma once

#include <cstdint>

#include "core/params.hpp"
#include "core/state.hpp"

namespace bedload {

// A small, portable generator (splitmix64) so the same seed gives the same
// scene with any standard library.
struct Rng {
  std::uint64_t s;
  explicit Rng(std::uint64_t seed) : s(seed) {}
  std::uint64_t next() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }  // [0, 1)
};

// Throws std::runtime_error when RSA cannot place N_b spheres.
Bedrock place_bedrock(const Params& p, const Derived& d, Rng& rng);

// Lattice sites from the lowest layer up, skipping sites that touch a
// roughness sphere. Throws when the box cannot hold N pebbles.
Pebbles place_pebbles(const Params& p, const Derived& d, const Bedrock& bed);

State make_initial_state(const Params& p, const Derived& d);

}  // namespace bedload
