// One time step as the paper's method section orders it (Sect. 2.5):
// kick-drift, neighbours, solid fraction and flow, forces, kick.
//
// Velocity Verlet with velocity-dependent forces (damping, friction, drag,
// viscous torque): forces at t+dt use the positions x(t+dt) and the predicted
// velocity v(t) + dt a(t) (second-order accurate, as x), then
//   v(t+dt) = v(t) + dt/2 (a(t) + a(t+dt)).
#pragma once

#include "contact.hpp"
#include "fluid.hpp"
#include "params.hpp"
#include "state.hpp"

namespace bedload {

// Constant after setup: parameters, derived quantities and the laws in the
// form the kernels take them.
struct Model {
  Params p;
  Derived d;
  ContactLaw pair_law, sphere_law, plane_law;
  DragLaw drag;
  double rot_drag = 0;      // 8 pi eta_w R^3, N m s (Eq. 16)
  double inv_mass = 0, inv_inertia = 0;
  double edge_margin = 0;   // m, contacts are evaluated down to delta > -edge_margin
  ApproachFilter approach;  // and only those whose normal approach can reach the edge weight
  int slices_per_diameter = 0;  // 2R / slice when whole (moment method), else 0
};

Model make_model(const Params& p);

// Eq. 18's static rule applied to the predicted speeds now: a pebble slower than this is static.
double static_speed_limit_now(const Params& p, const Pebbles& b);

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

// Stages, exposed for tests and benchmarks.
void kick_drift(const Model& m, State& s);
void update_solid_fraction(const Model& m, State& s);   // when a mask could have flipped
void compute_solid_fraction(const Model& m, State& s);  // always (the exact update itself)
void forces(const Model& m, State& s);          // neighbours, solid fraction and every force at the new positions
void body_forces(const Model& m, State& s);     // weight, drag, viscous torque, then plane_forces
void plane_forces(const Model& m, State& s);    // pebble-plane contacts
void pair_forces(const Model& m, State& s);     // pebble-pebble contacts
void bedrock_forces(const Model& m, State& s);  // pebble-roughness contacts
void final_kick(const Model& m, State& s);      // also accumulates the step's momentum, advances the clock

}  // namespace bedload
