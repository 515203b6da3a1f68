// The paper's items moved to its transport stage (lib/matched_stage.hpp): the Θ each lands on,
// what is dropped, the per-Θ slope in units of the threshold, and the scored table.
#include <gtest/gtest.h>

#include <cmath>

#include "lib/check.hpp"
#include "lib/first_screen.hpp"
#include "lib/matched_stage.hpp"

using nlohmann::json;

namespace {

// the paper's threshold 0.012, the model's 0.05: the paper's Θ 0.043 (stage 2.583) lands on
// 0.05 × 3.583 = 0.1792, 0.083 (stage 5.917) on 0.3458; 0.027 has no run here
const std::vector<double> kRunThetas = {0.1792, 0.3458, 0.1792};

json bands() {
  return {{"items",
           {{{"id", "theta_c"}, {"family", "theta_c"}, {"paper", 0.012}, {"band", {0.006, 0.018}}},
            {{"id", "p@0.043"},
             {"study", "paper"},
             {"what", "p"},
             {"fit", {{"law", "eq27_tool_cover"}, {"where", {{"theta", 0.043}}}}},
             {"parameter", "p"},
             {"paper", 2.77},
             {"band", {2.17, 3.37}}},
            {{"id", "p@0.027"},
             {"study", "paper"},
             {"fit", {{"law", "eq27_tool_cover"}, {"where", {{"theta", 0.027}}}}},
             {"parameter", "p"},
             {"paper", 2.11},
             {"band", {1.51, 2.71}}},
            {{"id", "slope"},
             {"study", "paper"},
             {"per_theta", true},
             {"fit", {{"law", "eq24_sigma0_affine"}, {"where", json::object()}}},
             {"parameter", "slope"},
             {"paper", 20},
             {"band", {10, 30}}}}}};
}

json fits() {
  auto fit = [](const std::string& law, const std::string& subset, const std::string& par,
                double v, double e) {
    return json{{"law", law},
                {"subset", subset},
                {"ok", true},
                {"parameters", {{par, {{"value", v}, {"stderr", e}}}}}};
  };
  return {{"families", {{{"theta_c", {{"value", 0.05}, {"method", "given"}}}}}},
          {"fits",
           {fit("eq27_tool_cover", "theta=0.1792", "p", 2.5, 0.1),
            fit("eq27_tool_cover", "theta=0.3458", "p", 9.0, 0.1),
            fit("eq24_sigma0_affine", "", "slope", 5.0, 0.5)}}};
}

}  // namespace

TEST(MatchedStage, EachItemLandsOnTheRunAtThePapersStage) {
  const auto m = analysis::stage_map(bands(), fits(), kRunThetas);
  EXPECT_DOUBLE_EQ(m.theta_c_paper, 0.012);
  EXPECT_DOUBLE_EQ(m.theta_c_model, 0.05);
  ASSERT_EQ(m.thetas.size(), 2u) << "the runs' Θ, once each";
  EXPECT_NEAR(m.stage(0.043), 31.0 / 12.0, 1e-12);
  EXPECT_DOUBLE_EQ(m.theta_at(0.043), 0.1792);
  EXPECT_DOUBLE_EQ(m.theta_at(0.083), 0.3458);
  EXPECT_TRUE(std::isnan(m.theta_at(0.027))) << "no run at stage 1.25";
  EXPECT_TRUE(std::isnan(m.theta_at(0.045))) << "0.5 % of the stage's Θ, not the nearest";
  EXPECT_THROW(analysis::stage_map(bands(), json{{"families", json::array()}}, kRunThetas),
               std::invalid_argument)
      << "fits without a threshold cannot be placed on a stage";
}

TEST(MatchedStage, BandsMoveTheirThetaDropThresholdsAndScaleASlopePerTheta) {
  const auto m = analysis::stage_map(bands(), fits(), kRunThetas);
  std::vector<std::string> dropped;
  const json sb = analysis::bands_at_stage(bands(), m, &dropped);
  ASSERT_EQ(sb["items"].size(), 2u);
  EXPECT_EQ(dropped, (std::vector<std::string>{"bands:theta_c", "bands:p@0.027"}));
  EXPECT_DOUBLE_EQ(sb["items"][0]["fit"]["where"]["theta"].get<double>(), 0.1792);
  EXPECT_NE(sb["items"][0]["what"].get<std::string>().find("at stage 2.58 (Θ 0.1792)"),
            std::string::npos);
  const auto rows = analysis::check_bands(sb, {{"paper", fits()}});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_DOUBLE_EQ(rows[0].value, 2.5);
  EXPECT_EQ(rows[0].verdict, "pass");
  // 5 per unit Θ with Θc 0.05 is 5 × 0.05 / 0.012 = 20.8 per the paper's unit: in band
  EXPECT_NEAR(rows[1].value, 5.0 * 0.05 / 0.012, 1e-9);
  EXPECT_NEAR(rows[1].stderr_, 0.5 * 0.05 / 0.012, 1e-9);
  EXPECT_EQ(rows[1].verdict, "pass");
}

TEST(MatchedStage, FindingsMoveEverySceneAndTheirThreshold) {
  const auto m = analysis::stage_map(bands(), fits(), kRunThetas);
  const json findings = {
      {"theta_c", 0.012},
      {"items",
       {{{"id", "decay"},
         {"what", "ratio"},
         {"num", {0.083, 2.0}},
         {"den", {{0.083, 0.3}, {0.083, 0.6}}}},
        {{"id", "rest"}, {"at", {0.005, 0.3}}},
        {{"id", "linear"}, {"at", {0.043, 0.3}}, {"at2", {0.027, 0.3}}}}}};
  std::vector<std::string> dropped;
  const json sf = analysis::findings_at_stage(findings, m, &dropped);
  EXPECT_DOUBLE_EQ(sf["theta_c"].get<double>(), 0.05);
  ASSERT_EQ(sf["items"].size(), 1u);
  EXPECT_DOUBLE_EQ(sf["items"][0]["num"][0].get<double>(), 0.3458);
  EXPECT_DOUBLE_EQ(sf["items"][0]["den"][1][0].get<double>(), 0.3458);
  EXPECT_DOUBLE_EQ(sf["items"][0]["den"][1][1].get<double>(), 0.6) << "σ stays";
  EXPECT_EQ(dropped, (std::vector<std::string>{"findings:rest", "findings:linear"}))
      << "an item is dropped when any of its scenes has no stage";
}

TEST(MatchedStage, TheTableHasARowPerStageThenTheLawsAcrossThem) {
  const auto m = analysis::stage_map(bands(), fits(), kRunThetas);
  const json sb = analysis::bands_at_stage(bands(), m);
  const auto checked = analysis::check_bands(sb, {{"paper", fits()}});
  const json no_findings = {{"items", json::array()}};
  const auto rows = analysis::stage_rows(m, sb, checked, no_findings, {});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].finding.rfind("stage 2.58", 0), 0u) << rows[0].finding;
  EXPECT_EQ(rows[1].finding, "across the stages");
  const std::string md = analysis::stage_section_markdown(m, rows, {"bands:theta_c"});
  EXPECT_NE(md.find("2 items scored: 2 in band, 0 out"), std::string::npos) << md;
  EXPECT_NE(md.find("`bands:theta_c`"), std::string::npos) << md;
  // the first screen reads the same rows by stage-bands:ID
  const json spec = {{"rows", {{{"finding", "tools"}, {"items", {"stage-bands:p@0.043"}}}}}};
  const auto screen = analysis::first_screen(spec, {}, {}, checked, {});
  EXPECT_EQ(screen[0].word, "reproduces");
  EXPECT_EQ(screen[0].items[0].ref, "stage-bands:p@0.043");
  const auto without = analysis::first_screen(spec, {}, {});
  EXPECT_EQ(without[0].items[0].verdict, "missing") << "no stage study given";
}
