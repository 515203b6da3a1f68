// The momentum-balance fluid (see momentum_balance.hpp): deposits of the
// pebbles' drag, the fluid solve and the drag table the pebbles read.
#include "physics/fluid_models/momentum_balance.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "core/fluid.hpp"
#include "physics/fluid_models/fluid_model.hpp"

namespace bedload {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kDepositInterval =
    1e-4;                       // s: a pebble at 5 m/s moves 0.5 mm, a thirtieth of a slice
constexpr int kMaxShares = 64;  // slices one sphere may cut (2R / slice + 2)

double sphere_volume(double r) { return 4.0 / 3.0 * kPi * r * r * r; }

// x drag on pebble i now and its derivative with respect to the fluid speed
// (the same law and velocities as body_forces)
double pebble_drag_x(const Model& m, const State& s, int i, double* factor, double* dfdu) {
  const Pebbles& b = s.peb;
  const double ux = s.flow.at(b.z[i]) - b.px[i], uy = -b.py[i], uz = -b.pz[i];
  const double speed = std::sqrt(ux * ux + uy * uy + uz * uz);
  const double c = drag_factor(m.drag, ux, uy, uz);
  if (factor) *factor = c;
  // d(c ux)/d ux = c + newton ux^2 / |U|
  if (dfdu) *dfdu = c + (speed > 0 ? m.drag.newton * ux * ux / speed : 0.0);
  return c * ux;
}

// log-consistent mixing-length factor of face f >= 1: with it clear water
// holds the log law exactly at the slice centres on either side
double face_factor(int f) { return 1.0 / (f * std::log((f + 0.5) / (f - 0.5))); }
// the same for the top face n under velocity forcing, where the gradient is
// taken over the half slice from the last centre to the held speed at z = n h
double top_factor(int n) { return 1.0 / (2.0 * n * std::log(n / (n - 0.5))); }

// Share of the part above z = 0 of a roughness sphere (centre c, radius r)
// in each slice from 0 up; returns the count of slices written
int exposed_shares(double c, double r, double h, int n, double* w) {
  const int top =
      std::clamp(static_cast<int>(std::floor((c + r) / h)), 0, std::min(n, kMaxShares) - 1);
  const double base = sphere_volume_below(0.0, c, r);
  const double exposed = sphere_volume(r) - base;
  double below = base;
  for (int k = 0; k <= top; ++k) {
    const double next = k == top ? sphere_volume(r) : sphere_volume_below((k + 1) * h, c, r);
    w[k] = exposed > 0 ? (next - below) / exposed : 0.0;
    below = next;
  }
  return top + 1;
}

// The share of a roughness sphere's frontal disc above z = 0 (its exposed
// frontal area over pi r^2): the circle's segment above the chord at -c
double exposed_frontal_share(double c, double r) {
  const double a = std::clamp(-c, -r, r);
  return (r * r * std::acos(a / r) - a * std::sqrt(r * r - a * a)) / (kPi * r * r);
}

// flow.roughness_drag: the plane under the roughness spheres is smooth,
// z0 = 0.13 nu / u_w (Nikuradse's smooth-wall law, u/u_w = ln(z u_w/nu)/kappa + 5),
// with u_w the wall's shear velocity of the last solve; below half a slice
double smooth_wall_z0(double nu, double u_w, double h) {
  return std::min(0.13 * nu / std::max(u_w, 1e-4), 0.25 * h);
}
}  // namespace

int volume_shares(double c, double r, double h, int n, double* w, int* count) {
  int k0 = static_cast<int>(std::floor((c - r) / h));
  int k1 = static_cast<int>(std::floor((c + r) / h));
  k0 = std::clamp(k0, 0, n - 1);
  k1 = std::clamp(k1, k0, std::min(n - 1, k0 + kMaxShares - 1));
  const double inv_v = 1.0 / sphere_volume(r);
  double below = 0;  // share below the lower face of slice k (the part under z = 0 goes to slice 0)
  for (int k = k0; k <= k1; ++k) {
    const double next = k == k1 ? 1.0 : sphere_volume_below((k + 1) * h, c, r) * inv_v;
    w[k - k0] = next - below;
    below = next;
  }
  *count = k1 - k0 + 1;
  return k0;
}

void fill_drag_table(const Model& m, State& s) {
  FlowProfile& f = s.flow;
  const FluidColumn& col = s.column;
  const double h = m.d.slice, r = m.p.radius, dz = h / FlowProfile::kNodes;
  const long table_slices = f.nodes / (FlowProfile::kNodes + 1);
  double w[kMaxShares];
  for (long k = 0; k < table_slices; ++k)
    for (int j = 0; j <= FlowProfile::kNodes; ++j) {
      int count = 0;
      const int k0 = volume_shares(k * h + j * dz, r, h, col.slices, w, &count);
      double v = 0;
      for (int q = 0; q < count; ++q) v += w[q] * col.u[k0 + q];
      f.speed[k * (FlowProfile::kNodes + 1) + j] = v;
    }
  f.speed[f.nodes] = f.speed[f.nodes + 1] = f.speed[f.nodes - 1];
}

void deposit_drag(const Model& m, State& s, double span) {
  Pebbles& b = s.peb;
  FluidColumn& col = s.column;
  const double h = m.d.slice, r = m.p.radius, dt = m.p.dt, v = sphere_volume(r);
  double w[kMaxShares];
  double total = 0;
  for (int i = 0; i < b.n; ++i) {
    if (!std::isfinite(b.z[i])) continue;  // the health check stops the run
    int count = 0;
    const int k0 = volume_shares(b.z[i], r, h, col.slices, w, &count);
    // the impulse J = sum c (U - v) dt the pebble received, U the volume mean of
    // u; each part of its volume takes its share from its own slice by the
    // local slip, w_k (J + (u_k - U) C) with C = sum c dt: the shares add up
    // to J exactly, and a slice faster than the pebble's mean gives more (the
    // fluid inside a pebble's extent is held by its own slip, not left free)
    const double impulse = b.drag_x[i] * dt, factor = b.drag_c[i] * dt;
    double mean = 0;
    for (int q = 0; q < count; ++q) mean += w[q] * col.u[k0 + q];
    double dfdu = 0;
    pebble_drag_x(m, s, i, nullptr, &dfdu);
    for (int q = 0; q < count; ++q) {
      col.impulse[k0 + q] += w[q] * (impulse + (col.u[k0 + q] - mean) * factor);
      col.volume[k0 + q] += w[q] * v;
      col.response[k0 + q] += w[q] * dfdu;
    }
    total += impulse;
    b.drag_x[i] = 0;
    b.drag_c[i] = 0;
  }
  s.acc.drag_impulse += total;
  if (m.p.roughness_drag) {
    // the roughness spheres at rest: their drag over the span since the last
    // deposit (the fluid's speed changes only at solves), taken where it acts,
    // as for a pebble; it is the bedrock's, not the pebbles' budget
    if (span < 0) span = col.deposit_steps * dt;
    const Bedrock& bed = s.bed;
    for (int k = 0; k < bed.n; ++k) {
      const int count = exposed_shares(bed.z[k], r, h, col.slices, w);
      double mean = 0;
      for (int q = 0; q < count; ++q) mean += w[q] * col.u[q];
      const double share = exposed_frontal_share(bed.z[k], r);
      const double c = share * (m.drag.stokes + m.drag.newton * std::fabs(mean));
      const double dfdu = share * (m.drag.stokes + 2 * m.drag.newton * std::fabs(mean));
      const double impulse = c * mean * span, factor = c * span;
      for (int q = 0; q < count; ++q) {
        col.impulse[q] += w[q] * (impulse + (col.u[q] - mean) * factor);
        col.response[q] += w[q] * dfdu;
      }
      col.roughness_impulse += impulse;
    }
  }
  ++col.deposits;
}

int solve_fluid(const Model& m, State& s, double interval, bool inertia) {
  FluidColumn& c = s.column;
  const int n = c.slices;
  const double rho = m.p.density_fluid, nu = m.p.viscosity / rho, h = m.d.slice;
  const double slab = m.p.box_x * m.p.box_y * h;
  const double deposits = std::max<long long>(1, c.deposits);
  // the interval's means: solid fraction, momentum sink, drag response
  c.phi.resize(n);
  c.drag.resize(n);
  std::vector<double> a(n);  // coefficient of (u - u_old) in the balance, kg/(m^3 s)
  double densest = 0;
  for (int k = 0; k < n; ++k) {
    c.phi[k] = c.volume[k] / (deposits * slab) + (m.p.roughness_drag ? s.phi_fixed[k] : 0.0);
    c.drag[k] = c.impulse[k] / (interval * slab);
    densest = std::max(densest, c.phi[k]);
  }
  if (m.p.mixing_phi_max > 0) {
    c.phi_m = m.p.mixing_phi_max;
  } else {
    c.phi_max_sum += densest;
    ++c.phi_max_count;
    c.phi_m = c.phi_max_sum / c.phi_max_count;
  }
  for (int k = 0; k < n; ++k) {
    const double eps = std::max(0.05, 1.0 - c.phi[k]);
    a[k] = inertia ? rho * eps / interval : c.response[k] / (deposits * slab);
  }
  // mixing length at the faces: l_f = c_f kappa (z_f - D_f), phi clamped to
  // phi_m up to the highest slice that reaches it
  std::vector<double> mix(n + 1, 0.0);
  c.mixing.assign(n + 1, 0.0);
  {
    const double phi_m = c.phi_m > 0 ? c.phi_m : 1.0;
    int top = -1;
    for (int k = 0; k < n; ++k)
      if (c.phi[k] >= phi_m * (1 - 1e-9))
        top = k;  // (the running mean of equal maxima rounds either way)
    double depth = 0;
    for (int f = 1; f <= n; ++f) {
      depth += h * (f - 1 <= top ? phi_m : std::min(c.phi[f - 1], phi_m)) / phi_m;
      const double factor = f < n ? face_factor(f) : top_factor(n);
      const double l = factor * m.p.kappa * std::max(0.0, f * h - depth);
      mix[f] = l * l;
      c.mixing[f] = m.p.kappa * std::max(0.0, f * h - depth);  // without the log factor
    }
    c.displacement = depth;  // D at the top: the origin of the log law above the bed
  }
  const double wall_z0 = m.p.roughness_drag ? smooth_wall_z0(nu, c.wall_u_star, h) : m.d.z0;
  const double wall = std::pow(m.p.kappa / std::log(0.5 * h / wall_z0), 2);
  const double top_stress =
      rho * s.flow.u_star * s.flow.u_star;  // U* now (flow.start_shields ramps it)
  // velocity forcing: the clear-water log law's speed held at z = n h
  const bool by_velocity = m.p.velocity_forcing;
  const double top_speed = log_profile(n * h, s.flow.u_star, m.p.kappa, m.d.z0);
  const std::vector<double> u_old = c.u;
  std::vector<double> tau(n + 1), slope(n + 1), res(n), lo(n), di(n), up(n), du(n);
  // stresses and their derivatives d tau / d g at the faces for the current u
  auto stresses = [&](const std::vector<double>& u) {
    const double turb0 = wall * std::fabs(u[0]);
    if (turb0 > nu / (0.5 * h)) {
      tau[0] = rho * turb0 * u[0];
      slope[0] = 2 * rho * turb0 * 0.5 * h;  // in units of a gradient: u0 / (h/2)
    } else {
      tau[0] = rho * nu / (0.5 * h) * u[0];
      slope[0] = rho * nu;
    }
    for (int f = 1; f < n; ++f) {
      const double g = (u[f] - u[f - 1]) / h, turb = mix[f] * std::fabs(g);
      if (turb > nu) {
        tau[f] = rho * turb * g;
        slope[f] = 2 * rho * turb;
      } else {
        tau[f] = rho * nu * g;
        slope[f] = rho * nu;
      }
    }
    if (by_velocity) {  // as at the wall, over the half slice below z = n h
      const double g = (top_speed - u[n - 1]) / (0.5 * h), turb = mix[n] * std::fabs(g);
      tau[n] = rho * std::max(turb, nu) * g;
      slope[n] = turb > nu ? 2 * rho * turb : rho * nu;
    } else {
      tau[n] = top_stress;
      slope[n] = 0;
    }
  };
  auto residual = [&](const std::vector<double>& u) {
    stresses(u);
    double norm = 0;
    for (int k = 0; k < n; ++k) {
      res[k] = a[k] * (u[k] - u_old[k]) + c.drag[k] - (tau[k + 1] - tau[k]) / h;
      norm = std::max(norm, std::fabs(res[k]));
    }
    return norm;
  };
  double norm = residual(c.u);
  int it = 0;
  for (; it < 100; ++it) {
    // Jacobian: tau_f depends on u_f and u_{f-1} through g = (u_f - u_{f-1}) / h
    for (int k = 0; k < n; ++k) {
      const double below = k == 0 ? slope[0] / (0.5 * h) / h : slope[k] / (h * h);
      const double above = k + 1 < n ? slope[k + 1] / (h * h) : slope[n] / (0.5 * h) / h;
      di[k] = a[k] + below + above;
      lo[k] = k > 0 ? -slope[k] / (h * h) : 0.0;
      up[k] = k + 1 < n ? -slope[k + 1] / (h * h) : 0.0;
      du[k] = -res[k];
    }
    // Thomas algorithm (diagonally dominant)
    for (int k = 1; k < n; ++k) {
      const double q = lo[k] / di[k - 1];
      di[k] -= q * up[k - 1];
      du[k] -= q * du[k - 1];
    }
    du[n - 1] /= di[n - 1];
    for (int k = n - 2; k >= 0; --k) du[k] = (du[k] - up[k] * du[k + 1]) / di[k];
    double step = 0, scale = 0;
    for (int k = 0; k < n; ++k) {
      step = std::max(step, std::fabs(du[k]));
      scale = std::max(scale, std::fabs(c.u[k]));
    }
    // a damped step when the full one makes the residual worse (|g| g is not smooth at 0)
    std::vector<double> trial(n);
    double lambda = 1, trial_norm = 0;
    for (int half = 0; half < 30; ++half, lambda *= 0.5) {
      for (int k = 0; k < n; ++k) trial[k] = c.u[k] + lambda * du[k];
      trial_norm = residual(trial);
      if (trial_norm <= norm || half == 29) break;
    }
    c.u.swap(trial);
    norm = trial_norm;
    if (lambda * step <= 1e-13 * (1 + scale)) {
      ++it;
      break;
    }
  }
  stresses(c.u);
  c.stress = tau;
  // the turbulent part (the Reynolds stress the fluctuations are drawn from)
  c.reynolds.assign(n + 1, 0.0);
  {
    const double turb0 = wall * std::fabs(c.u[0]);
    if (turb0 > nu / (0.5 * h)) c.reynolds[0] = tau[0];
    for (int f = 1; f < n; ++f) {
      const double g = (c.u[f] - c.u[f - 1]) / h;
      if (mix[f] * std::fabs(g) > nu) c.reynolds[f] = tau[f];
    }
    c.reynolds[n] =
        by_velocity ? (mix[n] * std::fabs((top_speed - c.u[n - 1]) / (0.5 * h)) > nu ? tau[n] : 0.0)
                    : c.reynolds[n - 1];
  }
  c.wall_u_star = std::sqrt(std::fabs(tau[0]) / rho);
  c.roughness_stress = c.roughness_impulse / (interval * m.p.box_x * m.p.box_y);
  c.roughness_impulse = 0;
  std::fill(c.impulse.begin(), c.impulse.end(), 0.0);
  std::fill(c.volume.begin(), c.volume.end(), 0.0);
  std::fill(c.response.begin(), c.response.end(), 0.0);
  c.deposits = 0;
  ++c.solves;
  c.newton_iterations += it;
  return it;
}

void setup_fluid_column(const Model& m, State& s) {
  FluidColumn& c = s.column;
  const int n = static_cast<int>(s.phi.size());
  const double h = m.d.slice, dt = m.p.dt;
  c = FluidColumn{};
  c.slices = n;
  c.deposit_steps = std::max(1LL, std::llround(kDepositInterval / dt));
  c.solve_deposits = std::max(1LL, std::llround(m.p.fluid_interval / (c.deposit_steps * dt)));
  c.u.resize(n);
  for (int k = 0; k < n; ++k) c.u[k] = log_profile((k + 0.5) * h, s.flow.u_star, m.p.kappa, m.d.z0);
  c.impulse.assign(n, 0.0);
  c.volume.assign(n, 0.0);
  c.response.assign(n, 0.0);
  c.phi.assign(n, 0.0);
  c.drag.assign(n, 0.0);
  c.wall_u_star = s.flow.u_star;
  // the steady balance with the pebbles as they are: deposit their drag as one
  // second's impulse and solve without inertia until the speeds settle
  fill_drag_table(m, s);
  Pebbles& b = s.peb;
  for (int iteration = 0; iteration < 200; ++iteration) {
    for (int i = 0; i < b.n; ++i) {
      double c = 0;
      b.drag_x[i] = pebble_drag_x(m, s, i, &c, nullptr) / dt;
      b.drag_c[i] = c / dt;
    }
    deposit_drag(m, s, 1.0);
    const std::vector<double> before = c.u;
    solve_fluid(m, s, 1.0, false);
    fill_drag_table(m, s);
    double change = 0, scale = 0;
    for (int k = 0; k < n; ++k) {
      change = std::max(change, std::fabs(c.u[k] - before[k]));
      scale = std::max(scale, std::fabs(c.u[k]));
    }
    if (change <= 1e-12 * (1 + scale)) break;
  }
  // the start leaves no trace in the run's sums
  std::fill(b.drag_x.begin(), b.drag_x.end(), 0.0);
  std::fill(b.drag_c.begin(), b.drag_c.end(), 0.0);
  s.acc.drag_impulse = 0;
  c.phi_max_sum = 0;
  c.phi_max_count = 0;
  if (m.p.mixing_phi_max <= 0) {  // phi_m's running mean starts from the start's densest slice
    c.phi_max_sum = c.phi_m;
    c.phi_max_count = 1;
  }
  c.solves = 0;
  c.newton_iterations = 0;
}

void couple_fluid(const Model& m, State& s) {
  FluidColumn& c = s.column;
  if (++c.steps_since_deposit < c.deposit_steps) return;
  c.steps_since_deposit = 0;
  deposit_drag(m, s);
  if (c.deposits < c.solve_deposits) return;
  solve_fluid(m, s, c.deposits * c.deposit_steps * m.p.dt, m.p.fluid_inertia);
  fill_drag_table(m, s);
}

namespace {
class MomentumBalance final : public FluidModel {
 public:
  const char* name() const override { return "momentum_balance"; }
  const char* description() const override {
    return "default since the calibration of doc/model.md: a 1D fluid on the slices that loses the "
           "momentum the pebbles gain, with a mixing length kappa (z - D(z)); Duran et al. 2012, "
           "the "
           "physics the paper's rule simplifies, Sect. 2.3";
  }
  std::string check(const Params& p, const Derived& d) const override {
    if (d.z0 >= 0.5 * d.slice)
      return "flow.feedback = momentum_balance needs z0 below half a slice (the wall law's first "
             "node): "
             "lower flow.z0_over_radius or raise flow.slice_over_radius";
    if (p.fluid_interval < p.dt) return "flow.fluid_interval must be at least time.dt";
    return "";
  }
  std::string reading(const Params& p) const override {
    char phi_m[32], f[224];
    if (p.mixing_phi_max > 0)
      std::snprintf(phi_m, sizeof phi_m, "%.3g", p.mixing_phi_max);
    else
      std::snprintf(phi_m, sizeof phi_m, "the run's own");
    std::snprintf(f, sizeof f, " (%s, every %.3g s, phi_m %s%s%s%s)",
                  p.fluid_inertia ? "with inertia" : "steady", p.fluid_interval, phi_m,
                  p.velocity_forcing ? ", forced by velocity" : "",
                  p.roughness_drag ? ", roughness spheres dragged over a smooth plane" : "",
                  p.fluctuations ? ", turbulent fluctuations" : "");
    return FluidModel::reading(p) + f;
  }
  void prepare(const Model& m, State& s) const override { setup_fluid_column(m, s); }
  // may advance the fluid for the next step
  void after_forces(const Model& m, State& s) const override { couple_fluid(m, s); }
  // the column reads the new U* at its next solve
  void shear_velocity_changed(const Model&, State&) const override {}
  bool keeps_column() const override { return true; }
};
}  // namespace

const FluidModel& momentum_balance_model() {
  static const MomentumBalance model;
  return model;
}

}  // namespace bedload
