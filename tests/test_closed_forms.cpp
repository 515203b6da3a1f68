// Closed forms the model must meet beyond single head-on impacts: the flux
// of pebbles gliding in vacuum (Eq. 17 exactly), momentum across many
// periodic wraps, friction in oblique impacts on the plane and between
// pebbles (tangential impulse, spin-up, angular momentum), horizontal drag
// relaxing toward the log law, and Eq. 9 at every preset's time step and at
// the stability bound, for every contact type and damping mode.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <vector>

#include "scene_builder.hpp"

using namespace bedload;
using namespace bedload::test;

namespace {

// total angular momentum about the origin: sum r x m v + I w
std::vector<double> angular_momentum(const Model& m, const State& s) {
  const Pebbles& b = s.peb;
  std::vector<double> l(3, 0.0);
  for (int i = 0; i < b.n; ++i) {
    l[0] += m.d.mass * (b.y[i] * b.vz[i] - b.z[i] * b.vy[i]) + m.d.inertia * b.wx[i];
    l[1] += m.d.mass * (b.z[i] * b.vx[i] - b.x[i] * b.vz[i]) + m.d.inertia * b.wy[i];
    l[2] += m.d.mass * (b.x[i] * b.vy[i] - b.y[i] * b.vx[i]) + m.d.inertia * b.wz[i];
  }
  return l;
}

}  // namespace

TEST(ClosedForm, PebblesGlidingInVacuumGiveQsOfEq17Exactly) {
  // N pebbles at u along x, nothing acting on them: every window's q_s is
  // N m u / (L_x W) (Eq. 17), to round-off; a flux off by a factor (area,
  // dt, mass) or a window that loses a step is caught
  const Params p = vacuum_params({{"output.window", 0.01}, {"output.sample_interval", 0.001}});
  const Model m = model_of(p);
  std::vector<Body> pebbles;
  const double u = 0.7;
  for (int i = 0; i < 12; ++i)
    pebbles.push_back({0.15 * i + 0.05, 0.3 + 0.03 * i, 0.5, u, 0.0, 0.0});
  State s = custom_state(m, pebbles);
  Recorder rec = make_recorder(m, s);
  while (rec.series.t_end.size() < 5) {
    advance(m, s, rec.next_sample_step - s.step);
    record(m, s, rec);
  }
  const double expected = 12 * m.d.mass * u / (p.box_x * p.box_y);
  for (double q : rec.series[Series::q_s]) EXPECT_NEAR(q, expected, 1e-12 * expected);
}

TEST(ClosedForm, MomentumIsConservedAcrossManyPeriodicWraps) {
  // a gas of 16 pebbles in one layer (z = 0.5 m, no vertical speed, no
  // gravity: no plane contact) in a 0.6 m box: each crosses the periodic
  // boundaries many times and collides across them; pair forces are equal and
  // opposite, so the total momentum keeps its value to round-off (1e-10 of
  // sum m |v|: a wrong image shift or a one-sided contact moves it by percents)
  const Params p = vacuum_params({{"box.length_x", 0.6}, {"box.width_y", 0.6}, {"time.dt", 1e-5}});
  const Model m = model_of(p);
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> v(-4.0, 4.0);
  std::vector<Body> pebbles;
  for (int i = 0; i < 16; ++i)
    pebbles.push_back({0.15 * (i % 4) + 0.07, 0.15 * (i / 4) + 0.07, 0.5, v(rng), v(rng)});
  State s = custom_state(m, pebbles);
  auto momentum = [&](const std::vector<double>& vel) {
    double sum = 0;
    for (double x : vel) sum += m.d.mass * x;
    return sum;
  };
  double scale = 0, speed = 0;
  for (int i = 0; i < s.peb.n; ++i) {
    scale += m.d.mass * (std::fabs(s.peb.vx[i]) + std::fabs(s.peb.vy[i]));
    speed += std::hypot(s.peb.vx[i], s.peb.vy[i]) / s.peb.n;
  }
  const double px = momentum(s.peb.vx), py = momentum(s.peb.vy);
  advance(m, s, 100000);  // 1 s
  EXPECT_GT(s.acc.pair_damping_work, 0) << "no collision at all";
  EXPECT_GT(speed * s.time / p.box_x, 3) << "too few wraps for the test";
  EXPECT_NEAR(momentum(s.peb.vx), px, 1e-10 * scale);
  EXPECT_NEAR(momentum(s.peb.vy), py, 1e-10 * scale);
  EXPECT_EQ(momentum(s.peb.vz), 0.0);
}

TEST(ClosedForm, ObliqueImpactOnThePlaneSpinsThePebbleUpAsFrictionDictates) {
  // v_n = 1 m/s down, v_t = 2 m/s along x, no spin. During the contact the
  // regularised friction (Eq. 10) acts on the slip v_s = v_x - R w_y; its
  // impulse J slows v_x by J/m and spins the pebble by J R / I, so
  //   R dw_y = -(5/2) dv_x  exactly (I = 2/5 m R^2),
  // and on the viscous branch v_s decays as exp(-(7/2) G t / m) over the
  // contact time T of Eq. 9. G = 500 kg/s keeps the viscous branch over the
  // contact's middle (mu N > G v_s), so the decay is within its edges' share
  // of the closed form (10 %); a sign flip of the tangential force makes the
  // slip grow, a dropped R or I breaks the exact ratio.
  const Model m = model_of(vacuum_params({{"contact.tangential_damping", 500.0}}));
  const double v_t = 2.0, r = m.p.radius;
  State s = custom_state(m, {{0.5, 0.5, r + 1e-4, v_t, 0.0, -1.0}});
  long long in_contact = 0;
  for (int i = 0; i < 100000 && (in_contact == 0 || s.peb.z[0] < r); ++i) {
    step(m, s);
    if (s.peb.z[0] < r) ++in_contact;
  }
  const double dvx = s.peb.vx[0] - v_t, dw = s.peb.wy[0];
  EXPECT_LT(dvx, 0) << "friction sped the pebble up";
  EXPECT_NEAR(r * dw, -2.5 * dvx, 1e-9 * std::fabs(dvx));
  const double slip_after = s.peb.vx[0] - r * s.peb.wy[0];
  const double expected =
      v_t * std::exp(-3.5 * m.p.tangential_damping / m.d.mass * m.d.pebble_plane.duration);
  EXPECT_NEAR(slip_after, expected, 0.1 * (v_t - expected)) << in_contact << " steps in contact";
  EXPECT_NEAR(s.peb.vz[0], m.d.pebble_plane.restitution, 0.01 * m.d.pebble_plane.restitution)
      << "friction changed the normal restitution";
}

TEST(ClosedForm, PebblePairFrictionConservesAngularMomentumAndSpinsBothAlike) {
  // two pebbles meeting with a tangential relative velocity: the friction
  // impulses are equal and opposite at the contact point, so the linear and
  // the angular momentum (about any point, spins included) are conserved, both
  // pebbles spin up by the same amount in the same sense, and the slip shrinks
  const Model m = model_of(vacuum_params({{"contact.tangential_damping", 500.0}}));
  State s = custom_state(m, {{0.9, 0.5, 0.5, 0.5, 0.3, 0.0}, {1.0001, 0.5, 0.5, -0.5, -0.3, 0.0}});
  const std::vector<double> l0 = angular_momentum(m, s);
  const double slip0 = (s.peb.vy[1] - s.peb.vy[0]);
  for (int i = 0; i < 2000; ++i) step(m, s);
  ASSERT_GT(s.acc.pair_friction_work, 0) << "no friction acted";
  const std::vector<double> l1 = angular_momentum(m, s);
  // the contact torques take the lever R, not the R - delta/2 of the
  // overlapping spheres (as DEM codes do), so L moves by the overlap's share,
  // delta / 2R < 1e-3, of the friction's angular impulse I (|dw_0| + |dw_1|);
  // a torque of the wrong sign or size moves it by the whole of it
  const double spin = m.d.inertia * (std::fabs(s.peb.wz[0]) + std::fabs(s.peb.wz[1]));
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(l1[k], l0[k], 1e-3 * spin) << "axis " << k;
  EXPECT_NEAR(s.peb.wz[0], s.peb.wz[1], 1e-12 * std::fabs(s.peb.wz[0]));
  EXPECT_GT(std::fabs(s.peb.wz[0]), 0);
  EXPECT_NEAR(s.peb.vy[0] + s.peb.vy[1], 0.0, 1e-12);
  // the slip at the contact, v_y of 1 less v_y of 0 less R (w_z0 + w_z1) along y
  const double slip1 = (s.peb.vy[1] - s.peb.vy[0]) - m.p.radius * (s.peb.wz[0] + s.peb.wz[1]);
  EXPECT_LT(std::fabs(slip1), std::fabs(slip0)) << "friction grew the slip";
  EXPECT_GT(slip1 * slip0, 0) << "friction reversed the slip (overshoot)";
}

TEST(ClosedForm, HorizontalDragRelaxesTowardTheLogLaw) {
  // a pebble at rest at z = 0.5 m in the log law (flow.feedback = none), no
  // gravity so that it stays at its height: u = V_f(z) - v_x obeys
  // du/dt = -(a + b u) u with a = 6 pi eta R / m, b = 0.2 rho pi R^2 / m, so
  //   u(t) = a u0 e^{-at} / (a + b u0 (1 - e^{-at})).
  // Velocity Verlet's error on this decay is O(dt^2), 1e-6 of u0 at dt = 1e-5;
  // a drag factor off by 1 % or the speed read at another height is caught.
  Params p = vacuum_params({{"flow.feedback", "none"},
                            {"flow.shields", 0.083},
                            {"fluid.density", 1000.0},
                            {"fluid.viscosity", 1e-3},
                            {"time.dt", 1e-5}});
  Model m = model_of(p);
  m.d.u_star = 0.35;  // Theta = 0.083 under g, given by hand since gravity is 0
  State s = custom_state(m, {{1.0, 0.5, 0.5}});
  const double vf = s.flow.at(0.5);
  ASSERT_GT(vf, 3.0);
  const double a = m.drag.stokes * m.inv_mass, b = m.drag.newton * m.inv_mass;
  for (int k = 1; k <= 4; ++k) {
    advance(m, s, 25000);  // 0.25 s
    const double t = s.time, e = std::exp(-a * t);
    const double u = a * vf * e / (a + b * vf * (1 - e));
    EXPECT_NEAR(vf - s.peb.vx[0], u, 1e-6 * vf) << "t = " << t;
    EXPECT_NEAR(s.peb.z[0], 0.5, 1e-12) << "the pebble left its height";
  }
}

TEST(ClosedForm, Eq9HoldsAtEveryPresetTimeStepAndAtTheBound) {
  // the restitution of Eq. 9 at the production steps: paper 1e-6, standard
  // and long 2e-6, fast 5e-6, the quick and ensemble studies 1e-5, and the
  // stability bound; for the plane, a roughness sphere and a pebble pair,
  // in every damping mode. Measured (doc/tests.md): within 0.4 % of Eq. 9 up
  // to 5e-6, 3 % at 1e-5 and 12.5 % at the bound. At e = 0.1, e moves by
  // 3.5 times a relative change of Gamma (d ln e / d ln Gamma = ln e / (1 -
  // zeta^2)), so the bounds of 1 %, 4 % and 15 % catch a Gamma off by 0.3 %,
  // 1.2 % and 4.5 %; the nearly critical pairs (e < 0.01) get 5e-4 and 1.5e-3
  // absolute, far below the e of order 1 that a damping of the wrong sign gives.
  for (const char* mode : {"bedrock_restitution", "per_pair_restitution", "literal"}) {
    for (double dt : {1e-6, 2e-6, 5e-6, 1e-5, -1.0}) {
      Params p = vacuum_params({{"contact.damping_mode", mode}});
      p.dt = dt > 0 ? dt : stable_dt_bound(p, derive(p));
      p.force_dt = true;
      const Model m = model_of(p);
      const double tol = dt < 0 ? 0.15 : dt > 5e-6 ? 0.04 : 0.01;
      struct Case {
        const char* what;
        std::vector<Body> pebbles, spheres;
        const ContactType* type;
      };
      const std::vector<Case> cases = {
          {"plane", {{0.5, 0.5, 0.0501, 0, 0, -1.0}}, {}, &m.d.pebble_plane},
          {"sphere",
           {{0.5, 0.5, -0.01 + 0.1001, 0, 0, -1.0}},
           {{0.5, 0.5, -0.01}},
           &m.d.pebble_sphere},
          {"pair",
           {{0.9, 0.5, 0.5, 0.5, 0, 0}, {1.0001, 0.5, 0.5, -0.5, 0, 0}},
           {},
           &m.d.pebble_pebble}};
      for (const Case& c : cases) {
        State s = custom_state(m, c.pebbles, c.spheres);
        const bool pair = c.pebbles.size() == 2;
        auto normal = [&] { return pair ? s.peb.vx[1] - s.peb.vx[0] : s.peb.vz[0]; };
        auto touching = [&] {
          return pair ? s.peb.x[1] - s.peb.x[0] < 0.1
                      : (c.spheres.empty() ? s.peb.z[0] < 0.05 : s.peb.z[0] + 0.01 < 0.1);
        };
        bool started = false;
        for (int i = 0; i < 400000; ++i) {
          step(m, s);
          if (touching())
            started = true;
          else if (started)
            break;
        }
        const double e = normal() / 1.0;
        const double want = c.type->restitution;
        // the literal mode's pebble pair is nearly critically damped (e = 0.0035): an absolute
        // bound
        const double bound = want < 0.01 ? (dt < 0 ? 1.5e-3 : 5e-4) : tol * want;
        EXPECT_NEAR(e, want, bound) << mode << ", dt " << p.dt << ", " << c.what;
      }
    }
  }
}
