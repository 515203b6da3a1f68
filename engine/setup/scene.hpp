// Initial state: roughness spheres by random sequential addition from the
// seed, pebbles at rest on a lattice (doc/model.md, Scene).
#pragma once

#include <cstdint>

#include "core/params.hpp"
#include "core/rng.hpp"
#include "core/state.hpp"

namespace bedload {

// Throws std::runtime_error when RSA cannot place N_b spheres.
Bedrock place_bedrock(const Params& p, const Derived& d, Rng& rng);

// Lattice sites from the lowest layer up, skipping sites that touch a
// roughness sphere; a partial top layer takes its sites in order, or at
// random from rng (Params::scattered_layer). Throws when the box cannot hold N pebbles.
Pebbles place_pebbles(const Params& p, const Derived& d, const Bedrock& bed, Rng& rng);

State make_initial_state(const Params& p, const Derived& d);

}  // namespace bedload
