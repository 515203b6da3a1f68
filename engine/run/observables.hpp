// Observables (Eqs. 17-20, Fig. 5) and their time means with block-averaged
// standard errors.
//
// Every time series is per window of output.window (delta t of Eq. 17):
// the flux, the bedrock energy flux and the friction and pair dissipation are
// window integrals divided by W L delta t; the cover and the kinetic energy
// are means over the samples taken inside the window.
#pragma once

#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

struct WindowSeries {
  std::vector<double> t_end;             // s, end of window
  std::vector<double> q_s;               // kg/(m s), Eq. 17
  std::vector<double> phi_e;             // W/m^2, Eqs. 19-20 (normal damping on the bedrock)
  std::vector<double> bed_friction;      // W/m^2, tangential work on the bedrock (reported apart)
  std::vector<double> pair_dissipation;  // W/m^2, pebble-pebble normal + tangential
  std::vector<double> impacts;           // bedrock contacts begun in the window, 1/(m^2 s)
  std::vector<double> cover;             // -, Eq. 18, mean over the window's samples
  std::vector<double> kinetic;           // J, translational + rotational, window mean
  std::vector<double> max_overlap;       // m, largest overlap in the window
  std::vector<double> max_speed;         // m/s, largest pebble speed in the window's samples
  // the momentum budget: the x drag the pebbles received over rho U*^2 W L (any feedback)
  std::vector<double> drag_budget;  // -
  // momentum_balance: the fluid stress on the bedrock (z = 0) over rho U*^2, window mean of the
  // samples (else NaN)
  std::vector<double> bed_fluid_stress;  // -
  // momentum_balance: the fluid column at each window's end, (windows x slices) and
  // (windows x (slices + 1)), flattened; empty under other feedbacks
  std::vector<double> fluid_u;       // m/s at slice centres
  std::vector<double> fluid_stress;  // Pa at the faces
};

struct Profiles {
  std::vector<double> z;              // (slices) slice centre, m
  std::vector<double> phi_mobile;     // (slices) time mean, pebbles
  std::vector<double> phi_fixed;      // (slices) roughness spheres (static)
  std::vector<double> v_fluid;        // (slices) time mean V_f at the slice centre, m/s
  std::vector<double> v_pebble;       // (slices) volume-weighted mean pebble v_x, m/s (NaN: none)
  std::vector<double> volume_sum;     // (slices) accumulated pebble volume (weights), m^3
  std::vector<double> vx_volume_sum;  // (slices) accumulated v_x * volume
  // momentum_balance (summed over samples; empty otherwise): the fluid column
  std::vector<double> fluid_u;       // (slices) m/s, fluid speed at the slice centres
  std::vector<double> fluid_stress;  // (slices + 1) Pa, fluid shear stress at the faces z = k h
  std::vector<double> fluid_drag;    // (slices) N/m^3, momentum the pebbles took from each slice
  long samples = 0;
};

// A time mean over the permanent regime with its block-averaged error.
struct Mean {
  double value = 0;
  double stderr_ = 0;
  long n = 0;            // windows used
  long block = 0;        // block size (windows) at which the error was read
  bool plateau = false;  // the blocking estimate reached a plateau (else: a lower bound)
};

struct Recorder {
  WindowSeries series;
  Profiles profiles;
  // window-local sample sums
  double cover_sum = 0, kinetic_sum = 0, max_speed = 0, bed_stress_sum = 0;
  long samples_in_window = 0;
  long long next_window_step = 0, next_sample_step = 0;
  long long window_steps = 0, sample_steps = 0;
  int cover_nx = 0, cover_ny = 0;
  std::vector<unsigned char> covered;  // (cover_nx * cover_ny) scratch
};

// Particle frames: positions and velocities at output.snapshot_interval.
struct Snapshots {
  std::vector<long long> step;
  std::vector<double> time;
  std::vector<double> position, velocity, angular_velocity;  // (frames x n x 3)
};

// Appends the state's frame.
void take_snapshot(const State& s, Snapshots& snap);

Recorder make_recorder(const Model& m, const State& s);

// Call after each step: samples and closes windows when their step comes.
void record(const Model& m, State& s, Recorder& r);

// Static cover fraction right now (Eq. 18); also returns the largest speed.
double static_cover(const Model& m, const State& s, Recorder& r, double* max_speed);

double kinetic_energy(const Model& m, const State& s);

// Standard error of the mean of a correlated series: the blocking method of
// Flyvbjerg & Petersen (1989), read at the first plateau of the estimate over
// block sizes that leave at least 8 blocks.
Mean block_mean(const std::vector<double>& x, size_t first);

// End of the transient by the marginal standard error rule (MSER, White 1997):
// the truncation d in [d_min, n/2] that minimises the squared standard error
// of the remaining mean, var(x[d:]) / (n - d). Returns n when d lands on n/2
// (the series may still be drifting).
size_t mser_truncation(const std::vector<double>& x, size_t d_min);

// Removes the last window (the one in which a run failed).
void drop_last_window(WindowSeries& w);

// First window whose start is at or after t0.
size_t first_window_after(const WindowSeries& w, double window, double t0);

}  // namespace bedload
