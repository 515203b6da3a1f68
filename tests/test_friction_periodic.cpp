// Regularised Coulomb friction (Eq. 10) and periodic boundaries.
#include <gtest/gtest.h>

#include <cmath>

#include "scene_builder.hpp"

using namespace bedload;
using namespace bedload::test;

namespace {
// A pebble resting on the plane (static overlap m g / k), sliding along x.
State sliding(const Model& m, double vx) {
  const double z = m.p.radius - m.d.weight / m.p.stiffness;
  return custom_state(m, {{1.0, 0.5, z, vx}});
}
double slip(const Model& m, const State& s) { return s.peb.vx[0] - m.p.radius * s.peb.wy[0]; }
}  // namespace

TEST(Friction, CoulombBranchDeceleratesSlipAtSevenHalvesMuG) {
  // |v_s| above mu N / G = 1.54 m/s: T = mu N, slip falls at mu g (1 + m R^2 / J) = 3.5 mu g
  const Model m = model_of(vacuum_params({{"gravity", 9.8}}));
  State s = sliding(m, 3.0);
  for (int i = 0; i < 100; ++i) step(m, s);  // let the tiny settling transient pass
  const double s0 = slip(m, s), t0 = s.time;
  for (int i = 0; i < 20000; ++i) step(m, s);  // 20 ms, stays above 1.54 m/s
  const double rate = (s0 - slip(m, s)) / (s.time - t0);
  EXPECT_GT(slip(m, s), m.p.friction * m.d.weight / m.p.tangential_damping);
  EXPECT_NEAR(rate, 3.5 * m.p.friction * 9.8, 0.002 * 3.5 * m.p.friction * 9.8);
}

TEST(Friction, ViscousBranchDecaysSlipExponentially) {
  // |v_s| below mu N / G: T = G v_s, slip decays as exp(-3.5 G t / m)
  const Model m = model_of(vacuum_params({{"gravity", 9.8}}));
  State s = sliding(m, 1.0);
  for (int i = 0; i < 100; ++i) step(m, s);
  const double s0 = slip(m, s), t0 = s.time;
  for (int i = 0; i < 200000; ++i) step(m, s);
  const double rate = 3.5 * m.p.tangential_damping / m.d.mass;
  EXPECT_NEAR(slip(m, s), s0 * std::exp(-rate * (s.time - t0)), 1e-4 * s0);
}

TEST(Friction, SlidingEndsInRollingAtFiveSevenths) {
  // angular momentum about the contact point is conserved: v_final = 5/7 v_0
  const Model m = model_of(vacuum_params({{"gravity", 9.8}}));
  State s = sliding(m, 3.0);
  for (int i = 0; i < 2000000; ++i) step(m, s);  // 2 s
  EXPECT_NEAR(s.peb.vx[0], 5.0 / 7.0 * 3.0, 1e-3);
  EXPECT_NEAR(slip(m, s), 0.0, 1e-3);
}

TEST(Periodic, PebbleCrossingTheBoundaryKeepsItsVelocity) {
  const Model m = model_of(vacuum_params());
  State s = custom_state(m, {{1.999, 0.999, 0.5, 1.0, 1.0, 0.0}});
  for (int i = 0; i < 200000; ++i) step(m, s);  // 0.2 m along x and y
  build_neighbors(m.p, s);                      // wraps positions
  EXPECT_DOUBLE_EQ(s.peb.vx[0], 1.0);
  EXPECT_DOUBLE_EQ(s.peb.vy[0], 1.0);
  EXPECT_NEAR(s.peb.x[0], 0.199, 1e-9);
  EXPECT_NEAR(s.peb.y[0], 0.199, 1e-9);
}

TEST(Periodic, ContactAcrossTheBoundaryActsLikeOneInside) {
  const Model m = model_of(vacuum_params());
  // the same oblique collision, once in the middle and once straddling x = 0 and y = 0
  State in = custom_state(
      m, {{0.9, 0.5, 0.5, 0.7, 0.1, 0.05, 3, -2, 1}, {1.0, 0.53, 0.51, -0.6, 0.0, 0.0, -1, 4, 0}});
  State across = custom_state(m, {{1.96, 0.99, 0.5, 0.7, 0.1, 0.05, 3, -2, 1},
                                  {0.06, 0.02, 0.51, -0.6, 0.0, 0.0, -1, 4, 0}});
  for (int i = 0; i < 10000; ++i) {
    step(m, in);
    step(m, across);
  }
  EXPECT_GT(in.acc.pair_damping_work, 0);
  for (int p = 0; p < 2; ++p) {
    EXPECT_NEAR(across.peb.vx[p], in.peb.vx[p], 1e-9);
    EXPECT_NEAR(across.peb.vy[p], in.peb.vy[p], 1e-9);
    EXPECT_NEAR(across.peb.vz[p], in.peb.vz[p], 1e-9);
    EXPECT_NEAR(across.peb.wz[p], in.peb.wz[p], 1e-7);
  }
  EXPECT_NEAR(across.acc.pair_damping_work, in.acc.pair_damping_work, 1e-9);
}

TEST(Periodic, RoughnessSphereAcrossTheBoundaryIsFelt) {
  const Model m = model_of(vacuum_params());
  // sphere at x = 0.01; pebble at x = 1.99 sits above it across the boundary
  State s = custom_state(m, {{1.99, 0.5, -0.01 + 0.097, 0, 0, 0}}, {{0.01, 0.5, -0.01}});
  step(m, s);
  EXPECT_GT(s.peb.fz[0], 0.0);  // pushed up
  EXPECT_LT(s.peb.fx[0], 0.0);  // and away from the sphere: it lies at +x across the boundary
}

TEST(Periodic, PebbleBelowZ0FeelsNoFlowAndNoNaN) {
  // a pebble pushed into the plane below z0 (hard case): drag uses V = 0
  const Model m = model_of(vacuum_params({{"flow.shields", 0.083},
                                          {"fluid.density", 1000.0},
                                          {"fluid.viscosity", 1e-3},
                                          {"gravity", 9.8}}));
  State s = custom_state(m, {{1.0, 0.5, 0.002}});
  EXPECT_EQ(s.flow.at(s.peb.z[0]), 0.0);
  for (int i = 0; i < 10; ++i) step(m, s);
  EXPECT_TRUE(std::isfinite(s.peb.z[0]));
  EXPECT_GT(s.peb.vz[0], 0.0);  // the plane pushes it out
}
