// flow.feedback = momentum_balance (the default): a
// horizontally averaged 1D fluid on the engine's slices that loses exactly
// the momentum the pebbles gain, after Duran, Andreotti & Claudin (2012),
// doi:10.1063/1.4757662, with the mixing length of Li & Sawamoto as used by
// Maurin et al. (2015), doi:10.1063/1.4935703 (doc/model.md, "The momentum
// balance"). On slice k (centre z_k, height h, faces at k h):
//
//   rho eps_k du_k/dt = (tau_{k+1} - tau_k) / h - f_k,      eps = 1 - phi
//   tau = rho max(nu, l^2 |du/dz|) du/dz,  l = c kappa (z - D(z)),  D = int phi/phi_m dz
//   tau at the top = rho U*^2; at z = 0 the wall law of Eq. 11 (z0 = R/15)
//
// f_k is the drag the pebbles received, spread over the slices each pebble
// cuts by the share of its volume in them; a pebble feels the fluid speed
// averaged over its volume with the same shares (symmetric coupling). c makes
// clear water give the log law (U*/kappa) ln(z/z0) at every slice centre.
// The pebbles' drag impulses are spread every ~1e-4 s (deposits) and the fluid
// is advanced every flow.fluid_interval by backward Euler in the stresses,
// its sink the impulse received meanwhile: the momentum the fluid loses is
// the pebbles' to round-off.
#pragma once

#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

// Share of a sphere (centre c, radius r) in each slice [k h, (k+1) h) of n:
// writes w[0..] for slices k0..k1 and returns k0 (k1 = k0 + count - 1). The
// parts below z = 0 and above the top fall in the first and last slice, so
// the shares add up to 1.
int volume_shares(double c, double r, double h, int n, double* w, int* count);

// Sets up the column (momentum mode): the log law, then the steady balance
// with the pebbles as they are, and the drag table the pebbles read.
void setup_fluid_column(const Model& m, State& s);

// After every step's forces: spreads the pebbles' drag impulse when a deposit
// is due and advances the fluid when a solve is due.
void couple_fluid(const Model& m, State& s);

// The stages, exposed for tests:
// spreads b.drag_x (times dt) of every pebble over the slices (and zeroes it);
// with flow.roughness_drag also the roughness spheres' drag over `span`
// seconds (negative: the deposit interval)
void deposit_drag(const Model& m, State& s, double span = -1);
// advances the fluid over `interval` seconds with the sums since the last solve
// (inertia false: the steady balance); returns the Newton iterations it took
int solve_fluid(const Model& m, State& s, double interval, bool inertia);
// writes the speed a pebble centred at z feels (the volume average of u) into the flow table
void fill_drag_table(const Model& m, State& s);

}  // namespace bedload
