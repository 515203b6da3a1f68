// The time loop: steps, observables, snapshots, health, progress.
#include "run/run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "physics/fluid_models/fluid_model.hpp"
#include "run/checkpoint.hpp"
#include "setup/scene.hpp"

namespace bedload {

using nlohmann::json;

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

json mean_json(const Mean& m) {
  return {{"mean", m.value},   {"stderr", m.stderr_},       {"windows", m.n},
          {"block_windows", m.block}, {"error_converged", m.plateau}};
}

std::string format_duration(double s) {
  char buf[32];
  if (s < 120) std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200) std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}
}  // namespace

void check_finite(const State& s) {
  const Pebbles& b = s.peb;
  for (int i = 0; i < b.n; ++i) {
    const double v[] = {b.x[i], b.y[i], b.z[i], b.vx[i], b.vy[i], b.vz[i], b.wx[i], b.wy[i], b.wz[i]};
    for (double x : v)
      if (!std::isfinite(x)) {
        std::ostringstream m;
        m << "numerical blow-up at step " << s.step << " (t = " << s.time << " s): pebble " << i
          << " has a non-finite position or velocity; lower time.dt";
        throw NumericalError(m.str());
      }
  }
}

// The reading of the paper's model a run used, in one line (doc/model.md).
std::string reading_text(const Params& p) {
  char b[512];
  std::snprintf(b, sizeof b,
                "damping %s (e %.3g); friction mu %.3g, G %.4g kg/s; phi %s, phi_b %.3g, slices R/%.3g; "
                "log law from %s%s; Phi_E %s%s; cover: < %.3g x fastest or < %.3g m/s",
                damping_mode_name(p.damping_mode), p.restitution, p.friction, p.tangential_damping,
                phi_shape_name(p.phi_shape), p.phi_b, 1.0 / p.slice_over_radius, log_origin_name(p.log_origin),
                p.log_origin == LogOrigin::BedSurface ? (" - " + std::to_string(p.log_origin_depth) + " R").c_str() : "",
                impact_energy_name(p.impact_energy),
                p.impact_energy == ImpactEnergy::MobileImpacts
                    ? (p.impact_duration > 0 ? (" over " + std::to_string(p.impact_duration) + " T_coll").c_str() : " (whole contacts)")
                    : "",
                p.cover_threshold, p.cover_speed_floor);
  // the default start and flow are left out, so that default readings read as before
  std::string extra = p.staggered_lattice ? "; start lattice staggered" : p.rained_start ? "; rained start" : "";
  if (p.start_shields > 0) {
    char r[96];
    std::snprintf(r, sizeof r, "; Theta from %.3g over %.3g s", p.start_shields, p.start_ramp);
    extra += r;
  }
  extra += p.fluid_model->reading(p);
  return std::string(b) + extra;
}

json derived_json(const Params& p, const Derived& d) {
  auto contact = [&](const ContactType& c) {
    return json{{"mass_eff_kg", c.mass_eff}, {"gamma_kg_per_s", c.gamma},
                {"restitution", c.restitution}, {"duration_s", c.duration},
                {"dt_over_duration", p.dt / c.duration}};
  };
  return {{"n_pebbles", d.n_pebbles},
          {"n_bedrock_spheres", d.n_bedrock},
          {"sigma_actual", d.n_pebbles * M_PI * p.radius * p.radius / (p.box_x * p.box_y)},
          {"chi_actual", d.n_bedrock * M_PI * p.radius * p.radius / (p.box_x * p.box_y)},
          {"mass_kg", d.mass},
          {"inertia_kg_m2", d.inertia},
          {"immersed_weight_N", d.weight},
          {"u_star_m_per_s", d.u_star},
          {"z0_m", d.z0},
          {"slice_m", d.slice},
          {"roughness_centre_z_m", d.z_roughness},
          {"damping_mode", damping_mode_name(p.damping_mode)},
          {"impact_energy", impact_energy_name(p.impact_energy)},
          {"solid_fraction_shape", phi_shape_name(p.phi_shape)},
          {"log_origin", log_origin_name(p.log_origin)},
          {"reading", reading_text(p)},
          {"pebble_pebble", contact(d.pebble_pebble)},
          {"pebble_sphere", contact(d.pebble_sphere)},
          {"pebble_plane", contact(d.pebble_plane)},
          {"steps_per_shortest_collision", d.steps_per_collision},
          {"stable_dt_bound_s", stable_dt_bound(p, d)},
          {"steps", d.n_steps}};
}

RunResult run_simulation(const Params& p, const RunOptions& opt) {
  RunResult res;
  res.model = make_model(p);
  const Model& m = res.model;
  res.state = make_initial_state(p, m.d);
  State& s = res.state;
  prepare_state(m, s);
  res.recorder = make_recorder(m, s);
  Recorder& rec = res.recorder;

  const long long n_steps = m.d.n_steps;
  const long long snap_every =
      p.snapshot_interval > 0 ? std::max(1LL, std::llround(p.snapshot_interval / p.dt)) : 0;
  const double overlap_limit = 0.25 * p.radius;
  const long long checkpoint_every =
      opt.checkpoint_interval > 0
          ? rec.window_steps * std::max(1LL, std::llround(opt.checkpoint_interval / p.window))
          : 0;
  double wall_before = 0;  // wall time of the run's earlier lives (resumed runs)
  CheckpointData ckpt{&s, &rec, &res.snapshots, 0};
  bool resumed = false;
  if (opt.resume && !opt.checkpoint_path.empty()) {
    try {
      resumed = read_checkpoint(opt.checkpoint_path, opt.identity, ckpt);
    } catch (const CheckpointError& e) {
      // another run's or a damaged checkpoint: keep it aside, start afresh
      std::fprintf(stderr, "bedload: not resuming: %s; set aside as %s.stale, starting afresh\n", e.what(),
                   opt.checkpoint_path.c_str());
      std::rename(opt.checkpoint_path.c_str(), (opt.checkpoint_path + ".stale").c_str());
      std::remove((opt.checkpoint_path + ".prev").c_str());
      res.state = make_initial_state(p, m.d);  // a failed decode may have touched it
      prepare_state(m, s);
      res.recorder = make_recorder(m, s);
      res.snapshots = Snapshots{};
    }
  }
  if (resumed) {
    res.resumed_from_step = s.step;
    wall_before = ckpt.wall_seconds;
    if (p.progress)
      std::fprintf(stderr, "bedload: resumed from %s at t = %.3f s (step %lld)\n", opt.checkpoint_path.c_str(),
                   s.time, s.step);
  } else {
    take_snapshot(s, res.snapshots);
  }
  const auto t0 = std::chrono::steady_clock::now();
  auto checkpoint = [&] {
    ckpt.wall_seconds = wall_before + seconds_since(t0);
    ++res.checkpoints_written;
    write_checkpoint(opt.checkpoint_path, opt.identity, ckpt, res.checkpoints_written == opt.kill_in_checkpoint);
  };
  double next_report = 3.0;  // first progress line after 3 s of wall time
  res.status = "completed";
  size_t adaptive_first = static_cast<size_t>(-1);  // transient (windows) an adaptive run found
  std::string stop_reason = p.adaptive ? "maximum duration" : "duration";
  try {
    while (s.step < n_steps) {
      // run to the next step anything looks at: a sample, a window, a snapshot or the end
      long long next = std::min({n_steps, rec.next_sample_step, rec.next_window_step});
      if (snap_every) next = std::min(next, (s.step / snap_every + 1) * snap_every);
      advance(m, s, std::max(1LL, next - s.step));
      record(m, s, rec);
      if (p.start_shields > 0 && s.time <= p.start_ramp + rec.sample_steps * p.dt) apply_shields_now(m, s);
      if (snap_every && s.step % snap_every == 0 && s.step < n_steps) take_snapshot(s, res.snapshots);
      if (s.step % rec.window_steps == 0) {  // health and control once per window
        check_finite(s);
        if (!rec.series.max_overlap.empty() && rec.series.max_overlap.back() > overlap_limit) {
          std::ostringstream msg;
          msg << "numerical blow-up at step " << s.step << " (t = " << s.time
              << " s): a contact overlap reached " << rec.series.max_overlap.back() / p.radius
              << " R (limit 0.25 R); lower time.dt or raise contact.stiffness";
          throw NumericalError(msg.str());
        }
        // adaptive run length: every 10 windows, find the transient and test the errors
        if (p.adaptive && rec.series.t_end.size() % 10 == 0) {
          const size_t d_min = first_window_after(rec.series, p.window, p.transient);
          const size_t d = mser_truncation(rec.series.q_s, d_min);
          if (d < rec.series.t_end.size() && rec.series.t_end.size() - d >= 20) {
            const Mean q = block_mean(rec.series.q_s, d), e = block_mean(rec.series.phi_e, d);
            const bool zero_flux = !(std::fabs(q.value) > 0);
            if ((zero_flux || q.stderr_ <= p.target_rel_error * std::fabs(q.value)) &&
                e.stderr_ <= p.target_rel_error * std::fabs(e.value) && q.plateau && e.plateau) {
              adaptive_first = d;
              stop_reason = "target error reached";
              break;
            }
          }
        }
        if (opt.stop && opt.stop->load()) {
          res.status = "interrupted";
          if (!opt.checkpoint_path.empty()) checkpoint();
          break;
        }
        if (checkpoint_every && !opt.checkpoint_path.empty() && s.step % checkpoint_every == 0 && s.step < n_steps)
          checkpoint();
        const double wall = seconds_since(t0);
        if (p.progress && wall >= next_report) {
          const double rate = (s.step - std::max(0LL, res.resumed_from_step)) / wall;
          std::fprintf(stderr, "bedload: t = %.2f / %.2f s  %.3g steps/s  ETA %s\n", s.time,
                       n_steps * p.dt, rate, format_duration((n_steps - s.step) / rate).c_str());
          next_report = wall + 5.0;
        }
      }
    }
  } catch (const NumericalError& e) {
    res.status = std::string("failed: ") + e.what();
    drop_last_window(rec.series);  // it may hold non-finite sums
  }
  res.wall_seconds = wall_before + seconds_since(t0);
  // the final state, unless it is the non-finite one that stopped the run
  const bool failed = res.status.rfind("failed", 0) == 0;
  if (!failed && res.snapshots.step.back() != s.step) take_snapshot(s, res.snapshots);
  res.ns_per_particle_step =
      s.step > 0 && s.peb.n > 0 ? 1e9 * res.wall_seconds / (double(s.step) * s.peb.n) : 0;

  // time means over the permanent regime
  const WindowSeries& w = rec.series;
  size_t first = first_window_after(w, p.window, p.transient);
  bool detected = false;
  if (p.adaptive) {  // at the end too, if the target was never met
    if (adaptive_first == static_cast<size_t>(-1)) adaptive_first = mser_truncation(w.q_s, first);
    if (adaptive_first < w.t_end.size()) {
      first = adaptive_first;
      detected = true;
    }
  }
  json& sum = res.summary;
  sum["status"] = res.status;
  sum["transient_s"] = first < w.t_end.size() ? w.t_end[first] - p.window : p.transient;
  sum["transient_detected"] = detected;
  sum["stop_reason"] = stop_reason;
  if (p.adaptive) sum["target_rel_error"] = p.target_rel_error;
  sum["windows_total"] = w.t_end.size();
  sum["Q_s"] = mean_json(block_mean(w.q_s, first));
  sum["Phi_E"] = mean_json(block_mean(w.phi_e, first));
  sum["cover"] = mean_json(block_mean(w.cover, first));
  sum["bed_friction_power"] = mean_json(block_mean(w.bed_friction, first));
  sum["pair_dissipation_power"] = mean_json(block_mean(w.pair_dissipation, first));
  sum["impact_rate"] = mean_json(block_mean(w.impacts, first));
  sum["kinetic_energy"] = mean_json(block_mean(w.kinetic, first));
  // the momentum budget (every feedback) and, for the momentum balance, the fluid's share at the bed
  sum["drag_budget"] = mean_json(block_mean(w.drag_budget, first));
  if (p.fluid_model->keeps_column()) {
    sum["bed_fluid_stress"] = mean_json(block_mean(w.bed_fluid_stress, first));
    sum["fluid"] = {{"phi_m", s.column.phi_m}, {"solves", s.column.solves},
                    {"newton_iterations_per_solve", s.column.solves ? double(s.column.newton_iterations) / s.column.solves : 0.0},
                    {"interval_s", s.column.solve_deposits * s.column.deposit_steps * p.dt},
                    {"deposit_interval_s", s.column.deposit_steps * p.dt}};
  }
  double max_overlap = 0;
  for (double v : w.max_overlap) max_overlap = std::max(max_overlap, v);
  sum["max_overlap_m"] = max_overlap;
  sum["steps"] = s.step;
  sum["simulated_s"] = s.time;
  sum["neighbor_builds"] = s.nl.builds;
  sum["wall_s"] = res.wall_seconds;
  sum["ns_per_particle_step"] = res.ns_per_particle_step;
  sum["units"] = {{"Q_s", "kg/(m s)"}, {"Phi_E", "W/m^2"}, {"cover", "-"},
                  {"bed_friction_power", "W/m^2"}, {"pair_dissipation_power", "W/m^2"},
                  {"impact_rate", "1/(m^2 s)"}, {"kinetic_energy", "J"},
                  {"drag_budget", "x drag on the pebbles / (rho_w U*^2 W L)"},
                  {"bed_fluid_stress", "fluid shear stress at z = 0 / (rho_w U*^2)"}};
  return res;
}

}  // namespace bedload
