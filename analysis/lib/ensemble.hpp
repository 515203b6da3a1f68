// Seed ensembles as a regression guard of the physics: the same study run
// with several seeds, each seed fitted alone, every fitted quantity reduced to
// its ensemble mean and spread; a new ensemble is compared with a baseline by
// Welch's t-test on each guarded quantity, Bonferroni-corrected so that the
// whole comparison raises a false alarm with probability at most alpha.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "lib/analyze.hpp"
#include "lib/summaries.hpp"

namespace analysis {

// A quantity is guarded when every seed fitted it and its spread over seeds
// is at most this fraction of its mean (the data determine it); the others
// are listed, with the reason, as unguarded.
constexpr double kMaxRelativeSpread = 0.5;
constexpr int kMinSeeds = 3;

// {"seeds": [...], "quantities": {id: {values, mean, sd, n, guarded, why}}}
nlohmann::json ensemble_of(const Table& runs, const Options& opt);

struct Comparison {
  nlohmann::json rows = nlohmann::json::array();  // one per quantity of the baseline
  int guarded = 0, failed = 0;
  double alpha = 0, per_test_alpha = 0;
  std::string markdown;
};

// Welch's two-sample t-test of each guarded quantity's mean (baseline against
// now) at alpha / (number of guarded quantities). A guarded quantity missing
// from now fails.
Comparison compare_ensembles(const nlohmann::json& baseline, const nlohmann::json& now,
                             double alpha);

// Two-sided p-value of Welch's test for means m1, m2 with sample sd s1, s2 of n1, n2 values.
double welch_p(double m1, double s1, int n1, double m2, double s2, int n2);

}  // namespace analysis
