// Domain rules per law (see fit_domain.hpp).
#include "lib/fit_domain.hpp"

#include <cmath>

#include "core/number_text.hpp"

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
}  // namespace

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
  const std::string law = fit.value("law", "");
  const json& pars = fit["parameters"];
  for (auto it = pars.begin(); it != pars.end(); ++it) {
    if (is_scale(it.key())) continue;
    const double v = it.value()["value"], e = it.value()["stderr"];
    if (it.key() != "theta_c" && std::fabs(e) > std::fabs(v))
      out.push_back(it.key() + "'s error " + number_text(e) + " larger than its value " +
                    number_text(v));
  }
  const std::string exponents = "the transport laws' exponents";
  if (law == "threshold_power_law" || law == "threshold_power_law_n_1.5") {
    const double tc = pars["theta_c"]["value"], tce = pars["theta_c"]["stderr"];
    for (const auto& p : threshold_problems(tc, tce, smallest_moving_theta)) out.push_back(p);
    require_range(out, pars, "n", kExponentMin, kExponentMax, exponents);
    require_positive(out, pars, "a", "a flux that grows with Theta");
  } else if (law == "eq22_power_law" || law == "eq25_power_law" || law == "fig8_qt_power_law") {
    require_range(out, pars, "n", kExponentMin, kExponentMax, exponents);
  } else if (law == "eq23_cover_saturation") {
    require_positive(out, pars, "Q_t", "a transport capacity");
    require_positive(out, pars, "sigma0", "a saturation supply");
  } else if (law == "eq27_tool_cover" || law == "eq27_tool_cover_p_fixed") {
    // p <= 0 or gamma <= 0: Phi_E has no interior peak, there is no tools effect to fit
    require_positive(out, pars, "p", "a tools effect");
    require_positive(out, pars, "gamma", "a cover effect");
    require_positive(out, pars, "Psi", "an energy flux");
  }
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
