// Seed ensembles (see ensemble.hpp).
#include "lib/ensemble.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <map>
#include <sstream>

#include "core/number_text.hpp"

namespace analysis {

using nlohmann::json;

namespace {

// every converged fitted value of one fits.json, by a stable id
std::map<std::string, double> quantities_of(const json& fits) {
  std::map<std::string, double> q;
  for (const auto& fam : fits.at("families"))
    for (const char* key : {"theta_c", "theta_i"})
      if (fam.contains(key) && fam[key].contains("value") && fam[key]["value"].is_number())
        q[std::string(key) + "@chi=" + number_text(fam.value("chi", 0.0)) +
          ",h_b=" + number_text(fam.value("h_b", 0.0))] = fam[key]["value"].get<double>();
  for (const auto& r : fits.at("fits")) {
    if (!r.at("ok").get<bool>()) continue;
    for (auto it = r["parameters"].begin(); it != r["parameters"].end(); ++it)
      if (it.value()["value"].is_number())
        q[r["law"].get<std::string>() + ":" + it.key() + "@" + r["subset"].get<std::string>()] =
            it.value()["value"].get<double>();
  }
  return q;
}

// each run's own time means, by scene: the engine's direct outputs, which a
// change of the physics moves before it moves a fitted exponent
void add_observables(const Table& t, std::map<std::string, double>& q) {
  for (const Run& r : t.runs) {
    const std::string at = "@sigma=" + number_text(r.sigma_nominal) +
                           ",Theta=" + number_text(r.theta) + ",chi=" + number_text(r.chi) +
                           ",h_b=" + number_text(r.h_b);
    q["run:Q_s" + at] = r.q_s;
    q["run:Phi_E" + at] = r.phi_e;
    q["run:C" + at] = r.cover;
  }
}

}  // namespace

json ensemble_of(const Table& runs, const Options& opt) {
  std::map<long long, Table> by_seed;
  for (const Run& r : runs.runs) by_seed[r.seed].runs.push_back(r);
  std::map<std::string, std::vector<double>> values;
  json seeds = json::array();
  for (const auto& [seed, t] : by_seed) {
    seeds.push_back(seed);
    std::map<std::string, double> q = quantities_of(analyze(t, opt).fits);
    add_observables(t, q);
    for (const auto& [id, v] : q) values[id].push_back(v);
  }
  const int n_seeds = static_cast<int>(by_seed.size());
  json q = json::object();
  for (const auto& [id, v] : values) {
    const int n = static_cast<int>(v.size());
    double mean = 0, ss = 0;
    for (double x : v) mean += x;
    mean /= n;
    for (double x : v) ss += (x - mean) * (x - mean);
    const double sd = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
    std::string why;
    if (n < n_seeds)
      why = "fitted in " + std::to_string(n) + " of " + std::to_string(n_seeds) + " seeds";
    else if (n < kMinSeeds)
      why = "fewer than " + std::to_string(kMinSeeds) + " seeds";
    else if (!(sd > 0))
      why = "no spread over seeds (fixed, not fitted)";
    else if (sd > kMaxRelativeSpread * std::fabs(mean))
      why = "spread over seeds " + number_text(sd / std::fabs(mean) * 100) +
            " % of the mean: the data do not determine it";
    q[id] = {{"values", v}, {"mean", mean},           {"sd", sd},
             {"n", n},      {"guarded", why.empty()}, {"why", why}};
  }
  return {{"seeds", seeds},
          {"quantities", q},
          {"rule", "guarded: fitted in every seed, at least " + std::to_string(kMinSeeds) +
                       " seeds, spread over seeds at most " +
                       number_text(kMaxRelativeSpread * 100) + " % of the mean"}};
}

double welch_p(double m1, double s1, int n1, double m2, double s2, int n2) {
  const double v1 = s1 * s1 / n1, v2 = s2 * s2 / n2;
  const double se = std::sqrt(v1 + v2);
  if (!(se > 0)) return m1 == m2 ? 1.0 : 0.0;
  const double t = std::fabs(m1 - m2) / se;
  const double dof = (v1 + v2) * (v1 + v2) / (v1 * v1 / (n1 - 1) + v2 * v2 / (n2 - 1));
  return 2 * gsl_cdf_tdist_Q(t, dof);
}

Comparison compare_ensembles(const json& baseline, const json& now, double alpha) {
  Comparison c;
  c.alpha = alpha;
  const json& bq = baseline.at("quantities");
  const json& nq = now.at("quantities");
  for (auto it = bq.begin(); it != bq.end(); ++it)
    if (it.value().at("guarded").get<bool>()) ++c.guarded;
  c.per_test_alpha = c.guarded ? alpha / c.guarded : alpha;
  std::ostringstream md, unguarded;
  md << "| quantity | baseline mean ± sd (n) | now mean ± sd (n) | Welch p | verdict "
        "|\n|---|---|---|---|---|\n";
  for (auto it = bq.begin(); it != bq.end(); ++it) {
    const json& b = it.value();
    if (!b.at("guarded").get<bool>()) {
      unguarded << "- `" << it.key() << "`: " << b.at("why").get<std::string>() << "\n";
      c.rows.push_back({{"id", it.key()}, {"verdict", "unguarded"}, {"why", b.at("why")}});
      continue;
    }
    json row = {{"id", it.key()},
                {"baseline_mean", b["mean"]},
                {"baseline_sd", b["sd"]},
                {"baseline_n", b["n"]}};
    std::string verdict;
    double p = 0;
    if (!nq.contains(it.key()) || nq[it.key()]["n"].get<int>() < 2) {
      verdict = "FAIL (not fitted now)";
    } else {
      const json& n = nq[it.key()];
      p = welch_p(b["mean"].get<double>(), b["sd"].get<double>(), b["n"].get<int>(),
                  n["mean"].get<double>(), n["sd"].get<double>(), n["n"].get<int>());
      row["now_mean"] = n["mean"];
      row["now_sd"] = n["sd"];
      row["now_n"] = n["n"];
      row["p"] = p;
      verdict = p < c.per_test_alpha ? "FAIL" : "pass";
    }
    if (verdict != "pass") ++c.failed;
    row["verdict"] = verdict;
    md << "| `" << it.key() << "` | " << number_text(b["mean"].get<double>()) << " ± "
       << number_text(b["sd"].get<double>()) << " (" << b["n"].get<int>() << ") | "
       << (row.contains("now_mean") ? number_text(row["now_mean"].get<double>()) + " ± " +
                                          number_text(row["now_sd"].get<double>()) + " (" +
                                          std::to_string(row["now_n"].get<int>()) + ")"
                                    : std::string("—"))
       << " | " << (row.contains("p") ? number_text(p) : std::string("—")) << " | " << verdict
       << " |\n";
    c.rows.push_back(row);
  }
  std::ostringstream head;
  head << "Welch's t-test per guarded quantity at alpha / m = " << number_text(alpha) << " / "
       << c.guarded << " = " << number_text(c.per_test_alpha)
       << " (Bonferroni: the whole comparison raises a false alarm with probability at most "
       << number_text(alpha) << "). " << c.failed << " of " << c.guarded
       << " guarded quantities fail.\n\n";
  c.markdown = head.str() + md.str() + "\nUnguarded (listed, not checked):\n\n" + unguarded.str();
  return c;
}

}  // namespace analysis
