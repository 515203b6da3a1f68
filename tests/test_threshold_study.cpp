// The threshold study's table (analysis/lib/threshold_study.cpp) on hand-made runs whose flux
// follows Q_s = a (Theta - Theta_c)^1.5 exactly, with a known Theta_c per bed, start and run
// length: the held fits must return it, the groups, drift, beds' scatter and the stage mapping
// must follow from it.
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "lib/threshold_study.hpp"

using nlohmann::json;

namespace {

const std::vector<double> kThetas = {0.02,  0.03, 0.035, 0.04,  0.045, 0.05,
                                     0.055, 0.06, 0.07,  0.083, 0.1};

// the threshold a run "has": per bed, per run length (drifting down as the runs lengthen)
double true_threshold(double sigma, long long seed, double length) {
  const double bed = sigma <= 0.6 ? 0.045 : 0.035;
  const double beds = 0.002 * (seed - 2);  // seeds 1, 2, 3: -0.002, 0, +0.002
  return bed + beds + 0.004 * 8 / length;
}

analysis::Table study(bool moving, const std::vector<long long>& seeds,
                      const std::vector<double>& lengths) {
  analysis::Table t;
  for (long long seed : seeds)
    for (double length : lengths)
      for (double sigma : {0.1, 0.3, 0.6, 1.5})
        for (double th : kThetas) {
          analysis::Run r;
          r.file = "synthetic";
          r.theta = th;
          r.sigma = r.sigma_nominal = sigma;
          r.chi = 0.36;
          r.h_b = 0.04;
          r.seed = seed;
          const double ex = th - true_threshold(sigma, seed, length);
          r.q_s = ex > 0 ? 2000 * std::pow(ex, 1.5) : 0.0;
          r.q_s_err = 0.02 * r.q_s + 0.005;
          r.phi_e = ex > 0 ? 100 * ex : 0.0;
          r.phi_e_err = 0.02 * r.phi_e + 0.005;
          r.cover = 0.1;
          r.cover_err = 0.01;
          r.parameters = {{"time.duration", length}, {"sediment.sigma", sigma}};
          if (moving) r.parameters["flow.start_shields"] = 0.15;
          t.runs.push_back(r);
        }
  return t;
}

analysis::Table joined(std::vector<analysis::Table> parts) {
  analysis::Table t;
  for (auto& p : parts) t.runs.insert(t.runs.end(), p.runs.begin(), p.runs.end());
  return t;
}

const json& result() {
  static const json j = analysis::threshold_study(
      joined({study(false, {1}, {8, 16, 32}), study(false, {2, 3}, {8}), study(true, {1}, {8})}));
  return j;
}

TEST(ThresholdStudy, TheHeldFitsFindEachGroupsThreshold) {
  // groups: rest seed 1 at 8, 16, 32 s, rest seeds 2 and 3 at 8 s, moving seed 1 at 8 s
  ASSERT_EQ(result()["groups"].size(), 6u);
  for (const json& g : result()["groups"])
    for (const json& e : g["per_sigma"]) {
      const double want = true_threshold(e["sigma"].get<double>(), g["seed"].get<long long>(),
                                         g["duration_s"].get<double>());
      ASSERT_TRUE(e["held"]["ok"].get<bool>()) << g.dump();
      EXPECT_NEAR(e["held"]["theta_c"].get<double>(), want, 2e-4) << e.dump();
    }
}

TEST(ThresholdStudy, BedrockAndCoverApartWithTheDriftAndTheBedsScatter) {
  const json& rest = result()["thresholds"]["rest"];
  // the longest run of the bed with the most lengths (seed 1, 32 s): 0.045 - 0.002 + 0.001
  EXPECT_EQ(rest["bedrock"]["seed"].get<long long>(), 1);
  EXPECT_EQ(rest["bedrock"]["duration_s"].get<double>(), 32.0);
  EXPECT_NEAR(rest["bedrock"]["value"].get<double>(), 0.044, 2e-4);
  EXPECT_NEAR(rest["cover"]["value"].get<double>(), 0.034, 2e-4);
  // 16 s read 0.045: 0.001 from 32 s, far beyond the fits' error: not converged
  EXPECT_NEAR(rest["bedrock"]["previous_value"].get<double>(), 0.045, 2e-4);
  EXPECT_FALSE(rest["bedrock"]["converged"].get<bool>());
  // three beds at 8 s: 0.047, 0.049, 0.051: sd 0.002, in the error
  EXPECT_EQ(rest["bedrock"]["beds"].get<int>(), 3);
  EXPECT_NEAR(rest["bedrock"]["bed_sd"].get<double>(), 0.002, 2e-4);
  EXPECT_GE(rest["bedrock"]["stderr"].get<double>(), 0.0019);
  // the moving start has one bed and one length: no drift, no beds' scatter
  const json& moving = result()["thresholds"]["moving"];
  EXPECT_NEAR(moving["bedrock"]["value"].get<double>(), 0.047, 2e-4);
  EXPECT_FALSE(moving["bedrock"].contains("converged"));
  EXPECT_FALSE(moving["bedrock"].contains("bed_sd"));
}

TEST(ThresholdStudy, TheFitsDocumentsFormAndTheStageMappingReadTheBedrocksFromRest) {
  const json& fam = result()["families"][0];
  const double tc = fam["theta_c"]["value"].get<double>();
  EXPECT_EQ(tc, result()["thresholds"]["rest"]["bedrock"]["value"].get<double>());
  const json templ = {{"base", {{"fidelity", "standard"}}},
                      {"sweep", {{"sediment.sigma", {0.1, 1.0}}}},
                      {"seeds", {1, 2}}};
  const json s = analysis::stage_study(result(), templ, {1.25, 4.1});
  ASSERT_EQ(s["sweep"]["flow.shields"].size(), 2u);
  EXPECT_NEAR(s["sweep"]["flow.shields"][0].get<double>(), tc * 2.25, 5e-5);
  EXPECT_NEAR(s["sweep"]["flow.shields"][1].get<double>(), tc * 5.1, 5e-5);
  EXPECT_EQ(s["seeds"], templ["seeds"]);
  // a template that already sweeps Theta is refused
  json bad = templ;
  bad["sweep"]["flow.shields"] = {0.1};
  EXPECT_THROW(analysis::stage_study(result(), bad, {1.25}), std::invalid_argument);
}

TEST(ThresholdStudy, TheTableNamesEveryGroupAndTheFreeFitsDomain) {
  const std::string md = analysis::threshold_markdown(result());
  EXPECT_NE(md.find("| rest | 1 | 32 | 0.3 | "), std::string::npos) << md;
  EXPECT_NE(md.find("| moving | 1 | 8 | 1.5 | "), std::string::npos) << md;
  EXPECT_NE(md.find("| rest | 3 | 8 | "), std::string::npos) << md;
}

}  // namespace
