// The time step's bias table (analysis/lib/time_step_bias.cpp) on hand-made summaries whose
// pairs are known: every number of the table is redone here from the values written.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "cli_scratch.hpp"
#include "lib/time_step_bias.hpp"

using nlohmann::json;

namespace {

json summary(double dt, long seed, double q, double phi, double rate, double theta = 0.083) {
  json s = {{"status", "completed"},
            {"wall_s", 10.0 / (dt * 1e6)},
            {"ns_per_particle_step", 25.0},
            {"parameters",
             {{"time.dt", dt},
              {"contact.stiffness", dt > 2e-5 ? 2e7 : 2e8},
              {"seed", seed},
              {"flow.shields", theta},
              {"sediment.sigma", 0.3}}}};
  auto obs = [&](const char* name, double mean, double err) {
    s[name] = {{"mean", mean}, {"stderr", err}};
  };
  obs("Q_s", q, 0.1 * q);
  obs("Phi_E", phi, 0.2 * phi);
  obs("cover", 0.2, 0.01);
  obs("impact_rate", rate, 0.1 * rate);
  obs("kinetic_energy", 1.0, 0.05);
  return s;
}

void write(const bedload::test::Scratch& dir, const std::string& name, const json& s) {
  std::ofstream(dir / (name + ".summary.json")) << s.dump();
}

// Three seeds at the reference dt 1e-6 and at 1e-5; the differences of Q_s are 0.1, 0.2, 0.3
// on reference means 4, 5, 6 (mean 5): bias 0.2 / 5 = 4 %, the pairs' sd 0.1, so the standard
// error 0.1 / sqrt(3) / 5; the unpaired one from the two columns' sds (1.1 and 1).
TEST(BiasTable, PairsEachSeedWithItsReference) {
  bedload::test::Scratch dir("bias", "pairs");
  const double qr[3] = {4, 5, 6}, dq[3] = {0.1, 0.2, 0.3};
  for (int i = 0; i < 3; ++i) {
    write(dir, "r" + std::to_string(i), summary(1e-6, i + 1, qr[i], 2.0, 100));
    write(dir, "x" + std::to_string(i), summary(1e-5, i + 1, qr[i] + dq[i], 2.2, 110));
  }
  std::string table;
  const json j = analysis::paired_bias({dir.dir.string()}, "time.dt", 1e-6, {}, table);
  ASSERT_EQ(j["scenes"].size(), 1u);
  const json& pts = j["scenes"][0]["points"];
  ASSERT_EQ(pts.size(), 2u);
  const json& p = pts[1];
  EXPECT_DOUBLE_EQ(p["value"].get<double>(), 1e-5);
  EXPECT_EQ(p["pairs"].get<int>(), 3);
  EXPECT_NEAR(p["Q_s"]["bias"].get<double>(), 0.04, 1e-12);
  EXPECT_NEAR(p["Q_s"]["bias_stderr"].get<double>(), 0.1 / std::sqrt(3.0) / 5, 1e-12);
  EXPECT_NEAR(p["Q_s"]["unpaired_stderr"].get<double>(), std::sqrt((1.21 + 1.0) / 3.0) / 5, 1e-12);
  EXPECT_NEAR(p["Q_s"]["run_relative_error"].get<double>(), 0.1, 1e-12);
  // 2 * (pairs' sd / mean) / 3 % = 2 * 0.02 / 0.03 -> 1.78, so 2 seeds
  EXPECT_EQ(p["Q_s"]["seeds_to_resolve_target"].get<double>(), 2.0);
  EXPECT_NEAR(p["Phi_E"]["bias"].get<double>(), 0.1, 1e-12);
  // the energy per impact: 2.2 / 110 against 2 / 100, no change
  EXPECT_NEAR(p["energy_per_impact"]["bias"].get<double>(), 0.0, 1e-12);
  EXPECT_NEAR(p["impact_rate"]["bias"].get<double>(), 0.1, 1e-12);
  // the reference against itself: no bias, no scatter of the differences
  EXPECT_EQ(pts[0]["Q_s"]["bias"].get<double>(), 0.0);
  EXPECT_NE(table.find("# scene sigma=0.3 theta=0.083"), std::string::npos);
  // the scatter split: the reference's sd 1 on a mean of 5; the pairs' sd 0.1, so one run's own
  // variance is 0.1^2 / 2 and the beds' the rest
  const json& sc = j["scenes"][0]["scatter"]["Q_s"];
  EXPECT_NEAR(sc["total_sd"].get<double>(), 0.2, 1e-12);
  EXPECT_NEAR(sc["within_run_sd"].get<double>(), std::sqrt(0.005) / 5, 1e-12);
  EXPECT_NEAR(sc["bed_sd"].get<double>(), std::sqrt(1 - 0.005) / 5, 1e-12);
}

// A seed that has no reference run is left out of the pairs; scenes are kept apart.
TEST(BiasTable, UnpairedSeedsAndOtherScenesStayOut) {
  bedload::test::Scratch dir("bias", "unpaired");
  write(dir, "r1", summary(1e-6, 1, 4, 2, 100));
  write(dir, "r2", summary(1e-6, 2, 6, 2, 100));
  write(dir, "x1", summary(2e-6, 1, 4.4, 2, 100));
  write(dir, "x2", summary(2e-6, 2, 6.6, 2, 100));
  write(dir, "x3", summary(2e-6, 3, 100, 2, 100));  // no reference: must not count
  write(dir, "o1", summary(1e-6, 1, 1, 1, 10, 0.209));
  write(dir, "o2", summary(2e-6, 1, 2, 1, 10, 0.209));
  std::string table;
  const json j = analysis::paired_bias({dir.dir.string()}, "time.dt", 1e-6, {}, table);
  ASSERT_EQ(j["scenes"].size(), 2u);
  for (const json& sc : j["scenes"]) {
    const json& p = sc["points"][1];
    if (sc["scene"]["flow.shields"].get<double>() == 0.083) {
      EXPECT_EQ(p["pairs"].get<int>(), 2);
      EXPECT_NEAR(p["Q_s"]["bias"].get<double>(), 0.1, 1e-12);
    } else {
      EXPECT_EQ(p["pairs"].get<int>(), 1);
      EXPECT_NEAR(p["Q_s"]["bias"].get<double>(), 1.0, 1e-12);
      EXPECT_TRUE(p["Q_s"]["bias_stderr"].is_null());  // one pair has no scatter
    }
  }
}

// The stiffness changed with the time step (k/10 at its own dt) is tied: the runs stay one
// scene, and the point records the tied value.
TEST(BiasTable, TiedKeysJoinTheSceneAndAreRecorded) {
  bedload::test::Scratch dir("bias", "tied");
  write(dir, "r1", summary(1e-6, 1, 4, 2, 100));
  write(dir, "k1", summary(3.16e-5, 1, 3, 2, 100));
  std::string table;
  const json untied = analysis::paired_bias({dir.dir.string()}, "time.dt", 1e-6, {}, table);
  EXPECT_EQ(untied["scenes"].size(), 1u);  // k/10 alone has no reference: its scene is dropped
  EXPECT_EQ(untied["scenes"][0]["points"].size(), 1u);
  const json j =
      analysis::paired_bias({dir.dir.string()}, "time.dt", 1e-6, {"contact.stiffness"}, table);
  ASSERT_EQ(j["scenes"].size(), 1u);
  const json& p = j["scenes"][0]["points"][1];
  EXPECT_NEAR(p["Q_s"]["bias"].get<double>(), -0.25, 1e-12);
  EXPECT_EQ(p["tied_values"]["contact.stiffness"].get<double>(), 2e7);
}

TEST(BiasTable, TwoRunsOfOneSeedAtOneValueAreAnError) {
  bedload::test::Scratch dir("bias", "twice");
  write(dir, "a", summary(1e-6, 1, 4, 2, 100));
  write(dir, "b", summary(1e-6, 1, 5, 2, 100));
  std::string table;
  EXPECT_THROW(analysis::paired_bias({dir.dir.string()}, "time.dt", 1e-6, {}, table),
               std::invalid_argument);
}

}  // namespace
