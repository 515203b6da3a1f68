// Hard cases with bounds from closed forms: pebbles started overlapping,
// exactly on the periodic boundary, the largest accepted time step at the
// strongest flow, and sigma = 10 in the default box.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "run/run.hpp"
#include "scene_builder.hpp"
#include "setup/scene.hpp"

using namespace bedload;
using namespace bedload::test;
using nlohmann::json;

namespace {
Params params_of(const json& in) {
  return params_from_resolved(resolve_manifest(in, "test"), "test");
}
}  // namespace

TEST(HardCase, PebblesStartedOverlappingSeparateWithAtMostTheStoredElasticEnergy) {
  // Two pebbles at rest, overlapping by d0, no gravity and no fluid: the
  // spring holds (1/2) k d0^2 and nothing else adds energy, so they leave
  // each other at a relative speed of at most d0 sqrt(k / m*), and at least e
  // times that (the dashpot acts over only half a collision).
  for (double e : {0.1, 0.999}) {
    const Model m = model_of(vacuum_params({{"contact.restitution", e}}));
    const double r = m.p.radius, d0 = 0.02 * r;
    State s = custom_state(m, {{1.0, 0.5, 0.5}, {1.0 + 2 * r - d0, 0.5, 0.5}});
    for (int i = 0; i < 20000; ++i) step(m, s);
    const double v_rel = s.peb.vx[1] - s.peb.vx[0];
    const double v0 = d0 * std::sqrt(m.p.stiffness / m.d.pebble_pebble.mass_eff);
    EXPECT_TRUE(std::isfinite(v_rel));
    EXPECT_LE(v_rel, v0 * (1 + 1e-3)) << "e = " << e << ": gained energy";
    EXPECT_GE(v_rel, e * v0) << "e = " << e;
    EXPECT_NEAR(s.peb.vx[0] + s.peb.vx[1], 0.0, 1e-12 * v0) << "momentum";
    EXPECT_GT(s.peb.x[1] - s.peb.x[0], 2 * r) << "still overlapping";
  }
}

TEST(HardCase, PebbleExactlyOnThePeriodicBoundaryIsWrappedAndFeelsItsNeighbour) {
  // one pebble at x = L exactly (the same point as x = 0), its neighbour just
  // inside x = 0 and overlapping it: the pair must act as the same pair in the
  // middle of the box does, and the positions stay in [0, L)
  const Model m = model_of(vacuum_params());
  const double r = m.p.radius, l = m.p.box_x, d0 = 0.01 * r;
  State edge = custom_state(m, {{l, 0.5, 0.5}, {2 * r - d0, 0.5, 0.5}});
  State mid = custom_state(m, {{1.0, 0.5, 0.5}, {1.0 + 2 * r - d0, 0.5, 0.5}});
  for (int i = 0; i < 5000; ++i) {
    step(m, edge);
    step(m, mid);
  }
  for (int p = 0; p < 2; ++p) {
    EXPECT_NEAR(edge.peb.vx[p], mid.peb.vx[p], 1e-12) << "pebble " << p;
    EXPECT_TRUE(std::isfinite(edge.peb.x[p]));
  }
  EXPECT_GT(edge.peb.vx[1], 0);
  // a pebble at y = W exactly, after a neighbour rebuild, sits at y in [0, W)
  State y_edge = custom_state(m, {{1.0, m.p.box_y, 0.5, 0, 0.3, 0}});
  for (int i = 0; i < 2000; ++i) step(m, y_edge);
  build_neighbors(m.p, y_edge);
  EXPECT_GE(y_edge.peb.y[0], 0.0);
  EXPECT_LT(y_edge.peb.y[0], m.p.box_y);
}

namespace {
// Run a short scene and check it stays finite, with every overlap below the
// elastic bound of the fastest impact it had: two pebbles approaching at v
// compress their contact by at most v sqrt(m*/k) (undamped, the largest m*),
// and no pair approaches faster than twice the largest speed the run
// sampled (every 0.01 s; a 25 % margin for a peak between samples). The
// static load of a ten-layer bed adds 10 m g / k, far below. An integration
// that overshoots by a time step's travel at the bound (v dt, a quarter of
// the bound) is caught; the old bound, from a fall from the lid, was 20
// times the overlaps these runs reach.
void expect_bounded(const Params& p, const char* what) {
  RunOptions opt;
  RunResult r = run_simulation(p, opt);
  ASSERT_EQ(r.status, "completed") << what;
  check_finite(r.state);
  double v_max = 0;
  for (double v : r.recorder.series[Series::max_speed]) v_max = std::max(v_max, v);
  const double m_eff = std::max(r.model.d.pebble_pebble.mass_eff, r.model.d.pebble_plane.mass_eff);
  const double bound =
      1.25 * 2 * v_max * std::sqrt(m_eff / p.stiffness) + 10 * r.model.d.weight / p.stiffness;
  const double overlap = r.summary["max_overlap_m"].get<double>();
  EXPECT_GT(overlap, 0) << what;
  EXPECT_LT(overlap, bound) << what << ": overlap beyond the elastic bound of the fastest impact";
  std::printf("%s: largest overlap %.3g m, bound %.3g m (largest speed %.3g m/s)\n", what, overlap,
              bound, v_max);
  EXPECT_TRUE(std::isfinite(r.summary["Q_s"]["mean"].get<double>())) << what;
}
}  // namespace

TEST(HardCase, LargestAcceptedTimeStepAtTheStrongestFlowStaysBounded) {
  // Theta = 0.11 (the paper's largest) at 0.98 of the stability bound
  Params probe = params_of({{"flow.shields", 0.11}});
  const double dt = 0.98 * stable_dt_bound(probe, derive(probe));
  const Params p = params_of({{"flow.shields", 0.11},
                              {"sediment.sigma", 1.0},
                              {"time.dt", dt},
                              {"time.duration", 0.6},
                              {"time.transient", 0.3},
                              {"output.window", 0.05},
                              {"output.progress", false}});
  expect_bounded(p, "Theta 0.11 at 0.98 of the dt bound");
}

TEST(HardCase, SigmaTenInTheDefaultBoxAtTheLargestTimeStepStaysBounded) {
  // ten layers of pebbles dropped onto the bed and driven at Theta = 0.11
  Params probe = params_of({{"flow.shields", 0.11}, {"sediment.sigma", 10.0}});
  const Derived d = derive(probe);
  ASSERT_GT(d.n_pebbles, 2500);
  const double dt = 0.98 * stable_dt_bound(probe, d);
  const Params p = params_of({{"flow.shields", 0.11},
                              {"sediment.sigma", 10.0},
                              {"time.dt", dt},
                              {"time.duration", 0.6},
                              {"time.transient", 0.3},
                              {"output.window", 0.05},
                              {"output.progress", false}});
  expect_bounded(p, "sigma 10, Theta 0.11, 0.98 of the dt bound");
}
