// The error budget that `bedload plan` prints (engine/setup/error_budget.cpp), on a hand-made
// model whose numbers give the expected errors and biases in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <string>

#include "cli_scratch.hpp"
#include "setup/error_budget.hpp"
#include "setup/study.hpp"

using nlohmann::json;

namespace {

json obs(double bias, double se) { return {{"bias", bias}, {"bias_stderr", se}}; }

json point(double dt, double k, double bq, double be) {
  return {{"value", dt},
          {"tied_values", {{"contact.stiffness", k}}},
          {"Q_s", obs(bq, 0.01)},
          {"Phi_E", obs(be, 0.02)},
          {"cover", obs(0.0, 0.01)}};
}

json scatter(double within, double bed) {
  return {{"seeds", 8},
          {"total_sd", std::hypot(within, bed)},
          {"within_run_sd", within},
          {"bed_sd", bed}};
}

// two scenes: the bedrock at the paper's Theta, a cover at the matched stage
std::string write_model(const bedload::test::Scratch& dir) {
  json scene_a = {{"scene",
                   {{"sediment.sigma", 0.3},
                    {"flow.shields", 0.083},
                    {"time.duration", 10.0},
                    {"time.transient", 2.0}}},
                  {"scatter",
                   {{"Q_s", scatter(0.12, 0.09)},
                    {"Phi_E", scatter(0.16, 0.12)},
                    {"cover", scatter(0.08, 0.06)}}},
                  {"points",
                   {point(1e-6, 2e8, 0, 0), point(2e-6, 2e8, 0.01, -0.02),
                    point(1e-5, 2e8, -0.02, 0.04), point(3.16e-5, 2e7, 0.5, 0.5)}}};
  json scene_b = scene_a;
  scene_b["scene"]["sediment.sigma"] = 1.0;
  scene_b["scene"]["flow.shields"] = 0.209;
  const json model = {{"knob", "time.dt"}, {"reference", 1e-6}, {"scenes", {scene_a, scene_b}}};
  const std::string path = dir / "model.json";
  std::ofstream(path) << model.dump();
  return path;
}

TEST(ErrorBudget, APointsErrorIsTheBedsAndTheRunsScatterOverItsSeeds) {
  bedload::test::Scratch dir("error-budget", "formula");
  const auto model = bedload::read_error_model(write_model(dir));
  ASSERT_EQ(model.size(), 2u);
  // 4 s averaged (half the model's 8) on 4 beds: sqrt((0.09^2 + 0.12^2 * 2) / 4)
  const auto e = bedload::expected_error(model, 0.3, 0.083, 2e-6, 2e8, 4.0, 4);
  EXPECT_NEAR(e.q_s, std::sqrt((0.09 * 0.09 + 0.12 * 0.12 * 2) / 4), 1e-12);
  EXPECT_NEAR(e.phi_e, std::sqrt((0.12 * 0.12 + 0.16 * 0.16 * 2) / 4), 1e-12);
  // the bias at 2e-6 exactly: |0.01| + 0.01 and |-0.02| + 0.02
  EXPECT_NEAR(e.bias_q_s, 0.02, 1e-12);
  EXPECT_NEAR(e.bias_phi_e, 0.04, 1e-12);
  // a dt between two measured ones reads the one below; k/10 is never read at full k
  const auto mid = bedload::expected_error(model, 0.3, 0.083, 1.5e-5, 2e8, 8.0, 1);
  EXPECT_NEAR(mid.bias_q_s, 0.03, 1e-12);
  const auto big = bedload::expected_error(model, 0.3, 0.083, 5e-5, 2e8, 8.0, 1);
  EXPECT_NEAR(big.bias_phi_e, 0.06, 1e-12);  // 1e-5's, not k/10's 0.5
  const auto soft = bedload::expected_error(model, 0.3, 0.083, 5e-5, 2e7, 8.0, 1);
  EXPECT_NEAR(soft.bias_q_s, 0.51, 1e-12);
  // below every measured dt the bias is not guessed
  EXPECT_TRUE(std::isnan(bedload::expected_error(model, 0.3, 0.083, 5e-7, 2e8, 8, 1).bias_q_s));
}

TEST(ErrorBudget, ThePointTakesTheNearestMeasuredScene) {
  bedload::test::Scratch dir("error-budget", "nearest");
  const auto model = bedload::read_error_model(write_model(dir));
  EXPECT_EQ(bedload::nearest_scene(model, 0.4, 0.07).sigma, 0.3);
  EXPECT_EQ(bedload::nearest_scene(model, 2.0, 0.2).sigma, 1.0);
}

TEST(ErrorBudget, PlanCountsSeedsAsBedsAndAppliesTheRule) {
  bedload::test::Scratch dir("error-budget", "plan");
  const auto model = bedload::read_error_model(write_model(dir));
  const json study = {{"base",
                       {{"flow.shields", 0.083},
                        {"sediment.sigma", 0.3},
                        {"time.dt", 1e-5},
                        {"time.duration", 10.0},
                        {"time.transient", 2.0}}},
                      {"seeds", {1, 2, 3, 4}}};
  const auto points = bedload::expand_study(study, "plan-test");
  const std::string text = bedload::plan_errors(points, "plan-test", model, "model.json");
  // one scene on 4 beds: Q_s sqrt((0.09^2 + 0.12^2) / 4) = 7.5 %; bias 0.03 / 0.075 = 0.4
  EXPECT_NE(text.find("1 scenes"), std::string::npos) << text;
  EXPECT_NE(text.find("Q_s 7.5 %"), std::string::npos) << text;
  // Phi_E: error sqrt((0.12^2 + 0.16^2) / 4) = 10 %, bias 0.06: 0.6 of it
  EXPECT_NE(text.find("largest bias of a point over its error: 0.60"), std::string::npos) << text;
  EXPECT_EQ(text.find("an exponent across"), std::string::npos) << text;  // one scene: none
}

// Across sigma the exponent's bias is the range of the points' biases (+- their s.e.) over the
// log range of sigma: at 1e-5 every scene reads Q_s -0.02 +- 0.01 and Phi_E 0.04 +- 0.02, so
// the biases span -0.03 to 0.06: 0.09 over ln(1 / 0.3)
TEST(ErrorBudget, AnExponentsBiasIsTheRangeOfThePointsBiasesOverTheLogRange) {
  bedload::test::Scratch dir("error-budget", "exponent");
  const auto model = bedload::read_error_model(write_model(dir));
  const json study = {{"base", {{"flow.shields", 0.083}, {"time.dt", 1e-5}}},
                      {"sweep", {{"sediment.sigma", {0.3, 0.5, 1.0}}}},
                      {"seeds", {1}}};
  const std::string text =
      bedload::plan_errors(bedload::expand_study(study, "plan-test"), "plan-test", model, "m");
  char want[96];
  std::snprintf(want, sizeof want, "an exponent across 3 sigma (0.3-1): bias <= %.3f",
                0.09 / std::log(1 / 0.3));
  EXPECT_NE(text.find(want), std::string::npos) << text;
}

TEST(ErrorBudget, AModelThatIsNotABiasTableIsRefusedWithItsPath) {
  bedload::test::Scratch dir("error-budget", "bad");
  const std::string path = dir / "fits.json";
  std::ofstream(path) << R"({"knob": "contact.stiffness", "scenes": []})";
  try {
    bedload::read_error_model(path);
    FAIL() << "accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos);
  }
}

}  // namespace
