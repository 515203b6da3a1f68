// Expected errors of a study's points from the measured error model (see error_budget.hpp).
#include "setup/error_budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <stdexcept>
#include <tuple>

#include "core/params.hpp"
#include "setup/manifest.hpp"
#include "setup/study.hpp"

namespace bedload {

using nlohmann::json;

namespace {

double number(const json& j, const char* key) {
  return j.contains(key) && j[key].is_number() ? j[key].get<double>()
                                               : std::numeric_limits<double>::quiet_NaN();
}

ErrorScene::Obs read_obs(const json& scene, const char* name) {
  ErrorScene::Obs o;
  const json& sc = scene.at("scatter");
  if (sc.contains(name) && sc[name].is_object()) {
    o.within = number(sc[name], "within_run_sd");
    o.bed = number(sc[name], "bed_sd");
  } else {
    o.within = o.bed = std::numeric_limits<double>::quiet_NaN();
  }
  for (const json& p : scene.at("points")) {
    o.dt.push_back(p.at("value").get<double>());
    o.bias.push_back(number(p.at(name), "bias"));
    o.bias_se.push_back(number(p.at(name), "bias_stderr"));
  }
  return o;
}

// the bias and its s.e. at the largest measured dt <= dt among the points at this stiffness
struct Bias {
  double value = std::numeric_limits<double>::quiet_NaN(), se = 0;
  double bound() const { return std::fabs(value) + se; }
};
Bias bias_at(const ErrorScene& s, const ErrorScene::Obs& o, double dt, double k) {
  Bias b;
  double best = -1;
  for (size_t i = 0; i < o.dt.size(); ++i)
    if (std::fabs(s.stiffness[i] - k) <= 1e-9 * k && o.dt[i] <= dt * (1 + 1e-9) && o.dt[i] > best) {
      best = o.dt[i];
      b.value = o.bias[i];
      b.se = std::isfinite(o.bias_se[i]) ? o.bias_se[i] : 0.0;
    }
  return b;
}

}  // namespace

std::vector<ErrorScene> read_error_model(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read the error model");
  json j;
  try {
    j = json::parse(in);
  } catch (const std::exception& e) {
    throw std::runtime_error(path + ": not JSON (" + e.what() + ")");
  }
  if (!j.contains("scenes") || !j["scenes"].is_array() || j.value("knob", "") != "time.dt")
    throw std::runtime_error(path + ": not a time-step bias table (bedload-fit bias --out)");
  std::vector<ErrorScene> model;
  for (const json& s : j["scenes"]) {
    ErrorScene e;
    const json& p = s.at("scene");
    e.sigma = p.at("sediment.sigma").get<double>();
    e.theta = p.at("flow.shields").get<double>();
    e.averaged_s = p.at("time.duration").get<double>() - p.at("time.transient").get<double>();
    e.q_s = read_obs(s, "Q_s");
    e.phi_e = read_obs(s, "Phi_E");
    e.cover = read_obs(s, "cover");
    for (const json& pt : s.at("points")) {
      const json tied = pt.value("tied_values", json::object());
      e.stiffness.push_back(number(tied, "contact.stiffness"));
    }
    model.push_back(e);
  }
  if (model.empty()) throw std::runtime_error(path + ": no scenes");
  return model;
}

const ErrorScene& nearest_scene(const std::vector<ErrorScene>& model, double sigma, double theta) {
  const ErrorScene* best = &model.front();
  double dmin = std::numeric_limits<double>::infinity();
  for (const auto& s : model) {
    const double a = std::log(std::max(sigma, 1e-3) / s.sigma);
    const double b = std::log(std::max(theta, 1e-4) / s.theta);
    if (a * a + b * b < dmin) dmin = a * a + b * b, best = &s;
  }
  return *best;
}

PointError expected_error(const std::vector<ErrorScene>& model, double sigma, double theta,
                          double dt, double stiffness, double averaged_s, int seeds) {
  PointError r;
  const ErrorScene& s = nearest_scene(model, sigma, theta);
  r.scene = &s;
  auto err = [&](const ErrorScene::Obs& o) {
    return std::sqrt((o.bed * o.bed + o.within * o.within * s.averaged_s / averaged_s) /
                     std::max(seeds, 1));
  };
  r.q_s = err(s.q_s);
  r.phi_e = err(s.phi_e);
  r.cover = err(s.cover);
  const Bias bq = bias_at(s, s.q_s, dt, stiffness), be = bias_at(s, s.phi_e, dt, stiffness),
             bc = bias_at(s, s.cover, dt, stiffness);
  r.bias_q_s = bq.bound(), r.bias_phi_e = be.bound(), r.bias_cover = bc.bound();
  r.signed_q_s = {bq.value - bq.se, bq.value + bq.se};
  r.signed_phi_e = {be.value - be.se, be.value + be.se};
  return r;
}

namespace {

struct Spread {
  std::vector<double> v;  // kept sorted
  void add(double x) {
    if (std::isfinite(x)) v.insert(std::upper_bound(v.begin(), v.end(), x), x);
  }
  std::string text() const {
    if (v.empty()) return "not measured";
    char b[96];
    const double med =
        v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    if (v.size() == 1)
      std::snprintf(b, sizeof b, "%.2g %%", 100 * med);
    else
      std::snprintf(b, sizeof b, "%.2g %% (%.2g-%.2g)", 100 * med, 100 * v.front(), 100 * v.back());
    return b;
  }
  // the upper of the two middle values (the median for an odd count)
  double upper_median() const { return v.empty() ? NAN : v[v.size() / 2]; }
  double max() const { return v.empty() ? std::nan("") : v.back(); }
};

}  // namespace

std::string plan_errors(const std::vector<StudyPoint>& points, const std::string& origin,
                        const std::vector<ErrorScene>& model, const std::string& model_path) {
  struct Scene {
    Params p;
    int seeds = 0;
  };
  std::map<std::string, Scene> scenes;  // resolved manifest without its seed -> beds
  for (const auto& pt : points) {
    nlohmann::json r = resolve_manifest(pt.manifest, origin);
    const Params p = params_from_resolved(r, origin);
    r.erase("seed");
    Scene& s = scenes[r.dump()];
    s.p = p;
    ++s.seeds;
  }
  Spread q, e, c, bq, be, bc, ratio;  // over the scenes
  std::map<std::string, int> used;
  // what moves a fitted exponent is how the bias varies across the points: its range (each
  // bias +- its s.e.) over the log range of the variable
  double lo = INFINITY, hi = -INFINITY, s_min = INFINITY, s_max = 0, t_min = INFINITY, t_max = 0;
  std::map<double, int> sigmas, thetas;
  for (const auto& [key, s] : scenes) {
    const PointError pe = expected_error(model, s.p.sigma, s.p.shields, s.p.dt, s.p.stiffness,
                                         s.p.duration - s.p.transient, s.seeds);
    q.add(pe.q_s), e.add(pe.phi_e), c.add(pe.cover);
    bq.add(pe.bias_q_s), be.add(pe.bias_phi_e), bc.add(pe.bias_cover);
    ratio.add(pe.bias_q_s / pe.q_s), ratio.add(pe.bias_phi_e / pe.phi_e);
    for (const auto& [a, b] : {pe.signed_q_s, pe.signed_phi_e})
      if (std::isfinite(a)) lo = std::min(lo, a), hi = std::max(hi, b);
    s_min = std::min(s_min, s.p.sigma), s_max = std::max(s_max, s.p.sigma);
    ++sigmas[s.p.sigma];
    if (s.p.shields > 0) {  // still water fits nothing in Theta
      t_min = std::min(t_min, s.p.shields), t_max = std::max(t_max, s.p.shields);
      ++thetas[s.p.shields];
    }
    char name[64];
    std::snprintf(name, sizeof name, "sigma %.3g, Theta %.3g", pe.scene->sigma, pe.scene->theta);
    ++used[name];
  }
  std::string out = "  expected error of a point's mean (" + std::to_string(scenes.size()) +
                    " scenes; model " + model_path + ", nearest measured scene:";
  for (const auto& [n, k] : used) out += " " + n + " x" + std::to_string(k) + ";";
  out.back() = ')';
  out += "\n    Q_s " + q.text() + ", Phi_E " + e.text() + ", C " + c.text() + "\n";
  out += "  time-step bias (|bias| + its s.e., at the measured dt at or below the study's): Q_s " +
         bq.text() + ", Phi_E " + be.text() + ", C " + bc.text() + "\n";
  char b[320];
  const double worst = ratio.max();
  if (std::isfinite(worst))
    std::snprintf(b, sizeof b, "  largest bias of a point over its error: %.2f\n", worst);
  else
    std::snprintf(b, sizeof b, "  bias over error: not measured at this dt and stiffness\n");
  out += b;
  // the rule (doc/numerics.md): an exponent's bias at most half its statistical error, whose
  // floor is a pure power law's slope error over the study's points
  const double e_med = q.upper_median();
  for (const auto& [what, n, range] :
       {std::tuple<const char*, size_t, double>{"sigma", sigmas.size(), s_max / s_min},
        {"Theta", thetas.size(), t_max / t_min}}) {
    if (n < 3 || !(range > 1) || !std::isfinite(lo)) continue;
    const double span = std::log(range);
    const double bias_bound = (hi - lo) / span, floor = e_med * std::sqrt(12.0 / n) / span;
    std::snprintf(b, sizeof b,
                  "  an exponent across %zu %s (%.3g-%.3g): bias <= %.3f (a pure power law's "
                  "slope error on these points would be %.3f; the fitted laws' are larger: "
                  "doc/numerics.md)\n",
                  n, what, what[0] == 's' ? s_min : t_min, what[0] == 's' ? s_max : t_max,
                  bias_bound, floor);
    out += b;
  }
  return out;
}

}  // namespace bedload
