// The flow's options beyond the mean drag, each against a closed form:
// velocity forcing (flow.forcing), lift (flow.lift_coefficient), turbulent
// fluctuations (flow.fluctuations), the roughness spheres' drag
// (flow.roughness_drag), a scattered partial layer (sediment.partial_layer) and a stress known
// to a factor (flow.stress_scale).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/body_forces.hpp"
#include "physics/flow_extras.hpp"
#include "physics/fluid_models/momentum_balance.hpp"
#include "run/run.hpp"
#include "scene_builder.hpp"
#include "setup/scene.hpp"

using namespace bedload;
using namespace bedload::test;
using nlohmann::json;

namespace {
constexpr double kPi = 3.14159265358979323846;

// the paper's water and flow under the momentum balance, no pebbles unless placed
Params column_params(json extra = json::object()) {
  json in = {{"fluid.density", 1000.0},
             {"fluid.viscosity", 1e-3},
             {"gravity", 9.8},
             {"flow.shields", 0.083},
             {"flow.feedback", "momentum_balance"},
             {"box.height_z", 1.0}};
  for (auto it = extra.begin(); it != extra.end(); ++it) in[it.key()] = it.value();
  return vacuum_params(in);
}

double worst_log_law_error(const Model& m, const State& s) {
  double worst = 0;
  for (int k = 0; k < s.column.slices; ++k)
    worst = std::max(worst, std::fabs(s.column.u[k] - log_profile((k + 0.5) * m.d.slice, m.d.u_star,
                                                                  m.p.kappa, m.d.z0)));
  return worst;
}

// pebbles held at rest: their drag deposited and the fluid solved until it settles
void settle_over_fixed_pebbles(const Model& m, State& s) {
  for (int it = 0; it < 200; ++it) {
    const std::vector<double> before = s.column.u;
    for (int i = 0; i < s.peb.n; ++i) {
      const double ux = s.flow.at(s.peb.z[i]);
      s.peb.drag_c[i] = (m.drag.stokes + m.drag.newton * std::fabs(ux)) * 1.0 / m.p.dt;
      s.peb.drag_x[i] = s.peb.drag_c[i] * ux;
    }
    deposit_drag(m, s, 1.0);  // one second's impulse, the roughness spheres' too
    solve_fluid(m, s, 1.0, false);
    fill_drag_table(m, s);
    double change = 0;
    for (int k = 0; k < s.column.slices; ++k)
      change = std::max(change, std::fabs(s.column.u[k] - before[k]));
    if (change < 1e-12) return;
  }
  ADD_FAILURE() << "the fluid over a fixed bed did not settle";
}

// square layers of touching pebbles, centres at R, 3R, 5R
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

TEST(VelocityForcing, ClearWaterIsTheLogLawAndTakesRhoUStarSquared) {
  const Model m = model_of(column_params({{"flow.forcing", "velocity"}}));
  State s = custom_state(m, {});
  EXPECT_LT(worst_log_law_error(m, s), 1e-12) << "after the steady start";
  for (int k = 0; k < 5; ++k) solve_fluid(m, s, 0.01, false);
  EXPECT_LT(worst_log_law_error(m, s), 1e-12) << "after five solves";
  const double tau = 1000 * m.d.u_star * m.d.u_star;
  for (double t : s.column.stress) EXPECT_NEAR(t, tau, 1e-9 * tau);
}

// flow.stress_scale f: the flow acts at Theta f, the scene keeps its nominal Theta. The clear
// water column takes rho U*^2 = f times the stress of the nominal Theta at every face, and the
// log law's speeds grow by sqrt(f); the factor 1 is the unscaled model bit for bit.
TEST(StressScale, TheFlowActsAtThetaTimesTheFactor) {
  const Model nominal = model_of(column_params());
  const Model scaled = model_of(column_params({{"flow.stress_scale", 1.21}}));
  const Model unit = model_of(column_params({{"flow.stress_scale", 1.0}}));
  EXPECT_EQ(unit.d.u_star, nominal.d.u_star);
  EXPECT_DOUBLE_EQ(scaled.p.shields, nominal.p.shields);
  EXPECT_NEAR(scaled.d.u_star, 1.1 * nominal.d.u_star, 1e-12 * nominal.d.u_star);
  State s = custom_state(scaled, {});
  for (int k = 0; k < 5; ++k) solve_fluid(scaled, s, 0.01, false);
  const double tau = 1.21 * 1000 * nominal.d.u_star * nominal.d.u_star;
  for (double t : s.column.stress) EXPECT_NEAR(t, tau, 1e-9 * tau);
  State s0 = custom_state(nominal, {});
  for (int k = 0; k < s.column.slices; ++k)
    EXPECT_NEAR(s.column.u[k], 1.1 * s0.column.u[k], 1e-9 * s0.column.u[k]) << "slice " << k;
}

// Over a fixed packed bed the stress-forced column gives the bed's log law,
// u = (u_b/kappa) ln((z - d)/z0'), with u_b = U*. Under velocity forcing the
// same bed (drag nearly quadratic: the law keeps d and z0') must hold the
// clear-water speed at the top, so its stress is the closed form
// rho (kappa u_top / ln((H - d)/z0'))^2. A packed bed raises the origin and,
// to the mixing length, is smoother than the bedrock: the stress falls.
TEST(VelocityForcing, OverAFixedPackedBedTheTopSpeedHoldsAndTheStressIsTheDisplacedLogLaws) {
  const Model ms = model_of(column_params());
  const Model mv = model_of(column_params({{"flow.forcing", "velocity"}}));
  const std::vector<Body> bed = packed_bed(ms.p, 3);
  State ss = custom_state(ms, bed), sv = custom_state(mv, bed);
  settle_over_fixed_pebbles(ms, ss);
  settle_over_fixed_pebbles(mv, sv);
  const int n = ss.column.slices;
  const double h = ms.d.slice, top = n * h, kappa = ms.p.kappa, u_star = ms.d.u_star;
  // the bed's origin (the drag centroid, Jackson 1981) and roughness from the stress-forced column
  double moment = 0, total = 0;
  for (int k = 0; k < n; ++k)
    moment += ss.column.drag[k] * (k + 0.5) * h, total += ss.column.drag[k];
  const double d = moment / total;
  const double z_last = (n - 0.5) * h;
  const double z0b = (z_last - d) * std::exp(-kappa * ss.column.u[n - 1] / u_star);
  const double u_top = log_profile(top, u_star, kappa, ms.d.z0);
  const double tau_closed = 1000 * std::pow(kappa * u_top / std::log((top - d) / z0b), 2);
  const double tau_top = sv.column.stress[n];
  std::printf("d = %.4f m, z0' = %.3g m; stress %.2f Pa (closed form %.2f, rho U*^2 %.2f)\n", d,
              z0b, tau_top, tau_closed, 1000 * u_star * u_star);
  EXPECT_NEAR(tau_top, tau_closed, 0.01 * tau_closed);
  // the speed held at the top: the last centre's speed is the bed's law there
  const double u_b = std::sqrt(tau_top / 1000);
  EXPECT_NEAR(sv.column.u[n - 1], u_b / kappa * std::log((z_last - d) / z0b), 0.01 * u_top);
  // steady: the stress at the wall plus the bed's drag is the top stress
  double drag = 0;
  for (int k = 0; k < n; ++k) drag += sv.column.drag[k] * h;
  EXPECT_NEAR(sv.column.stress[0] + drag, tau_top, 1e-6 * tau_top);
}

// Sparse pebbles resting on the plane add drag near the bed: held at the top
// speed, the column takes more than rho U*^2 (stress forcing: exactly that).
TEST(VelocityForcing, SparseRestingPebblesRaiseTheStressTheBedTakes) {
  const Model ms = model_of(column_params());
  const Model mv = model_of(column_params({{"flow.forcing", "velocity"}}));
  std::vector<Body> sparse;
  const double r = ms.p.radius;
  for (int i = 0; i < 5; ++i)
    for (int j = 0; j < 3; ++j) sparse.push_back({(i + 0.5) * 0.4, (j + 0.5) * 0.333, r});
  State ss = custom_state(ms, sparse), sv = custom_state(mv, sparse);
  settle_over_fixed_pebbles(ms, ss);
  settle_over_fixed_pebbles(mv, sv);
  const int n = ss.column.slices;
  const double tau = 1000 * ms.d.u_star * ms.d.u_star;
  EXPECT_NEAR(ss.column.stress[n], tau, 1e-9 * tau);
  EXPECT_GT(sv.column.stress[n], 1.02 * tau);
  std::printf("velocity forcing: the bed takes %.3f rho U*^2\n", sv.column.stress[n] / tau);
  // the top holds the clear-water speed, so the last centre stays near the clear-water law
  const double clear = log_profile((n - 0.5) * ms.d.slice, ms.d.u_star, ms.p.kappa, ms.d.z0);
  EXPECT_NEAR(sv.column.u[n - 1], clear, 0.005 * clear);
  EXPECT_LT(ss.column.u[n - 1], 0.97 * clear) << "stress forcing: the pebbles slow the column";
}

TEST(VelocityForcing, ColumnlessModelsRefuseIt) {
  const Params p = vacuum_params({{"flow.feedback", "two_region"}, {"flow.forcing", "velocity"}});
  EXPECT_THROW(check_consistency(p, derive(p), "test"), ManifestError);
}

// Lift on a pebble at rest in the paper's log law (the two-region rule in
// clear water: V_f is the log law itself): the closed form
// 1/2 rho C_L pi R^2 (U*/kappa)^2 (ln^2((z + R)/z0) - ln^2((z - R)/z0)).
TEST(Lift, APebbleAtRestInTheLogLawTakesTheClosedForm) {
  for (double z : {0.06, 0.1, 0.3}) {
    const Params p = vacuum_params({{"fluid.density", 1000.0},
                                    {"fluid.viscosity", 1e-3},
                                    {"flow.shields", 0.083},
                                    {"flow.feedback", "two_region"},
                                    {"flow.lift_coefficient", 0.2}});
    const Model m = model_of(p);
    const Model m0 = model_of(vacuum_params({{"fluid.density", 1000.0},
                                             {"fluid.viscosity", 1e-3},
                                             {"flow.shields", 0.083},
                                             {"flow.feedback", "two_region"}}));
    State s = custom_state(m, {{0.5, 0.5, z}}), s0 = custom_state(m0, {{0.5, 0.5, z}});
    const double r = p.radius, k = m.p.kappa, z0 = m.d.z0, u = m.d.u_star / k;
    const double closed =
        0.5 * 1000 * 0.2 * kPi * r * r * u * u *
        (std::pow(std::log((z + r) / z0), 2) - std::pow(std::log((z - r) / z0), 2));
    const double lift = s.peb.fz[0] - s0.peb.fz[0];
    EXPECT_NEAR(lift, closed, 1e-4 * closed) << "z = " << z;
    EXPECT_EQ(s.peb.fx[0], s0.peb.fx[0])
        << "lift is vertical: the drag and the budget are untouched";
  }
}

// Under the momentum balance in clear water the column is the log law at the
// slice centres; between them the point speed is interpolated in ln z
TEST(Lift, UnderTheColumnThePointSpeedFollowsTheLogLaw) {
  const Model m = model_of(column_params({{"flow.lift_coefficient", 0.2}}));
  State s = custom_state(m, {});
  for (double z = 0.004; z < 0.9; z *= 1.37) {
    const double law = log_profile(z, m.d.u_star, m.p.kappa, m.d.z0);
    EXPECT_NEAR(point_speed(m, s, z), law, 1e-9 * law) << "z = " << z;
  }
  EXPECT_EQ(point_speed(m, s, 0.5 * m.d.z0), 0.0) << "below z0";
}

// The eddies of one pebble held at a height: their sampled moments are the
// prescription (<w'^2> = u_R^2, <u'^2> = 2 u_R^2, -<u'w'> = u_R^2, u_R^2 the
// column's Reynolds stress there over rho), each lasts 0.33 l / u_R with l
// the mixing length there, and the same seed gives the same eddies.
TEST(Fluctuations, TheEddiesHaveThePrescribedMomentsAndLifetime) {
  const Model m = model_of(column_params({{"flow.fluctuations", true}, {"seed", 7}}));
  const double z = 0.3;
  State s = custom_state(m, {{0.5, 0.5, z}});
  // the column's Reynolds stress and mixing length at z (faces at k h, linear between)
  const double x = z / m.d.slice, t = x - std::floor(x);
  const size_t f = static_cast<size_t>(x);
  const double stress =
      s.column.reynolds[f] + t * (s.column.reynolds[f + 1] - s.column.reynolds[f]);
  const double mixing = s.column.mixing[f] + t * (s.column.mixing[f + 1] - s.column.mixing[f]);
  const double u_r2 = stress / 1000;
  EXPECT_NEAR(mixing, m.p.kappa * z, 1e-3 * mixing) << "one pebble barely moves the origin";
  double sx = 0, sz = 0, sxz = 0, sy = 0;
  int draws = 0;
  double last = s.eddies.until[0];
  std::vector<double> lives;
  const double dt = 1e-3;
  for (int k = 0; k < 4000000 && draws < 20000; ++k) {
    s.time += dt;
    flow_extra_forces(m, s);
    if (s.eddies.until[0] != last) {
      lives.push_back(s.eddies.until[0] - s.time);
      last = s.eddies.until[0];
      const double ux = s.eddies.ux[0], uy = s.eddies.uy[0], uz = s.eddies.uz[0];
      sx += ux * ux, sy += uy * uy, sz += uz * uz, sxz += ux * uz;
      ++draws;
    }
  }
  ASSERT_EQ(draws, 20000);
  // 4 standard errors of a variance estimate: sqrt(2/n) relative (Gaussian)
  const double tol = 4 * std::sqrt(2.0 / draws);
  EXPECT_NEAR(sz / draws / u_r2, 1.0, tol);
  EXPECT_NEAR(sy / draws / u_r2, 1.0, tol);
  EXPECT_NEAR(sx / draws / u_r2, 2.0, 2 * tol);
  EXPECT_NEAR(-sxz / draws / u_r2, 1.0, 2 * tol);
  const double expected = 0.33 * mixing / std::sqrt(u_r2);
  for (double l : lives) EXPECT_NEAR(l, expected, 1e-3 * expected);
  // the same seed, the same eddies
  State again = custom_state(m, {{0.5, 0.5, z}});
  again.time += dt;
  flow_extra_forces(m, again);
  State first = custom_state(m, {{0.5, 0.5, z}});
  first.time += dt;
  flow_extra_forces(m, first);
  EXPECT_EQ(again.eddies.ux[0], first.eddies.ux[0]);
  EXPECT_EQ(again.eddies.uz[0], first.eddies.uz[0]);
}

// The drag an eddy adds is the pebble's own: the impulse deposited in the
// fluid equals the sum of the pebbles' x force over the steps (3 ms of fall
// from 0.2 m and more: no contacts), to round-off.
TEST(Fluctuations, TheFluidLosesExactlyTheDragThePebblesFeel) {
  const Model m = model_of(column_params({{"flow.fluctuations", true}}));
  State s = custom_state(m, {{0.5, 0.5, 0.3}, {1.2, 0.4, 0.5}, {0.3, 0.8, 0.2}});
  double impulse = 0;
  for (int k = 0; k < 3000; ++k) {
    step(m, s);
    for (int i = 0; i < s.peb.n; ++i) impulse += s.peb.fx[i] * m.p.dt;
  }
  // the drag summed since the last deposit is still with the pebbles
  double pending = 0;
  for (int i = 0; i < s.peb.n; ++i) pending += s.peb.drag_x[i] * m.p.dt;
  EXPECT_NEAR(s.acc.drag_impulse + pending, impulse, 1e-9 * std::fabs(impulse));
  double eddies = 0;
  for (int i = 0; i < s.peb.n; ++i) eddies += std::fabs(s.eddies.ux[i]);
  EXPECT_GT(eddies, 0) << "the pebbles felt eddies";
}

TEST(Fluctuations, ColumnlessModelsRefuseThem) {
  const Params p = vacuum_params({{"flow.feedback", "two_region"}, {"flow.fluctuations", true}});
  EXPECT_THROW(check_consistency(p, derive(p), "test"), ManifestError);
}

// A partial top layer: in order it fills the box from x = 0 as one block;
// scattered, its sites spread over the whole length, from the seed.
TEST(PartialLayer, ScatteredSitesSpreadOverTheBoxFromTheSeed) {
  auto layer_x = [](const std::string& mode, int seed) {
    const Params p = vacuum_params({{"sediment.count", 0},
                                    {"bedrock.chi", 0.3},
                                    {"seed", seed},
                                    {"sediment.partial_layer", mode}});
    Params q = p;
    const int per_layer = 19 * 9;  // floor(2 / 2.02 R) x floor(1 / 2.02 R)
    q.pebble_count = per_layer + per_layer / 3;
    Derived d = derive(q);
    Rng rng(q.seed);
    const Bedrock bed = place_bedrock(q, d, rng);
    const Pebbles peb = place_pebbles(q, d, bed, rng);
    EXPECT_EQ(peb.n, q.pebble_count);
    double top = 0;
    for (int i = 0; i < peb.n; ++i) top = std::max(top, peb.z[i]);
    std::vector<double> xs;
    for (int i = 0; i < peb.n; ++i)
      if (peb.z[i] == top) xs.push_back(peb.x[i]);
    // no two pebbles closer than the lattice allows
    for (int i = 0; i < peb.n; ++i)
      for (int j = i + 1; j < peb.n; ++j) {
        const double dx = peb.x[i] - peb.x[j], dy = peb.y[i] - peb.y[j], dz = peb.z[i] - peb.z[j];
        EXPECT_GE(dx * dx + dy * dy + dz * dz, 4 * q.radius * q.radius * 0.999);
      }
    return xs;
  };
  auto quarters = [](const std::vector<double>& xs) {
    std::vector<int> q(4, 0);
    for (double x : xs) ++q[std::min(3, static_cast<int>(x / 0.5))];
    return q;
  };
  const auto block = layer_x("block", 1);
  const double fill = block.size() / (19.0 * 9.0);
  ASSERT_LT(fill, 0.75) << "the top layer is partial";
  for (double x : block)
    EXPECT_LT(x, (fill + 0.06) * 2.0) << "in order, the partial layer is a block from x = 0";
  const auto a = layer_x("scattered", 1), b = layer_x("scattered", 1), c = layer_x("scattered", 2);
  EXPECT_EQ(a, b) << "the same seed, the same sites";
  EXPECT_NE(a, c);
  for (int n : quarters(a)) EXPECT_GT(n, 0.12 * a.size()) << "every quarter of x holds a share";
}

namespace {
// clear water over the roughness spheres alone (flow.roughness_drag), settled:
// the log law's origin d and roughness z0' fitted above the spheres, and the
// bedrock's share of the stress with `pebbles` resting on top
struct RoughnessLaw {
  double d, z0, slope_error, bed_share;
};
RoughnessLaw roughness_law(double chi, double h_b, const std::vector<Body>& pebbles = {}) {
  const Params p = column_params(
      {{"flow.roughness_drag", true}, {"bedrock.chi", chi}, {"bedrock.height", h_b}, {"seed", 3}});
  const Model m = model_of(p);
  Derived d = derive(p);
  Rng rng(p.seed);
  const Bedrock bed = place_bedrock(p, d, rng);
  std::vector<Body> spheres;
  for (int k = 0; k < bed.n; ++k) spheres.push_back({bed.x[k], bed.y[k], bed.z[k]});
  State s = custom_state(m, pebbles, spheres);
  settle_over_fixed_pebbles(m, s);
  const double h = m.d.slice, u_star = m.d.u_star, kappa = m.p.kappa, tau = 1000 * u_star * u_star;
  const int k_lo = static_cast<int>((h_b + 4 * p.radius) / h), k_hi = static_cast<int>(0.6 / h);
  RoughnessLaw out{0, 0, 1e300, (s.column.stress[0] + s.column.roughness_stress) / tau};
  if (!pebbles.empty()) return out;
  double best_rms = 1e300;
  for (double dd = 0; dd < h_b + p.radius; dd += 0.0005) {
    // u = (U*/kappa) ln((z - d)/z0): with the slope fixed at U*/kappa, z0 from the mean
    double mean = 0;
    for (int k = k_lo; k <= k_hi; ++k)
      mean += std::log((k + 0.5) * h - dd) - kappa * s.column.u[k] / u_star;
    mean /= k_hi - k_lo + 1;
    double rms = 0;
    for (int k = k_lo; k <= k_hi; ++k)
      rms += std::pow(s.column.u[k] - u_star / kappa * (std::log((k + 0.5) * h - dd) - mean), 2);
    if (rms < best_rms) best_rms = rms, out.d = dd, out.z0 = std::exp(mean);
  }
  out.slope_error = std::sqrt(best_rms / (k_hi - k_lo + 1)) / (u_star / kappa);
  return out;
}
}  // namespace

// The roughness spheres as drag elements: above them the clear-water flow is
// a log law of slope U*/kappa whose origin and z0 follow chi and h_b; with
// pebbles resting on the bed, the bedrock's share of the stress rises with
// h_b, and with chi up to the default (doc/model.md gives the numbers: z0 at
// the defaults is about R/120, not the paper's R/15).
TEST(RoughnessDrag, TheLogLawAboveTheSpheresFollowsChiAndHb) {
  const double r = 0.05;
  const RoughnessLaw base = roughness_law(0.36, 0.04);
  const RoughnessLaw sparse = roughness_law(0.08, 0.04), dense = roughness_law(0.52, 0.04);
  const RoughnessLaw low = roughness_law(0.36, 0.02), high = roughness_law(0.36, 0.08);
  for (const auto& [name, law] : {std::pair{"defaults", base},
                                  {"chi 0.08", sparse},
                                  {"chi 0.52", dense},
                                  {"h_b 0.02", low},
                                  {"h_b 0.08", high}})
    std::printf("%-9s d = %.4f m, z0 = %.5f m (R/15 = %.5f), misfit %.4f U*/kappa\n", name, law.d,
                law.z0, r / 15, law.slope_error);
  for (const RoughnessLaw& law : {base, sparse, dense, low, high})
    EXPECT_LT(law.slope_error, 0.01) << "a log law with slope U*/kappa above the spheres";
  // the origin lies inside the roughness layer and rises with it; z0 is a
  // small part of the protrusion h_b and grows with it; with chi it peaks
  // at an intermediate density (denser spheres shelter each other, as in
  // Raupach 1992's partition)
  for (const auto& [law, h_b] :
       {std::pair{base, 0.04}, {sparse, 0.04}, {dense, 0.04}, {low, 0.02}, {high, 0.08}}) {
    EXPECT_GT(law.d, 0);
    EXPECT_LT(law.d, h_b);
    EXPECT_GT(law.z0, 0);
    EXPECT_LT(law.z0, h_b / 10);
  }
  EXPECT_LT(low.d, base.d);
  EXPECT_LT(base.d, high.d);
  EXPECT_LT(sparse.d, base.d);
  EXPECT_LT(base.d, dense.d);
  EXPECT_LT(low.z0, base.z0);
  EXPECT_LT(base.z0, high.z0);
  EXPECT_LT(sparse.z0, base.z0);
  EXPECT_LT(dense.z0, base.z0);
  // pebbles resting on the roughness (sigma 0.3 on a lattice): the bedrock's share
  auto resting = [](double h_b) {
    std::vector<Body> pebbles;
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 4; ++j)
        pebbles.push_back({(i + 0.5) * 0.25, (j + 0.5) * 0.25, h_b + 0.05});
    return pebbles;
  };
  const double s_sparse = roughness_law(0.08, 0.04, resting(0.04)).bed_share;
  const double s_base = roughness_law(0.36, 0.04, resting(0.04)).bed_share;
  const double s_dense = roughness_law(0.52, 0.04, resting(0.04)).bed_share;
  const double s_low = roughness_law(0.36, 0.02, resting(0.02)).bed_share;
  const double s_high = roughness_law(0.36, 0.08, resting(0.08)).bed_share;
  std::printf(
      "bedrock's share with 32 pebbles resting: chi 0.08 / 0.36 / 0.52: %.3f / %.3f / %.3f; "
      "h_b 0.02 / 0.04 / 0.08: %.3f / %.3f / %.3f\n",
      s_sparse, s_base, s_dense, s_low, s_base, s_high);
  EXPECT_LT(s_sparse, s_base);
  EXPECT_LT(s_dense, s_base) << "the densest spheres shelter each other";
  EXPECT_LT(s_low, s_base);
  EXPECT_LT(s_base, s_high);
}
