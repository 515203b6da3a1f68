// Domain rules per law (see fit_domain.hpp).
#include "lib/fit_domain.hpp"

#include <cmath>

#include "core/number_text.hpp"
#include "lib/law_registry.hpp"

namespace analysis {

using nlohmann::json;

namespace {
// the relative-error rule reads the results (thresholds, exponents, sigma0, gamma, slopes),
// not the scales: an additive offset (an intercept, the logarithm of a prefactor) may be zero,
// and a prefactor (a, Psi, Q_t, A) trades off against its exponent, so its error says how the
// two correlate, not whether the law was found
bool is_scale(const std::string& name) {
  return name == "intercept" || name.rfind("ln_", 0) == 0 || name == "a" || name == "Psi" ||
         name == "Q_t";
}
}  // namespace

void require_range(std::vector<std::string>& out, const json& pars, const std::string& name,
                   double lo, double hi, const std::string& what) {
  if (!pars.contains(name)) return;
  const double v = pars[name]["value"];
  if (!(v >= lo && v <= hi))
    out.push_back(name + " = " + number_text(v) + " outside " + what + " [" + number_text(lo) +
                  ", " + number_text(hi) + "]");
}

void require_positive(std::vector<std::string>& out, const json& pars, const std::string& name,
                      const std::string& what) {
  if (!pars.contains(name)) return;
  const double v = pars[name]["value"];
  if (!(v > 0)) out.push_back(name + " = " + number_text(v) + " not > 0 (" + what + ")");
}

std::vector<std::string> threshold_problems(double theta_c, double err,
                                            double smallest_moving_theta, const std::string& name) {
  std::vector<std::string> out;
  if (!(theta_c > 0))
    out.push_back(name + " = " + number_text(theta_c) + " <= 0: a threshold below still water");
  else if (std::isfinite(smallest_moving_theta) && theta_c > smallest_moving_theta)
    out.push_back(name + " = " + number_text(theta_c) + " above the smallest moving Theta " +
                  number_text(smallest_moving_theta));
  if (std::isfinite(theta_c) && std::fabs(err) > std::fabs(theta_c))
    out.push_back(name + "'s error " + number_text(err) + " larger than its value");
  return out;
}

std::vector<std::string> domain_problems(const json& fit, double smallest_moving_theta) {
  std::vector<std::string> out;
  if (!fit.value("ok", false) || !fit.contains("parameters")) return out;
  auto error_rule = [&](const json& values, bool skip_scales) {
    for (auto it = values.begin(); it != values.end(); ++it) {
      if (skip_scales && is_scale(it.key())) continue;
      const double v = it.value()["value"], e = it.value()["stderr"];
      if (it.key() != "theta_c" && std::fabs(e) > std::fabs(v))
        out.push_back(it.key() + "'s error " + number_text(e) + " larger than its value " +
                      number_text(v));
    }
  };
  error_rule(fit["parameters"], true);
  // the law's own rule, from the law table (a name the table does not hold has none)
  if (const Law* law = find_law(fit.value("law", ""))) law->domain(fit, smallest_moving_theta, out);
  if (fit.contains("derived")) error_rule(fit["derived"], false);
  return out;
}

double onset_theta(const std::vector<double>& thetas, const std::vector<double>& q_s,
                   const std::vector<double>& q_s_err) {
  double onset = std::nan("");
  for (size_t i = thetas.size(); i-- > 0;) {
    if (!(q_s[i] > 3 * q_s_err[i] && q_s[i] > 0)) break;
    onset = thetas[i];
  }
  return onset;
}

void mark_domain(json& j, const std::vector<std::string>& problems) {
  j["domain"] = problems.empty() ? "valid" : "invalid";
  if (!problems.empty()) j["domain_problems"] = problems;
}

bool marked_invalid(const json& j, std::string& why) {
  if (j.value("domain", "") != "invalid") return false;
  why.clear();
  for (const auto& p : j.value("domain_problems", json::array()))
    why += (why.empty() ? "" : "; ") + p.get<std::string>();
  return true;
}

}  // namespace analysis
