// The momentum-balance fluid (flow.feedback = momentum_balance) against
// closed forms: the log law in clear water, a fixed packed bed, the stress
// identity, exact momentum exchange, a bounded fluid in a thick moving bed,
// and the momentum budget every feedback records.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>

#include "physics/fluid_models/momentum_balance.hpp"
#include "run/run.hpp"
#include "scene_builder.hpp"

using namespace bedload;
using namespace bedload::test;
using nlohmann::json;

namespace {
constexpr double kPi = 3.14159265358979323846;

// the paper's water and flow, no pebbles unless placed
Params flow_params(json extra = json::object()) {
  json in = {{"fluid.density", 1000.0},
             {"fluid.viscosity", 1e-3},
             {"gravity", 9.8},
             {"flow.shields", 0.083},
             {"flow.feedback", "momentum_balance"}};
  for (auto it = extra.begin(); it != extra.end(); ++it) in[it.key()] = it.value();
  return vacuum_params(in);
}

// the column's fluid speeds against the log law at the slice centres
double worst_log_law_error(const Model& m, const State& s) {
  double worst = 0;
  for (int k = 0; k < s.column.slices; ++k)
    worst = std::max(worst, std::fabs(s.column.u[k] - log_profile((k + 0.5) * m.d.slice, m.d.u_star,
                                                                  m.p.kappa, m.d.z0)));
  return worst;
}

// pebbles held in place (never integrated): every interval, their drag at
// rest is deposited and the fluid solved, until the speeds stop changing
void settle_fluid_over_fixed_pebbles(const Model& m, State& s, double interval, bool inertia,
                                     int intervals) {
  for (int it = 0; it < intervals; ++it) {
    const std::vector<double> before = s.column.u;
    for (int i = 0; i < s.peb.n; ++i) {
      const double ux = s.flow.at(s.peb.z[i]);  // pebble at rest: U = V_f
      s.peb.drag_c[i] = (m.drag.stokes + m.drag.newton * std::fabs(ux)) * interval / m.p.dt;
      s.peb.drag_x[i] = s.peb.drag_c[i] * ux;
    }
    deposit_drag(m, s);
    solve_fluid(m, s, interval, inertia);
    fill_drag_table(m, s);
    double change = 0;
    for (int k = 0; k < s.column.slices; ++k)
      change = std::max(change, std::fabs(s.column.u[k] - before[k]));
    if (change < 1e-12) return;
  }
  ADD_FAILURE() << "the fluid over a fixed bed did not settle in " << intervals << " intervals";
}

// a packed bed: square layers of touching pebbles, centres at R, 3R, 5R (top at 6R)
std::vector<Body> packed_bed(const Params& p, int layers) {
  std::vector<Body> bed;
  const double r = p.radius, a = 2 * r;
  for (int l = 0; l < layers; ++l)
    for (int i = 0; i < static_cast<int>(p.box_x / a); ++i)
      for (int j = 0; j < static_cast<int>(p.box_y / a); ++j)
        bed.push_back({(i + 0.5) * a, (j + 0.5) * a, r + l * a});
  return bed;
}
}  // namespace

TEST(MomentumBalance, VolumeSharesAreTheExactCapVolumesAndAddUpToOne) {
  const double r = 0.05, h = r / 3.5;
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> centre(-0.01, 0.3);
  for (int trial = 0; trial < 200; ++trial) {
    const double c = centre(rng);
    double w[64];
    int count = 0;
    const int k0 = volume_shares(c, r, h, 40, w, &count);
    double sum = 0;
    for (int q = 0; q < count; ++q) {
      sum += w[q];
      // the slab's share by direct quadrature of the cross-section pi (r^2 - (z - c)^2)
      const int k = k0 + q;
      const double lo = q == 0 ? c - r : std::max(k * h, c - r),
                   hi = q == count - 1 ? c + r : std::min((k + 1) * h, c + r);
      double v = 0;
      const int n = 2000;
      for (int i = 0; i < n; ++i) {
        const double z = lo + (i + 0.5) * (hi - lo) / n;
        v += kPi * std::max(0.0, r * r - (z - c) * (z - c)) * (hi - lo) / n;
      }
      EXPECT_NEAR(w[q], v / (4.0 / 3.0 * kPi * r * r * r), 2e-6) << "c = " << c << ", slice " << k;
    }
    EXPECT_NEAR(sum, 1.0, 1e-14);
  }
}

TEST(MomentumBalance, ClearWaterIsTheLogLawAtEverySliceCentre) {
  for (bool inertia : {true, false}) {
    const Model m = model_of(flow_params({{"flow.fluid_inertia", inertia}}));
    State s = custom_state(m, {});
    EXPECT_LT(worst_log_law_error(m, s), 1e-12) << "after the steady start";
    for (int k = 0; k < 5; ++k) solve_fluid(m, s, 0.01, inertia);
    EXPECT_LT(worst_log_law_error(m, s), 1e-12) << "after five solves, inertia " << inertia;
    // the stress is rho U*^2 at every face, the wall included
    const double top = 1000 * m.d.u_star * m.d.u_star;
    for (double tau : s.column.stress) EXPECT_NEAR(tau, top, 1e-9 * top);
  }
}

TEST(MomentumBalance, FixedPackedBedStopsTheFluidInsideAndCarriesTheLogLawAbove) {
  for (bool inertia : {false, true}) {
    const Model m = model_of(flow_params({{"flow.fluid_inertia", inertia}, {"box.height_z", 1.0}}));
    const std::vector<Body> bed = packed_bed(m.p, 3);
    State s = custom_state(m, bed);
    settle_fluid_over_fixed_pebbles(m, s, 0.01, inertia, inertia ? 30000 : 100);
    const double r = m.p.radius, h = m.d.slice, top = 6 * r, u_star = m.d.u_star;
    const double tau_top = 1000 * u_star * u_star;
    // inside the bed, below the top layer's centres: the fluid is all but at rest
    for (int k = 0; (k + 1) * h <= 5 * r; ++k)
      EXPECT_LT(std::fabs(s.column.u[k]), 0.05 * u_star) << "slice " << k;
    // steady: the stress at the wall plus the drag carried equals rho U*^2
    double drag = 0;
    for (int k = 0; k < s.column.slices; ++k) drag += s.column.drag[k] * h;
    EXPECT_NEAR(s.column.stress[0] + drag, tau_top, 1e-6 * tau_top) << "inertia " << inertia;
    // above the bed the stress is the fluid's alone and the law is logarithmic,
    // u = (U*/kappa) ln((z - d)/z0'): find d by the best straight line in ln(z - d)
    int k_lo = static_cast<int>((top + 2 * r) / h), k_hi = static_cast<int>(0.6 / h);
    for (int k = k_lo; k <= k_hi; ++k) EXPECT_NEAR(s.column.stress[k], tau_top, 1e-6 * tau_top);
    double best_d = 0, best_rms = 1e300, best_slope = 0;
    for (double d = 0; d < top + 0.5 * r; d += 0.001) {
      double sx = 0, sy = 0, sxx = 0, sxy = 0;
      const int n = k_hi - k_lo + 1;
      for (int k = k_lo; k <= k_hi; ++k) {
        const double x = std::log((k + 0.5) * h - d), y = s.column.u[k];
        sx += x, sy += y, sxx += x * x, sxy += x * y;
      }
      const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx), icpt = (sy - slope * sx) / n;
      double rms = 0;
      for (int k = k_lo; k <= k_hi; ++k)
        rms += std::pow(s.column.u[k] - icpt - slope * std::log((k + 0.5) * h - d), 2);
      if (rms < best_rms) best_rms = rms, best_d = d, best_slope = slope;
    }
    std::printf(
        "inertia %d: log-law origin d = %.3f m (bed top %.3f m), slope %.4f (U*/kappa %.4f), u at "
        "top+R %.3f m/s\n",
        inertia, best_d, top, best_slope, u_star / m.p.kappa,
        s.column.u[static_cast<int>((top + r) / h)]);
    EXPECT_NEAR(best_slope, u_star / m.p.kappa, 0.01 * u_star / m.p.kappa);
    // the closed form of the origin (Jackson 1981, doi:10.1017/S0022112081002279): the
    // height at which the bed's drag acts, its centroid sum z f dz / sum f dz. The fit
    // (1 mm steps, slices R/3.5) finds it within 0.1 R; drag spread a slice too high
    // or too low moves either by 0.29 R
    double moment = 0, total = 0;
    for (int k = 0; k < s.column.slices; ++k)
      moment += s.column.drag[k] * (k + 0.5) * h, total += s.column.drag[k];
    const double d_jackson = moment / total;
    EXPECT_NEAR(best_d, d_jackson, 0.1 * r) << "inertia " << inertia;
    EXPECT_LT(best_d, top);
  }
}

TEST(MomentumBalance, SteadyStateDoesNotDependOnTheFluidInterval) {
  const Model m = model_of(flow_params({{"flow.fluid_inertia", false}, {"box.height_z", 1.0}}));
  const std::vector<Body> bed = packed_bed(m.p, 2);
  State a = custom_state(m, bed), b = custom_state(m, bed);
  settle_fluid_over_fixed_pebbles(m, a, 0.01, false, 100);
  settle_fluid_over_fixed_pebbles(m, b, 0.005, false, 100);
  for (int k = 0; k < a.column.slices; ++k)
    EXPECT_NEAR(a.column.u[k], b.column.u[k], 1e-9) << "slice " << k;
}

TEST(MomentumBalance, TheFluidLosesExactlyTheMomentumThePebblesGain) {
  const Model m = model_of(flow_params());
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> x(0, 2), y(0, 1), z(0.0, 1.9);
  std::vector<Body> pebbles;
  for (int i = 0; i < 300; ++i) pebbles.push_back({x(rng), y(rng), z(rng)});
  pebbles.push_back({0.3, 0.3, 0.001});  // below z0, partly below z = 0
  pebbles.push_back({2.0, 1.0, 0.5});    // on the periodic boundary
  State s = custom_state(m, pebbles);
  std::uniform_real_distribution<double> force(-5, 20);
  double given = 0;
  for (int i = 0; i < s.peb.n; ++i) {
    s.peb.drag_x[i] = force(rng);
    given += s.peb.drag_x[i] * m.p.dt;
  }
  std::fill(s.column.impulse.begin(), s.column.impulse.end(), 0.0);
  std::fill(s.column.volume.begin(), s.column.volume.end(), 0.0);
  const double acc_before = s.acc.drag_impulse;
  deposit_drag(m, s);
  double spread = 0, volume = 0;
  for (int k = 0; k < s.column.slices; ++k)
    spread += s.column.impulse[k], volume += s.column.volume[k];
  EXPECT_NEAR(spread, given, 1e-13 * std::fabs(given));
  EXPECT_NEAR(s.acc.drag_impulse - acc_before, given, 1e-13 * std::fabs(given));
  EXPECT_NEAR(volume, s.peb.n * 4.0 / 3.0 * kPi * std::pow(m.p.radius, 3), 1e-12);
  for (int i = 0; i < s.peb.n; ++i) EXPECT_EQ(s.peb.drag_x[i], 0.0);
}

TEST(MomentumBalance, TheBudgetIsTheMomentumTheDragGaveAPebble) {
  // one pebble falling through the flow, touching nothing: the drag is its
  // only x force, so the budget's impulse is m (v_x(T) - v_x(0)) (to the
  // half step at Verlet's ends)
  for (const char* feedback : {"two_region", "momentum_balance", "none"}) {
    Params p = flow_params({{"flow.feedback", feedback},
                            {"time.dt", 1e-5},
                            {"output.window", 0.05},
                            {"time.duration", 0.3},
                            {"time.transient", 0.0}});
    const Model m = model_of(p);
    State s = custom_state(m, {{1.0, 0.5, 1.8}});
    Recorder rec = make_recorder(m, s);
    const double v0 = s.peb.vx[0];
    while (s.step < 30000) {
      advance(m, s, rec.next_window_step - s.step);
      record(m, s, rec);
    }
    double budget = 0;
    for (double b : rec.series[Series::drag_budget]) budget += b;
    const double tau = 1000 * m.d.u_star * m.d.u_star, area = p.box_x * p.box_y;
    const double from_budget = budget * tau * area * p.window;
    const double gained = m.d.mass * (s.peb.vx[0] - v0);
    // momentum_balance holds back the impulse since its last deposit (at most 1e-4 s of drag)
    const double held = s.peb.drag_x[0] * p.dt;
    EXPECT_NEAR(from_budget + held, gained, 2e-4 * gained) << feedback;
    EXPECT_GT(gained, 1.0) << "the flow accelerated the pebble";
    EXPECT_GT(s.peb.z[0], 2 * m.p.radius) << "it never reached the bed";
  }
}

TEST(MomentumBalance, AThickMovingBedKeepsItsFluidBoundedAndItsStressBalanced) {
  // sigma = 4 (1019 pebbles) at Theta = 0.083: the bed falls, packs and is eroded
  for (bool inertia : {false, true}) {
    Params p = flow_params({{"fluid.viscosity", 1e-3},
                            {"sediment.count", -1},
                            {"sediment.sigma", 4.0},
                            {"bedrock.chi", 0.36},
                            {"time.dt", 5e-6},
                            {"time.duration", 1.2},
                            {"time.transient", 0.6},
                            {"flow.fluid_inertia", inertia},
                            {"output.snapshot_interval", 0.0}});
    RunOptions opt;
    const RunResult r = run_simulation(p, opt);
    ASSERT_EQ(r.status, "completed");
    const double u_max = log_profile(p.box_z, r.model.d.u_star, p.kappa, r.model.d.z0);
    for (double u : r.state.column.u) {
      EXPECT_GT(u, -0.05 * r.model.d.u_star) << "inertia " << inertia;
      EXPECT_LT(u, 1.2 * u_max) << "inertia " << inertia;
    }
    const auto& w = r.recorder.series;
    for (size_t i = 0; i < w.t_end.size(); ++i)
      EXPECT_GT(w[Series::bed_fluid_stress][i], -0.01) << "window " << i;
    // the column is recorded at every window's end
    EXPECT_EQ(w.fluid_u.size(), w.t_end.size() * r.state.column.u.size());
    EXPECT_EQ(w.fluid_stress.size(), w.t_end.size() * (r.state.column.u.size() + 1));
    if (!inertia) {
      // the steady balance: grains and wall carry rho U*^2 (window means of a statistically steady
      // bed)
      double sum = 0;
      int n = 0;
      for (size_t i = w.t_end.size() / 2; i < w.t_end.size(); ++i)
        sum += w[Series::drag_budget][i] + w[Series::bed_fluid_stress][i], ++n;
      // 1 in the mean, within three standard errors of the windows' mean (measured:
      // 0.987, standard error 0.0074 over 6 windows); the old bound, 5 %, let a
      // drag or a wall stress short by 4 % pass
      double sq = 0;
      for (size_t i = w.t_end.size() / 2; i < w.t_end.size(); ++i)
        sq += std::pow(w[Series::drag_budget][i] + w[Series::bed_fluid_stress][i] - sum / n, 2);
      const double se = std::sqrt(sq / (n - 1) / n);
      EXPECT_NEAR(sum / n, 1.0, 3 * se) << "standard error " << se;
    }
  }
}
