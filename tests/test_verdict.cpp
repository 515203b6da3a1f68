// The code that says "reproduces": the bands' verdicts (analysis/lib/check.cpp), the findings'
// scores (score.cpp, the logarithmic band) and the first screen's word for each finding
// (first_screen.cpp), table-driven, each case at a band's edge or just beyond it.
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/check.hpp"
#include "lib/first_screen.hpp"
#include "lib/score.hpp"
#include "lib/summaries.hpp"

using nlohmann::json;

namespace {

// A fits document with one fit (law "law_a", subset "sigma=1") whose parameter "k" is
// value +- err, its domain as given, and one family holding theta_c.
json fits_with(double value, double err, const std::string& domain = "valid") {
  json fit = {{"law", "law_a"},
              {"subset", "sigma=1"},
              {"ok", true},
              {"domain", domain},
              {"parameters", {{"k", {{"value", value}, {"stderr", err}}}}}};
  if (domain == "invalid") fit["domain_problems"] = {"exponent outside [0.5, 5]"};
  return {{"fits", {fit}},
          {"families", {{{"theta_c", {{"value", value}, {"stderr", err}, {"domain", domain}}}}}}};
}

json band_item(const json& band) {
  return {
      {"id", "k"},    {"study", "s"},     {"fit", {{"law", "law_a"}, {"where", {{"sigma", 1}}}}},
      {"paper", 1.0}, {"parameter", "k"}, {"band", band}};
}

json error_item(double paper_error) {
  return {
      {"id", "k"},    {"study", "s"},     {"fit", {{"law", "law_a"}, {"where", {{"sigma", 1}}}}},
      {"paper", 1.0}, {"parameter", "k"}, {"paper_error", paper_error}};
}

std::string verdict_of(const json& item, const json& fits) {
  const auto rows = analysis::check_bands({{"items", {item}}}, {{"s", fits}});
  EXPECT_EQ(rows.size(), 1u);
  return rows.empty() ? "" : rows[0].verdict;
}

}  // namespace

TEST(Verdict, ALinearBandPassesAtBothEdgesAndFailsJustBeyondThem) {
  // band [0.8, 1.2]; a small error, so the value alone decides
  struct Case {
    double value;
    const char* verdict;
  } cases[] = {{0.8, "pass"},        {1.2, "pass"}, {1.0, "pass"}, {0.8 - 1e-9, "FAIL"},
               {1.2 + 1e-9, "FAIL"}, {2.4, "FAIL"}, {0.4, "FAIL"}, {-1.0, "FAIL"}};
  for (const auto& c : cases)
    EXPECT_EQ(verdict_of(band_item({0.8, 1.2}), fits_with(c.value, 1e-3)), c.verdict)
        << "value " << c.value;
}

TEST(Verdict, AnErrorWiderThanTheBandIsUndeterminedUnlessTwoErrorsOutside) {
  // band [0.5, 1.5], half-width 0.5: an error above it says nothing either way, unless the value
  // lies more than two errors beyond the band
  struct Case {
    double value, err;
    const char* verdict;
  } cases[] = {{1.0, 0.5, "pass"},
               {1.0, 0.5 + 1e-9, "undetermined"},
               {1.8, 0.6, "undetermined"},               // 0.3 beyond: half an error
               {1.5 + 1.2 - 1e-9, 0.6, "undetermined"},  // two errors beyond
               {1.5 + 1.2 + 1e-6, 0.6, "FAIL"},          // just over two errors
               {0.5 - 1.2 - 1e-6, 0.6, "FAIL"},          // the lower side too
               {0.5 - 1.2 + 1e-6, 0.6, "undetermined"}};
  for (const auto& c : cases)
    EXPECT_EQ(verdict_of(band_item({0.5, 1.5}), fits_with(c.value, c.err)), c.verdict)
        << "value " << c.value << " +- " << c.err;
}

TEST(Verdict, TheThreeSigmaCombinedFormPassesWithinThreeCombinedErrors) {
  // paper 1 +- 0.1, ours +- 0.1: tolerance 3 sqrt(0.02) = 0.4243
  const double tol = 3 * std::sqrt(0.1 * 0.1 + 0.1 * 0.1);
  struct Case {
    double value, err;
    const char* verdict;
  } cases[] = {{1.0 + tol * (1 - 1e-9), 0.1, "pass"},
               {1.0 - tol * (1 - 1e-9), 0.1, "pass"},
               {1.0 + tol * (1 + 1e-9), 0.1, "FAIL"},
               {1.0 - tol * (1 + 1e-9), 0.1, "FAIL"},
               // our error more than 3 x the paper's: undetermined unless more than two of
               // ours beyond the paper's 3 sigma (0.3 + 0.62 here); beyond it, the 3-sigma
               // combined tolerance (0.977) decides
               {1.0, 0.31, "undetermined"},
               {1.9, 0.31, "undetermined"},
               {1.95, 0.31, "pass"},
               {2.0, 0.31, "FAIL"}};
  for (const auto& c : cases)
    EXPECT_EQ(verdict_of(error_item(0.1), fits_with(c.value, c.err)), c.verdict)
        << "value " << c.value << " +- " << c.err;
  const auto rows =
      analysis::check_bands({{"items", {error_item(0.1)}}}, {{"s", fits_with(1, 0.1)}});
  EXPECT_NE(rows[0].band_text.find("3σ combined"), std::string::npos) << rows[0].band_text;
}

TEST(Verdict, InvalidFitsAndMissingItemsNeverPass) {
  // a fit outside its law's domain is invalid whatever the band says
  EXPECT_EQ(verdict_of(band_item({-100, 100}), fits_with(1.0, 1e-3, "invalid")), "invalid");
  json fam = {{"id", "theta_c"}, {"study", "s"}, {"family", "theta_c"}, {"band", {0, 2}}};
  EXPECT_EQ(verdict_of(fam, fits_with(1.0, 1e-3, "invalid")), "invalid");
  EXPECT_EQ(verdict_of(fam, fits_with(1.0, 1e-3)), "pass");
  // a study not run, a law not fitted, a parameter the fit lacks, a fit that failed
  EXPECT_EQ(analysis::check_bands({{"items", {band_item({0, 2})}}}, {})[0].verdict, "missing");
  json other_law = band_item({0, 2});
  other_law["fit"]["law"] = "law_b";
  EXPECT_EQ(verdict_of(other_law, fits_with(1.0, 1e-3)), "missing");
  json other_par = band_item({0, 2});
  other_par["parameter"] = "q";
  EXPECT_EQ(verdict_of(other_par, fits_with(1.0, 1e-3)), "missing");
  json failed = fits_with(1.0, 1e-3);
  failed["fits"][0]["ok"] = false;
  failed["fits"][0]["problem"] = "did not converge";
  const auto rows = analysis::check_bands({{"items", {band_item({0, 2})}}}, {{"s", failed}});
  EXPECT_EQ(rows[0].verdict, "missing");
  EXPECT_NE(rows[0].detail.find("did not converge"), std::string::npos) << rows[0].detail;
  json other_subset = band_item({0, 2});
  other_subset["fit"]["where"] = {{"sigma", 2}};
  EXPECT_EQ(verdict_of(other_subset, fits_with(1.0, 1e-3)), "missing");
}

TEST(Verdict, TheCountLineCountsEachVerdictOnce) {
  std::vector<analysis::CheckRow> rows;
  for (const char* v :
       {"pass", "pass", "FAIL", "undetermined", "invalid", "invalid", "invalid", "missing"}) {
    analysis::CheckRow r;
    r.id = v;
    r.verdict = v;
    rows.push_back(r);
  }
  const std::string md = analysis::report_markdown(rows, "t", "");
  EXPECT_NE(md.find("**2 pass, 1 fail, 1 undetermined, 3 invalid, 1 missing** (of 8"),
            std::string::npos)
      << md.substr(0, 300);
  EXPECT_NE(md.find("| **FAIL** |"), std::string::npos);
}

namespace {
// one finding scored on one run at (Theta 0.1, sigma 1) whose Q_s is q +- e
analysis::ScoreRow scored(const json& band, bool log, double q, double e, double paper = 1.0) {
  json finding = json::object();
  finding["id"] = "f";
  finding["kind"] = "value";
  finding["quantity"] = "Q_s";
  finding["at"] = {0.1, 1.0};
  finding["paper"] = paper;
  finding["band"] = band;
  finding["log"] = log;
  json findings = json::object();
  findings["items"] = json::array({finding});
  analysis::Table t;
  analysis::Run r;
  r.theta = 0.1;
  r.sigma = r.sigma_nominal = 1.0;
  r.q_s = q;
  r.q_s_err = e;
  t.runs.push_back(r);
  return analysis::score_reading(findings, t).at(0);
}
}  // namespace

TEST(Verdict, ALogarithmicBandScoresInDecades) {
  // paper 1, band [0.1, 10] in log10: the edges score -1 and +1, a decade beyond scores -2, +2
  struct Case {
    double value;
    double score;
    const char* verdict;
  } cases[] = {{1.0, 0.0, "in band"},
               {10.0, 1.0, "in band"},
               {0.1, -1.0, "in band"},
               {10.0 * 1.0001, 1.0 + std::log10(1.0001), "out"},
               {0.1 / 1.0001, -1.0 - std::log10(1.0001), "out"},
               {100.0, 2.0, "out"},
               {0.01, -2.0, "out"}};
  for (const auto& c : cases) {
    const auto row = scored({0.1, 10.0}, true, c.value, 1e-6 * c.value);
    EXPECT_NEAR(row.score, c.score, 1e-9) << "value " << c.value;
    EXPECT_EQ(row.verdict, c.verdict) << "value " << c.value;
  }
  // an asymmetric log band: paper 1, band [0.5, 100]: 100 scores +1, 0.5 scores -1
  EXPECT_NEAR(analysis::band_score(100, 1, 0.5, 100, true), 1.0, 1e-12);
  EXPECT_NEAR(analysis::band_score(0.5, 1, 0.5, 100, true), -1.0, 1e-12);
  EXPECT_NEAR(analysis::band_score(10, 1, 0.5, 100, true), 0.5, 1e-12);
  // a linear band with the paper at its lower edge
  EXPECT_EQ(scored({0.0, 0.05}, false, 0.0, 1e-6, 0.0).verdict, "in band");
  EXPECT_EQ(scored({0.0, 0.05}, false, 0.0500001, 1e-9, 0.0).verdict, "out");
  // an error wider than the band: undetermined; far outside it anyway: out
  EXPECT_EQ(scored({0.8, 1.2}, false, 1.3, 0.5).verdict, "undetermined");
  EXPECT_EQ(scored({0.8, 1.2}, false, 5.0, 0.5).verdict, "out");
}

namespace {
analysis::ScreenItem item(const char* verdict, double paper = 1.0, double value = 2.0) {
  analysis::ScreenItem i;
  i.ref = "bands:x";
  i.verdict = verdict;
  i.paper = paper;
  i.value = value;
  return i;
}
}  // namespace

TEST(FirstScreen, EachFindingTakesTheWordItsItemsGive) {
  using V = std::vector<const char*>;
  struct Case {
    V verdicts;
    const char* word;
  } cases[] = {
      {{"in band"}, "reproduces"},
      {{"in band", "in band", "in band"}, "reproduces"},
      {{"in band", "out"}, "partly (1 of 2 in band)"},
      {{"in band", "undetermined"}, "partly (1 of 2 in band)"},
      {{"in band", "invalid", "missing"},
       "partly (1 of 3 in band; 1 fit outside the law's domain)"},
      {{"in band", "invalid", "invalid"},
       "partly (1 of 3 in band; 2 fits outside the law's domain)"},
      {{"out"}, "does not reproduce"},
      {{"out", "undetermined", "invalid"}, "does not reproduce (1 fit outside the law's domain)"},
      {{"undetermined"}, "not decided (no item scored either way)"},
      {{"invalid", "missing"},
       "not decided (no item scored either way; 1 fit outside the law's domain)"},
      {{}, "not decided (no item scored either way)"},
  };
  for (const auto& c : cases) {
    std::vector<analysis::ScreenItem> items;
    for (const char* v : c.verdicts) items.push_back(item(v));
    EXPECT_EQ(analysis::finding_word(items), c.word) << c.verdicts.size() << " items";
  }
}

TEST(FirstScreen, AnItemOutOfBandSaysByWhatFactor) {
  EXPECT_EQ(analysis::off_by(item("out", 0.012, 0.041)), "3.4 × the paper's");
  EXPECT_EQ(analysis::off_by(item("out", 40, 0.157)), "0.0039 × the paper's");
  EXPECT_EQ(analysis::off_by(item("in band", 1, 1.1)), "");
  EXPECT_EQ(analysis::off_by(item("out", 0, 0.2)), "") << "no factor of a zero";
  EXPECT_EQ(analysis::off_by(item("undetermined", 1, 9)), "");
}

TEST(FirstScreen, RowsLookUpBothTablesAndATypoShowsAsMissing) {
  analysis::CheckRow band;
  band.id = "theta_c";
  band.what = "motion threshold";
  band.verdict = "FAIL";
  band.paper = 0.012;
  band.value = 0.041;
  band.stderr_ = 0.002;
  analysis::ScoreRow finding;
  finding.id = "F";
  finding.what = "cover function";
  finding.verdict = "in band";
  finding.paper = 1;
  finding.value = 0.9;
  const json spec = {{"rows",
                      {{{"finding", "threshold"}, {"items", {"bands:theta_c"}}},
                       {{"finding", "F"}, {"items", {"findings:F"}}},
                       {{"finding", "both"}, {"items", {"bands:theta_c", "findings:F"}}},
                       {{"finding", "typo"}, {"items", {"findings:theta_c"}}}}}};
  const auto rows = analysis::first_screen(spec, {band}, {finding});
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].word, "does not reproduce");
  EXPECT_EQ(rows[1].word, "reproduces");
  EXPECT_EQ(rows[2].word, "partly (1 of 2 in band)");
  EXPECT_EQ(rows[3].word, "not decided (no item scored either way)");
  EXPECT_EQ(rows[3].items[0].verdict, "missing");
  const std::string md = analysis::first_screen_markdown(rows);
  EXPECT_NE(md.find("| threshold: **does not reproduce** | motion threshold | 0.012 | 0.041 ± "
                    "0.002 | out, 3.4 × the paper's |"),
            std::string::npos)
      << md;
  EXPECT_NE(md.find("| F: **reproduces** | cover function | 1 | 0.9 ± 0 | in band |"),
            std::string::npos)
      << md;
  EXPECT_THROW(analysis::first_screen({{"rows", {{{"finding", "x"}, {"items", {"theta_c"}}}}}},
                                      {band}, {finding}),
               std::invalid_argument)
      << "an item must name its table";
}

TEST(Verdict, ABandNamesItsFitByKeyAndValueExactly) {
  // fits at sigma 1.25 and then 1: "sigma = 1" is the second, whatever their order
  json fits = fits_with(2.0, 1e-3);
  json first = fits["fits"][0];
  first["subset"] = "chi=0.36,h_b=0.04,sigma=1.25";
  first["parameters"]["k"]["value"] = 9.0;
  json second = fits["fits"][0];
  second["subset"] = "chi=0.36,h_b=0.04,sigma=1";
  fits["fits"] = {first, second};
  json item = band_item({1.5, 2.5});
  const auto rows = analysis::check_bands({{"items", {item}}}, {{"s", fits}});
  EXPECT_EQ(rows[0].verdict, "pass");
  EXPECT_DOUBLE_EQ(rows[0].value, 2.0) << "sigma = 1 took the fit at sigma 1.25";
  // a value no fit has: missing (not fitted there); a key none has, or a name two fit: an error
  item["fit"]["where"] = {{"theta", 0.083}};
  EXPECT_THROW(analysis::check_bands({{"items", {item}}}, {{"s", fits}}), std::invalid_argument)
      << "a key no fit of the law has is a band that names its fit wrongly";
  item["fit"]["where"] = {{"sigma", 1.5}};
  EXPECT_EQ(analysis::check_bands({{"items", {item}}}, {{"s", fits}})[0].verdict, "missing");
  item["fit"]["where"] = {{"chi", 0.36}};
  EXPECT_THROW(analysis::check_bands({{"items", {item}}}, {{"s", fits}}), std::invalid_argument);
  // the subset's keys: numbers where they read as one
  const json keys = analysis::subset_keys("chi=0.36,h_b=0.04,theta=0.083,contact.damping_mode=lit");
  EXPECT_DOUBLE_EQ(keys["theta"].get<double>(), 0.083);
  EXPECT_EQ(keys["contact.damping_mode"], "lit");
  EXPECT_TRUE(analysis::subset_matches("chi=0.36,theta=0.0830000000001", {{"theta", 0.083}}));
  EXPECT_FALSE(analysis::subset_matches("chi=0.36,theta=0.0831", {{"theta", 0.083}}));
}
