// The law table (see law_registry.hpp): every law's name, grouping, curve, held parameters,
// derived values, domain rule and figure tables, written here once.
#include "lib/law_registry.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "core/number_text.hpp"
#include "lib/fit_domain.hpp"

namespace analysis {

using nlohmann::json;

namespace {

// the rule shared by the transport laws in Theta: an exponent within kExponentMin..Max
void exponent_rule(const json& fit, double, std::vector<std::string>& out) {
  require_range(out, fit["parameters"], "n", kExponentMin, kExponentMax,
                "the transport laws' exponents");
}

// a law whose only rule is the shared one (no error larger than its value)
void no_rule_beyond_the_errors(const json&, double, std::vector<std::string>&) {}

void threshold_rule(const json& fit, double moving_theta, std::vector<std::string>& out) {
  const json& pars = fit["parameters"];
  for (const auto& p :
       threshold_problems(pars["theta_c"]["value"], pars["theta_c"]["stderr"], moving_theta))
    out.push_back(p);
  exponent_rule(fit, moving_theta, out);
  require_positive(out, pars, "a", "a flux that grows with Theta");
}

// the free threshold fit beyond the held one's rule: an exponent below 1 (a flux that rises
// fastest at the threshold itself, where the points near onset trade n against Theta_c), or a
// Theta_c within its error of a Theta of the grid (pinned at a point, not located between
// points) is no threshold
void free_threshold_rule(const json& fit, double moving_theta, std::vector<std::string>& out) {
  threshold_rule(fit, moving_theta, out);
  const json& pars = fit["parameters"];
  if (pars.contains("n") && pars["n"]["value"].get<double>() < 1)
    out.push_back("n = " + number_text(pars["n"]["value"].get<double>()) +
                  " below 1: the exponent trades off against Theta_c near onset");
  const double tc = pars["theta_c"]["value"];
  const double err = std::fabs(pars["theta_c"]["stderr"].get<double>());
  for (const auto& g : fit.value("grid", json::array()))
    if (std::fabs(tc - g.get<double>()) <= err) {
      out.push_back("Theta_c = " + number_text(tc) + " within its error " + number_text(err) +
                    " of the grid point Theta = " + number_text(g.get<double>()));
      break;
    }
}

void saturation_rule(const json& fit, double, std::vector<std::string>& out) {
  require_positive(out, fit["parameters"], "Q_t", "a transport capacity");
  require_positive(out, fit["parameters"], "sigma0", "a saturation supply");
}

// p <= 0 or gamma <= 0: Phi_E has no interior peak, there is no tools effect to fit
void tool_cover_rule(const json& fit, double, std::vector<std::string>& out) {
  require_positive(out, fit["parameters"], "p", "a tools effect");
  require_positive(out, fit["parameters"], "gamma", "a cover effect");
  require_positive(out, fit["parameters"], "Psi", "an energy flux");
}

// sigma_m = p gamma, where Phi_E of Eq. 27 peaks, its error from the covariance of p and gamma
ValueWithError peak_supply(const fit::Result& r) {
  double pe, ge;
  size_t ip, ig;
  const double p = parameter(r, "p", &pe, &ip), g = parameter(r, "gamma", &ge, &ig);
  const double var = g * g * pe * pe + p * p * ge * ge + 2 * p * g * r.covariance[ip][ig];
  return {p * g, std::sqrt(std::max(0.0, var))};
}

// a held parameter's value
double held(const Law& l, const std::string& name) {
  for (const auto& [n, v] : l.held)
    if (n == name) return v;
  throw std::logic_error(l.name + ": no held parameter " + name);
}

// the threshold fits record the Theta grid they were given: the free fit's rule reads it
fit::Result threshold_fit(const Law& l, const laws::Points& p, const LawInput& in) {
  double n = 0;
  if (!l.held.empty()) n = held(l, "n");
  fit::Result r = laws::fit_threshold(p, l.name, in.subset, l.held.empty() ? nullptr : &n);
  r.grid = p.x;
  std::sort(r.grid.begin(), r.grid.end());
  r.grid.erase(std::unique(r.grid.begin(), r.grid.end()), r.grid.end());
  return r;
}

fit::Result power_law_fit(const Law& l, const laws::Points& p, const LawInput& in) {
  if (l.held.empty()) return laws::fit_power_law(p, l.name, in.subset);
  const double n = held(l, "n");
  return laws::fit_power_law(p, l.name, in.subset, &n);
}

fit::Result affine_fit(const Law& l, const laws::Points& p, const LawInput& in) {
  return laws::fit_affine(p, l.name, in.subset);
}

fit::Result tool_cover_fit(const Law& l, const laws::Points& p, const LawInput& in) {
  if (l.held.empty()) return laws::fit_tool_cover(p, l.name, in.subset);
  const double pf = held(l, "p");
  return laws::fit_tool_cover(p, l.name, in.subset, &pf);
}

// Eq. 33 takes its Theta's sigma0 from Eq. 23 (Sect. 3.4)
double eq23_sigma0(const LawInput& in) {
  const fit::Result* r = in.earlier(LawId::eq23);
  return r ? parameter(*r, "sigma0", nullptr, nullptr) : std::nan("");
}

// a law's entry with its identity, appended to the table
Law& add(std::vector<Law>& t, LawId id, const char* name, Stage stage, Input input,
         const char* curve) {
  Law l;
  l.id = id;
  l.name = name;
  l.stage = stage;
  l.input = input;
  l.curve = curve;
  t.push_back(l);
  return t.back();
}

// the threshold, then the laws in Theta - Theta_c per sigma and m across sigma
void add_laws_in_theta(std::vector<Law>& t) {
  {
    Law& l = add(t, LawId::threshold, "threshold_power_law", Stage::threshold_per_sigma,
                 Input::onset_flux, "Q_s = a (Theta - Theta_c)^n");
    l.fit = threshold_fit;
    l.domain = free_threshold_rule;
  }
  {
    Law& l = add(t, LawId::threshold_n_held, "threshold_power_law_n_1.5",
                 Stage::threshold_per_sigma, Input::onset_flux, "Q_s = a (Theta - Theta_c)^1.5");
    l.held = {{"n", 1.5}};  // Eq. 21's and Fig. 8's exponent
    l.fit = threshold_fit;
    l.domain = threshold_rule;
  }
  {
    Law& l = add(t, LawId::eq22, "eq22_power_law", Stage::per_sigma, Input::excess_flux,
                 "Q_s = f (Theta - Theta_c)^n");
    l.fit = power_law_fit;
    l.domain = exponent_rule;
    l.feeds = {"eq22_n_of_sigma", "curves_eq22"};
  }
  {
    Law& l = add(t, LawId::eq25, "eq25_power_law", Stage::per_sigma, Input::excess_energy,
                 "Phi_E = Phi_1 (Theta - Theta_c)^m");
    l.fit = power_law_fit;
    l.domain = exponent_rule;
    l.feeds = {"eq25_m_of_sigma", "curves_eq25"};
  }
  {
    Law& l = add(t, LawId::eq25_m, "eq25_m_linear_in_sigma", Stage::across_sigma, Input::m_of_sigma,
                 "m = intercept + slope sigma");
    l.fit = affine_fit;
    l.domain = no_rule_beyond_the_errors;
  }
}

// the laws in sigma per Theta
void add_laws_in_sigma(std::vector<Law>& t) {
  {
    Law& l = add(t, LawId::eq23, "eq23_cover_saturation", Stage::per_theta, Input::sigma_flux,
                 "Q_s = Q_t (1 - exp(-sigma / sigma0))");
    l.fit = [](const Law& l, const laws::Points& p, const LawInput& in) {
      return laws::fit_cover_saturation(p, l.name, in.subset);
    };
    l.domain = saturation_rule;
    l.feeds = {"eq24_sigma0", "curves_eq23"};
  }
  {
    Law& l = add(t, LawId::eq27, "eq27_tool_cover", Stage::per_theta, Input::sigma_energy,
                 "Phi_E = Psi sigma^p exp(-sigma / gamma)");
    l.fit = tool_cover_fit;
    l.domain = tool_cover_rule;
    l.derived = {{"sigma_m", peak_supply}};
    l.feeds = {"table2", "curves_eq27", "eq27_by_family"};
  }
  {
    Law& l = add(t, LawId::eq27_p_held, "eq27_tool_cover_p_fixed", Stage::per_theta,
                 Input::sigma_energy, "Phi_E = Psi sigma exp(-sigma / gamma)");
    l.held = {{"p", 1.0}};
    l.fit = tool_cover_fit;
    l.domain = tool_cover_rule;
    l.feeds = {"table2", "curves_eq27"};
  }
  {
    Law& l = add(t, LawId::eq33, "eq33_cover_tail", Stage::per_theta, Input::cover_function,
                 "F = A exp(-phi' sigma / (3 sigma0)), sigma above the tail's bound");
    l.applies = [](const LawInput& in) {
      return in.excess_known && std::isfinite(eq23_sigma0(in));
    };
    l.fit = [](const Law& l, const laws::Points& p, const LawInput& in) {
      return laws::fit_cover_tail(p, l.name, eq23_sigma0(in), in.tail_sigma_min, in.subset);
    };
    l.domain = no_rule_beyond_the_errors;
    l.feeds = {"table3", "curves_eq33", "fig14_cover_models"};
  }
}

// the laws across Theta, of what the laws in sigma found
void add_laws_across_theta(std::vector<Law>& t) {
  {
    Law& l = add(t, LawId::eq24, "eq24_sigma0_affine", Stage::across_theta, Input::sigma0_of_excess,
                 "sigma0 = intercept + slope (Theta - Theta_c)");
    l.fit = affine_fit;
    l.domain = no_rule_beyond_the_errors;
  }
  {
    Law& l = add(t, LawId::fig8, "fig8_qt_power_law", Stage::across_theta, Input::q_t_of_excess,
                 "Q_t = a (Theta - Theta_c)^n");
    l.fit = power_law_fit;
    l.domain = exponent_rule;
  }
  {
    Law& l = add(t, LawId::fig8_beta_held, "fig8_qt_power_law_beta_1.5", Stage::across_theta,
                 Input::q_t_of_excess, "Q_t = a (Theta - Theta_c)^1.5");
    l.held = {{"n", 1.5}};
    l.fit = power_law_fit;
    l.domain = no_rule_beyond_the_errors;  // the exponent is held
  }
  {
    Law& l = add(t, LawId::fig11, "fig11_max_phi_e_affine", Stage::across_theta,
                 Input::max_energy_of_excess, "max Phi_E = intercept + slope (Theta - Theta_c)");
    l.fit = affine_fit;
    l.domain = no_rule_beyond_the_errors;
    l.feeds = {"fig11_max_phie", "curves_fig11"};
  }
}

std::vector<Law> built_in_laws() {
  std::vector<Law> t;
  add_laws_in_theta(t);
  add_laws_in_sigma(t);
  add_laws_across_theta(t);
  return t;
}

std::vector<Law>& table() {
  static std::vector<Law> t = built_in_laws();
  return t;
}

}  // namespace

const std::vector<Law>& law_table() { return table(); }

double parameter(const fit::Result& r, const std::string& name, double* err, size_t* index) {
  for (size_t i = 0; i < r.names.size(); ++i)
    if (r.names[i] == name) {
      if (err) *err = r.stderr_[i];
      if (index) *index = i;
      return r.value[i];
    }
  throw std::logic_error(r.law + ": no parameter " + name);
}

const Law& law(LawId id) {
  for (const Law& l : table())
    if (l.id == id && id != LawId::registered) return l;
  throw std::logic_error("no built-in law of this id");
}

const std::string& law_name(LawId id) { return law(id).name; }

const Law* find_law(const std::string& name) {
  for (const Law& l : table())
    if (l.name == name) return &l;
  return nullptr;
}

void register_law(Law l) {
  if (l.name.empty() || find_law(l.name))
    throw std::invalid_argument("register_law: the name '" + l.name + "' is empty or taken");
  if (!l.fit || !l.domain)
    throw std::invalid_argument("register_law: '" + l.name + "' needs a fit and a domain rule");
  l.id = LawId::registered;
  table().push_back(std::move(l));
}

Attempt attempt_law(const Law& l, const LawInput& in, double moving_theta) {
  Attempt a;
  try {
    fit::Result r = l.fit(l, in.points(l.input), in);
    a.json = result_json(r);
    if (!l.derived.empty()) {
      a.json["derived"] = json::object();
      for (const auto& d : l.derived) {
        const ValueWithError v = d.of(r);
        a.json["derived"][d.name] = {{"value", v.value}, {"stderr", v.stderr_}};
      }
    }
    mark_domain(a.json, domain_problems(a.json, moving_theta));
    a.result = std::move(r);
  } catch (const fit::FitError& e) {
    a.json = {{"law", l.name}, {"subset", in.subset}, {"ok", false}, {"problem", e.what()}};
  }
  return a;
}

json result_json(const fit::Result& r) {
  json p = json::object();
  for (size_t i = 0; i < r.names.size(); ++i)
    p[r.names[i]] = {{"value", r.value[i]}, {"stderr", r.stderr_[i]}};
  json j = {{"law", r.law},
            {"subset", r.subset},
            {"space", r.space},
            {"ok", true},
            {"parameters", p},
            {"covariance", r.covariance},
            {"parameter_order", r.names},
            {"chi2", r.chi2},
            {"dof", r.dof},
            {"reduced_chi2", r.dof > 0 ? json(r.reduced_chi2()) : json(nullptr)},
            {"n_points", r.n_points},
            {"iterations", r.iterations},
            {"solver_status", r.status},
            {"max_correlation", r.max_correlation},
            {"notes", r.notes}};
  if (!r.grid.empty()) j["grid"] = r.grid;
  return j;
}

}  // namespace analysis
