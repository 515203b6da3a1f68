// One time step as the paper's method section orders it (Sect. 2.5):
// kick-drift, neighbours, solid fraction and flow, forces, kick.
//
// Velocity Verlet with velocity-dependent forces (damping, friction, drag,
// viscous torque): forces at t+dt use the positions x(t+dt) and the predicted
// velocity v(t) + dt a(t) (second-order accurate, as x), then
//   v(t+dt) = v(t) + dt/2 (a(t) + a(t+dt)).
// The stages have headers of their own: integrate.hpp, solid_fraction.hpp,
// body_forces.hpp, contacts.hpp, neighbors.hpp and fluid_models/.
#pragma once

#include "core/model.hpp"
#include "core/params.hpp"
#include "core/state.hpp"

namespace bedload {

// The model of a run: the laws from the parameters, the fluid model chosen once.
Model make_model(const Params& p);

// Sets the flow to Theta = shields_at(p, s.time) (a bed that starts mobile):
// the shear velocity of the log law or of the momentum balance's top stress.
void apply_shields_now(const Model& m, State& s);

// Builds neighbour structures, the static solid fraction and the initial forces.
void prepare_state(const Model& m, State& s);

// Advance one step (a non-finite state is caught at the next neighbour build or health check).
void step(const Model& m, State& s);

// Advance `count` steps: the same bits as calling step() count times, faster
// (the half kicks that meet between two steps share one pass). The state is
// at a whole step only at the end: observe it between calls.
void advance(const Model& m, State& s, long long count);

// Neighbours, solid fraction and flow, and every force at the new positions.
void forces(const Model& m, State& s);

}  // namespace bedload
