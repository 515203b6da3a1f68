// Neighbour lists: the near lists the contact scans read must hold every pair
// the contact law can see, however they are trimmed (neighbors.cpp).
#include <gtest/gtest.h>

#include <cstring>

#include "run/bench_scene.hpp"
#include "scene_builder.hpp"
#include "setup/scene.hpp"

using namespace bedload;

namespace {

// Verlet-list entries within the contact law's reach this step (contact_margin
// on the current speeds) that are missing from the near lists: the near lists
// are in-order subsequences of the Verlet lists, so one walk over both finds them.
long long pairs_missing_from_near_lists(const Model& m, const State& s) {
  const NeighborList& nl = s.nl;
  const Pebbles& b = s.peb;
  const double r = m.p.radius, em = m.edge_margin, dt = m.p.dt;
  long long missing = 0;
  size_t t = 0;
  for (size_t q = 0; q < nl.pi.size(); ++q) {
    const int i = nl.pi[q], j = nl.pj[q];
    const bool listed = t < nl.near_pi.size() && nl.near_pi[t] == i && nl.near_pj[t] == j &&
                        nl.near_psx[t] == nl.psx[q] && nl.near_psy[t] == nl.psy[q];
    t += listed;
    const double dx = b.x[j] - b.x[i] + nl.psx[q], dy = b.y[j] - b.y[i] + nl.psy[q],
                 dz = b.z[j] - b.z[i];
    const double reach = 2 * r + contact_margin(em, dt, b.speed[i] + b.speed[j]);
    missing += !listed && dx * dx + dy * dy + dz * dz < reach * reach;
  }
  t = 0;
  for (size_t q = 0; q < nl.bi.size(); ++q) {
    const int i = nl.bi[q], k = nl.bk[q];
    const bool listed = t < nl.near_bi.size() && nl.near_bi[t] == i && nl.near_bk[t] == k &&
                        nl.near_bsx[t] == nl.bsx[q] && nl.near_bsy[t] == nl.bsy[q];
    t += listed;
    const double dx = s.bed.x[k] - b.x[i] + nl.bsx[q], dy = s.bed.y[k] - b.y[i] + nl.bsy[q],
                 dz = s.bed.z[k] - b.z[i];
    const double reach = 2 * r + contact_margin(em, dt, b.speed[i]);
    missing += !listed && dx * dx + dy * dy + dz * dz < reach * reach;
  }
  t = 0;
  for (int i = 0; i < b.n; ++i) {
    const bool listed = t < nl.near_plane.size() && nl.near_plane[t] == i;
    t += listed;
    missing += !listed && r - b.z[i] > -contact_margin(em, dt, b.speed[i]);
  }
  return missing;
}

bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}

Params falling_pile(double near_skin_over_radius) {
  const nlohmann::json in = {{"sediment", {{"sigma", 4.0}}},
                             {"box", {{"length_x", 0.6}, {"width_y", 0.6}}},
                             {"flow", {{"shields", 0.083}}},
                             {"time", {{"dt", 1e-5}}},
                             {"neighbors", {{"near_skin_over_radius", near_skin_over_radius}}}};
  return params_from_resolved(resolve_manifest(in, "test"), "test");
}

}  // namespace

TEST(Neighbors, NearListsHoldEveryPairWithinReachAndChangeNoBit) {
  // A sigma = 4 pile (183 pebbles) dropped in the flow at dt = 1e-5: falling,
  // landing, a bed forming under the flow. After every one of 30 000 steps
  // every pair within the law's reach must be in the near lists, and the run
  // must end with the same bits as one that scans the whole Verlet lists.
  const Model m = make_model(falling_pile(0.01));
  const Model m_all = make_model(falling_pile(0.0));  // no near lists
  State s = make_initial_state(m.p, m.d), all = s;
  prepare_state(m, s);
  prepare_state(m_all, all);
  const long long near0 = s.nl.near_builds;
  double near_entries = 0, list_entries = 0;
  const int steps = 30000;
  for (int k = 0; k < steps; ++k) {
    step(m, s);
    step(m_all, all);
    ASSERT_EQ(pairs_missing_from_near_lists(m, s), 0) << "step " << s.step;
    near_entries += s.nl.near_pi.size();
    list_entries += s.nl.pi.size();
  }
  EXPECT_EQ(all.nl.near_pi.size(), all.nl.pi.size());  // the reference really scanned everything
  for (auto field : {&Pebbles::x, &Pebbles::y, &Pebbles::z, &Pebbles::vx, &Pebbles::vy,
                     &Pebbles::vz, &Pebbles::wx, &Pebbles::wy, &Pebbles::wz})
    EXPECT_TRUE(same_bits(s.peb.*field, all.peb.*field));
  EXPECT_EQ(s.acc.bed_damping_work, all.acc.bed_damping_work);
  EXPECT_EQ(s.acc.pair_damping_work, all.acc.pair_damping_work);
  EXPECT_EQ(s.acc.bed_impacts, all.acc.bed_impacts);
  // the near lists did their job: redrawn often, much shorter than the Verlet lists
  EXPECT_GT(s.nl.near_builds - near0, 300);
  EXPECT_LT(near_entries, 0.6 * list_entries);
}

TEST(Neighbors, TheCheckFindsPairsMissingFromNearListsThatAreNeverRedrawn) {
  // The check above must be able to fail: with every pebble's allowance set
  // huge before each step, the near lists are redrawn only at Verlet builds,
  // and pairs that closed in since are missing.
  const Model m = make_model(falling_pile(0.01));
  State s = make_initial_state(m.p, m.d);
  prepare_state(m, s);
  for (int k = 0; k < 10000; ++k) step(m, s);  // landed, a bed forming
  long long missing = 0;
  for (int k = 0; k < 5000; ++k) {
    for (double& room : s.nl.near_room) room = 1e300;
    step(m, s);
    missing += pairs_missing_from_near_lists(m, s);
  }
  EXPECT_GT(missing, 0);
}

TEST(Neighbors, NearListsCatchTheHalfStepBeforeAFastContact) {
  // Head-on approaches at 2 m/s (a pair closing at 4 m/s, a pebble onto a
  // roughness sphere and one onto the plane), from gaps that put the redraws
  // at every phase of the redraw period: the pairs must be in the near lists from the
  // half step before they touch, which a redraw rule without the speed term
  // of the reach misses at some phases.
  using namespace bedload::test;
  const Params p = vacuum_params({{"time.dt", 1e-6}});
  const Model m = model_of(p);
  const double r = p.radius, v = 2.0;
  long long touched = 0;
  const int phases = 200;  // gaps 0.25 v dt apart over more than a redraw period (about 24 steps)
  for (int f = 0; f < phases; ++f) {
    const double gap = 2e-4 + f * 0.25 * v * p.dt;
    State s = custom_state(m,
                           {{0.5, 0.5, 0.5, v, 0, 0},
                            {0.5 + 2 * r + gap, 0.5, 0.5, -v, 0, 0},
                            {1.5, 0.5, r + gap, 0, 0, -v},
                            {1.0, 0.2, 0.3 + gap, 0, 0, -v}},
                           {{1.0, 0.2, 0.3 - 2 * r}});
    for (int k = 0; k < 200; ++k) {
      step(m, s);
      ASSERT_EQ(pairs_missing_from_near_lists(m, s), 0) << "gap " << gap << ", step " << s.step;
    }
    touched += s.acc.pair_damping_work > 0 && s.acc.bed_damping_work > 0;
  }
  EXPECT_EQ(touched, phases) << "the approaches did not all reach contact";
}

TEST(Neighbors, ContactCountsFollowTheReachAndTheApproachFilter) {
  // The counts make bench's roofline multiplies each contact's work by
  // (bench_scene.cpp, pair_counts), on three pairs far from each other and
  // from the plane: one overlapping at rest (touching, evaluated); one a
  // gap g apart sliding past each other at +-u (within the reach of their
  // speeds, 0.505 dt 2u, but with no normal approach: dropped by the
  // approach filter); one the same gap apart closing at 2u (evaluated).
  const Model m = test::model_of(test::vacuum_params({{"time.dt", 1e-5}}));
  ASSERT_GT(m.approach.per_speed, 0.0);  // the filter is on (edge correction)
  const double r = m.p.radius, u = 0.1, dt = m.p.dt;
  const double gap = 0.5 * kReachPerSpeed * dt * 2 * u;  // half the reach of the speeds
  const double z = 0.3;
  const State s = test::custom_state(m, {{0.3, 0.5, z},
                                         {0.3 + 2 * r - 1e-3 * r, 0.5, z},
                                         {0.6, 0.5, z, 0, u},
                                         {0.6 + 2 * r + gap, 0.5, z, 0, -u},
                                         {0.9, 0.5, z, u},
                                         {0.9 + 2 * r + gap, 0.5, z, -u}});
  const nlohmann::json c = pair_counts(m, s);
  const double n = 6;
  EXPECT_DOUBLE_EQ(c["list"].get<double>(), 3 / n);
  EXPECT_DOUBLE_EQ(c["within_reach"].get<double>(), 3 / n);
  EXPECT_DOUBLE_EQ(c["evaluated"].get<double>(), 2 / n);
  EXPECT_DOUBLE_EQ(c["touching"].get<double>(), 1 / n);
  EXPECT_DOUBLE_EQ(c["bed_near"].get<double>(), 0.0);
  EXPECT_DOUBLE_EQ(c["plane_near"].get<double>(), 0.0);
}
