// Single impacts and conservation laws against the closed forms of Eq. 9.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <string>
#include <vector>

#include "physics/body_forces.hpp"
#include "physics/contacts.hpp"
#include "scene_builder.hpp"
#include "setup/scene.hpp"

using namespace bedload;
using namespace bedload::test;

namespace {

struct Impact {
  double restitution;  // |v_n after| / |v_n before|
  double duration;     // s in contact
  double dissipated;   // J recorded by the engine's bedrock / pair accounting
};

// Runs until the contact has ended; v_rel is the normal approach speed.
Impact run_impact(const Model& m, State& s, double v_before, double (*normal_speed)(const State&),
                  bool (*touching)(const State&), bool pair) {
  long long in_contact = 0;
  bool started = false;
  for (int i = 0; i < 200000; ++i) {
    step(m, s);
    if (touching(s)) {
      started = true;
      ++in_contact;
    } else if (started) {
      break;
    }
  }
  const double e = normal_speed(s) / v_before;
  const double work = pair ? s.acc.pair_damping_work : s.acc.bed_damping_work;
  return {e, in_contact * m.p.dt, work};
}

double plane_speed(const State& s) { return s.peb.vz[0]; }
bool plane_touch(const State& s) { return s.peb.z[0] < 0.05; }

double pair_speed(const State& s) { return s.peb.vx[1] - s.peb.vx[0]; }
bool pair_touch(const State& s) { return s.peb.x[1] - s.peb.x[0] < 0.1; }

double sphere_speed(const State& s) { return s.peb.vz[0]; }
bool sphere_touch(const State& s) { return s.peb.z[0] - (-0.01) < 0.1; }

void expect_impact(const Impact& got, const ContactType& c, double v, const char* what) {
  EXPECT_NEAR(got.restitution, c.restitution, 0.01 * c.restitution) << what;
  EXPECT_NEAR(got.duration, c.duration, 0.01 * c.duration) << what;
  const double expected = (1 - c.restitution * c.restitution) * 0.5 * c.mass_eff * v * v;
  EXPECT_NEAR(got.dissipated, expected, 0.01 * expected) << what;
}

const char* kModes[] = {"bedrock_restitution", "per_pair_restitution", "literal"};

}  // namespace

TEST(Contact, PlaneImpactMatchesEq9InEveryDampingMode) {
  for (const char* mode : kModes) {
    const Model m = model_of(vacuum_params({{"contact.damping_mode", mode}}));
    State s = custom_state(m, {{0.5, 0.5, 0.0501, 0, 0, -1.0}});
    const Impact got = run_impact(m, s, 1.0, plane_speed, plane_touch, false);
    expect_impact(got, m.d.pebble_plane, 1.0, mode);
  }
}

TEST(Contact, RoughnessSphereImpactMatchesEq9InEveryDampingMode) {
  for (const char* mode : kModes) {
    const Model m = model_of(vacuum_params({{"contact.damping_mode", mode}}));
    // sphere centre at z = -0.01 (h_b = 4 cm); pebble straight above it
    State s = custom_state(m, {{0.5, 0.5, -0.01 + 0.1001, 0, 0, -2.0}}, {{0.5, 0.5, -0.01}});
    const Impact got = run_impact(m, s, 2.0, sphere_speed, sphere_touch, false);
    expect_impact(got, m.d.pebble_sphere, 2.0, mode);
  }
}

TEST(Contact, PebblePairImpactMatchesEq9InEveryDampingMode) {
  for (const char* mode : kModes) {
    const Model m = model_of(vacuum_params({{"contact.damping_mode", mode}}));
    State s = custom_state(m, {{0.9, 0.5, 0.5, 0.5, 0, 0}, {1.0001, 0.5, 0.5, -0.5, 0, 0}});
    const Impact got = run_impact(m, s, 1.0, pair_speed, pair_touch, true);
    expect_impact(got, m.d.pebble_pebble, 1.0, mode);
  }
}

TEST(Contact, DefaultModeGivesEveryContactTheCalibratedRestitution) {
  // the default (doc/model.md, chosen by the calibration score): e = 0.1 for every contact type
  const Derived d = derive(vacuum_params());
  for (const ContactType* c : {&d.pebble_plane, &d.pebble_sphere, &d.pebble_pebble})
    EXPECT_NEAR(c->restitution, 0.1, 1e-12);
  // Eq. 9 inverted: Gamma = 2 sqrt(m* k) zeta, zeta = -ln e / sqrt(pi^2 + ln^2 e)
  const double zeta = -std::log(0.1) / std::sqrt(M_PI * M_PI + std::log(0.1) * std::log(0.1));
  EXPECT_NEAR(d.pebble_plane.gamma, 2 * std::sqrt(1.309 * 2e8) * zeta, 0.01 * d.pebble_plane.gamma);
}

TEST(Contact, BedrockRestitutionModeGivesThePapersEAtBedrock) {
  const Derived d = derive(vacuum_params(
      {{"contact.damping_mode", "bedrock_restitution"}, {"contact.restitution", 0.3}}));
  EXPECT_NEAR(d.pebble_plane.restitution, 0.3, 1e-12);
  EXPECT_NEAR(d.pebble_plane.gamma, 1.158e4, 5.0);         // doc/model.md
  EXPECT_NEAR(d.pebble_plane.duration, 2.72e-4, 0.01e-4);  // doc/model.md
  EXPECT_NEAR(d.pebble_pebble.restitution, 0.16, 0.005);
}

TEST(Contact, LiteralPaperDampingGivesTheRestitutionDocModelQuotes) {
  const Derived d = derive(vacuum_params({{"contact.damping_mode", "literal"}}));
  EXPECT_NEAR(d.pebble_plane.restitution, 0.085, 0.001);
  EXPECT_NEAR(d.pebble_pebble.restitution, 0.0035, 0.0005);
}

TEST(Contact, StiffImpactAtTheLargestAcceptedTimeStepStaysAccurate) {
  // the hard case: 5 m/s onto the plane at the stability bound
  Params p = vacuum_params();
  const Derived d0 = derive(p);
  p.dt = stable_dt_bound(p, d0);
  const Model m = model_of(p);
  State s = custom_state(m, {{0.5, 0.5, 0.0501, 0, 0, -5.0}});
  const Impact got = run_impact(m, s, 5.0, plane_speed, plane_touch, false);
  EXPECT_NEAR(got.restitution, m.d.pebble_plane.restitution, 0.05 * m.d.pebble_plane.restitution);
  EXPECT_LT(s.acc.max_overlap, 0.02 * p.radius);
}

namespace {
// Largest relative energy error, sampled between contacts, of an elastic
// bouncing scene (Gamma = 0, no friction, no fluid, gravity on) over 1 s.
double elastic_energy_error(double dt, long long* bounces) {
  const Params p = vacuum_params({{"contact.damping_mode", "literal"},
                                  {"contact.damping", 0.0},
                                  {"contact.friction", 0.0},
                                  {"contact.tangential_damping", 0.0},
                                  {"gravity", 9.8},
                                  {"time.dt", dt}});
  const Model m = model_of(p);
  State s = custom_state(m, {{0.50, 0.50, 0.20, 0.3, 0.0, 0.0},
                             {0.70, 0.52, 0.35, -0.4, 0.1, 0.0},
                             {0.60, 0.48, 0.55, 0.0, 0.0, -1.0},
                             {1.90, 0.50, 0.15, 1.0, 0.0, 0.0}});
  auto energy = [&](const State& st) {  // kinetic + potential (no spring: no contact)
    double e = kinetic_energy(m, st);
    for (int i = 0; i < st.peb.n; ++i) e += m.d.weight * st.peb.z[i];
    return e;
  };
  const double e0 = energy(s);
  double worst = 0;
  *bounces = 0;
  const long long steps = std::llround(1.0 / dt), every = std::llround(1e-3 / dt);
  for (long long i = 0; i < steps; ++i) {
    s.acc.max_overlap = 0;
    step(m, s);
    *bounces += s.acc.bed_impacts;
    s.acc.bed_impacts = 0;
    if (i % every == 0 && s.acc.max_overlap <= 0)
      worst = std::max(worst, std::fabs(energy(s) - e0) / e0);
  }
  return worst;
}
}  // namespace

TEST(Contact, ElasticCollisionsConserveTotalEnergy) {
  // Between contacts the energy error of velocity Verlet comes only from the
  // kinks of the force at contact edges: small, and second order in dt.
  long long bounces = 0, bounces_half = 0;
  const double err = elastic_energy_error(1e-6, &bounces);
  const double err_half = elastic_energy_error(5e-7, &bounces_half);
  EXPECT_GT(bounces, 5);
  EXPECT_EQ(bounces, bounces_half);
  EXPECT_LT(err, 1e-4) << bounces << " bounces";
  EXPECT_LT(err_half, err / 3) << "energy error is not second order in dt";
}

TEST(Contact, PairContactsConserveLinearMomentum) {
  // oblique collision with friction and rotation: internal forces only
  const Model m = model_of(vacuum_params());
  State s = custom_state(
      m, {{0.9, 0.5, 0.5, 0.7, 0.1, 0.05, 3, -2, 1}, {1.0, 0.53, 0.51, -0.6, 0.0, 0.0, -1, 4, 0}});
  const double px0 = s.peb.vx[0] + s.peb.vx[1], py0 = s.peb.vy[0] + s.peb.vy[1],
               pz0 = s.peb.vz[0] + s.peb.vz[1];
  for (int i = 0; i < 10000; ++i) step(m, s);
  EXPECT_GT(s.acc.pair_damping_work, 0);  // they did collide
  EXPECT_NEAR(s.peb.vx[0] + s.peb.vx[1], px0, 1e-12);
  EXPECT_NEAR(s.peb.vy[0] + s.peb.vy[1], py0, 1e-12);
  EXPECT_NEAR(s.peb.vz[0] + s.peb.vz[1], pz0, 1e-12);
}

TEST(Contact, KernelGivesZeroFrictionAtZeroSlidingVelocity) {
  const ContactLaw law{2e8, 1e4, 0.6, 5};
  const ContactForce f = contact_force(law, 0, 0, -1, 1e-5, 0, 0, 0);
  EXPECT_EQ(f.fx, 0.0);
  EXPECT_EQ(f.fy, 0.0);
  EXPECT_DOUBLE_EQ(f.fz, 2e8 * 1e-5);
  EXPECT_TRUE(std::isfinite(f.friction_power));
}

TEST(Contact, NormalForceIsNotClippedAtTheEndOfAContact) {
  // separating fast at small overlap: the damping term makes it attractive (Eq. 9)
  const ContactLaw law{2e8, 1e4, 0.6, 5};
  const ContactForce f = contact_force(law, 0, 0, -1, 1e-7, 0, 0, 1.0);  // g.n = -1: separating
  EXPECT_LT(f.fz, 0.0);  // pulls the pebble back down towards the plane
}

namespace {
// forces of one state from all three force stages
State forces_of(const Model& m, State s) {
  s.acc = Accumulators{};
  body_forces(m, s);
  pair_forces(m, s);
  bedrock_forces(m, s);
  return s;
}
// "" when every force, torque, contact flag and accumulator is the same. Forces
// compare by value: a left-out pair would have added an exact zero, which can
// turn a force of -0 into +0 and nothing else (and v + (+-0) = v for every v
// but -0, which no addition makes). The accumulators compare bit for bit.
std::string first_difference(const State& a, const State& b) {
  const char* names[] = {"fx", "fy", "fz", "tx", "ty", "tz"};
  const std::vector<double>* va[] = {&a.peb.fx, &a.peb.fy, &a.peb.fz,
                                     &a.peb.tx, &a.peb.ty, &a.peb.tz};
  const std::vector<double>* vb[] = {&b.peb.fx, &b.peb.fy, &b.peb.fz,
                                     &b.peb.tx, &b.peb.ty, &b.peb.tz};
  for (int k = 0; k < 6; ++k)
    for (size_t i = 0; i < va[k]->size(); ++i)
      if ((*va[k])[i] != (*vb[k])[i])
        return std::string(names[k]) + "[" + std::to_string(i) +
               "]: " + std::to_string((*va[k])[i]) + " vs " + std::to_string((*vb[k])[i]);
  if (a.peb.on_bed != b.peb.on_bed) return "on_bed";
  if (std::memcmp(&a.acc, &b.acc, sizeof a.acc) != 0) return "accumulators";
  return "";
}
// The scans' speed-bounded reach and the approach filter before the law
// against every contact within the fixed 25 dt evaluated.
std::string margin_changes_bits(const Model& m, const State& s) {
  State unbounded = s;
  for (double& v : unbounded.peb.speed)
    v = std::numeric_limits<double>::infinity();  // margin = the fixed 25 dt
  Model unfiltered = m;
  unfiltered.approach.per_speed = std::numeric_limits<double>::infinity();  // keeps every contact
  return first_difference(forces_of(m, s), forces_of(unfiltered, unbounded));
}
}  // namespace

TEST(Contact, SpeedBoundedMarginLeavesOutOnlyExactZeros) {
  // Pairs farther apart than (|v_i| + |v_j|) dt / 2, or than |(v_i - v_j) . n| dt / 2,
  // cannot carry an edge-weighted force, so the per-pair margin (contact_margin)
  // and the approach filter must give the same forces as the fixed 25 dt margin. A sigma = 4 pile
  // dropped in the flow at dt = 1e-5 (fast approaches, many pairs within 25 dt but beyond their
  // bound), checked every 500 steps.
  const nlohmann::json in = {{"sediment", {{"sigma", 4.0}}},
                             {"box", {{"length_x", 0.6}, {"width_y", 0.6}}},
                             {"flow", {{"shields", 0.083}}},
                             {"time", {{"dt", 1e-5}}}};
  const Params p = params_from_resolved(resolve_manifest(in, "test"), "test");
  const Model m = make_model(p);
  State s = make_initial_state(p, m.d);
  prepare_state(m, s);
  long long in_band = 0, in_contact = 0, dropped = 0;
  for (int k = 0; k < 100; ++k) {  // 0.5 s: falling, landing, a flowing pile
    for (int i = 0; i < 500; ++i) step(m, s);
    ASSERT_EQ(margin_changes_bits(m, s), "") << "step " << s.step;
    for (size_t q = 0; q < s.nl.pi.size(); ++q) {
      const int i = s.nl.pi[q], j = s.nl.pj[q];
      const double dx = s.peb.x[j] - s.peb.x[i] + s.nl.psx[q],
                   dy = s.peb.y[j] - s.peb.y[i] + s.nl.psy[q], dz = s.peb.z[j] - s.peb.z[i];
      const double gap = std::sqrt(dx * dx + dy * dy + dz * dz) - 2 * p.radius;
      const double reach = contact_margin(m.edge_margin, p.dt, s.peb.speed[i] + s.peb.speed[j]);
      in_band += gap > reach && gap < m.edge_margin;
      in_contact += gap < 0;
      // within the scan's reach but dropped by the approach filter
      const double vn = ((s.peb.px[i] - s.peb.px[j]) * dx + (s.peb.py[i] - s.peb.py[j]) * dy +
                         (s.peb.pz[i] - s.peb.pz[j]) * dz) /
                        (gap + 2 * p.radius);
      dropped +=
          gap < reach && gap > 1.01 * (m.approach.per_speed * std::fabs(vn) + m.approach.floor);
    }
  }
  EXPECT_GT(in_band, 100) << "the scene never put pairs in the band the check is about";
  EXPECT_GT(dropped, 100) << "... nor pairs that only the approach filter leaves out";
  EXPECT_GT(in_contact, 100);
}

TEST(Contact, SpeedBoundedMarginKeepsTheHalfStepBeforeAFastContact) {
  // head-on pairs at 2 m/s closing speed: the edge weight is nonzero while the
  // gap is below |delta_dot| dt / 2 = 1e-6 m at dt = 1e-6; just inside and just
  // outside that gap, and the same against a roughness sphere and the plane
  const Params p = vacuum_params({{"time.dt", 1e-6}});
  const Model m = model_of(p);
  const double r = p.radius, v = 1.0, reach = v * p.dt;  // half of 2 v dt
  for (double f : {0.5, 0.98, 1.02, 3.0}) {
    const double gap = f * reach;
    State s = custom_state(m,
                           {{0.5, 0.5, 0.5, v, 0, 0},
                            {0.5 + 2 * r + gap, 0.5, 0.5, -v, 0, 0},
                            {1.5, 0.5, r + 0.5 * gap, 0, 0, -v},
                            {1.0, 0.2, 0.3 + 0.5 * gap, 0, 0, -v}},
                           {{1.0, 0.2, 0.3 - 2 * r}});
    ASSERT_EQ(margin_changes_bits(m, s), "") << f;
    s.acc = Accumulators{};
    pair_forces(m, s);
    if (f < 1)
      EXPECT_GT(s.acc.pair_damping_work, 0) << f;  // the weighted damping acts
    else
      EXPECT_EQ(s.acc.pair_damping_work, 0) << f;
  }
}
