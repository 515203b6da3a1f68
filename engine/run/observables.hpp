// Observables (Eqs. 17-20, Fig. 5) and their time means with block-averaged
// standard errors.
//
// Every time series is per window of output.window (delta t of Eq. 17); the list of
// them, with how each window aggregates its value, is core/window_series.hpp.
#pragma once

#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"
#include "core/window_series.hpp"

namespace bedload {

struct WindowSeries {
  std::vector<double> t_end;  // s, end of window
  // one series per entry of window_series() (core/window_series.hpp: name, unit, aggregation),
  // in its order
  std::vector<std::vector<double>> values =
      std::vector<std::vector<double>>(window_series().size());
  // momentum_balance: the fluid column at each window's end, (windows x slices) and
  // (windows x (slices + 1)), flattened; empty under other feedbacks
  std::vector<double> fluid_u;       // m/s at slice centres
  std::vector<double> fluid_stress;  // Pa at the faces

  std::vector<double>& operator[](Series s) { return values[index_of(s)]; }
  const std::vector<double>& operator[](Series s) const { return values[index_of(s)]; }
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
