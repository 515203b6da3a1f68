// Claimed errors against the seeds' scatter (lib/seed_scatter.hpp) on hand-made runs: pairs
// whose difference is known in units of their errors.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/seed_scatter.hpp"

namespace {

analysis::Run run(const std::string& study, long long seed, double sigma, double q, double qe) {
  analysis::Run r;
  r.file = "out/" + study + "/runs/p" + std::to_string(seed) + ".summary.json";
  r.seed = seed;
  r.sigma_nominal = r.sigma = sigma;
  r.q_s = q;
  r.q_s_err = qe;
  r.phi_e = 1;
  r.phi_e_err = 0;  // no error on either side: left out
  r.cover = 0;
  r.cover_err = 0;
  r.parameters = {{"seed", seed}, {"sediment.sigma", sigma}};
  return r;
}

}  // namespace

TEST(SeedScatter, PairsOfSeedsAtOneSceneInUnitsOfTheirErrors) {
  analysis::Table t;
  // bedrock: two seeds 3 combined errors apart (e = 1 each: combined √2)
  t.runs.push_back(run("a", 1, 0.3, 10, 1));
  t.runs.push_back(run("a", 2, 0.3, 10 + 3 * std::sqrt(2.0), 1));
  // cover: three seeds, each pair exactly one combined error apart in size
  t.runs.push_back(run("a", 1, 2, 0, 1));
  t.runs.push_back(run("a", 2, 2, std::sqrt(2.0), 1));
  t.runs.push_back(run("a", 3, 2, 0, 1));  // with seed 1: z = 0
  // another study at another scene: never paired with study a
  t.runs.push_back(run("b", 3, 0.5, 100, 1));
  const auto rows = analysis::seed_scatter(t);
  ASSERT_EQ(rows.size(), 2u) << "one row per study, observable and regime with a pair";
  EXPECT_EQ(rows[0].regime, "bedrock");
  EXPECT_EQ(rows[0].pairs, 1);
  EXPECT_NEAR(rows[0].rms_z, 3, 1e-12);
  EXPECT_EQ(rows[1].regime, "cover");
  EXPECT_EQ(rows[1].pairs, 3);
  EXPECT_NEAR(rows[1].rms_z, std::sqrt(2.0 / 3.0), 1e-12);  // z = -1, 0, 1
  EXPECT_NEAR(rows[1].median_abs_z, 1, 1e-12);
  const std::string md = analysis::seed_scatter_markdown(rows);
  EXPECT_NE(md.find("| a | Q_s | bedrock | 1 | 3 (> 2) |"), std::string::npos) << md;
  // a scene's other beds in another folder are paired with it, and the row names both
  t.runs.push_back(run("a_beds", 4, 0.3, 10, 1));
  const auto joined = analysis::seed_scatter(t);
  ASSERT_EQ(joined.size(), 2u);
  const auto& bedrock = joined[0].regime == "bedrock" ? joined[0] : joined[1];
  EXPECT_EQ(bedrock.study, "a + a_beds");
  EXPECT_EQ(bedrock.pairs, 3);
  EXPECT_NEAR(bedrock.rms_z, std::sqrt(6.0), 1e-12);  // z = -3, 0, 3
}
