// The momentum-balance fluid (flow.feedback = momentum_balance): a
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

namespace bedload {

struct Model;
struct State;

struct FluidColumn {
  int slices = 0;                  // fluid cells: the engine's slices
  long long deposit_steps = 0;     // steps between two deposits
  long long solve_deposits = 0;    // deposits between two solves
  long long steps_since_deposit = 0;
  long long deposits = 0;          // since the last solve
  std::vector<double> u;           // (slices) m/s, the fluid's x speed at slice centres
  // the pebbles' side since the last solve, slice by slice
  std::vector<double> impulse;     // (slices) N s, x drag impulse the pebbles received, spread by volume
  std::vector<double> volume;      // (slices) m^3, pebble volume, summed over the deposits
  std::vector<double> response;    // (slices) kg/s, dF_x/dU of the pebbles, spread by volume, summed over deposits
  double phi_max_sum = 0;          // sum over solves of the densest slice's phi (phi_m's running mean)
  long long phi_max_count = 0;
  // the last solve, for the observables
  std::vector<double> stress;      // (slices + 1) Pa, fluid shear stress at the faces z = k h
  std::vector<double> drag;        // (slices) N/m^3, the momentum sink f_k used
  std::vector<double> phi;         // (slices) the interval's mean solid fraction
  double phi_m = 0;                // the phi_m used
  long long solves = 0;
  long long newton_iterations = 0;  // summed over solves
};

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
// spreads b.drag_x (times dt) of every pebble over the slices (and zeroes it)
void deposit_drag(const Model& m, State& s);
// advances the fluid over `interval` seconds with the sums since the last solve
// (inertia false: the steady balance); returns the Newton iterations it took
int solve_fluid(const Model& m, State& s, double interval, bool inertia);
// writes the speed a pebble centred at z feels (the volume average of u) into the flow table
void fill_drag_table(const Model& m, State& s);

}  // namespace bedload
