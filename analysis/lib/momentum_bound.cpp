// The momentum bound (see momentum_bound.hpp).
#include "lib/momentum_bound.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"

namespace analysis {

using bedload::number_text;
using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// a flow that conserves momentum (the only one the bound holds for), forced by stress
bool balance(const Run& r) {
  return std::isfinite(r.drag_budget) &&
         r.parameters.value("flow.feedback", "") == "momentum_balance";
}
bool stress_forced_balance(const Run& r) {
  return balance(r) && r.parameters.value("flow.forcing", "stress") == "stress";
}

// the stress the bed took, in Shields units: Θ under forcing by stress; under forcing by
// velocity what the forcing gave (recorded as shields_total), which the bound then holds to
double stress_taken(const Run& r) {
  return stress_forced_balance(r) || !std::isfinite(r.shields_total) ? r.theta : r.shields_total;
}

// a run's reading without its forcing (the bound is read at the stress the bed took)
std::string reading_but_forcing(const Run& r) {
  std::string t = r.reading;
  const std::string velocity = ", forced by velocity";
  if (const auto at = t.find(velocity); at != std::string::npos) t.erase(at, velocity.size());
  return t;
}

// the mean of values with their own errors: the larger of the scatter's and the errors' s.e.
void combine(const std::vector<double>& v, const std::vector<double>& e, double& mean,
             double& err) {
  const double n = static_cast<double>(v.size());
  mean = 0;
  for (double x : v) mean += x / n;
  double ss = 0, ee = 0;
  for (size_t k = 0; k < v.size(); ++k) ss += (v[k] - mean) * (v[k] - mean), ee += e[k] * e[k];
  const double scatter = v.size() > 1 ? std::sqrt(ss / (n - 1) / n) : 0.0;
  err = std::max(scatter, std::sqrt(ee) / n);
}

// linear between the scenes' Θ (NaN outside them)
double between(const std::vector<CarriedAtTheta>& t, double theta, double CarriedAtTheta::*v,
               double CarriedAtTheta::*e, double* err) {
  if (err) *err = std::nan("");
  for (const auto& c : t)
    if (std::fabs(theta - c.theta) < 1e-9) {
      if (err) *err = c.*e;
      return c.*v;
    }
  for (size_t k = 0; k + 1 < t.size(); ++k)
    if (theta > t[k].theta && theta < t[k + 1].theta) {
      const double w = (theta - t[k].theta) / (t[k + 1].theta - t[k].theta);
      if (err) *err = std::max(t[k].*e, t[k + 1].*e);
      return (1 - w) * (t[k].*v) + w * (t[k + 1].*v);
    }
  return std::nan("");
}

// beyond by more than two combined errors
bool beyond(double value, double err, double bound, double bound_err) {
  return std::isfinite(bound) && value - bound > 2 * std::hypot(err, std::isfinite(bound_err)
                                                                         ? bound_err
                                                                         : 0.0);
}

}  // namespace

double MomentumScale::q1(double theta, double* err) const {
  return between(thetas, theta, &CarriedAtTheta::q1, &CarriedAtTheta::q1_err, err);
}

double MomentumScale::e1(double theta, double* err) const {
  return between(thetas, theta, &CarriedAtTheta::e1, &CarriedAtTheta::e1_err, err);
}

double MomentumScale::mu(double theta, double* err) const {
  return between(thetas, theta, &CarriedAtTheta::mu, &CarriedAtTheta::mu_err, err);
}

MomentumScale momentum_scale(const Table& scenes) {
  struct Values {
    std::vector<double> mu, mu_e, q, q_e, e, e_e;
  };
  std::map<double, Values> by_theta;
  MomentumScale s;
  for (const Run& r : scenes.runs) {
    if (!stress_forced_balance(r) || !(r.sigma > 0)) continue;
    Values& v = by_theta[std::round(r.theta * 1e9) / 1e9];
    v.mu.push_back(1.5 * r.theta * r.drag_budget / r.sigma);
    v.mu_e.push_back(1.5 * r.theta * r.drag_budget_err / r.sigma);
    v.q.push_back(r.q_s / r.sigma);
    v.q_e.push_back(r.q_s_err / r.sigma);
    v.e.push_back(r.phi_e / r.sigma);
    v.e_e.push_back(r.phi_e_err / r.sigma);
    s.scene = laws::Scene{r.rho_s, r.rho_w, r.g, r.radius};
    if (by_theta.size() == 1 && v.mu.size() == 1)
      s.chi = r.chi, s.h_b = r.h_b, s.reading = reading_but_forcing(r);
    if (std::fabs(r.chi - s.chi) > 1e-9 || std::fabs(r.h_b - s.h_b) > 1e-9 ||
        reading_but_forcing(r) != s.reading)
      throw std::invalid_argument("the momentum scenes hold more than one bed or reading (" +
                                  r.file + "): mu_eff is measured on one");
  }
  if (by_theta.empty())
    throw std::invalid_argument("the momentum scenes hold no run of a momentum-conserving flow "
                                "forced by stress (no drag budget)");
  s.mu_eff = INFINITY;
  for (const auto& [theta, v] : by_theta) {
    CarriedAtTheta c;
    c.theta = theta;
    c.runs = static_cast<int>(v.mu.size());
    combine(v.mu, v.mu_e, c.mu, c.mu_err);
    combine(v.q, v.q_e, c.q1, c.q1_err);
    combine(v.e, v.e_e, c.e1, c.e1_err);
    s.thetas.push_back(c);
    s.mu_eff = std::min(s.mu_eff, c.mu - 2 * c.mu_err);
  }
  if (!(s.mu_eff > 0))
    throw std::invalid_argument("the momentum scenes give no positive mu_eff (" +
                                number_text(s.mu_eff) + "): too few or too noisy runs");
  return s;
}

std::vector<RunAgainstBound> runs_against_bound(const MomentumScale& s, const Table& runs) {
  std::vector<RunAgainstBound> out;
  for (const Run& r : runs.runs) {
    if (!balance(r) || !(r.kinetic_energy > 0)) continue;
    RunAgainstBound b;
    b.file = r.file;
    b.theta = r.theta;
    b.forcing = r.parameters.value("flow.forcing", "stress");
    b.theta_taken = stress_taken(r);
    b.sigma = r.sigma;
    b.budget = r.drag_budget;
    b.budget_err = r.drag_budget_err;
    const double w = r.parameters.at("box.width_y"), l = r.parameters.at("box.length_x");
    const double mass = r.rho_s * 4.0 / 3.0 * kPi * std::pow(r.radius, 3);
    const double ke = r.kinetic_energy, ke_err = r.err(bedload::Series::kinetic);
    b.sigma_carried = kPi * r.radius * r.radius * w * l * r.q_s * r.q_s / (2 * mass * ke);
    b.sigma_carried_err =
        b.sigma_carried * std::hypot(r.q_s != 0 ? 2 * r.q_s_err / r.q_s : 0.0,
                                     std::isfinite(ke_err) ? ke_err / ke : 0.0);
    b.sigma_max = s.sigma_max(b.theta_taken);
    const double carried = std::min(r.sigma, b.sigma_max);
    double qe = 0, ee = 0;
    b.q_max = s.q1(b.theta_taken, &qe) * carried;
    b.q_max_err = qe * carried;
    b.phi_max = s.e1(b.theta_taken, &ee) * carried;
    b.phi_max_err = ee * carried;
    b.q_s = r.q_s, b.q_s_err = r.q_s_err, b.phi_e = r.phi_e, b.phi_e_err = r.phi_e_err;
    // tested where μ_eff was measured (the scenes' Θ); the ceilings of Q_s and Φ_E from a
    // lone pebble's are reported beside, not tested: they assume a carried pebble moves no
    // faster than a lone one on the bedrock
    // and on the scenes' bed and reading: μ_eff is theirs (a smoother bedrock, or a lift, needs
    // less drag per pebble)
    b.other_scene = std::fabs(r.chi - s.chi) > 1e-9 || std::fabs(r.h_b - s.h_b) > 1e-9 ||
                    reading_but_forcing(r) != s.reading;
    b.tested = !b.other_scene && b.theta_taken >= s.thetas.front().theta - 1e-9 &&
               b.theta_taken <= s.thetas.back().theta + 1e-9;
    b.sigma_beyond = beyond(b.sigma_carried, b.sigma_carried_err, b.sigma_max, 0.0);
    std::vector<std::string> why;
    // the pebbles' drag is at most the stress the bed took (ρw U*² under forcing by stress)
    if (beyond(b.budget, b.budget_err, b.theta_taken / b.theta, 0.0))
      why.push_back("drag above the stress the bed took");
    if (b.tested && b.sigma_beyond)
      why.push_back("carried sigma " + number_text(b.sigma_carried, 3) + " above " +
                    number_text(b.sigma_max, 3));
    b.within = why.empty();
    for (size_t k = 0; k < why.size(); ++k) b.why += (k ? "; " : "") + why[k];
    out.push_back(b);
  }
  return out;
}

std::vector<PaperAgainstBound> paper_against_bound(const MomentumScale& s, const json& bands,
                                                   double theta_c_model) {
  double theta_c = 0, slope = 0;
  for (const json& i : bands.at("items")) {
    if (i.value("id", "") == "theta_c") theta_c = i.at("paper").get<double>();
    if (i.value("id", "") == "sigma0_slope") slope = i.at("paper").get<double>();
  }
  if (!(theta_c > 0) || !(slope > 0))
    throw std::invalid_argument("the bands hold no theta_c and sigma0_slope of the paper");
  std::vector<PaperAgainstBound> out;
  auto add = [&](const std::string& ref, const std::string& what, double tp, double t,
                 double paper, double bound) {
    out.push_back({ref, what, tp, t, paper, bound, paper / bound});
  };
  for (const json& i : bands.at("items")) {
    const std::string id = i.value("id", "");
    if (id.rfind("sigma_m@", 0) != 0) continue;
    const double tp = i.at("fit").at("where").at("theta"), sm = i.at("paper");
    const double sigma0 = slope * (tp - theta_c);
    add("bands:sigma0_slope", "σ0 = a (Θ − Θc), Eq. 24", tp, tp, sigma0, s.sigma_max(tp));
    add("bands:" + id, "σm, Table 2", tp, tp, sm, s.sigma_max(tp));
    if (!(theta_c_model > 0)) continue;
    const double t = theta_c_model * tp / theta_c;  // Θc(model) (1 + stage)
    add("stage-bands:sigma0_slope", "σ0 = a (Θ − Θc), Eq. 24", tp, t, sigma0, s.sigma_max(t));
    add("stage-bands:" + id, "σm, Table 2", tp, t, sm, s.sigma_max(t));
  }
  return out;
}

std::vector<PaperAgainstBound> smallest_per_ref(const std::vector<PaperAgainstBound>& paper) {
  std::map<std::string, PaperAgainstBound> best;
  for (const auto& p : paper)
    if (!best.count(p.ref) || p.factor < best[p.ref].factor) best[p.ref] = p;
  std::vector<PaperAgainstBound> out;
  for (const auto& [ref, p] : best) out.push_back(p);
  return out;
}

BoundSummary summarise_runs(const std::vector<RunAgainstBound>& runs, const MomentumScale& s) {
  BoundSummary t;
  double closest = -1;
  for (const auto& r : runs) {
    if (!r.tested) {
      t.budget_within += r.within;
      t.other_scene += r.other_scene;
      t.other_scene_beyond += r.other_scene && r.sigma_beyond;
      continue;
    }
    ++t.tested;
    t.within += r.within;
    t.velocity += r.forcing == "velocity";
    if (r.sigma_carried / r.sigma_max > closest) {
      closest = r.sigma_carried / r.sigma_max;
      t.closest = r;
    }
    if (std::isfinite(r.q_max) && r.q_max > 0)
      t.q_ratio_max = std::max(t.q_ratio_max, r.q_s / r.q_max);
    if (std::isfinite(r.phi_max) && r.phi_max > 0)
      t.phi_ratio_max = std::max(t.phi_ratio_max, r.phi_e / r.phi_max);
  }
  t.closest_mu = s.mu(t.closest.theta_taken);
  return t;
}

double decisive_margin(const BoundSummary& t) { return std::max(1.0, t.q_ratio_max); }

json bound_json(const MomentumScale& s, const std::vector<RunAgainstBound>& runs,
                const std::vector<PaperAgainstBound>& paper) {
  json j;
  j["mu_eff"] = s.mu_eff;
  for (const auto& c : s.thetas)
    j["scenes"].push_back({{"theta", c.theta},
                           {"runs", c.runs},
                           {"mu", c.mu},
                           {"mu_err", c.mu_err},
                           {"q_per_sigma", c.q1},
                           {"q_per_sigma_err", c.q1_err},
                           {"phi_e_per_sigma", c.e1},
                           {"phi_e_per_sigma_err", c.e1_err}});
  int within = 0;
  j["runs"] = json::array();
  for (const auto& r : runs) {
    within += r.within;
    j["runs"].push_back({{"file", r.file},
                         {"theta", r.theta},
                         {"sigma", r.sigma},
                         {"forcing", r.forcing},
                         {"theta_taken", r.theta_taken},
                         {"drag_budget", r.budget},
                         {"sigma_carried_at_least", r.sigma_carried},
                         {"sigma_max", r.sigma_max},
                         {"q_s", r.q_s},
                         {"q_max", std::isfinite(r.q_max) ? json(r.q_max) : json()},
                         {"phi_e", r.phi_e},
                         {"phi_max", std::isfinite(r.phi_max) ? json(r.phi_max) : json()},
                         {"tested", r.tested},
                         {"other_scene", r.other_scene},
                         {"sigma_beyond", r.sigma_beyond},
                         {"within", r.within},
                         {"why", r.why}});
  }
  const BoundSummary t = summarise_runs(runs, s);
  j["runs_read"] = runs.size();
  // how many runs each folder gave the test (a test with nothing to hold says so)
  j["tested_by_folder"] = json::object();
  for (const auto& r : runs) {
    const std::string folder = r.file.substr(0, r.file.find_last_of('/') + 1);
    j["tested_by_folder"][folder] = j["tested_by_folder"].value(folder, 0) + (r.tested ? 1 : 0);
  }
  j["runs_tested"] = t.tested;
  j["runs_tested_within"] = t.within;
  j["runs_within"] = within;
  j["closest"] = {{"file", t.closest.file},
                  {"sigma_carried_at_least", t.closest.sigma_carried},
                  {"sigma_max", t.closest.sigma_max},
                  {"own_mu_eff", t.closest_mu}};
  j["q_s_over_lone_pebble_max"] = t.q_ratio_max;
  j["phi_e_over_lone_pebble_max"] = t.phi_ratio_max;
  j["paper"] = json::array();
  for (const auto& p : paper)
    j["paper"].push_back({{"ref", p.ref},
                          {"what", p.what},
                          {"theta_paper", p.theta_paper},
                          {"theta", p.theta},
                          {"paper", p.paper},
                          {"bound", p.bound},
                          {"factor", p.factor}});
  // what the report marks: each first-screen item's smallest factor, where it exceeds the margin
  j["margin"] = decisive_margin(t);
  j["by_ref"] = json::array();
  for (const auto& p : smallest_per_ref(paper))
    if (p.factor > decisive_margin(t))
      j["by_ref"].push_back(
          {{"ref", p.ref}, {"factor", p.factor}, {"theta_paper", p.theta_paper}});
  return j;
}

std::string bound_markdown(const MomentumScale& s, const std::vector<RunAgainstBound>& runs,
                           const std::vector<PaperAgainstBound>& paper) {
  std::ostringstream m;
  m << "| Θ | scenes | μ_eff | Q_s per unit σ (kg/(m s)) | Φ_E per unit σ (W/m²) |\n"
       "|---|---|---|---|---|\n";
  for (const auto& c : s.thetas)
    m << "| " << number_text(c.theta, 3) << " | " << c.runs << " | " << number_text(c.mu, 3)
      << " ± " << number_text(c.mu_err, 2) << " | " << number_text(c.q1, 3) << " ± "
      << number_text(c.q1_err, 2) << " | " << number_text(c.e1, 3) << " ± "
      << number_text(c.e1_err, 2) << " |\n";
  m << "\nThe bound takes μ_eff = " << number_text(s.mu_eff, 3)
    << " (the smallest scene's μ two standard errors down): σ_max = 3Θ/(2 μ_eff) = "
    << number_text(1.5 / s.mu_eff, 3) << " Θ.\n\n";
  const BoundSummary t = summarise_runs(runs, s);
  const size_t untested = runs.size() - t.tested;
  m << t.within << " of " << t.tested
    << " runs of a momentum-conserving flow on the scenes' bed and reading and at their Θ ("
    << t.velocity
    << " of them forced by velocity, at the stress they took) lie within the bound. Of the "
    << untested << " others (another Θ, bed or reading), " << t.budget_within
    << " took no more drag than the stress the bed took; " << t.other_scene_beyond << " of the "
    << t.other_scene
    << " on other beds or readings carry more than this bound allows (a smoother bedrock, or a "
       "lift, needs less drag per pebble: μ_eff is the scene's)";
  if (t.within < t.tested) {
    m << "; beyond it:";
    for (const auto& r : runs)
      if (!r.within) m << "\n- `" << r.file << "`: " << r.why;
  }
  m << ". The closest: a carried supply of at least " << number_text(t.closest.sigma_carried, 3)
    << " where σ_max = " << number_text(t.closest.sigma_max, 3) << " (Θ "
    << number_text(t.closest.theta_taken, 4) << ", σ " << number_text(t.closest.sigma, 3)
    << "); with that Θ's own μ_eff the bound would allow "
    << number_text(1.5 * t.closest.theta_taken / t.closest_mu, 3)
    << ". A lone pebble's Q_s and Φ_E per unit σ times min(σ, σ_max) are not bounds: the runs "
       "reach "
    << number_text(t.q_ratio_max, 3) << " and " << number_text(t.phi_ratio_max, 3)
    << " times them: a carried pebble can outrun a lone one, so that σ0 (a flux over a lone "
       "pebble's) can exceed the carried supply by as much; a paper's value counts as beyond the "
       "bound only by more than "
    << number_text(decisive_margin(t), 3)
    << " × σ_max.\n\n| the paper's | at its Θ | read at Θ | paper | at most | factor |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& p : paper)
    m << "| " << p.what << " | " << number_text(p.theta_paper, 3) << " | "
      << number_text(p.theta, 4) << " | " << number_text(p.paper, 3) << " | "
      << number_text(p.bound, 3) << " | "
      << (p.factor > decisive_margin(t) ? "**" + number_text(p.factor, 2) + "× beyond**"
          : p.factor > 1 ? number_text(p.factor, 2) + " (beyond, within the margin)"
                         : number_text(p.factor, 2) + " (within)")
      << " |\n";
  return m.str();
}

}  // namespace analysis
