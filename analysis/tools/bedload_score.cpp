// bedload-score: readings of the model scored against the paper's findings.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>

#include "core/atomic_file.hpp"
#include "lib/fidelity_table.hpp"
#include "lib/score.hpp"
#include "tools/tool_args.hpp"

using nlohmann::json;
using namespace analysis::tools;

namespace {

// DIR/NAME.dat for figures/calibration.gp: one block per Theta
void write_dat(const std::string& dat, const std::string& name, const analysis::Table& t) {
  std::filesystem::create_directories(dat);
  std::vector<analysis::Run> runs = t.runs;
  std::sort(runs.begin(), runs.end(), [](const auto& x, const auto& y) {
    return x.theta != y.theta ? x.theta < y.theta : x.sigma_nominal < y.sigma_nominal;
  });
  std::ostringstream o;
  o << "# " << name
    << ": Theta sigma Q_s Q_s_err Phi_E Phi_E_err C C_err Q_s/Q_s(sigma 1) Phi_E/max "
       "Phi_E(sigma 0.3, 0.6)"
       " (one block per Theta; NaN where the reference scene is missing)\n";
  auto at = [&](double theta, double sigma) -> const analysis::Run* {
    for (const auto& r : runs)
      if (r.theta == theta && std::fabs(r.sigma_nominal - sigma) < 1e-9) return &r;
    return nullptr;
  };
  double last = -1;
  for (const auto& r : runs) {
    if (last >= 0 && r.theta != last) o << "\n\n";
    last = r.theta;
    o << r.theta << " " << r.sigma_nominal << " " << r.q_s << " " << r.q_s_err << " " << r.phi_e
      << " " << r.phi_e_err << " " << r.cover << " " << r.cover_err;
    const analysis::Run* q1 = at(r.theta, 1.0);
    const analysis::Run* p06 = at(r.theta, 0.6);
    const analysis::Run* p03 = at(r.theta, 0.3);
    const double peak = std::max(p06 ? p06->phi_e : 0.0, p03 ? p03->phi_e : 0.0);
    o << " " << (q1 && q1->q_s > 0 ? std::to_string(r.q_s / q1->q_s) : "NaN");
    o << " " << (peak > 0 ? std::to_string(r.phi_e / peak) : "NaN") << "\n";
  }
  bedload::write_file_atomic(dat + "/" + name + ".dat", o.str());
}

// the momentum budget, scene by scene and reading by reading
void write_budget(const std::string& budget_md,
                  const std::vector<std::pair<std::string, std::string>>& readings,
                  const std::vector<analysis::Table>& tables) {
  // scene by scene: the drag the pebbles receive over what the flow has (rho U*^2 W L),
  // and under the momentum balance the fluid's share on the bedrock beside it
  std::map<std::pair<double, double>, std::vector<std::string>> rows;
  for (size_t k = 0; k < tables.size(); ++k)
    for (const auto& r : tables[k].runs) {
      auto& row = rows[{r.theta, r.sigma_nominal}];
      row.resize(tables.size(), "-");
      char cell[96];
      if (r.theta == 0)
        std::snprintf(cell, sizeof cell, "no flow");  // rho U*^2 = 0: no budget to share
      else if (std::isnan(r.drag_budget))
        std::snprintf(cell, sizeof cell, "not recorded");
      else if (std::isnan(r.bed_fluid_stress))
        std::snprintf(cell, sizeof cell, "%.3g ± %.2g", r.drag_budget, r.drag_budget_err);
      else if (std::isnan(r.shields_total))
        std::snprintf(cell, sizeof cell, "%.3g ± %.2g (+ %.2g on the bedrock)", r.drag_budget,
                      r.drag_budget_err, r.bed_fluid_stress);
      else  // the stress the bed took, in units of Theta (1 under stress forcing)
        std::snprintf(cell, sizeof cell,
                      "%.3g ± %.2g (+ %.2g on the bedrock; "
                      "Θ_total/Θ %.3g)",
                      r.drag_budget, r.drag_budget_err, r.bed_fluid_stress,
                      r.shields_total / r.theta);
      row[k] = cell;
    }
  std::ostringstream b;
  b << "Drag the pebbles receive over the flow's momentum, Σ F_x / (ρ_w U*² W L), per scene "
       "(mean ± standard "
       "error). The flow has ρ_w U*² per unit area to give: a value above 1 is momentum the "
       "fluid does not have. "
       "Under the momentum balance the grains and the fluid's stress on the bedrock share it "
       "(their sum is 1 in a steady state when the column is forced by stress); Θ_total is "
       "the stress the bed took in Shields units, given where the summary records it.\n\n"
       "| Θ | σ |";
  for (const auto& [name, dir] : readings) b << " " << name << " |";
  b << "\n|---|---|";
  for (size_t k = 0; k < readings.size(); ++k) b << "---|";
  b << "\n";
  for (const auto& [key, cells] : rows) {
    b << "| " << key.first << " | " << key.second << " |";
    for (const auto& c : cells) b << " " << c << " |";
    b << "\n";
  }
  bedload::write_file_atomic(budget_md, "# The momentum budget\n\n" + b.str());
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> a(argv + 1, argv + argc);
  if (a.empty() || a[0] == "--help") {
    std::cout
        << "usage: bedload-score --findings FINDINGS.json [--md SCORE.md] [--title T] [--dat DIR] "
           "[--budget-md B.md] [--fidelity-md F.md] NAME=DIR[,DIR...] ...\n"
           "--budget-md: the momentum budget of every scene and reading (drag on the pebbles / rho "
           "U*^2 W L).\n"
           "--fidelity-md: the fidelity table (doc/model.md): saturation, Phi_E along sigma, Eq. "
           "27,\n"
           "the thresholds, Theta_total and the budget per reading (give each reading its\n"
           "calibration and fidelity runs: NAME=CAL_DIR,FIDELITY_DIR).\n"
           "Scores each reading's calibration runs (NAME=directory of *.summary.json) against the\n"
           "findings; prints the table (Markdown), writes it to --md, and with --dat writes\n"
           "DIR/NAME.dat (Theta sigma Q_s err Phi_E err C err) for figures/calibration.gp.\n"
           "Exit 0, or 1 with --strict when a finding is out of its band or missing, 2 on bad "
           "input.\n";
    return a.empty() ? 2 : 0;
  }
  try {
    std::string findings_path, md, dat, budget_md, fidelity_md,
        title = "Calibration: readings of the model against the paper's findings";
    std::vector<std::pair<std::string, std::string>> readings;
    bool strict = false;
    for (size_t i = 0; i < a.size(); ++i) {
      if (a[i] == "--findings")
        findings_path = value_arg(a, i);
      else if (a[i] == "--md")
        md = value_arg(a, i);
      else if (a[i] == "--dat")
        dat = value_arg(a, i);
      else if (a[i] == "--budget-md")
        budget_md = value_arg(a, i);
      else if (a[i] == "--fidelity-md")
        fidelity_md = value_arg(a, i);
      else if (a[i] == "--title")
        title = value_arg(a, i);
      else if (a[i] == "--strict")
        strict = true;
      else {
        readings.push_back(assignment_arg(a[i], "NAME=RUNS_DIR"));
      }
    }
    if (findings_path.empty()) throw std::invalid_argument("--findings is required");
    if (readings.empty()) throw std::invalid_argument("no NAME=RUNS_DIR given");
    const json findings = read_json_file(findings_path);
    std::vector<analysis::ReadingScore> scores;
    std::vector<analysis::Table> tables;
    for (const auto& [name, dir] : readings) {
      std::vector<std::string> dirs;  // NAME=DIR1,DIR2: one reading's runs from several folders
      for (size_t a0 = 0, c; a0 <= dir.size(); a0 = c + 1) {
        c = dir.find(',', a0);
        if (c == std::string::npos) c = dir.size();
        if (c > a0) dirs.push_back(dir.substr(a0, c - a0));
      }
      const analysis::Table t = analysis::read_summaries(dirs);
      tables.push_back(t);
      for (const auto& s : t.skipped)
        std::cerr << "bedload-score: " << name << ": skipped " << s << "\n";
      scores.push_back(analysis::summarise(name, analysis::score_reading(findings, t)));
      if (!dat.empty()) write_dat(dat, name, t);
    }
    if (!budget_md.empty()) write_budget(budget_md, readings, tables);
    if (!fidelity_md.empty()) {
      std::vector<analysis::FidelityRow> rows;
      for (size_t k = 0; k < tables.size(); ++k)
        rows.push_back(analysis::fidelity_row(readings[k].first, tables[k]));
      bedload::write_file_atomic(fidelity_md, "# Fidelity: each reading's numbers\n\n" +
                                                  analysis::fidelity_markdown(rows));
    }
    const std::string table = analysis::score_markdown(scores, findings);
    std::cout << table;
    if (!md.empty()) {
      bedload::write_file_atomic(md, "# " + title + "\n\n" + table);
    }
    int bad = 0;
    for (const auto& r : scores) bad += r.out + r.missing;
    if (strict && bad)
      std::cerr << "bedload-score: " << bad << " findings out of band or missing (--strict)\n";
    return strict && bad ? 1 : 0;
  } catch (const std::exception& e) {
    std::cerr << "bedload-score: error: " << e.what() << "\n";
    return 2;
  }
}
