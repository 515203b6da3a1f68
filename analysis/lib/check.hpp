// Fitted values against reference bands (the paper's values, or our own
// baselines), rendered as a Markdown report.
//
// A bands file: { "source": "...", "items": [ {
//   "id": "theta_c", "what": "motion threshold",
//   "study": "theta_sweep",                         // which fits.json (key of the fits map)
//   "family": "theta_c"  |  "fit": {"law": "...", "where": {"theta": 0.083}},
//                                   // the one fit of the law whose subset has these keys and
//                                   // values (numbers to 1e-9); none: missing; several: an error
//   "parameter": "slope",                           // with "fit"; parameters or derived values
//   "paper": 0.012, "source": "Sect. 3.1",
//   "band": [0.006, 0.018]  |  "paper_error": 0.03 // pass if within 3 sqrt(e^2 + ours^2)
//   "band_why": "...",
//   "scale": 1.0,                                   // optional: value and error times this
//   "per_theta": true } ] }                         // optional: a value per unit Θ (at a
//                                                   // matched stage it is scaled by Θc)
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace analysis {

struct CheckRow {
  std::string id, what, source, study,
      verdict;         // verdict: pass, FAIL, undetermined, invalid, missing
  std::string figure;  // the figure it belongs to (figNN), "" if none
  double paper = 0, value = 0, stderr_ = 0;
  std::string band_text, detail;
  bool known_invalid = false;  // the item says its fit was already invalid where it came from
};

// A fit's subset ("chi=0.36,h_b=0.04,theta=0.083") as keys and values (numbers where they read as
// one), and whether it has every key of `where` with its value.
nlohmann::json subset_keys(const std::string& subset);
bool subset_matches(const std::string& subset, const nlohmann::json& where);

// Throws std::invalid_argument when an item names its fit ambiguously (several fits match).
std::vector<CheckRow> check_bands(const nlohmann::json& bands,
                                  const std::map<std::string, nlohmann::json>& fits_by_study);

// The report's head: the title, then (when a verdict is given) the verdict, the counts and the
// table, with the preamble (provenance) folded after them; without a verdict the preamble first.
std::string report_markdown(const std::vector<CheckRow>& rows, const std::string& title,
                            const std::string& preamble, const std::string& verdict = "");

// One section per figure: the image (figures/figNN.png beside the report) and
// two lines, what matches (items in band) and what does not. `figures` lists
// figNN -> caption in order; the items name their figure.
std::string figures_markdown(const std::vector<CheckRow>& rows,
                             const std::vector<std::pair<std::string, std::string>>& figures);

}  // namespace analysis
