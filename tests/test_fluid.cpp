// Fluid laws (Eqs. 11-16) against closed forms.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

#include "physics/body_forces.hpp"
#include "physics/solid_fraction.hpp"
#include "scene_builder.hpp"
#include "setup/scene.hpp"

using namespace bedload;
using namespace bedload::test;
using nlohmann::json;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Terminal speed where the immersed weight balances F = a u + b u^2.
double terminal_speed(double weight, double a, double b) {
  if (b == 0) return weight / a;
  return (-a + std::sqrt(a * a + 4 * b * weight)) / (2 * b);
}

// a pebble falling from high up in still water, no contact during the test
State falling(const Model& m) { return custom_state(m, {{1.0, 0.5, 1.5}}); }
}  // namespace

TEST(Fluid, FreeFallInVacuumIsExact) {
  const Model m = model_of(vacuum_params({{"gravity", 9.8}}));
  State s = falling(m);
  for (int i = 0; i < 200000; ++i) step(m, s);  // 0.2 s
  const double t = s.time;
  EXPECT_NEAR(s.peb.vz[0], -9.8 * t, 1e-9);
  EXPECT_NEAR(s.peb.z[0], 1.5 - 0.5 * 9.8 * t * t, 1e-9);
}

TEST(Fluid, NewtonBranchFollowsTanhFallAndTerminalSpeed) {
  // viscosity 0: quadratic drag only, v(t) = -v_t tanh(g' t / v_t)
  const Model m = model_of(vacuum_params({{"gravity", 9.8}, {"fluid.density", 1000.0}}));
  State s = falling(m);
  const double b = 0.2 * 1000 * kPi * 0.05 * 0.05;
  const double vt = std::sqrt(m.d.weight / b);
  const double gp = m.d.weight / m.d.mass;
  for (int i = 0; i < 100000; ++i) step(m, s);  // 0.1 s
  EXPECT_NEAR(s.peb.vz[0], -vt * std::tanh(gp * s.time / vt), 1e-6 * vt);
  // released at vt/2, it approaches vt as vt tanh(atanh(1/2) + g' t / vt)
  s = custom_state(m, {{1.0, 0.5, 1.9, 0, 0, -vt * 0.5}});
  for (int i = 0; i < 800000; ++i) step(m, s);
  const double v_end = vt * std::tanh(std::atanh(0.5) + gp * s.time / vt);
  EXPECT_NEAR(-s.peb.vz[0], v_end, 1e-6 * vt);
  EXPECT_GT(v_end, 0.99 * terminal_speed(m.d.weight, 0, b));
}

TEST(Fluid, StokesBranchFollowsExponentialApproach) {
  // rho_w = 0 removes the Newton term (and buoyancy); eta = 100 Pa s
  const Model m = model_of(vacuum_params({{"gravity", 9.8}, {"fluid.viscosity", 100.0}}));
  State s = falling(m);
  const double a = 6 * kPi * 100 * 0.05;
  const double vt = m.d.weight / a, tau = m.d.mass / a;
  for (int i = 0; i < 100000; ++i) step(m, s);  // 0.1 s = 7 tau
  EXPECT_NEAR(s.peb.vz[0], -vt * (1 - std::exp(-s.time / tau)), 1e-6 * vt);
}

TEST(Fluid, MixedDragReachesTheQuadraticRootTerminalSpeed) {
  // both terms matter: eta = 2 Pa s, rho_w = 1000
  const Model m = model_of(
      vacuum_params({{"gravity", 9.8}, {"fluid.density", 1000.0}, {"fluid.viscosity", 2.0}}));
  const double a = 6 * kPi * 2.0 * 0.05, b = 0.2 * 1000 * kPi * 0.05 * 0.05;
  const double vt = terminal_speed(m.d.weight, a, b);
  State s = custom_state(m, {{1.0, 0.5, 1.9, 0, 0, -vt}});
  for (int i = 0; i < 300000; ++i) step(m, s);
  EXPECT_NEAR(-s.peb.vz[0], vt, 1e-6 * vt);
  EXPECT_GT(a * vt, 0.1 * m.d.weight);  // the Stokes part is not negligible here
}

TEST(Fluid, DragIsFiniteAtZeroRelativeVelocity) {
  const DragLaw law{6 * kPi * 1e-3 * 0.05, 0.2 * 1000 * kPi * 0.05 * 0.05};
  const double c = drag_factor(law, 0, 0, 0);
  EXPECT_TRUE(std::isfinite(c));
  EXPECT_EQ(c, law.stokes);  // no division by Re_p: the Stokes factor exactly
  // and the force is continuous there: at |U| = 1e-9 m/s the Newton part adds
  // newton |U| / stokes = 1.7e-6 of the Stokes drag, no more (a law written with
  // C_D = 24/Re_p would blow up or lose the Stokes part)
  const double u = 1e-9, f = drag_factor(law, u, 0, 0) * u;
  EXPECT_NEAR(f, law.stokes * u, 2e-6 * law.stokes * u);
  EXPECT_GT(f, law.stokes * u);
}

TEST(Fluid, ViscousTorqueDecaysSpinExponentially) {
  // J dW/dt = -8 pi eta R^3 W  =>  W(t) = W0 exp(-t 8 pi eta R^3 / J)
  const Model m = model_of(vacuum_params({{"fluid.viscosity", 1.0}}));
  State s = custom_state(m, {{1.0, 0.5, 1.0, 0, 0, 0, 0, 0, 10.0}});
  for (int i = 0; i < 100000; ++i) step(m, s);
  const double rate = 8 * kPi * 1.0 * 0.05 * 0.05 * 0.05 / m.d.inertia;
  EXPECT_NEAR(s.peb.wz[0], 10.0 * std::exp(-rate * s.time), 1e-6 * 10.0);
}

TEST(Fluid, LogProfileAndClampBelowZ0) {
  const double us = 0.3, k = 0.41, z0 = 0.05 / 15;
  EXPECT_DOUBLE_EQ(log_profile(z0 * std::exp(1.0), us, k, z0), us / k);
  EXPECT_DOUBLE_EQ(log_profile(0.5 * z0, us, k, z0), 0.0);
  EXPECT_DOUBLE_EQ(log_profile(-0.01, us, k, z0), 0.0);
  EXPECT_DOUBLE_EQ(log_profile(z0, us, k, z0), 0.0);
}

TEST(Fluid, TabulatedProfileMatchesTheLogLaw) {
  FlowProfile f;
  const double us = 0.35, k = 0.41, z0 = 0.05 / 15, slice = 0.05 / 3.5;
  f.setup(2.0, slice, us, k, z0);
  double worst = 0;
  for (double z = 0.03; z < 1.99; z += 0.000731) {
    const double exact = log_profile(z, us, k, z0);
    worst = std::max(worst, std::fabs(f.at(z) - exact) / exact);
  }
  EXPECT_LT(worst, 1e-5);
  EXPECT_EQ(f.at(0.5 * z0), 0.0);
}

// The branch-free lookup must give exactly what the plain interpolation gives:
// 0 at z <= 0 or NaN, the last node above the table, linear within a slice,
// also with slices masked (including the last, which the pad follows).
TEST(Fluid, BranchFreeLookupEqualsPlainInterpolationBitForBit) {
  FlowProfile f;
  const double slice = 0.05 / 3.5;
  f.setup(0.3, slice, 0.35, 0.41, 0.05 / 15);
  const int slices = static_cast<int>(f.nodes / (FlowProfile::kNodes + 1));
  auto plain = [&](double z) {
    if (!(z > 0)) return 0.0;
    const double s = z * f.inv_dz;
    if (s >= 1e15) return f.speed[f.nodes - 1];
    const long i = static_cast<long>(s);
    const long idx = i + (i >> FlowProfile::kShift);
    if (idx + 1 >= f.nodes) return f.speed[f.nodes - 1];
    const double t = s - static_cast<double>(i);
    return f.speed[idx] + t * (f.speed[idx + 1] - f.speed[idx]);
  };
  std::vector<double> zs = {
      -1.0, -0.0, 0.0, 1e-300, std::nan(""), 1e300, std::numeric_limits<double>::infinity()};
  for (double z = -0.01; z < 0.4; z += 0.0000917) zs.push_back(z);
  for (long i = 0; i < f.nodes + 3; ++i)
    zs.push_back(i / f.inv_dz);  // node points and the top edge
  for (int pass = 0; pass < 3; ++pass) {
    if (pass == 1)
      for (int k = 0; k < slices; k += 3) f.set_slice(k, false);
    if (pass == 2) f.set_slice(slices - 1, false);
    for (double z : zs) {
      const double a = f.at(z), b = plain(z);
      ASSERT_EQ(std::memcmp(&a, &b, sizeof a), 0)
          << "z = " << z << " pass " << pass << ": " << a << " vs " << b;
    }
  }
}

TEST(Fluid, VectorisedLoadsEqualTheScalarFormulaBitForBit) {
  // With AVX-512, body_forces computes the fluid loads eight pebbles at a time
  // by hand (step.cpp); each lane must give the bits of the scalar formula
  // below, also for z <= 0, at table nodes, above the table, for NaN, and in
  // the tail (203 pebbles), with the flow masked in places (feedback).
  const Params p = vacuum_params({{"fluid.density", 1000.0},
                                  {"fluid.viscosity", 1e-3},
                                  {"gravity", 9.81},
                                  {"flow.shields", 0.083}});
  const Model m = model_of(p);
  std::vector<Body> bodies;
  unsigned long long seed = 12345;
  auto uniform = [&](double lo, double hi) {  // a fixed LCG: the same numbers everywhere
    seed = seed * 6364136223846793005ULL + 1442695040888963407ULL;
    return lo + (hi - lo) * static_cast<double>(seed >> 11) * 0x1p-53;
  };
  std::vector<double> zs = {-0.3,         -0.0,    0.0,
                            1e-300,       1e300,   std::numeric_limits<double>::infinity(),
                            std::nan(""), p.box_z, 2 * p.box_z};
  State probe = custom_state(m, {});
  const double dz = 1.0 / probe.flow.inv_dz;
  for (int k = 0; k < 90; ++k) zs.push_back(k * 7 * dz);  // table nodes
  while (zs.size() < 203) zs.push_back(uniform(-0.01, 0.5));
  for (size_t i = 0; i < zs.size(); ++i)
    bodies.push_back({uniform(0, p.box_x), uniform(0, p.box_y), 1.0, uniform(-2, 2), uniform(-2, 2),
                      uniform(-2, 2), uniform(-50, 50), uniform(-50, 50), uniform(-50, 50)});
  State s = custom_state(m, bodies);
  for (size_t i = 0; i < zs.size(); ++i) s.peb.z[i] = zs[i];
  s.nl.near_plane.clear();  // fluid loads alone
  const int slices = static_cast<int>(s.flow.nodes / (FlowProfile::kNodes + 1));
  auto same = [](double a, double b) {
    return std::memcmp(&a, &b, sizeof a) == 0 || (std::isnan(a) && std::isnan(b));
  };
  for (int pass = 0; pass < 2; ++pass) {
    if (pass == 1)
      for (int k = 1; k < slices; k += 4) s.flow.set_slice(k, false);
    body_forces(m, s);
    const Pebbles& b = s.peb;
    for (int i = 0; i < b.n; ++i) {
      const double ux = s.flow.at(b.z[i]) - b.px[i], uy = -b.py[i], uz = -b.pz[i];
      const double c = drag_factor(m.drag, ux, uy, uz);
      const double want[6] = {c * ux,
                              c * uy,
                              c * uz - m.d.weight,
                              -m.rot_drag * b.pwx[i],
                              -m.rot_drag * b.pwy[i],
                              -m.rot_drag * b.pwz[i]};
      const double got[6] = {b.fx[i], b.fy[i], b.fz[i], b.tx[i], b.ty[i], b.tz[i]};
      for (int k = 0; k < 6; ++k)
        ASSERT_TRUE(same(got[k], want[k]))
            << "pebble " << i << " z = " << b.z[i] << " component " << k << " pass " << pass << ": "
            << got[k] << " vs " << want[k];
      ASSERT_EQ(b.on_bed[i], 0);
    }
  }
}

TEST(Fluid, ShieldsAndShearVelocityRoundTrip) {
  for (double th : {0.0, 0.012, 0.047, 0.083, 0.11}) {
    const double us = u_star_of(th, 1000, 2500, 9.8, 0.05);
    EXPECT_NEAR(shields_of(us, 1000, 2500, 9.8, 0.05), th, 1e-15);
  }
  // Eq. 13 by hand at Theta = 0.083
  EXPECT_NEAR(u_star_of(0.083, 1000, 2500, 9.8, 0.05),
              std::sqrt(0.083 * 2 * 1500 * 9.8 * 0.05 / 1000), 1e-15);
}

TEST(Fluid, SliceVolumesOfOneSphereSumToItsVolume) {
  for (double c : {0.05, 0.0731, 0.5, 0.01, -0.01}) {
    std::vector<double> v(200, 0.0);
    deposit_sphere(v, 0.05 / 3.5, c, 0.05);
    double sum = 0;
    for (double x : v) sum += x;
    // parts below z = 0 are outside the slices
    const double full = 4.0 / 3.0 * kPi * std::pow(0.05, 3);
    const double expected = full - sphere_volume_below(0.0, c, 0.05);
    EXPECT_NEAR(sum, expected, 1e-15) << "centre " << c;
    // and each slice holds its own part: the cap between its faces, pi t^2 (3R - t) / 3 with t
    // the height of each face above the sphere's bottom (a volume one slice off keeps the sum)
    const double h = 0.05 / 3.5, r = 0.05;
    auto cap = [&](double z) {
      const double t = std::clamp(z - (c - r), 0.0, 2 * r);
      return kPi * t * t * (3 * r - t) / 3;
    };
    for (int k = 0; k < 200; ++k)
      EXPECT_NEAR(v[k], cap((k + 1) * h) - cap(std::max(0.0, k * h)), 1e-15)
          << "centre " << c << ", slice " << k;
  }
  // a cap of height t: pi t^2 (3R - t)/3
  EXPECT_NEAR(sphere_volume_below(0.02, 0.05, 0.05), kPi * 0.02 * 0.02 * (0.15 - 0.02) / 3, 1e-18);
}

TEST(Fluid, FlowStopsWhereSolidFractionReachesPhiB) {
  // a dense layer of pebbles: 171 in one lattice layer, centres at z = 0.3
  Params p = vacuum_params({{"flow.feedback", "two_region"},
                            {"flow.shields", 0.083},
                            {"gravity", 9.8},
                            {"fluid.density", 1000.0},
                            {"fluid.viscosity", 1e-3}});
  const Model m = model_of(p);
  std::vector<Body> layer;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) layer.push_back({(i + 0.5) * 0.1, (j + 0.5) * 0.1, 0.3});
  State s = custom_state(m, layer);
  // solid fraction of the slice holding the equator: 200 spheres in 2 m^2
  const int k = static_cast<int>(0.3 / m.d.slice);
  ASSERT_GE(s.phi[k], p.phi_b);
  EXPECT_EQ(s.flowing[k], 0);
  EXPECT_EQ(s.flow.at(0.3), 0.0);
  EXPECT_GT(s.flow.at(0.6), 0.0);  // clear water above
  EXPECT_NEAR(s.flow.at(0.6), log_profile(0.6, m.d.u_star, p.kappa, m.d.z0), 1e-5);
  // summed over slices, phi times slab volume gives the pebbles' volume
  double vol = 0;
  for (double f : s.phi) vol += f * p.box_x * p.box_y * m.d.slice;
  EXPECT_NEAR(vol, 200 * 4.0 / 3.0 * kPi * std::pow(0.05, 3), 1e-12);
}

TEST(Fluid, SolidFractionMomentMethodMatchesTheSliceSweep) {
  // random pebbles, some touching z = 0 and some near the top of the table
  Rng rng(5);
  std::vector<Body> bodies;
  for (int i = 0; i < 400; ++i)
    bodies.push_back({rng.uniform() * 2, rng.uniform(), 0.045 + rng.uniform() * 0.5});
  bodies.push_back({0.5, 0.5, 0.049});
  bodies.push_back({0.5, 0.5, 1.99});
  for (bool fixed : {false, true}) {
    const json common = {{"flow.feedback", "two_region"},
                         {"flow.feedback_counts_fixed", fixed},
                         {"bedrock.chi", 0.36}};
    json a = common, b = common;
    a["flow.solid_fraction_moments"] = true;
    b["flow.solid_fraction_moments"] = false;
    const Model ma = model_of(vacuum_params(a)), mb = model_of(vacuum_params(b));
    ASSERT_GT(ma.slices_per_diameter, 0);
    ASSERT_EQ(mb.slices_per_diameter, 0);
    const std::vector<Body> spheres = {{0.3, 0.3, -0.01}, {1.2, 0.7, -0.01}};
    const State sa = custom_state(ma, bodies, spheres), sb = custom_state(mb, bodies, spheres);
    ASSERT_EQ(sa.phi.size(), sb.phi.size());
    for (size_t k = 0; k < sa.phi.size(); ++k) EXPECT_NEAR(sa.phi[k], sb.phi[k], 1e-12) << k;
    EXPECT_EQ(sa.flowing, sb.flowing);
  }
}

TEST(Fluid, SkippedSolidFractionUpdatesNeverMissAMaskFlip) {
  // phi is recomputed only when a slice's mask could have flipped (bounds in
  // step.cpp). A sigma = 4 pile dropped in the flow (0.6 m x 0.6 m, 183
  // pebbles, dt = 1e-5): after every step the mask must equal the one an exact
  // update of the same positions gives, while most updates are skipped and
  // slices do flip.
  const json in = {{"sediment", {{"sigma", 4.0}}},
                   {"box", {{"length_x", 0.6}, {"width_y", 0.6}}},
                   {"flow", {{"shields", 0.083}, {"feedback", "two_region"}}},
                   {"time", {{"dt", 1e-5}}}};
  const Params p = params_from_resolved(resolve_manifest(in, "test"), "test");
  const Model m = make_model(p);
  State s = make_initial_state(p, m.d);
  prepare_state(m, s);
  const long long updates0 = s.phi_updates;
  const int steps = 30000;  // 0.3 s: falling, landing, the bed forming under the flow
  long long flips = 0;
  std::vector<std::uint8_t> before = s.flowing;
  for (int i = 0; i < steps; ++i) {
    step(m, s);
    State exact = s;
    compute_solid_fraction(m, exact);
    ASSERT_EQ(s.flowing, exact.flowing) << "step " << s.step;
    for (size_t k = 0; k < before.size(); ++k) flips += before[k] != s.flowing[k];
    before = s.flowing;
  }
  const long long updates = s.phi_updates - updates0;
  EXPECT_LT(updates, steps / 2) << "updates were not skipped";
  EXPECT_GT(updates, 10);
  EXPECT_GT(flips, 5) << "no slice changed state: the check saw nothing";
}
