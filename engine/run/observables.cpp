// Observable accumulation and the blocking analysis (see observables.hpp).
#include "run/observables.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "physics/fluid_models/fluid_model.hpp"

namespace bedload {

namespace {
long long steps_of(double interval, double dt) {
  return std::max(1LL, static_cast<long long>(std::llround(interval / dt)));
}
}  // namespace

void take_snapshot(const State& s, Snapshots& snap) {
  const Pebbles& b = s.peb;
  snap.step.push_back(s.step);
  snap.time.push_back(s.time);
  for (int i = 0; i < b.n; ++i) {
    snap.position.insert(snap.position.end(), {b.x[i], b.y[i], b.z[i]});
    snap.velocity.insert(snap.velocity.end(), {b.vx[i], b.vy[i], b.vz[i]});
    snap.angular_velocity.insert(snap.angular_velocity.end(), {b.wx[i], b.wy[i], b.wz[i]});
  }
}

Recorder make_recorder(const Model& m, const State& s) {
  Recorder r;
  r.window_steps = steps_of(m.p.window, m.p.dt);
  r.sample_steps = steps_of(m.p.sample_interval, m.p.dt);
  r.next_window_step = s.step + r.window_steps;
  r.next_sample_step = s.step + r.sample_steps;
  // cells of side 2R (Eq. 18): 20 x 10 for the paper's box
  r.cover_nx = std::max(1, static_cast<int>(std::lround(m.p.box_x / (2 * m.p.radius))));
  r.cover_ny = std::max(1, static_cast<int>(std::lround(m.p.box_y / (2 * m.p.radius))));
  r.covered.assign(static_cast<size_t>(r.cover_nx) * r.cover_ny, 0);
  const size_t ns = s.phi.size();
  Profiles& p = r.profiles;
  p.z.resize(ns);
  for (size_t k = 0; k < ns; ++k) p.z[k] = (k + 0.5) * m.d.slice;
  p.phi_mobile.assign(ns, 0.0);
  p.phi_fixed = s.phi_fixed;
  p.v_fluid.assign(ns, 0.0);
  p.v_pebble.assign(ns, 0.0);
  p.volume_sum.assign(ns, 0.0);
  p.vx_volume_sum.assign(ns, 0.0);
  if (m.p.fluid_model->keeps_column()) {
    p.fluid_u.assign(ns, 0.0);
    p.fluid_stress.assign(ns + 1, 0.0);
    p.fluid_drag.assign(ns, 0.0);
  }
  return r;
}

double kinetic_energy(const Model& m, const State& s) {
  const Pebbles& b = s.peb;
  double t = 0, w = 0;
  for (int i = 0; i < b.n; ++i) {
    t += b.vx[i] * b.vx[i] + b.vy[i] * b.vy[i] + b.vz[i] * b.vz[i];
    w += b.wx[i] * b.wx[i] + b.wy[i] * b.wy[i] + b.wz[i] * b.wz[i];
  }
  return 0.5 * m.d.mass * t + 0.5 * m.d.inertia * w;
}

double static_cover(const Model& m, const State& s, Recorder& r, double* max_speed) {
  const Pebbles& b = s.peb;
  double vmax2 = 0;
  for (int i = 0; i < b.n; ++i)
    vmax2 = std::max(vmax2, b.vx[i] * b.vx[i] + b.vy[i] * b.vy[i] + b.vz[i] * b.vz[i]);
  if (max_speed) *max_speed = std::sqrt(vmax2);
  const double limit = static_speed_limit(m.p, std::sqrt(vmax2));
  const double thr2 = limit * limit;
  std::fill(r.covered.begin(), r.covered.end(), 0);
  const double lx = m.p.box_x, ly = m.p.box_y;
  long n = 0;
  for (int i = 0; i < b.n; ++i) {
    const double v2 = b.vx[i] * b.vx[i] + b.vy[i] * b.vy[i] + b.vz[i] * b.vz[i];
    if (!(v2 < thr2)) continue;
    const double x = b.x[i] - lx * std::floor(b.x[i] / lx),
                 y = b.y[i] - ly * std::floor(b.y[i] / ly);
    const int cx = std::min(r.cover_nx - 1, static_cast<int>(x / lx * r.cover_nx));
    const int cy = std::min(r.cover_ny - 1, static_cast<int>(y / ly * r.cover_ny));
    unsigned char& c = r.covered[cx * r.cover_ny + cy];
    n += c ^ 1;
    c = 1;
  }
  return static_cast<double>(n) / r.covered.size();
}

static void sample_profiles(const Model& m, const State& s, Profiles& p) {
  const Pebbles& b = s.peb;
  const double rad = m.p.radius, h = m.d.slice;
  const int ns = static_cast<int>(p.z.size());
  for (int i = 0; i < b.n; ++i) {
    const double c = b.z[i];
    const int k0 = std::max(0, static_cast<int>(std::floor((c - rad) / h)));
    const int k1 = std::min(ns - 1, static_cast<int>(std::floor((c + rad) / h)));
    double below = sphere_volume_below(k0 * h, c, rad);
    for (int k = k0; k <= k1; ++k) {
      const double next = sphere_volume_below((k + 1) * h, c, rad);
      p.volume_sum[k] += next - below;
      p.vx_volume_sum[k] += (next - below) * b.vx[i];
      below = next;
    }
  }
  for (int k = 0; k < ns; ++k) p.v_fluid[k] += s.flow.at(p.z[k]);
  if (!p.fluid_u.empty()) {
    const FluidColumn& c = s.column;
    for (int k = 0; k < ns; ++k) p.fluid_u[k] += c.u[k], p.fluid_drag[k] += c.drag[k];
    for (size_t k = 0; k < p.fluid_stress.size() && k < c.stress.size(); ++k)
      p.fluid_stress[k] += c.stress[k];
  }
  ++p.samples;
}

void record(const Model& m, State& s, Recorder& r) {
  if (s.step >= r.next_sample_step) {
    r.next_sample_step += r.sample_steps;
    double vmax = 0;
    r.cover_sum += static_cover(m, s, r, &vmax);
    r.kinetic_sum += kinetic_energy(m, s);
    r.max_speed = std::max(r.max_speed, vmax);
    if (!s.column.stress.empty())  // the bedrock's share: its wall, and its roughness spheres' drag
      r.bed_stress_sum += s.column.stress[0] + s.column.roughness_stress;
    ++r.samples_in_window;
    if (s.time >= m.p.transient) sample_profiles(m, s, r.profiles);
  }
  if (s.step >= r.next_window_step) {
    r.next_window_step += r.window_steps;
    const double span = r.window_steps * m.p.dt, area = m.p.box_x * m.p.box_y;
    const double per = 1.0 / (span * area);
    Accumulators& a = s.acc;
    if (!m.p.fluid_model->keeps_column()) {
      // the budget's sums (the momentum balance spreads them over the slices as it goes)
      double total = 0;
      for (int i = 0; i < s.peb.n; ++i) total += s.peb.drag_x[i];
      std::fill(s.peb.drag_x.begin(), s.peb.drag_x.end(), 0.0);
      std::fill(s.peb.drag_c.begin(), s.peb.drag_c.end(), 0.0);
      a.drag_impulse += total * m.p.dt;
    }
    const double tau_top = m.p.density_fluid * m.d.u_star * m.d.u_star;
    WindowSeries& w = r.series;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const double ns = std::max(1L, r.samples_in_window);
    w.t_end.push_back(s.time);
    w[Series::q_s].push_back(a.momentum_x_dt * per);
    w[Series::phi_e].push_back(a.bed_damping_work * per);
    w[Series::bed_friction].push_back(a.bed_friction_work * per);
    w[Series::pair_dissipation].push_back((a.pair_damping_work + a.pair_friction_work) * per);
    w[Series::impacts].push_back(static_cast<double>(a.bed_impacts) * per);
    w[Series::cover].push_back(r.samples_in_window ? r.cover_sum / ns : nan);
    w[Series::kinetic].push_back(r.samples_in_window ? r.kinetic_sum / ns : kinetic_energy(m, s));
    w[Series::max_overlap].push_back(a.max_overlap);
    w[Series::max_speed].push_back(r.max_speed);
    w[Series::drag_budget].push_back(tau_top > 0 ? a.drag_impulse * per / tau_top : nan);
    const bool column_sampled = m.p.fluid_model->keeps_column() && r.samples_in_window;
    w[Series::bed_fluid_stress].push_back(
        column_sampled && tau_top > 0 ? r.bed_stress_sum / ns / tau_top : nan);
    // the series added at run time, before the window's sums are cleared
    const std::vector<SeriesEntry>& all = window_series();
    for (size_t k = index_of(Series::count); k < all.size(); ++k)
      w.values[k].push_back(all[k].at_window_end(m, s));
    if (m.p.fluid_model->keeps_column()) {
      w.fluid_u.insert(w.fluid_u.end(), s.column.u.begin(), s.column.u.end());
      std::vector<double> tau = s.column.stress;
      tau.resize(s.column.u.size() + 1,
                 std::numeric_limits<double>::quiet_NaN());  // (before the first solve)
      w.fluid_stress.insert(w.fluid_stress.end(), tau.begin(), tau.end());
    }
    a = Accumulators{};
    r.cover_sum = r.kinetic_sum = r.max_speed = r.bed_stress_sum = 0;
    r.samples_in_window = 0;
  }
}

Mean block_mean(const std::vector<double>& x, size_t first) {
  Mean out;
  if (first >= x.size()) {
    out.value = out.stderr_ = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  std::vector<double> b(x.begin() + first, x.end());
  out.n = static_cast<long>(b.size());
  double sum = 0;
  for (double v : b) sum += v;
  out.value = sum / b.size();
  if (b.size() < 2) {
    out.stderr_ = std::numeric_limits<double>::quiet_NaN();
    return out;
  }
  // standard error at each blocking level (block sizes 1, 2, 4, ...; >= 8 blocks)
  std::vector<double> se, se_err;
  std::vector<long> sizes;
  for (long block = 1; b.size() >= 8 || block == 1; block *= 2) {
    const size_t n = b.size();
    double mean = 0;
    for (double v : b) mean += v;
    mean /= n;
    double var = 0;
    for (double v : b) var += (v - mean) * (v - mean);
    se.push_back(std::sqrt(var / (static_cast<double>(n) * (n - 1))));
    se_err.push_back(se.back() / std::sqrt(2.0 * (n - 1)));
    sizes.push_back(block);
    if (n < 16) break;
    std::vector<double> c(n / 2);
    for (size_t i = 0; i < n / 2; ++i) c[i] = 0.5 * (b[2 * i] + b[2 * i + 1]);
    b.swap(c);
  }
  // plateau: the first level whose successor no longer rises by more than
  // the level's own statistical uncertainty; read the error there
  for (size_t k = 0; k + 1 < se.size(); ++k)
    if (se[k + 1] <= se[k] + se_err[k]) {
      out.stderr_ = std::max(se[k], se[k + 1]);
      out.block = sizes[k + 1];
      out.plateau = true;
      return out;
    }
  // no plateau (series too short for its correlation time): the largest estimate
  size_t best = 0;
  for (size_t k = 1; k < se.size(); ++k)
    if (se[k] > se[best]) best = k;
  out.stderr_ = se[best];
  out.block = sizes[best];
  out.plateau = false;
  return out;
}

size_t mser_truncation(const std::vector<double>& x, size_t d_min) {
  const size_t n = x.size();
  if (n < 4 || d_min >= n / 2) return n;
  // suffix sums make every candidate O(1)
  std::vector<double> s1(n + 1, 0.0), s2(n + 1, 0.0);
  for (size_t i = n; i-- > 0;) {
    s1[i] = s1[i + 1] + x[i];
    s2[i] = s2[i + 1] + x[i] * x[i];
  }
  size_t best = n;
  double best_v = 1e300;
  for (size_t d = d_min; d <= n / 2; ++d) {
    const double m = n - d, mean = s1[d] / m;
    const double v = std::max(0.0, s2[d] / m - mean * mean) / m;
    if (v < best_v) {
      best_v = v;
      best = d;
    }
  }
  return best >= n / 2 ? n : best;
}

void drop_last_window(WindowSeries& w) {
  const size_t windows = w.t_end.size();
  if (!w.t_end.empty()) w.t_end.pop_back();
  for (std::vector<double>& v : w.values)
    if (!v.empty()) v.pop_back();
  // the fluid column's rows of the last window
  for (auto* v : {&w.fluid_u, &w.fluid_stress})
    if (windows > 0 && !v->empty()) v->resize(v->size() - v->size() / windows);
}

size_t first_window_after(const WindowSeries& w, double window, double t0) {
  for (size_t i = 0; i < w.t_end.size(); ++i)
    if (w.t_end[i] - window >= t0 - 1e-12) return i;
  return w.t_end.size();
}

}  // namespace bedload
