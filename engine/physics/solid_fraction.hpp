// The slices' solid fraction phi and the two-region mask (Sect. 2.3).
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

void update_solid_fraction(const Model& m, State& s);   // when a mask could have flipped
void compute_solid_fraction(const Model& m, State& s);  // always (the exact update itself)

}  // namespace bedload
