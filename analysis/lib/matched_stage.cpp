// The paper's findings at its transport stage (see matched_stage.hpp).
#include "lib/matched_stage.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"
#include "lib/analyze.hpp"

namespace analysis {

using bedload::number_text;
using nlohmann::json;

double StageMap::stage(double theta_paper) const {
  return (theta_paper - theta_c_paper) / theta_c_paper;
}

double StageMap::theta_at(double theta_paper) const {
  const double want = theta_c_model * (1 + stage(theta_paper));
  for (double t : thetas)
    if (want > 0 && std::fabs(t - want) <= 0.005 * want) return t;
  return std::nan("");
}

StageMap stage_map(const json& bands, const json& stage_fits,
                   const std::vector<double>& run_thetas) {
  StageMap m;
  for (const json& item : bands.at("items"))
    if (item.value("id", "") == "theta_c") m.theta_c_paper = item.at("paper").get<double>();
  m.theta_c_model = first_theta_c(stage_fits).value_or(0.0);
  if (!(m.theta_c_paper > 0))
    throw std::invalid_argument("the bands hold no theta_c item with the paper's threshold");
  if (!(m.theta_c_model > 0))
    throw std::invalid_argument("the matched-stage fits hold no theta_c (fit them with "
                                "--theta-c-from the threshold study)");
  m.thetas = run_thetas;
  std::sort(m.thetas.begin(), m.thetas.end());
  m.thetas.erase(std::unique(m.thetas.begin(), m.thetas.end()), m.thetas.end());
  return m;
}

namespace {

std::string stage_words(const StageMap& m, double theta_paper) {
  return "stage " + number_text(m.stage(theta_paper), 3) + " (the paper's Θ " +
         number_text(theta_paper, 3) + ", here Θ " + number_text(m.theta_at(theta_paper), 4) +
         ")";
}

// an item's stage, short (its row says the rest)
std::string stage_tag(const StageMap& m, double theta_paper) {
  return " — at stage " + number_text(m.stage(theta_paper), 3) + " (Θ " +
         number_text(m.theta_at(theta_paper), 4) + ")";
}

// a scene [Θ, σ] at the stage of its Θ; false when that stage has no run
bool move_scene(json& at, const StageMap& m, double& theta_paper) {
  theta_paper = at.at(0).get<double>();
  const double t = m.theta_at(theta_paper);
  if (!std::isfinite(t)) return false;
  at[0] = t;
  return true;
}

}  // namespace

json bands_at_stage(const json& bands, const StageMap& m, std::vector<std::string>* dropped) {
  json out = bands;
  out["items"] = json::array();
  for (json item : bands.at("items")) {
    const std::string id = item.value("id", "");
    // a threshold is the mapping's input here, not a finding
    const bool has_theta = item.contains("fit") && item["fit"].contains("where") &&
                           item["fit"]["where"].contains("theta");
    const double theta_paper = has_theta ? item["fit"]["where"]["theta"].get<double>() : 0;
    const double theta = has_theta ? m.theta_at(theta_paper) : 0;
    if (item.contains("family") || (has_theta && !std::isfinite(theta))) {
      if (dropped) dropped->push_back("bands:" + id);
      continue;
    }
    if (has_theta) {
      item["fit"]["where"]["theta"] = theta;
      item["stage_of"] = theta_paper;
      item["what"] = item.value("what", id) + stage_tag(m, theta_paper);
    } else if (item.value("per_theta", false)) {
      item["scale"] = m.theta_c_model / m.theta_c_paper;
      item["what"] = item.value("what", id) + " — per Θc: × " +
                     number_text(m.theta_c_model / m.theta_c_paper, 3) + " (Θc " +
                     number_text(m.theta_c_model, 3) + " over the paper's " +
                     number_text(m.theta_c_paper, 3) + ")";
    }
    out["items"].push_back(item);
  }
  return out;
}

json findings_at_stage(const json& findings, const StageMap& m,
                       std::vector<std::string>* dropped) {
  json out = findings;
  out["theta_c"] = m.theta_c_model;
  out["items"] = json::array();
  for (json item : findings.at("items")) {
    bool ok = true;
    double first = std::nan(""), theta_paper = 0;
    for (const char* key : {"at", "at2", "num", "den"}) {
      if (!item.contains(key)) continue;
      json& v = item[key];
      const bool list = v.at(0).is_array();
      for (size_t k = 0; k < (list ? v.size() : 1); ++k) {
        ok = ok && move_scene(list ? v[k] : v, m, theta_paper);
        if (std::isnan(first)) first = theta_paper;
      }
    }
    if (!ok || std::isnan(first)) {
      if (dropped) dropped->push_back("findings:" + item.value("id", ""));
      continue;
    }
    item["stage_of"] = first;
    item["what"] = item.value("what", "") + stage_tag(m, first);
    out["items"].push_back(item);
  }
  return out;
}

std::vector<ScreenRow> stage_rows(const StageMap& m, const json& stage_bands,
                                  const std::vector<CheckRow>& bands, const json& stage_findings,
                                  const std::vector<ScoreRow>& findings) {
  // each item's stage by its id (0: across stages)
  std::map<std::string, double> band_stage, finding_stage;
  for (const json& i : stage_bands.at("items")) band_stage[i.at("id")] = i.value("stage_of", 0.0);
  for (const json& i : stage_findings.at("items"))
    finding_stage[i.at("id")] = i.value("stage_of", 0.0);
  std::map<double, ScreenRow> by_stage;
  // refs as the first screen names them at the stage (stage-bands:ID, stage-findings:ID)
  for (const auto& b : bands) {
    by_stage[band_stage[b.id]].items.push_back(screen_item(b));
    by_stage[band_stage[b.id]].items.back().ref = "stage-bands:" + b.id;
  }
  for (const auto& f : findings) {
    by_stage[finding_stage[f.id]].items.push_back(screen_item(f));
    by_stage[finding_stage[f.id]].items.back().ref = "stage-findings:" + f.id;
  }
  std::vector<ScreenRow> rows;
  for (auto& [theta_paper, row] : by_stage) {
    row.finding = theta_paper > 0 ? stage_words(m, theta_paper) : "across the stages";
    row.word = finding_word(row.items);
    rows.push_back(row);
  }
  // the laws across stages last
  std::stable_partition(rows.begin(), rows.end(),
                        [](const ScreenRow& r) { return r.finding != "across the stages"; });
  return rows;
}

std::string stage_section_markdown(const StageMap& m, const std::vector<ScreenRow>& rows,
                                   const std::vector<std::string>& dropped) {
  std::map<std::string, int> count;
  int n = 0;
  for (const auto& r : rows)
    for (const auto& i : r.items) ++count[i.verdict], ++n;
  std::ostringstream s;
  s << "Each of the paper's items moved to the Θ where (Θ − Θc)/Θc is the paper's, with this "
       "model's Θc = "
    << number_text(m.theta_c_model, 4)
    << " (the bedrock's, from rest, as the threshold study measured it) against the paper's "
    << number_text(m.theta_c_paper, 3)
    << "; the bands are the paper's, scored as at its own Θ (the matched_stage study).\n\n"
    << n << " items scored: " << count["in band"] << " in band, " << count["out"] << " out, "
    << count["undetermined"] << " undetermined, " << count["invalid"]
    << " invalid (fits outside their law's domain), " << count["missing"] << " missing.\n\n"
    << first_screen_markdown(rows) << "\n";
  if (!dropped.empty()) {
    s << "Left out (no run at their stage, or a threshold, which is the mapping's input):";
    for (size_t k = 0; k < dropped.size(); ++k) s << (k ? ", " : " ") << "`" << dropped[k] << "`";
    s << ".\n";
  }
  return s.str();
}

}  // namespace analysis
