// A reading of the model scored against the paper's findings: each finding
// is a number computed from a few calibration scenes (a ratio, a value, the
// cover function F, a threshold, a ratio to MPM), compared with the paper's
// value and band (reference_data/calibration_findings.json).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/summaries.hpp"

namespace analysis {

struct ScoreRow {
  std::string id, what, source;
  std::string verdict;  // "in band", "out", "undetermined" (error wider than the band), "missing"
  double paper = 0, value = 0, err = 0;
  double lo = 0, hi = 0;
  bool log = false;
  double score = 0;  // (ours - paper) / (paper to the band edge on that side); |score| <= 1 in band
  double err_score = 0;  // the standard error in the same units
  std::string detail;    // why missing
};

// Scores one reading's runs. Scenes are found by (Theta, nominal sigma).
std::vector<ScoreRow> score_reading(const nlohmann::json& findings, const Table& runs);

// The score of one value against a band, in log10 where log is set.
double band_score(double value, double paper, double lo, double hi, bool log);
// A row's standard error in the same units: over the band's half-width on the value's side.
double error_score(const ScoreRow& r);

struct ReadingScore {
  std::string name;
  std::vector<ScoreRow> rows;
  int in_band = 0, out = 0, undetermined = 0, missing = 0;
};
ReadingScore summarise(const std::string& name, std::vector<ScoreRow> rows);
// The median of |score| over the findings that could be computed (a tie-break between readings).
double median_abs_score(const ReadingScore& r);

// One table: findings down, readings across (value, score), and a total line.
std::string score_markdown(const std::vector<ReadingScore>& readings,
                           const nlohmann::json& findings);

}  // namespace analysis
