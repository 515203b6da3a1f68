// The report's first screen: each of the paper's headline findings as a few scored items (fitted
// values against reference_data/paper_bands.json, findings against
// reference_data/calibration_findings.json) and the word the finding takes, which follows from
// the items' verdicts and nothing else. The spec (reference_data/first_screen.json) names the
// items; every number on the screen comes from the runs and the bands.
//
// A spec: { "rows": [ { "finding": "cover effect: ...",
//                       "items": ["findings:Qs_saturation@0.083", "bands:theta_c", ...] } ] }
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/check.hpp"
#include "lib/score.hpp"

namespace analysis {

// One scored item, whichever table it came from. verdict: "in band", "out", "undetermined",
// "invalid" (a fit outside its law's domain) or "missing".
struct ScreenItem {
  std::string ref, what, verdict, detail;
  double paper = 0, value = 0, err = 0;
  // the paper's value over the most a flow forced by stress can carry (lib/momentum_bound.hpp),
  // where that is above 1; 0 where no bound is computed or the paper's value lies within it
  double beyond_momentum = 0;
};

struct ScreenRow {
  std::string finding, word;
  std::vector<ScreenItem> items;
};

ScreenItem screen_item(const CheckRow& r);
ScreenItem screen_item(const ScoreRow& r);

// "reproduces" only when every item is in band; "does not reproduce" when none is and at least
// one is out; "partly (k of n in band)" otherwise when any is in band or out; "not decided"
// when no item could be scored either way. Fits outside their law's domain are counted in the
// word ("; 6 fits outside the law's domain").
std::string finding_word(const std::vector<ScreenItem>& items);

// How far an item is off: ours over the paper's value ("" for an item in band or without a
// value, or a paper value of zero).
std::string off_by(const ScreenItem& item);

// The rows of the spec, each item looked up by "bands:ID" or "findings:ID", or at the paper's
// transport stage by "stage-bands:ID" or "stage-findings:ID" (lib/matched_stage.hpp); an item the
// tables do not hold is "missing" (the spec names it, so a typo shows on the screen, never
// vanishes).
std::vector<ScreenRow> first_screen(const nlohmann::json& spec, const std::vector<CheckRow>& bands,
                                    const std::vector<ScoreRow>& findings,
                                    const std::vector<CheckRow>& stage_bands = {},
                                    const std::vector<ScoreRow>& stage_findings = {});

// Marks each item whose ref the bound's by_ref list names with a factor above 1 ("beyond the
// flow's momentum"); bound: bedload-fit momentum-bound's JSON.
void mark_beyond_momentum(std::vector<ScreenRow>& rows, const nlohmann::json& bound);

// The first screen as a Markdown table: a line per item, the finding's word on its first line.
std::string first_screen_markdown(const std::vector<ScreenRow>& rows);

}  // namespace analysis
