// The readings of the paper's model that the calibration study scores
// (doc/model.md): the cover rule at rest and in motion (Eq. 18), impacts of
// mobile pebbles against every contact (Eqs. 19-20), and the log law's origin
// (Eq. 11). Each against a closed form or an exact count.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "scene_builder.hpp"

using namespace bedload;
using namespace bedload::test;

namespace {

// n pebbles in distinct 2R cells of the default box, all at height z
std::vector<Body> spread(int n, double z) {
  std::vector<Body> b;
  for (int k = 0; k < n; ++k) b.push_back({0.05 + 0.1 * (k % 20), 0.05 + 0.1 * (k / 20), z});
  return b;
}

double cell_fraction(int cells) { return cells * 0.1 * 0.1 / (2.0 * 1.0); }

}  // namespace

TEST(Observables, CoverAtRestAndInMotion) {
  const Model m = model_of(vacuum_params());
  // at rest: jitter speeds of 1e-5 to 4e-5 m/s, all alike; every pebble is static
  std::vector<Body> rest = spread(40, 0.05);
  for (size_t k = 0; k < rest.size(); ++k) rest[k].vx = 1e-5 * (1 + k % 4);
  State s = custom_state(m, rest);
  Recorder r = make_recorder(m, s);
  EXPECT_DOUBLE_EQ(static_cover(m, s, r, nullptr), cell_fraction(40));
  // the paper's relative rule alone (floor 0) marks only those below a tenth of the fastest
  Params literal = vacuum_params({{"output.cover_speed_floor", 0.0}});
  const Model ml = model_of(literal);
  State sl = custom_state(ml, rest);
  Recorder rl = make_recorder(ml, sl);
  EXPECT_DOUBLE_EQ(static_cover(ml, sl, rl, nullptr), 0.0);  // 1e-5 is not below 0.1 x 4e-5
  // in motion: one at 3 m/s, 10 at 0.2 m/s (static: below 0.3), 29 at 0.5 m/s (mobile)
  std::vector<Body> moving = spread(40, 0.05);
  moving[0].vx = 3.0;
  for (int k = 1; k < 40; ++k) moving[k].vx = k <= 10 ? 0.2 : 0.5;
  State sm = custom_state(m, moving);
  Recorder rm = make_recorder(m, sm);
  EXPECT_DOUBLE_EQ(static_cover(m, sm, rm, nullptr), cell_fraction(10));
}

namespace {

// The damping work recorded on the bedrock while one pebble drops onto the
// plane at speed v (no fluid, no gravity unless g is given), over `steps`.
double bed_work(const char* mode, double duration, double v, double g, long steps,
                double z0 = 0.0505) {
  Params p = vacuum_params({{"output.impact_energy", mode},
                            {"output.impact_duration", duration},
                            {"gravity", g},
                            {"time.dt", 1e-6}});
  const Model m = model_of(p);
  State s = custom_state(m, {{1.0, 0.5, z0, 0, 0, -v}});
  for (long k = 0; k < steps; ++k) step(m, s);
  return s.acc.bed_damping_work;
}

}  // namespace

TEST(Impacts, AMobilePebblesImpactCountsInFullInEveryReading) {
  const Params p = vacuum_params();
  const ContactType& c = derive(p).pebble_plane;
  const double v = 1.0, expected = (1 - c.restitution * c.restitution) * 0.5 * c.mass_eff * v * v;
  // 2000 steps: the 500 us fall to the plane, the 272 us collision, and the flight after it
  for (const char* mode : {"all_contacts", "mobile_impacts"})
    for (double duration : {0.0, 1.0}) {
      const double w = bed_work(mode, duration, v, 0.0, 2000);
      EXPECT_NEAR(w, expected, 0.01 * expected) << mode << " duration " << duration;
    }
  // a cut shorter than the collision drops part of it
  EXPECT_LT(bed_work("mobile_impacts", 0.3, v, 0.0, 2000), 0.8 * expected);
}

TEST(Impacts, ARestingPebbleAddsChatterToAllContactsOnly) {
  // a pebble let go at rest touching the plane sinks to equilibrium under its
  // weight: the damping dissipates (m g)^2 / (2 k) (released m g delta minus
  // the stored k delta^2 / 2); it was never mobile, so mobile_impacts counts none
  const Params p = vacuum_params({{"gravity", 9.8}});
  const Derived d = derive(p);
  const double mg = d.mass * 9.8, expected = mg * mg / (2 * p.stiffness);
  const double all = bed_work("all_contacts", 0.0, 0.0, 9.8, 20000, 0.05);
  EXPECT_NEAR(all, expected, 0.02 * expected);
  EXPECT_EQ(bed_work("mobile_impacts", 0.0, 0.0, 9.8, 20000, 0.05), 0.0);
}

TEST(Fluid, LogOriginFollowsTheTopOfTheDenseRegion) {
  // the profile itself: V(zd + h) = log law at h, zero up to zd + z0
  FlowProfile f;
  f.setup(2.0, 0.05 / 3.5, 0.3, 0.41, 0.05 / 15);
  std::vector<std::uint8_t> on(f.nodes / (FlowProfile::kNodes + 1), 1);
  f.set_origin(0.2, on);
  for (double h : {0.001, 0.01, 0.05, 0.3, 1.0})
    EXPECT_NEAR(f.at(0.2 + h), log_profile(h, 0.3, 0.41, 0.05 / 15),
                1e-4 * (1 + log_profile(h, 0.3, 0.41, 0.05 / 15)));
  EXPECT_EQ(f.at(0.2 + 0.003), 0.0);
  EXPECT_EQ(f.at(0.1), 0.0);
  // in a run: a dense monolayer (centres at z = R) stops the flow in its middle
  // slices; the origin sits at the top of the highest of them, less the depth
  for (double depth : {0.0, 0.5}) {
    Params p = vacuum_params({{"flow.feedback", "two_region"},
                              {"flow.log_origin", "bed_surface"},
                              {"flow.log_origin_depth", depth},
                              {"flow.shields", 0.05},
                              {"fluid.density", 1000.0},
                              {"gravity", 9.8}});
    const Model m = model_of(p);
    std::vector<Body> layer;
    for (int i = 0; i < 20; ++i)
      for (int j = 0; j < 10; ++j) layer.push_back({0.05 + 0.1 * i, 0.05 + 0.1 * j, 0.05});
    State s = custom_state(m, layer);
    int top = -1;
    for (int k = 0; k < static_cast<int>(s.flowing.size()); ++k)
      if (!s.flowing[k]) top = k;
    ASSERT_GE(top, 0) << "a square monolayer (sigma = 0.785) must stop the flow in some slice";
    const double expected = (top + 1) * m.d.slice - depth * p.radius;
    EXPECT_DOUBLE_EQ(s.flow.origin, expected) << "depth " << depth;
    EXPECT_NEAR(s.flow.at(expected + 0.05), log_profile(0.05, m.d.u_star, p.kappa, m.d.z0), 1e-4);
  }
}

TEST(Fluid, ColumnSolidFractionSpreadsEachPebbleOverItsHeight) {
  // a flat square monolayer at z = R: with exact caps the middle slice reads
  // about sigma (the equator's area fraction); as columns every slice the
  // layer spans reads (2/3) sigma, and both hold the layer's whole volume
  std::vector<Body> layer;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 10; ++j) layer.push_back({0.05 + 0.1 * i, 0.05 + 0.1 * j, 0.0500001});
  const double sigma = 200 * M_PI * 0.05 * 0.05 / 2.0;
  double total[2] = {0, 0}, peak[2] = {0, 0};
  int idx = 0;
  for (const char* shape : {"exact_caps", "column"}) {
    Params p = vacuum_params({{"flow.feedback", "two_region"},
                              {"flow.solid_fraction_shape", shape},
                              {"flow.shields", 0.05},
                              {"fluid.density", 1000.0},
                              {"gravity", 9.8}});
    const Model m = model_of(p);
    State s = custom_state(m, layer);
    for (double v : s.phi) {
      total[idx] += v * 2.0 * 1.0 * m.d.slice;
      peak[idx] = std::max(peak[idx], v);
    }
    ++idx;
  }
  const double volume = 200 * 4.0 / 3.0 * M_PI * 0.05 * 0.05 * 0.05;
  EXPECT_NEAR(total[0], volume, 1e-9 * volume);
  EXPECT_NEAR(total[1], volume, 1e-9 * volume);
  EXPECT_NEAR(peak[0], sigma, 0.01 * sigma);  // 1 - (h/R)^2 averaged over the middle slice: 0.993
  EXPECT_NEAR(peak[1], 2.0 / 3.0 * sigma, 1e-9 * sigma);  // every slice the column fills
}
