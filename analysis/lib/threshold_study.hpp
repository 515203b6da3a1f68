// The threshold, measured: the threshold study's runs (Q_s against Theta on a grid refined near
// onset, per sigma, from rest and from a moving bed, at several run lengths) fitted group by
// group with the chain's own threshold fits, and the bedrock and cover thresholds that every
// stage mapping reads (doc/model.md, "The threshold, measured").
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/summaries.hpp"

namespace analysis {

// sigma at or below this is "on the bedrock" (a partial first layer), above it "under a cover"
inline constexpr double kBedrockSigmaMax = 0.6;

// Groups the runs by start ("rest": flow.start_shields absent or 0; "moving" otherwise) and by
// run length (time.duration); fits each group as bedload-fit does and reads, per sigma, the
// threshold with n held at 1.5 and the free fit beside it (with its domain). The result's
// "thresholds" give, per start at the longest run length, the bedrock's (sigma <= 0.6) and the
// cover's (sigma > 0.6) Theta_c: the held fits' combination over sigma (laws::
// combine_thresholds), with whether the two longest run lengths agree within one standard
// error. "families" carries the bedrock threshold from rest in the fits document's form, so
// that bedload-fit --theta-c-from reads it.
nlohmann::json threshold_study(const Table& runs);

// The study's table as Markdown: Theta_c per sigma, start and run length, then the thresholds.
std::string threshold_markdown(const nlohmann::json& study);

// A matched-stage study from a template (base, sweep without flow.shields, seeds): Theta =
// Theta_c (1 + stage) for each stage, with Theta_c the bedrock threshold from rest of `study`.
nlohmann::json stage_study(const nlohmann::json& study, const nlohmann::json& templ,
                           const std::vector<double>& stages);

}  // namespace analysis
