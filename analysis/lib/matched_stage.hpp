// The paper's findings read at its transport stage. Each item at the paper's Θ is moved
// to the model's Θ with the same stage (Θ − Θc)/Θc, the model's Θc being the bedrock's
// as the threshold study measured it (the matched-stage study's fits carry it). The
// bands and the findings are rewritten for the matched-stage runs and then scored as
// they are at the paper's Θ: nothing else changes.
//
// A band item marked "per_theta": true (a slope per unit Θ, Eq. 24's) is compared in
// units of the threshold: its value times Θc(model)/Θc(paper). Items whose stage has no
// run (a Θ below the threshold, or a threshold itself) are left out, and counted.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/check.hpp"
#include "lib/first_screen.hpp"
#include "lib/score.hpp"

namespace analysis {

struct StageMap {
  double theta_c_paper = 0, theta_c_model = 0;
  std::vector<double> thetas;  // the Θ of the matched-stage runs

  // the paper's (Θ − Θc)/Θc at its Θ
  double stage(double theta_paper) const;
  // the run Θ at that stage (within 0.5 % of Θc(model)(1 + stage)); NaN when none is
  double theta_at(double theta_paper) const;
};

// Θc(paper) from the bands' theta_c item, Θc(model) from the fits' families (the threshold they
// were fitted with), the Θ from the runs. Throws when the fits hold no threshold.
StageMap stage_map(const nlohmann::json& bands, const nlohmann::json& stage_fits,
                   const std::vector<double>& run_thetas);

// The bands or findings at the matched stage: Θ rewritten, "what" saying the stage and Θ, items
// without a stage dropped (their ids in *dropped).
nlohmann::json bands_at_stage(const nlohmann::json& bands, const StageMap& m,
                              std::vector<std::string>* dropped = nullptr);
nlohmann::json findings_at_stage(const nlohmann::json& findings, const StageMap& m,
                                 std::vector<std::string>* dropped = nullptr);

// The scored table: a row per stage (its Table 2/3 items and its findings), then a row of the
// laws across stages; each row's word as the first screen gives it.
std::vector<ScreenRow> stage_rows(const StageMap& m, const nlohmann::json& stage_bands,
                                  const std::vector<CheckRow>& bands,
                                  const nlohmann::json& stage_findings,
                                  const std::vector<ScoreRow>& findings);

// The section's text (no heading): the mapping, the counts (in band / out / undetermined /
// invalid / missing), the table and what was left out.
std::string stage_section_markdown(const StageMap& m, const std::vector<ScreenRow>& rows,
                                   const std::vector<std::string>& dropped);

}  // namespace analysis
