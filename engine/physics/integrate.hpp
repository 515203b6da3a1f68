// Time integration (velocity Verlet, step.hpp) and the per-step sums that
// need v(t + dt): the Eq. 17 integrand, impact counts, the Eq. 19 weights.
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

// Eq. 18's static rule applied to the predicted speeds now: a pebble slower than this is static.
double static_speed_limit_now(const Params& p, const Pebbles& b);

void kick_drift(const Model& m, State& s);  // x(t + dt), the half-step and the predicted velocities
void final_kick(const Model& m,
                State& s);  // also accumulates the step's momentum, advances the clock
// final_kick of one step and kick_drift of the next in one pass (the same bits)
void kick_across_steps(const Model& m, State& s);

}  // namespace bedload
