// The bias of a numerical knob on paired runs (see time_step_bias.hpp).
#include "lib/time_step_bias.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lib/convergence.hpp"
#include "lib/summaries.hpp"

namespace analysis {

using nlohmann::json;

const std::vector<BiasObservable>& bias_observables() {
  static const std::vector<BiasObservable> o = {{"Q_s", 0.03},
                                                {"Phi_E", 0.05},
                                                {"cover", 0.05},
                                                {"impact_rate", 0.05},
                                                {"energy_per_impact", 0.05},
                                                {"kinetic_energy", 0.05}};
  return o;
}

namespace {

struct RunValues {
  std::vector<double> mean, rel_err;  // per observable
  double wall = 0, ns = 0;
};

double field(const json& s, const std::string& name, const char* what) {
  if (!s.contains(name) || !s[name].contains(what) || !s[name][what].is_number())
    return std::nan("");
  return s[name][what].get<double>();
}

RunValues read_values(const json& s) {
  RunValues v;
  for (const auto& o : bias_observables()) {
    double m, e;
    if (o.name == "energy_per_impact") {
      const double phi = field(s, "Phi_E", "mean"), rate = field(s, "impact_rate", "mean");
      m = rate > 0 ? phi / rate : std::nan("");
      const double re_phi = field(s, "Phi_E", "stderr") / phi;
      const double re_rate = field(s, "impact_rate", "stderr") / rate;
      e = std::sqrt(re_phi * re_phi + re_rate * re_rate);  // an upper estimate
    } else {
      m = field(s, o.name, "mean");
      e = m != 0 ? field(s, o.name, "stderr") / std::fabs(m) : std::nan("");
    }
    v.mean.push_back(m);
    v.rel_err.push_back(e);
  }
  v.wall = s.value("wall_s", std::nan(""));
  v.ns = s.value("ns_per_particle_step", std::nan(""));
  return v;
}

double median(std::vector<double> x) {
  x.erase(std::remove_if(x.begin(), x.end(), [](double v) { return !std::isfinite(v); }), x.end());
  if (x.empty()) return std::nan("");
  std::sort(x.begin(), x.end());
  const size_t n = x.size();
  return n % 2 ? x[n / 2] : 0.5 * (x[n / 2 - 1] + x[n / 2]);
}

struct MeanSd {
  double mean = std::nan(""), sd = std::nan("");
  int n = 0;
};

MeanSd mean_sd(const std::vector<double>& x) {
  MeanSd r;
  double s = 0, ss = 0;
  for (double v : x)
    if (std::isfinite(v)) s += v, ss += v * v, ++r.n;
  if (r.n == 0) return r;
  r.mean = s / r.n;
  if (r.n > 1) r.sd = std::sqrt(std::max(0.0, (ss - r.n * r.mean * r.mean) / (r.n - 1)));
  return r;
}

json number_or_null(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// one knob value against the reference, over the seeds both have
json compare(const std::map<long, RunValues>& at, const std::map<long, RunValues>& ref,
             std::string& line) {
  std::vector<long> seeds;
  for (const auto& [seed, v] : at)
    if (ref.count(seed)) seeds.push_back(seed);
  json pj = {{"pairs", seeds.size()}};
  std::vector<double> walls, nss;
  for (long s : seeds) walls.push_back(at.at(s).wall), nss.push_back(at.at(s).ns);
  pj["wall_s_median"] = number_or_null(median(walls));
  pj["ns_per_particle_step_median"] = number_or_null(median(nss));
  char buf[128];
  std::snprintf(buf, sizeof buf, " %zu %.4g %.4g", seeds.size(), median(walls), median(nss));
  line += buf;
  const auto& obs = bias_observables();
  for (size_t o = 0; o < obs.size(); ++o) {
    std::vector<double> x, r, d, re;
    for (long s : seeds) {
      x.push_back(at.at(s).mean[o]);
      r.push_back(ref.at(s).mean[o]);
      d.push_back(at.at(s).mean[o] - ref.at(s).mean[o]);
      re.push_back(ref.at(s).rel_err[o]);
    }
    const MeanSd mx = mean_sd(x), mr = mean_sd(r), md = mean_sd(d);
    const double scale = std::fabs(mr.mean);
    const double bias = scale > 0 ? md.mean / scale : std::nan("");
    const double se = scale > 0 && md.n > 1 ? md.sd / std::sqrt(md.n) / scale : std::nan("");
    const double se_unpaired = scale > 0 && mx.n > 1 && mr.n > 1
                                   ? std::sqrt((mx.sd * mx.sd + mr.sd * mr.sd) / mx.n) / scale
                                   : std::nan("");
    const double sd_pair = se * std::sqrt(double(md.n));
    const double need = std::ceil(std::pow(2 * sd_pair / obs[o].target, 2));
    const double run_err = median(re);
    pj[obs[o].name] = {{"reference_mean", number_or_null(mr.mean)},
                       {"bias", number_or_null(bias)},
                       {"bias_stderr", number_or_null(se)},
                       {"unpaired_stderr", number_or_null(se_unpaired)},
                       {"run_relative_error", number_or_null(run_err)},
                       {"target", obs[o].target},
                       {"seeds_to_resolve_target", number_or_null(need)}};
    std::snprintf(buf, sizeof buf, " %.5g %.5g %.5g %.5g %.5g", bias, se, se_unpaired, run_err,
                  need);
    line += buf;
  }
  return pj;
}

// The seed scatter of the reference runs split in two: the differences of a pair (the same
// bed at the nearest other value of the knob) carry the runs' own fluctuations twice and none
// of the bed's, so within-run variance = Var(pair difference) / 2, and the bed's part = the
// reference's variance less that (clamped at 0). Relative to the reference's mean.
json scatter_split(const std::map<double, std::map<long, RunValues>>& byk, double reference) {
  const auto ref = byk.find(reference);
  auto next = std::next(ref) != byk.end() ? std::next(ref) : byk.end();
  if (next == byk.end() && ref != byk.begin()) next = std::prev(ref);
  json out = json::object();
  const auto& obs = bias_observables();
  for (size_t o = 0; o < obs.size(); ++o) {
    std::vector<double> r, d, claimed;
    for (const auto& [seed, v] : ref->second) {
      r.push_back(v.mean[o]);
      claimed.push_back(v.rel_err[o]);
      if (next != byk.end() && next->second.count(seed))
        d.push_back(next->second.at(seed).mean[o] - v.mean[o]);
    }
    const MeanSd mr = mean_sd(r), md = mean_sd(d);
    const double scale = std::fabs(mr.mean);
    if (!(scale > 0) || mr.n < 2 || md.n < 2) {
      out[obs[o].name] = nullptr;
      continue;
    }
    const double total = mr.sd * mr.sd, within = 0.5 * md.sd * md.sd;
    out[obs[o].name] = {{"seeds", mr.n},
                        {"total_sd", mr.sd / scale},
                        {"within_run_sd", std::sqrt(within) / scale},
                        {"bed_sd", std::sqrt(std::max(0.0, total - within)) / scale},
                        {"claimed_sd", number_or_null(median(claimed))}};
  }
  return out;
}

}  // namespace

json paired_bias(const std::vector<std::string>& inputs, const std::string& knob, double reference,
                 const std::vector<std::string>& tied, std::string& table) {
  // scene -> knob value -> seed -> values
  std::map<std::string, std::map<double, std::map<long, RunValues>>> groups;
  std::map<std::string, std::map<double, json>> tied_values;  // what changed with the knob
  for (const KnobPlace& k : knob_places(inputs, knob, tied)) {
    auto& slot = groups[k.scene][k.value];
    if (slot.count(k.seed))
      throw std::invalid_argument(k.file + ": two runs of one scene with seed " +
                                  std::to_string(k.seed) + " at " + knob + " = " +
                                  std::to_string(k.value));
    slot[k.seed] = read_values(k.summary);
    tied_values[k.scene][k.value] = k.tied;
  }
  json out = {{"knob", knob}, {"reference", reference}, {"tied", tied}, {"scenes", json::array()}};
  std::ostringstream t;
  t << "# the bias of " << knob << " against " << reference
    << " on paired seeds (same bed, same start); relative to the reference's mean\n"
    << "# value pairs wall_s ns_per_particle_step, then per observable (";
  for (const auto& o : bias_observables()) t << o.name << " ";
  t << "): bias bias_stderr unpaired_stderr run_relative_error seeds_to_resolve_target\n"
    << "# (seeds_to_resolve_target: seeds for a 2-standard-error resolution of the target, "
    << "3 % for Q_s and 5 % for the others)\n";
  for (const auto& [scene, byk] : groups) {
    auto ref = byk.find(reference);
    if (ref == byk.end()) continue;
    const json sp = json::parse(scene);
    json sj = {{"scene", sp}, {"points", json::array()}};
    sj["scatter"] = scatter_split(byk, reference);
    t << "\n\n# scene sigma=" << sp.value("sediment.sigma", 0.0)
      << " theta=" << sp.value("flow.shields", 0.0) << "\n";
    for (const auto& [kv, runs] : byk) {
      std::string line;
      json pj = compare(runs, ref->second, line);
      pj["value"] = kv;
      pj["tied_values"] = tied_values[scene][kv];
      char head[64];
      std::snprintf(head, sizeof head, "%.6g", kv);
      t << head << line << "\n";
      sj["points"].push_back(pj);
    }
    out["scenes"].push_back(sj);
  }
  table = t.str();
  return out;
}

namespace {

std::string percent(const json& o) {
  if (!o.contains("bias") || !o["bias"].is_number()) return "—";
  char b[64];
  if (o["bias_stderr"].is_number())
    std::snprintf(b, sizeof b, "%+.1f ± %.1f", 100 * o["bias"].get<double>(),
                  100 * o["bias_stderr"].get<double>());
  else
    std::snprintf(b, sizeof b, "%+.1f", 100 * o["bias"].get<double>());
  return b;
}

std::string short_number(double v, const char* format = "%.3g") {
  char b[32];
  std::snprintf(b, sizeof b, format, v);
  return b;
}

}  // namespace

std::string bias_markdown(const json& bias) {
  const auto& obs = bias_observables();
  std::ostringstream m;
  m << "| scene | " << bias.value("knob", "knob") << " | pairs | ns per particle-step | ";
  for (const auto& o : obs) m << "Δ" << o.name << " (%) | ";
  m << "\n|---|---|---|---|";
  for (size_t i = 0; i < obs.size(); ++i) m << "---|";
  m << "\n";
  for (const json& sc : bias.at("scenes")) {
    const json& s = sc["scene"];
    const std::string scene = "σ " + short_number(s.value("sediment.sigma", 0.0)) + ", Θ " +
                              short_number(s.value("flow.shields", 0.0));
    const double reference = bias.value("reference", 0.0);
    const json* ref_point = nullptr;
    for (const json& p : sc["points"]) {
      const double v = p["value"].get<double>();
      if (v == reference) {
        ref_point = &p;
        continue;
      }
      m << "| " << scene << " | " << short_number(v);
      const json tied = p.value("tied_values", json::object());
      for (const auto& [k, tv] : tied.items())
        if (tv.is_number() && ref_point && ref_point->contains("tied_values") &&
            (*ref_point)["tied_values"].value(k, tv.get<double>()) != tv.get<double>())
          m << " (" << k.substr(k.find('.') + 1) << " " << short_number(tv.get<double>()) << ")";
      m << " | " << p.value("pairs", 0) << " | "
        << short_number(p.value("ns_per_particle_step_median", 0.0), "%.1f") << " | ";
      for (const auto& o : obs) m << percent(p[o.name]) << " | ";
      m << "\n";
    }
    if (!ref_point) continue;
    m << "| " << scene << ": one run's error (%); seeds for a 2-s.e. resolution | "
      << short_number(reference) << " | " << ref_point->value("pairs", 0) << " | "
      << short_number(ref_point->value("ns_per_particle_step_median", 0.0), "%.1f") << " | ";
    for (const auto& o : obs) {
      const json& r = (*ref_point)[o.name];
      // the seeds come from the largest pair scatter among the values of the knob alone (a
      // point whose tied keys differ, k/10 at its own dt, is another model)
      double need = 0;
      for (const json& p : sc["points"])
        if (p.value("tied_values", json::object()) == ref_point->value("tied_values", json{}) &&
            p[o.name]["seeds_to_resolve_target"].is_number())
          need = std::max(need, p[o.name]["seeds_to_resolve_target"].get<double>());
      m << (r["run_relative_error"].is_number()
                ? short_number(100 * r["run_relative_error"].get<double>(), "%.1f")
                : std::string("—"))
        << "; " << (need > 0 ? short_number(need, "%.0f") : std::string("—")) << " | ";
    }
    m << "\n";
  }
  // the error budget's two terms per scene, and the runs' own claimed error beside the first
  const std::vector<std::string> fitted = {"Q_s", "Phi_E", "cover"};
  m << "\n| scene | averaged (s) | seeds | ";
  for (const auto& o : fitted) m << o << ": total / one run / beds / claimed (%) | ";
  m << "\n|---|---|---|";
  for (size_t i = 0; i < fitted.size(); ++i) m << "---|";
  m << "\n";
  for (const json& sc : bias.at("scenes")) {
    const json& s = sc["scene"];
    m << "| σ " << short_number(s.value("sediment.sigma", 0.0)) << ", Θ "
      << short_number(s.value("flow.shields", 0.0)) << " | "
      << short_number(s.value("time.duration", 0.0) - s.value("time.transient", 0.0)) << " | ";
    int seeds = 0;
    for (const auto& o : fitted)
      if (sc["scatter"][o].is_object()) seeds = sc["scatter"][o].value("seeds", 0);
    m << seeds << " | ";
    for (const auto& o : fitted) {
      const json& x = sc["scatter"][o];
      if (!x.is_object()) {
        m << "— | ";
        continue;
      }
      m << short_number(100 * x["total_sd"].get<double>(), "%.1f") << " / "
        << short_number(100 * x["within_run_sd"].get<double>(), "%.1f") << " / "
        << short_number(100 * x["bed_sd"].get<double>(), "%.1f") << " / "
        << (x["claimed_sd"].is_number() ? short_number(100 * x["claimed_sd"].get<double>(), "%.1f")
                                        : std::string("—"))
        << " | ";
    }
    m << "\n";
  }
  return m.str();
}

}  // namespace analysis
