// Scene construction, hard bed states, determinism, observables.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "run/reference_scenes.hpp"
#include "run/run.hpp"
#include "scene_builder.hpp"
#include "setup/physics_stamp.hpp"
#include "setup/scene.hpp"

using namespace bedload;
using namespace bedload::test;
using nlohmann::json;

namespace {
Params params_of(const json& in) {
  return params_from_resolved(resolve_manifest(in, "test"), "test");
}
double periodic_dist(double dx, double l) { return dx - l * std::round(dx / l); }

}  // namespace

TEST(Scene, RoughnessPlacementHitsChiWithoutOverlaps) {
  for (double chi : {0.08, 0.36, 0.52}) {
    const Params p = params_of({{"bedrock", {{"chi", chi}}}});
    const Derived d = derive(p);
    Rng rng(7);
    const Bedrock b = place_bedrock(p, d, rng);
    ASSERT_EQ(b.n, d.n_bedrock);
    EXPECT_NEAR(b.n * M_PI * 0.05 * 0.05 / 2.0, chi, 0.01);
    for (int i = 0; i < b.n; ++i)
      for (int j = i + 1; j < b.n; ++j) {
        const double dx = periodic_dist(b.x[j] - b.x[i], 2.0),
                     dy = periodic_dist(b.y[j] - b.y[i], 1.0);
        ASSERT_GE(dx * dx + dy * dy, 0.01 - 1e-12) << chi;
      }
  }
}

TEST(Scene, InitialLatticeHasNoOverlapsAndStartsAt8cm) {
  const Params p = params_of({{"sediment", {{"sigma", 4.0}}}});
  const Derived d = derive(p);
  const State s = make_initial_state(p, d);
  ASSERT_EQ(s.peb.n, d.n_pebbles);
  double zmin = 1e9;
  for (int i = 0; i < s.peb.n; ++i) zmin = std::min(zmin, s.peb.z[i]);
  EXPECT_NEAR(zmin, 0.08, 1e-12);
  for (int i = 0; i < s.peb.n; ++i) {
    for (int j = i + 1; j < s.peb.n; ++j) {
      const double dx = periodic_dist(s.peb.x[j] - s.peb.x[i], 2.0),
                   dy = periodic_dist(s.peb.y[j] - s.peb.y[i], 1.0), dz = s.peb.z[j] - s.peb.z[i];
      ASSERT_GE(dx * dx + dy * dy + dz * dz, 0.01);
    }
    for (int k = 0; k < s.bed.n; ++k) {
      const double dx = periodic_dist(s.bed.x[k] - s.peb.x[i], 2.0),
                   dy = periodic_dist(s.bed.y[k] - s.peb.y[i], 1.0), dz = s.bed.z[k] - s.peb.z[i];
      ASSERT_GE(dx * dx + dy * dy + dz * dz, 0.01);
    }
  }
}

TEST(Scene, StaggeredLatticeShiftsOddLayersByHalfASpacingInsideTheBox) {
  const Params ps = params_of({{"sediment", {{"sigma", 2.0}}}});
  const State sq = make_initial_state(ps, derive(ps));
  const Params p = params_of({{"sediment", {{"sigma", 2.0}, {"initial_lattice", "staggered"}}}});
  const State st = make_initial_state(p, derive(p));
  ASSERT_EQ(st.peb.n, sq.peb.n);
  const double a = 0.101, hx = 2.0 / 19 / 2, hy = 1.0 / 9 / 2;  // half the site spacings
  int shifted = 0;
  for (int i = 0; i < st.peb.n; ++i) {
    ASSERT_GE(st.peb.x[i], 0.0);
    ASSERT_LT(st.peb.x[i], 2.0);
    ASSERT_GE(st.peb.y[i], 0.0);
    ASSERT_LT(st.peb.y[i], 1.0);
    const int layer = static_cast<int>(std::lround((st.peb.z[i] - 0.08) / a));
    // site centres sit at odd multiples of the half spacing, even ones after the shift
    const double ux = st.peb.x[i] / hx, uy = st.peb.y[i] / hy;
    const bool on_shifted = std::fabs(ux - 2 * std::round(ux / 2)) < 1e-9 &&
                            std::fabs(uy - 2 * std::round(uy / 2)) < 1e-9;
    EXPECT_EQ(on_shifted, layer % 2 == 1) << "pebble " << i << " layer " << layer;
    shifted += on_shifted;
    for (int j = i + 1; j < st.peb.n; ++j) {
      const double dx = periodic_dist(st.peb.x[j] - st.peb.x[i], 2.0),
                   dy = periodic_dist(st.peb.y[j] - st.peb.y[i], 1.0),
                   dz = st.peb.z[j] - st.peb.z[i];
      ASSERT_GE(dx * dx + dy * dy + dz * dz, 0.01);
    }
  }
  EXPECT_GT(shifted, 100);  // sigma 2: 109 + 171 + 171 + 58, layers 1 and 3 shifted
}

TEST(Scene, SameSeedSameSceneOtherSeedOtherScene) {
  const Params p = params_of(json::object());
  const Derived d = derive(p);
  Rng a(3), b(3), c(4);
  EXPECT_EQ(place_bedrock(p, d, a).x, place_bedrock(p, d, b).x);
  Rng a2(3);
  EXPECT_NE(place_bedrock(p, d, a2).x, place_bedrock(p, d, c).x);
}

namespace {
// Mechanical energy: kinetic + immersed-weight potential + springs of every contact.
double mechanical_energy(const Model& m, const State& s) {
  double e = kinetic_energy(m, s);
  const double r = m.p.radius, k = m.p.stiffness;
  for (int i = 0; i < s.peb.n; ++i) {
    e += m.d.weight * s.peb.z[i];
    if (s.peb.z[i] < r) e += 0.5 * k * (r - s.peb.z[i]) * (r - s.peb.z[i]);
  }
  // spring energy of one contact from the centre separation
  auto spring = [&](double dx, double dy, double dz) {
    const double d = 2 * r - std::sqrt(dx * dx + dy * dy + dz * dz);
    return d > 0 ? 0.5 * k * d * d : 0.0;
  };
  const NeighborList& nl = s.nl;
  for (size_t q = 0; q < nl.pi.size(); ++q) {
    const int i = nl.pi[q], j = nl.pj[q];
    e += spring(s.peb.x[j] - s.peb.x[i] + nl.psx[q], s.peb.y[j] - s.peb.y[i] + nl.psy[q],
                s.peb.z[j] - s.peb.z[i]);
  }
  for (size_t q = 0; q < nl.bi.size(); ++q) {
    const int i = nl.bi[q], kk = nl.bk[q];
    e += spring(s.bed.x[kk] - s.peb.x[i] + nl.bsx[q], s.bed.y[kk] - s.peb.y[i] + nl.bsy[q],
                s.bed.z[kk] - s.peb.z[i]);
  }
  return e;
}
}  // namespace

TEST(Stability, DenseStaticBedNeverGainsEnergy) {
  // sigma = 4 with no flow in a small box (0.6 m x 0.6 m, 183 pebbles, 6
  // lattice layers dropped onto the roughness). With the regularised friction
  // of Eq. 10 there is no static friction, so the pile keeps rearranging for a
  // while: kinetic energy may rise in an avalanche, but only by releasing
  // potential energy. Nothing drives it, so the mechanical energy must never
  // grow: a numerical instability would show as a gain.
  const Params p = params_of({{"sediment", {{"sigma", 4.0}}},
                              {"box", {{"length_x", 0.6}, {"width_y", 0.6}}},
                              {"flow", {{"shields", 0.0}}},
                              {"time", {{"dt", 1e-5}}}});
  const Model m = make_model(p);
  State s = make_initial_state(p, m.d);
  prepare_state(m, s);
  double prev = mechanical_energy(m, s), worst_gain = 0, max_overlap = 0;
  const double e0 = prev;
  for (int w = 0; w < 400; ++w) {  // 4 s in 10 ms windows
    for (int i = 0; i < 1000; ++i) step(m, s);
    const double e = mechanical_energy(m, s);
    worst_gain = std::max(worst_gain, e - prev);
    prev = e;
    max_overlap = std::max(max_overlap, s.acc.max_overlap);
  }
  EXPECT_LT(worst_gain, 1e-6 * std::fabs(e0)) << "J gained in one window";
  EXPECT_LT(prev, e0 - 1.0) << "the pile did not settle at all";
  EXPECT_LT(max_overlap, 0.01 * p.radius);
  EXPECT_LT(kinetic_energy(m, s), 0.01 * s.peb.n) << "J: still flowing at the end";
}

TEST(Determinism, SameManifestAndSeedGiveTheSameBits) {
  // the reference scenes (run/reference_scenes.cpp: both fluid models and the
  // recorded campaign's keys), twice, against the stored fingerprints
  // (reference_data/physics_fingerprints.txt, compiled into the engine's stamp);
  // regenerate only on purpose: make regen-determinism
  const std::string fresh = fingerprints_now(), again = fingerprints_now();
  if (const char* out = std::getenv("BEDLOAD_WRITE_FINGERPRINT")) std::ofstream(out) << fresh;
  EXPECT_EQ(fresh, again) << "the same manifests and seeds gave other bits";
  auto lines = [](const std::string& text) {
    std::map<std::string, std::string> by_name;
    std::istringstream in(text);
    for (std::string name, hex; in >> name >> hex;) by_name[name] = hex;
    return by_name;
  };
  const auto stored = lines(stored_fingerprints()), now = lines(fresh);
  EXPECT_EQ(now.size(), 2 * reference_scenes().size());
  for (const auto& [name, hex] : now) {
    ASSERT_TRUE(stored.count(name)) << "no reference fingerprint for " << name;
    EXPECT_EQ(hex, stored.at(name)) << name << ": fingerprint changed"
                                    << " (an intended physics change? make regen-determinism)";
  }
  EXPECT_EQ(stored.size(), now.size()) << "the stored file names scenes the engine no longer runs";
}

TEST(PhysicsStamp, IsTheHashOfWhatTheEngineDoes) {
  // the stamp comes from behaviour alone: recomputed from the fingerprints
  // the engine gives now, it is the engine's; so a rewrite that keeps every
  // bit keeps the stamp (no source text enters it)
  EXPECT_EQ(physics_stamp_of(fingerprints_now(), physics_keys_text()), physics_stamp());
  EXPECT_EQ(physics_stamp().size(), 12u);
}

TEST(PhysicsStamp, MovesWithAPhysicalConstant) {
  const std::string keys = physics_keys_text();
  // one constant of the physics changed for the reference scenes: other bits, another stamp
  const std::string fp = stored_fingerprints(),
                    changed = fingerprints_now({"contact.friction=0.5"});
  EXPECT_NE(changed, fp);
  EXPECT_NE(physics_stamp_of(changed, keys), physics_stamp());
  // one key's default changed, even where the reference scenes would not feel it
  std::string other_keys = keys;
  const size_t at = other_keys.find("output.cover_threshold=0.1\n");
  ASSERT_NE(at, std::string::npos) << keys;
  other_keys.replace(at, std::string("output.cover_threshold=0.1").size(),
                     "output.cover_threshold=0.2");
  EXPECT_NE(physics_stamp_of(fp, other_keys), physics_stamp());
}

TEST(Determinism, AdvanceEqualsSteppingOneStepAtATime) {
  // advance() fuses the half kicks that meet between steps; it must give the
  // bits of step() called as often, accumulators and clock included
  const Params p = params_of({{"sediment", {{"count", 50}}},
                              {"box", {{"length_x", 0.4}, {"width_y", 0.4}}},
                              {"time", {{"dt", 1e-5}}}});
  const Model m = make_model(p);
  State a = make_initial_state(p, m.d);
  prepare_state(m, a);
  State b = a;
  for (int i = 0; i < 20000; ++i) step(m, a);  // 0.2 s: falling, landing, rolling in the flow
  for (int chunk : {1, 2, 7, 990, 19000}) advance(m, b, chunk);
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(state_fingerprint(a), state_fingerprint(b));
  EXPECT_EQ(0, std::memcmp(&a.acc, &b.acc, sizeof a.acc));
  EXPECT_GT(a.acc.bed_impacts, 0);
  EXPECT_GT(a.acc.momentum_x_dt, 0);
  for (auto v : {&Pebbles::px, &Pebbles::pwx, &Pebbles::fx, &Pebbles::tz, &Pebbles::speed})
    EXPECT_EQ(0, std::memcmp((a.peb.*v).data(), (b.peb.*v).data(), a.peb.n * sizeof(double)));
}

TEST(Observables, BlockAveragingRecoversTheErrorOfACorrelatedSeries) {
  // AR(1) with coefficient a: the true standard error of the mean is
  // sigma_x / sqrt(n) * sqrt((1 + a) / (1 - a)).
  const double a = 0.8;
  Rng rng(11);
  const size_t n = 1 << 16;
  int inside = 0;
  const int trials = 20;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(n);
    double v = 0;
    for (size_t i = 0; i < n; ++i) {
      // Box-Muller normal
      const double u1 = rng.uniform() + 1e-300, u2 = rng.uniform();
      const double g = std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
      v = a * v + std::sqrt(1 - a * a) * g;
      x[i] = v;
    }
    const Mean m = block_mean(x, 0);
    const double truth = 1.0 / std::sqrt(double(n)) * std::sqrt((1 + a) / (1 - a));
    EXPECT_NEAR(m.stderr_, truth, 0.35 * truth);
    if (std::fabs(m.value) < 2 * truth) ++inside;
  }
  EXPECT_GE(inside, 16);  // ~95 % of means within 2 standard errors
}

TEST(Observables, RunWritesFluxEnergyAndCoverWithErrors) {
  const Params p = params_of({{"sediment", {{"sigma", 0.3}}},
                              {"time", {{"duration", 0.6}, {"transient", 0.2}, {"dt", 5e-6}}},
                              {"output", {{"progress", false}}}});
  const RunResult r = run_simulation(p, {});
  ASSERT_EQ(r.status, "completed");
  EXPECT_EQ(r.recorder.series[Series::q_s].size(), 6u);
  EXPECT_GT(r.summary["Q_s"]["mean"].get<double>(), 0.0);
  EXPECT_GT(r.summary["Phi_E"]["mean"].get<double>(), 0.0);
  EXPECT_TRUE(std::isfinite(r.summary["Q_s"]["stderr"].get<double>()));
  EXPECT_EQ(r.summary["Q_s"]["windows"].get<long>(), 4);
}

TEST(Observables, MserFindsTheEndOfARampTransient) {
  // 40 windows of linear rise, then 200 of stationary noise
  Rng rng(21);
  std::vector<double> x;
  for (int i = 0; i < 40; ++i) x.push_back(100.0 * i / 40 + (rng.uniform() - 0.5) * 4);
  for (int i = 0; i < 200; ++i) x.push_back(100.0 + (rng.uniform() - 0.5) * 4);
  const size_t d = mser_truncation(x, 0);
  EXPECT_GE(d, 35u);
  EXPECT_LE(d, 50u);
  // a series still drifting has no end of transient
  std::vector<double> ramp;
  for (int i = 0; i < 100; ++i) ramp.push_back(i);
  EXPECT_EQ(mser_truncation(ramp, 0), ramp.size());
}

TEST(Observables, AdaptiveRunStopsAtTheTargetErrorAndRecordsTheTransient) {
  const Params p = params_of({{"sediment", {{"sigma", 0.3}}},
                              {"time",
                               {{"dt", 1e-5},
                                {"duration", 30.0},
                                {"transient", 0.5},
                                {"adaptive", true},
                                {"target_rel_error", 0.05}}},
                              {"output", {{"progress", false}, {"snapshot_interval", 0.0}}}});
  const RunResult r = run_simulation(p, {});
  ASSERT_EQ(r.status, "completed");
  const auto& s = r.summary;
  EXPECT_EQ(s["stop_reason"], "target error reached");
  EXPECT_LT(s["simulated_s"].get<double>(), 30.0);
  EXPECT_TRUE(s["transient_detected"].get<bool>());
  EXPECT_GE(s["transient_s"].get<double>(), 0.5);
  EXPECT_LE(s["Q_s"]["stderr"].get<double>(), 0.05 * s["Q_s"]["mean"].get<double>());
  EXPECT_LE(s["Phi_E"]["stderr"].get<double>(), 0.05 * s["Phi_E"]["mean"].get<double>());
}
