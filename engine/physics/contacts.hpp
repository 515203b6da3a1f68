// Contact forces (Eqs. 7-10) over the near lists.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

void plane_forces(const Model& m, State& s);    // pebble-plane contacts
void pair_forces(const Model& m, State& s);     // pebble-pebble contacts
void bedrock_forces(const Model& m, State& s);  // pebble-roughness contacts

}  // namespace bedload
