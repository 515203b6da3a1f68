// Seed ensembles (see ensemble.hpp).
#include "lib/ensemble.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"
#include "lib/fit_domain.hpp"

namespace analysis {

using nlohmann::json;

namespace {

// every converged fitted value of one fits.json, by a stable id; the ids of
// fits outside their law's domain (fit_domain.hpp) go to `invalid`: such a
// value is a shape no law has, and is never guarded
std::map<std::string, double> quantities_of(const json& fits, std::set<std::string>& invalid) {
  std::map<std::string, double> q;
  std::string why;
  for (const auto& fam : fits.at("families"))
    for (const char* key : {"theta_c", "theta_i"})
      if (fam.contains(key) && fam[key].contains("value") && fam[key]["value"].is_number()) {
        const std::string id = std::string(key) + "@chi=" + number_text(fam.value("chi", 0.0)) +
                               ",h_b=" + number_text(fam.value("h_b", 0.0));
        q[id] = fam[key]["value"].get<double>();
        if (marked_invalid(fam[key], why)) invalid.insert(id);
      }
  for (const auto& r : fits.at("fits")) {
    if (!r.at("ok").get<bool>()) continue;
    const bool out_of_domain = marked_invalid(r, why);
    for (auto it = r["parameters"].begin(); it != r["parameters"].end(); ++it)
      if (it.value()["value"].is_number()) {
        const std::string id =
            r["law"].get<std::string>() + ":" + it.key() + "@" + r["subset"].get<std::string>();
        q[id] = it.value()["value"].get<double>();
        if (out_of_domain) invalid.insert(id);
      }
  }
  return q;
}

// each run's own time means, by scene: the engine's direct outputs, which a
// change of the physics moves before it moves a fitted exponent (the impact
// rate, kinetic energy and dissipated powers see a change of the contact law
// that the fitted laws, at 5 seeds, do not: doc/tests.md)
void add_observables(const Table& t, std::map<std::string, double>& q) {
  for (const Run& r : t.runs) {
    const std::string at = "@sigma=" + number_text(r.sigma_nominal) +
                           ",Theta=" + number_text(r.theta) + ",chi=" + number_text(r.chi) +
                           ",h_b=" + number_text(r.h_b);
    q["run:Q_s" + at] = r.q_s;
    q["run:Phi_E" + at] = r.phi_e;
    q["run:C" + at] = r.cover;
    const std::pair<const char*, double> direct[] = {{"run:impact_rate", r.impact_rate},
                                                     {"run:kinetic_energy", r.kinetic_energy},
                                                     {"run:pair_dissipation", r.pair_dissipation},
                                                     {"run:bed_friction", r.bed_friction}};
    for (const auto& [name, v] : direct)
      if (std::isfinite(v)) q[name + at] = v;
  }
}

}  // namespace

json ensemble_of(const Table& runs, const Options& opt) {
  std::map<long long, Table> by_seed;
  for (const Run& r : runs.runs) by_seed[r.seed].runs.push_back(r);
  std::map<std::string, std::vector<double>> values;
  std::map<std::string, int> invalid_in;  // id -> seeds whose fit left its domain
  json seeds = json::array();
  for (const auto& [seed, t] : by_seed) {
    seeds.push_back(seed);
    std::set<std::string> invalid;
    std::map<std::string, double> q = quantities_of(analyze(t, opt).fits, invalid);
    for (const std::string& id : invalid) ++invalid_in[id];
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
    if (invalid_in.count(id))
      why = "outside its law's domain in " + std::to_string(invalid_in[id]) + " of " +
            std::to_string(n_seeds) + " seeds";
    else if (n < n_seeds)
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
          {"rule", "guarded: fitted in every seed and inside its law's domain, at least " +
                       std::to_string(kMinSeeds) + " seeds, spread over seeds at most " +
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

double detectable_shift(double sd, int n, int n_guarded, double alpha, double power) {
  if (n < 2 || n_guarded < 1) return std::nan("");
  const double dof = 2.0 * (n - 1);
  const double a = alpha / n_guarded;
  const double t = gsl_cdf_tdist_Pinv(1 - a / 2, dof) + gsl_cdf_tdist_Pinv(power, dof);
  return t * sd * std::sqrt(2.0 / n);
}

std::string guard_markdown(const json& baseline, double alpha) {
  const json& q = baseline.at("quantities");
  int fitted = 0, fitted_guarded = 0, means = 0, means_guarded = 0;
  for (auto it = q.begin(); it != q.end(); ++it) {
    const bool run_mean = it.key().rfind("run:", 0) == 0;
    const bool guarded = it.value().at("guarded").get<bool>();
    (run_mean ? means : fitted) += 1;
    (run_mean ? means_guarded : fitted_guarded) += guarded;
  }
  const int guarded = fitted_guarded + means_guarded;
  std::ostringstream md;
  md << "The baseline (physics " << baseline.value("engine_physics", std::string("?")) << ", "
     << baseline.at("seeds").size() << " seeds) holds " << q.size() << " quantities and guards "
     << guarded << ": " << fitted_guarded << " of its " << fitted << " fitted values and "
     << means_guarded << " of its " << means << " run means. Each guarded fitted value, with the "
     << "shift of its mean that a new ensemble of as many seeds catches half the time and 9 times "
     << "in 10 (Welch at alpha / m = " << number_text(alpha) << " / " << guarded << "):\n\n"
     << "| quantity | baseline mean ± seed spread | shift caught half the time | 9 in 10 |\n"
     << "|---|---|---|---|\n";
  for (auto it = q.begin(); it != q.end(); ++it) {
    const json& b = it.value();
    if (it.key().rfind("run:", 0) == 0 || !b.at("guarded").get<bool>()) continue;
    const double mean = b.at("mean").get<double>(), sd = b.at("sd").get<double>();
    const int n = b.at("n").get<int>();
    const double d50 = detectable_shift(sd, n, guarded, alpha, 0.5);
    const double d90 = detectable_shift(sd, n, guarded, alpha, 0.9);
    auto rel = [&](double d) {
      return number_text(d) + " (" + number_text(std::round(100 * d / std::fabs(mean))) + " %)";
    };
    md << "| `" << it.key() << "` | " << number_text(mean) << " ± " << number_text(sd) << " | "
       << rel(d50) << " | " << rel(d90) << " |\n";
  }
  return md.str();
}

Comparison compare_ensembles(const json& baseline, const json& now, double alpha) {
  Comparison c;
  const std::string b_physics = baseline.value("engine_physics", std::string());
  const std::string n_physics = now.value("engine_physics", std::string());
  if (!b_physics.empty() && !n_physics.empty() && b_physics != n_physics)
    throw std::invalid_argument("the baseline was made by physics " + b_physics +
                                " and the new ensemble by " + n_physics +
                                ": regenerate the baseline (make regen-ensemble) after an "
                                "intended physics change");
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
