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
  return {{"mean", m.value},
          {"stderr", m.stderr_},
          {"windows", m.n},
          {"block_windows", m.block},
          {"error_converged", m.plateau}};
}

std::string format_duration(double s) {
  char buf[32];
  if (s < 120)
    std::snprintf(buf, sizeof buf, "%.0f s", s);
  else if (s < 7200)
    std::snprintf(buf, sizeof buf, "%.1f min", s / 60);
  else
    std::snprintf(buf, sizeof buf, "%.1f h", s / 3600);
  return buf;
}
}  // namespace

void check_finite(const State& s) {
  const Pebbles& b = s.peb;
  for (int i = 0; i < b.n; ++i) {
    const double v[] = {b.x[i],  b.y[i],  b.z[i],  b.vx[i], b.vy[i],
                        b.vz[i], b.wx[i], b.wy[i], b.wz[i]};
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
  std::snprintf(
      b, sizeof b,
      "damping %s (e %.3g); friction mu %.3g, G %.4g kg/s; phi %s, phi_b %.3g, slices R/%.3g; "
      "log law from %s%s; Phi_E %s%s; cover: < %.3g x fastest or < %.3g m/s",
      damping_mode_name(p.damping_mode), p.restitution, p.friction, p.tangential_damping,
      phi_shape_name(p.phi_shape), p.phi_b, 1.0 / p.slice_over_radius,
      log_origin_name(p.log_origin),
      p.log_origin == LogOrigin::BedSurface
          ? (" - " + std::to_string(p.log_origin_depth) + " R").c_str()
          : "",
      impact_energy_name(p.impact_energy),
      p.impact_energy == ImpactEnergy::MobileImpacts
          ? (p.impact_duration > 0
                 ? (" over " + std::to_string(p.impact_duration) + " T_coll").c_str()
                 : " (whole contacts)")
          : "",
      p.cover_threshold, p.cover_speed_floor);
  // the default start and flow are left out, so that default readings read as before
  std::string extra = p.staggered_lattice ? "; start lattice staggered"
                      : p.rained_start    ? "; rained start"
                                          : "";
  if (p.start_shields > 0) {
    char r[96];
    std::snprintf(r, sizeof r, "; Theta from %.3g over %.3g s", p.start_shields, p.start_ramp);
    extra += r;
  }
  if (p.scattered_layer) extra += "; partial layer scattered";
  extra += p.fluid_model->reading(p);
  if (p.lift_coefficient > 0) {
    char r[48];
    std::snprintf(r, sizeof r, "; lift C_L %.3g", p.lift_coefficient);
    extra += r;
  }
  return std::string(b) + extra;
}

json derived_json(const Params& p, const Derived& d) {
  auto contact = [&](const ContactType& c) {
    return json{{"mass_eff_kg", c.mass_eff},
                {"gamma_kg_per_s", c.gamma},
                {"restitution", c.restitution},
                {"duration_s", c.duration},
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

namespace {

// A run's time loop in named steps: start (or resume), advance window by
// window with the health checks, the adaptive stop and checkpoints, then the
// time means.
class RunLoop {
 public:
  RunLoop(const Params& p, const RunOptions& opt, RunResult& res)
      : p_(p), opt_(opt), res_(res), m_(res.model), s_(res.state), rec_(res.recorder) {}

  void run() {
    start_or_resume();
    advance_to_end();
    finish();
    summarize();
  }

 private:
  const Params& p_;
  const RunOptions& opt_;
  RunResult& res_;
  const Model& m_;
  State& s_;
  Recorder& rec_;
  double wall_before_ = 0;  // wall time of the run's earlier lives (resumed runs)
  std::chrono::steady_clock::time_point t0_;
  size_t adaptive_first_ = static_cast<size_t>(-1);  // transient (windows) an adaptive run found
  std::string stop_reason_;

  long long snapshot_every() const {
    return p_.snapshot_interval > 0 ? std::max(1LL, std::llround(p_.snapshot_interval / p_.dt)) : 0;
  }

  // a fresh scene, or the checkpoint of this very run (another run's or a damaged one is set aside)
  void start_or_resume() {
    CheckpointData ckpt{&s_, &rec_, &res_.snapshots, 0};
    bool resumed = false;
    if (opt_.resume && !opt_.checkpoint_path.empty()) {
      try {
        resumed = read_checkpoint(opt_.checkpoint_path, opt_.identity, ckpt);
      } catch (const CheckpointError& e) {
        std::fprintf(stderr, "bedload: not resuming: %s; set aside as %s.stale, starting afresh\n",
                     e.what(), opt_.checkpoint_path.c_str());
        std::rename(opt_.checkpoint_path.c_str(), (opt_.checkpoint_path + ".stale").c_str());
        std::remove((opt_.checkpoint_path + ".prev").c_str());
        res_.state = make_initial_state(p_, m_.d);  // a failed decode may have touched it
        prepare_state(m_, s_);
        res_.recorder = make_recorder(m_, s_);
        res_.snapshots = Snapshots{};
      }
    }
    if (resumed) {
      res_.resumed_from_step = s_.step;
      wall_before_ = ckpt.wall_seconds;
      if (p_.progress)
        std::fprintf(stderr, "bedload: resumed from %s at t = %.3f s (step %lld)\n",
                     opt_.checkpoint_path.c_str(), s_.time, s_.step);
    } else {
      take_snapshot(s_, res_.snapshots);
    }
    t0_ = std::chrono::steady_clock::now();
  }

  void checkpoint() {
    CheckpointData ckpt{&s_, &rec_, &res_.snapshots, wall_before_ + seconds_since(t0_)};
    ++res_.checkpoints_written;
    write_checkpoint(opt_.checkpoint_path, opt_.identity, ckpt,
                     res_.checkpoints_written == opt_.kill_in_checkpoint);
  }

  // NumericalError on a non-finite state or an overlap beyond 0.25 R
  void check_health() const {
    check_finite(s_);
    const std::vector<double>& overlap = rec_.series[Series::max_overlap];
    if (!overlap.empty() && overlap.back() > 0.25 * p_.radius) {
      std::ostringstream msg;
      msg << "numerical blow-up at step " << s_.step << " (t = " << s_.time
          << " s): a contact overlap reached " << overlap.back() / p_.radius
          << " R (limit 0.25 R); lower time.dt or raise contact.stiffness";
      throw NumericalError(msg.str());
    }
  }

  // adaptive run length, every 10 windows: the transient found and both errors at the target
  bool target_error_reached() {
    if (!p_.adaptive || rec_.series.t_end.size() % 10 != 0) return false;
    const size_t d_min = first_window_after(rec_.series, p_.window, p_.transient);
    const size_t d = mser_truncation(rec_.series[Series::q_s], d_min);
    if (d >= rec_.series.t_end.size() || rec_.series.t_end.size() - d < 20) return false;
    const Mean q = block_mean(rec_.series[Series::q_s], d);
    const Mean e = block_mean(rec_.series[Series::phi_e], d);
    const bool zero_flux = !(std::fabs(q.value) > 0);
    if ((zero_flux || q.stderr_ <= p_.target_rel_error * std::fabs(q.value)) &&
        e.stderr_ <= p_.target_rel_error * std::fabs(e.value) && q.plateau && e.plateau) {
      adaptive_first_ = d;
      return true;
    }
    return false;
  }

  void report_progress(double& next_report) const {
    const double wall = seconds_since(t0_);
    if (!p_.progress || wall < next_report) return;
    const long long n_steps = m_.d.n_steps;
    const double rate = (s_.step - std::max(0LL, res_.resumed_from_step)) / wall;
    std::fprintf(stderr, "bedload: t = %.2f / %.2f s  %.3g steps/s  ETA %s\n", s_.time,
                 n_steps * p_.dt, rate, format_duration((n_steps - s_.step) / rate).c_str());
    next_report = wall + 5.0;
  }

  // to the end, a stop signal, the target error or a blow-up (status "failed: ...")
  void advance_to_end() {
    const long long n_steps = m_.d.n_steps, snap_every = snapshot_every();
    const long long checkpoint_every =
        opt_.checkpoint_interval > 0
            ? rec_.window_steps * std::max(1LL, std::llround(opt_.checkpoint_interval / p_.window))
            : 0;
    double next_report = 3.0;  // first progress line after 3 s of wall time
    res_.status = "completed";
    stop_reason_ = p_.adaptive ? "maximum duration" : "duration";
    try {
      while (s_.step < n_steps) {
        // run to the next step anything looks at: a sample, a window, a snapshot or the end
        long long next = std::min({n_steps, rec_.next_sample_step, rec_.next_window_step});
        if (snap_every) next = std::min(next, (s_.step / snap_every + 1) * snap_every);
        advance(m_, s_, std::max(1LL, next - s_.step));
        record(m_, s_, rec_);
        if (p_.start_shields > 0 && s_.time <= p_.start_ramp + rec_.sample_steps * p_.dt)
          apply_shields_now(m_, s_);
        if (snap_every && s_.step % snap_every == 0 && s_.step < n_steps)
          take_snapshot(s_, res_.snapshots);
        if (s_.step % rec_.window_steps != 0) continue;
        // health and control once per window
        check_health();
        if (target_error_reached()) {
          stop_reason_ = "target error reached";
          break;
        }
        if (opt_.stop && opt_.stop->load()) {
          res_.status = "interrupted";
          if (!opt_.checkpoint_path.empty()) checkpoint();
          break;
        }
        if (checkpoint_every && !opt_.checkpoint_path.empty() && s_.step % checkpoint_every == 0 &&
            s_.step < n_steps)
          checkpoint();
        report_progress(next_report);
      }
    } catch (const NumericalError& e) {
      res_.status = std::string("failed: ") + e.what();
      drop_last_window(rec_.series);  // it may hold non-finite sums
    }
  }

  // the wall time and the final state, unless it is the non-finite one that stopped the run
  void finish() {
    res_.wall_seconds = wall_before_ + seconds_since(t0_);
    const bool failed = res_.status.rfind("failed", 0) == 0;
    if (!failed && res_.snapshots.step.back() != s_.step) take_snapshot(s_, res_.snapshots);
    res_.ns_per_particle_step =
        s_.step > 0 && s_.peb.n > 0 ? 1e9 * res_.wall_seconds / (double(s_.step) * s_.peb.n) : 0;
  }

  // what the summary gives of each window series (core/window_series.hpp), with its units
  void summarize_series(size_t first) {
    const WindowSeries& w = rec_.series;
    const std::vector<SeriesEntry>& all = window_series();
    json& sum = res_.summary;
    for (size_t k = 0; k < all.size(); ++k) {
      const SeriesEntry& e = all[k];
      if (has_time_mean(e)) sum["units"][e.summary_key] = summary_unit_of(e);
      if (e.summary == SummaryReading::time_mean ||
          (e.summary == SummaryReading::time_mean_with_column && p_.fluid_model->keeps_column()))
        sum[e.summary_key] = mean_json(block_mean(w.values[k], first));
      if (e.summary == SummaryReading::run_max) {
        double largest = 0;
        for (double v : w.values[k]) largest = std::max(largest, v);
        sum[e.summary_key] = largest;
      }
    }
  }

  // time means over the permanent regime
  void summarize() {
    const WindowSeries& w = rec_.series;
    size_t first = first_window_after(w, p_.window, p_.transient);
    bool detected = false;
    if (p_.adaptive) {  // at the end too, if the target was never met
      if (adaptive_first_ == static_cast<size_t>(-1))
        adaptive_first_ = mser_truncation(w[Series::q_s], first);
      if (adaptive_first_ < w.t_end.size()) {
        first = adaptive_first_;
        detected = true;
      }
    }
    json& sum = res_.summary;
    sum["status"] = res_.status;
    sum["transient_s"] = first < w.t_end.size() ? w.t_end[first] - p_.window : p_.transient;
    sum["transient_detected"] = detected;
    sum["stop_reason"] = stop_reason_;
    if (p_.adaptive) sum["target_rel_error"] = p_.target_rel_error;
    sum["windows_total"] = w.t_end.size();
    summarize_series(first);
    {
      // Theta_total: the stress the bed took (the pebbles' drag, plus the wall
      // where there is a column) in Shields units; Theta itself under stress
      // forcing in a steady state, more under velocity forcing when the bed drags
      std::vector<double> total(w[Series::drag_budget]);
      const bool column = p_.fluid_model->keeps_column();
      for (size_t i = 0; i < total.size(); ++i)
        total[i] = flow_shields(p_) * (total[i] + (column ? w[Series::bed_fluid_stress][i] : 0.0));
      sum["shields_total"] = mean_json(block_mean(total, first));
      sum["units"]["shields_total"] =
          "the stress the bed took (pebbles' drag + wall) / ((rho_s - rho_w) g 2R)";
    }
    if (p_.fluid_model->keeps_column()) {
      const FluidColumn& c = s_.column;
      sum["fluid"] = {
          {"phi_m", c.phi_m},
          {"solves", c.solves},
          {"newton_iterations_per_solve", c.solves ? double(c.newton_iterations) / c.solves : 0.0},
          {"interval_s", c.solve_deposits * c.deposit_steps * p_.dt},
          {"deposit_interval_s", c.deposit_steps * p_.dt},
          {"forcing", p_.velocity_forcing ? "velocity" : "stress"},
          {"displacement_m", c.displacement}};
    }
    sum["steps"] = s_.step;
    sum["simulated_s"] = s_.time;
    sum["neighbor_builds"] = s_.nl.builds;
    sum["wall_s"] = res_.wall_seconds;
    sum["ns_per_particle_step"] = res_.ns_per_particle_step;
  }
};

}  // namespace

RunResult run_simulation(const Params& p, const RunOptions& opt) {
  RunResult res;
  res.model = make_model(p);
  res.state = make_initial_state(p, res.model.d);
  prepare_state(res.model, res.state);
  res.recorder = make_recorder(res.model, res.state);
  RunLoop(p, opt, res).run();
  return res;
}

}  // namespace bedload
