// The momentum balance's fluid column (physics/fluid_models/momentum_balance.hpp):
// its speeds and stresses on the engine's slices and the pebbles' drag since
// the last solve. Part of State, so that checkpoints and observables see it.
#pragma once

#include <vector>

namespace bedload {

struct FluidColumn {
  int slices = 0;                // fluid cells: the engine's slices
  long long deposit_steps = 0;   // steps between two deposits
  long long solve_deposits = 0;  // deposits between two solves
  long long steps_since_deposit = 0;
  long long deposits = 0;  // since the last solve
  std::vector<double> u;   // (slices) m/s, the fluid's x speed at slice centres
  // the pebbles' side since the last solve, slice by slice
  std::vector<double>
      impulse;  // (slices) N s, x drag impulse the pebbles received, spread by volume
  std::vector<double> volume;  // (slices) m^3, pebble volume, summed over the deposits
  std::vector<double>
      response;  // (slices) kg/s, dF_x/dU of the pebbles, spread by volume, summed over deposits
  double roughness_impulse = 0;  // N s, the roughness spheres' drag since the last solve
  double phi_max_sum = 0;  // sum over solves of the densest slice's phi (phi_m's running mean)
  long long phi_max_count = 0;
  // the last solve, for the observables
  std::vector<double> stress;  // (slices + 1) Pa, fluid shear stress at the faces z = k h
  std::vector<double> drag;    // (slices) N/m^3, the momentum sink f_k used
  std::vector<double> phi;     // (slices) the interval's mean solid fraction
  std::vector<double> reynolds;  // (slices + 1) Pa, the turbulent part of the stress at the faces
  std::vector<double> mixing;    // (slices + 1) m, the mixing length kappa (z - D) at the faces
  double phi_m = 0;            // the phi_m used
  double displacement = 0;     // m, D(z) at the top: the log law's origin above the bed
  double roughness_stress = 0;   // Pa, the roughness spheres' drag per area (flow.roughness_drag)
  double wall_u_star = 0;        // m/s, sqrt(wall stress / rho) of the last solve (smooth wall)
  long long solves = 0;
  long long newton_iterations = 0;  // summed over solves
};

}  // namespace bedload
