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

// The smallest shift of a guarded quantity's mean that compare_ensembles catches with
// probability `power`, for a new ensemble of as many seeds with the baseline's spread sd:
// (t_{1 - a/2} + t_{power}) sd sqrt(2/n), a = alpha / n_guarded, t on 2 (n - 1) degrees of
// freedom (Welch's test with equal spreads and sizes).
double detectable_shift(double sd, int n, int n_guarded, double alpha, double power);

// What the baseline guards, as Markdown (doc/tests.md holds it, generated): the counts of
// fitted and run-mean quantities, guarded of each, and a row per guarded fitted quantity
// with its mean, spread and the shifts caught half the time and 9 times in 10 at alpha.
std::string guard_markdown(const nlohmann::json& baseline, double alpha);

// Two-sided p-value of Welch's test for means m1, m2 with sample sd s1, s2 of n1, n2 values.
double welch_p(double m1, double s1, int n1, double m2, double s2, int n2);

}  // namespace analysis
