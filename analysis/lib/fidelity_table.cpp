// The fidelity table (see fidelity_table.hpp).
#include "lib/fidelity_table.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "lib/analyze.hpp"
#include "lib/check.hpp"
#include "lib/fit_domain.hpp"
#include "lib/law_registry.hpp"
#include "lib/laws.hpp"

namespace analysis {

namespace {
const Run* scene(const Table& t, double theta, double sigma) {
  for (const Run& r : t.runs)
    if (std::fabs(r.theta - theta) < 1e-9 && std::fabs(r.sigma_nominal - sigma) < 1e-9) return &r;
  return nullptr;
}

std::string number(double v, const char* format = "%.3g") {
  if (std::isnan(v)) return "–";
  char b[48];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

std::string with_error(double v, double e) {
  if (std::isnan(v)) return "–";
  return number(v) + " ± " + number(e, "%.2g");
}
}  // namespace

const std::vector<double>& fidelity_sigmas() {
  static const std::vector<double> s = {0.1, 0.3, 0.6, 1.0, 2.0};
  return s;
}

FidelityRow fidelity_row(const std::string& reading, const Table& t) {
  FidelityRow row;
  row.reading = reading;
  auto ratio = [&](double theta) {
    const Run *q4 = scene(t, theta, 4.0), *q1 = scene(t, theta, 1.0);
    return q4 && q1 && q1->q_s > 0 ? q4->q_s / q1->q_s : NAN;
  };
  row.q_ratio_083 = ratio(0.083);
  row.q_ratio_043 = ratio(0.043);
  for (double s : fidelity_sigmas()) {
    const Run* r = scene(t, 0.083, s);
    row.phi_e_083.push_back(r ? r->phi_e : NAN);
  }
  if (const Run* r = scene(t, 0.061, 0.6)) row.phi_e_061_06 = r->phi_e;
  for (const Run& r : t.runs) {
    if (!(r.theta > 0)) continue;
    if (!std::isnan(r.shields_total)) {
      const double x = r.shields_total / r.theta;
      row.shields_total_min =
          std::isnan(row.shields_total_min) ? x : std::min(row.shields_total_min, x);
      row.shields_total_max =
          std::isnan(row.shields_total_max) ? x : std::max(row.shields_total_max, x);
    }
    if (!std::isnan(r.drag_budget)) {
      row.budget_min =
          std::isnan(row.budget_min) ? r.drag_budget : std::min(row.budget_min, r.drag_budget);
      row.budget_max =
          std::isnan(row.budget_max) ? r.drag_budget : std::max(row.budget_max, r.drag_budget);
    }
  }
  if (const Run* r = scene(t, 0.083, 4.0)) {
    laws::Scene sc{r->rho_s, r->rho_w, r->g, r->radius};
    row.mpm_ratio = r->q_s / laws::mpm(0.083, 0.047, sc);
  }
  // the fits, by the chain every study uses
  const Output out = analyze(t, Options{});
  const std::string &tool = law_name(LawId::eq27), &threshold = law_name(LawId::threshold);
  for (const auto& f : out.fits["fits"]) {
    const std::string law = f.value("law", ""), sub = f.value("subset", "");
    const bool tool_here = law == tool && subset_matches(sub, {{"theta", 0.083}});
    const bool bedrock = law == threshold && subset_matches(sub, {{"sigma", 0.3}});
    const bool cover = law == threshold && subset_matches(sub, {{"sigma", 4}});
    const bool wanted = tool_here || bedrock || cover;
    if (!f.value("ok", false)) {
      if (wanted)
        row.problems += (row.problems.empty() ? "" : "; ") + f.value("problem", law + " failed");
      continue;
    }
    const auto& par = f["parameters"];
    std::string why;
    const bool invalid = wanted && marked_invalid(f, why);
    if (invalid)
      row.problems += (row.problems.empty() ? "" : "; ") + law + " at " + sub + ": " + why;
    if (tool_here) {
      row.p_invalid = invalid;
      row.p = par["p"]["value"], row.p_err = par["p"]["stderr"];
      if (f.contains("derived") && f["derived"].contains("sigma_m")) {
        row.sigma_m = f["derived"]["sigma_m"]["value"];
        row.sigma_m_err = f["derived"]["sigma_m"]["stderr"];
      }
    }
    if (bedrock) {
      row.theta_c_bedrock = par["theta_c"]["value"];
      row.theta_c_bedrock_err = par["theta_c"]["stderr"];
      row.theta_c_bedrock_invalid = invalid;
    }
    if (cover) {
      row.theta_c_cover = par["theta_c"]["value"];
      row.theta_c_cover_err = par["theta_c"]["stderr"];
      row.theta_c_cover_invalid = invalid;
    }
  }
  return row;
}

namespace {
std::string flag(bool invalid) { return invalid ? " (invalid)" : ""; }
}  // namespace

std::string fidelity_markdown(const std::vector<FidelityRow>& rows) {
  std::ostringstream o;
  o << "| reading | Q_s(4)/Q_s(1) at Θ 0.083 / 0.043 "
       "| Φ_E (W/m²) at Θ 0.083, σ 0.1 / 0.3 / 0.6 / 1 / 2 | Φ_E(0.061, 0.6) "
       "| Eq. 27 at 0.083: p | σ_m | Θc bedrock (σ 0.3) | Θc cover (σ 4) "
       "| Θ_total/Θ | budget | Q_s(0.083, 4)/MPM |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const FidelityRow& r : rows) {
    std::string phi;
    for (size_t k = 0; k < r.phi_e_083.size(); ++k)
      phi += (k ? " / " : "") + number(r.phi_e_083[k]);
    o << "| " << r.reading << " | " << number(r.q_ratio_083) << " / " << number(r.q_ratio_043)
      << " | " << phi << " | " << number(r.phi_e_061_06) << " | " << with_error(r.p, r.p_err)
      << flag(r.p_invalid) << " | " << with_error(r.sigma_m, r.sigma_m_err) << flag(r.p_invalid)
      << " | " << with_error(r.theta_c_bedrock, r.theta_c_bedrock_err)
      << flag(r.theta_c_bedrock_invalid) << " | "
      << with_error(r.theta_c_cover, r.theta_c_cover_err) << flag(r.theta_c_cover_invalid) << " | "
      << number(r.shields_total_min) << "–" << number(r.shields_total_max) << " | "
      << number(r.budget_min) << "–" << number(r.budget_max) << " | " << number(r.mpm_ratio)
      << " |\n";
  }
  o << "\nΘ_total: the stress the bed took (pebbles' drag plus the bedrock's share) "
       "in Shields units, its ratio to Θ over the scenes with flow; "
       "budget: the pebbles' drag over ρ_w U*² W L; "
       "MPM: Eq. 21 with Θc = 0.047. A dash: no run, or the fit failed; (invalid): the fit left "
       "its law's physical domain";
  bool any = false;
  for (const FidelityRow& r : rows) any = any || !r.problems.empty();
  o << (any ? ":\n\n" : ".\n");
  for (const FidelityRow& r : rows)
    if (!r.problems.empty()) o << "- " << r.reading << ": " << r.problems << "\n";
  return o.str();
}

}  // namespace analysis
