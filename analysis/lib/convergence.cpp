// Speed against error (see convergence.hpp).
#include "lib/convergence.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "lib/summaries.hpp"

namespace analysis {

using nlohmann::json;

namespace {
struct Agg {
  double sum[3] = {0, 0, 0}, sumsq[3] = {0, 0, 0}, var[3] = {0, 0, 0}, wall = 0, ns = 0;
  int n = 0;
};
const char* kObs[3] = {"Q_s", "Phi_E", "cover"};
// sample variance of the seeds' means (NaN below two seeds)
double seed_variance(const Agg& a, int o) {
  if (a.n < 2) return std::nan("");
  const double m = a.sum[o] / a.n;
  return std::max(0.0, (a.sumsq[o] - a.n * m * m) / (a.n - 1));
}
}  // namespace

std::vector<KnobPlace> knob_places(const std::vector<std::string>& inputs, const std::string& knob,
                                   const std::vector<std::string>& tied) {
  std::vector<KnobPlace> out;
  for (const auto& f : summary_files(inputs)) {
    std::ifstream in(f);
    KnobPlace k;
    k.summary = json::parse(in);
    if (k.summary.value("status", "") != "completed") continue;
    json p = k.summary.at("parameters");
    if (!p.contains(knob)) throw std::invalid_argument(f + ": no parameter '" + knob + "'");
    k.file = f;
    k.value = p[knob].get<double>();
    k.seed = p.value("seed", 0L);
    for (const char* drop : {"seed", "_study", "_point"}) p.erase(drop);
    p.erase(knob);
    k.tied = json::object();
    for (const auto& t : tied)
      if (p.contains(t)) k.tied[t] = p[t], p.erase(t);
    k.scene = p.dump();
    out.push_back(std::move(k));
  }
  return out;
}

json convergence(const std::vector<std::string>& inputs, const std::string& knob, double reference,
                 std::string& table, const std::vector<std::string>& tied) {
  // scene -> knob value -> aggregate
  std::map<std::string, std::map<double, Agg>> groups;
  for (const KnobPlace& k : knob_places(inputs, knob, tied)) {
    const json& s = k.summary;
    Agg& a = groups[k.scene][k.value];
    for (int o = 0; o < 3; ++o) {
      const double m = s[kObs[o]]["mean"].get<double>();
      a.sum[o] += m;
      a.sumsq[o] += m * m;
      const double e = s[kObs[o]]["stderr"].is_number() ? s[kObs[o]]["stderr"].get<double>() : 0.0;
      a.var[o] += e * e;
    }
    a.wall += s["wall_s"].get<double>();
    a.ns += s["ns_per_particle_step"].get<double>();
    ++a.n;
  }
  json out = {{"knob", knob}, {"reference", reference}, {"scenes", json::array()}};
  std::ostringstream t;
  t << "# knob=" << knob << " reference=" << reference
    << "\n# value wall_s ns_per_particle_step dQ_s dQ_s_err dPhi_E dPhi_E_err dC dC_err seeds "
       "dQ_s_scatter_err dPhi_E_scatter_err dC_scatter_err   (relative deviations from the "
       "reference; _err from "
       "the runs' block errors, _scatter_err from the seed-to-seed spread, nan below 2 seeds; "
       "blocks: scenes)\n";
  for (const auto& [scene, byk] : groups) {
    auto ref = byk.find(reference);
    if (ref == byk.end()) continue;
    const Agg& r = ref->second;
    json sj = {{"scene", json::parse(scene)}, {"points", json::array()}};
    t << "\n\n# scene sigma=" << json::parse(scene).value("sediment.sigma", 0.0)
      << " theta=" << json::parse(scene).value("flow.shields", 0.0) << "\n";
    for (const auto& [kv, a] : byk) {
      json pj = {{"value", kv},
                 {"seeds", a.n},
                 {"wall_s", a.wall / a.n},
                 {"ns_per_particle_step", a.ns / a.n}};
      char line[512];
      int len = std::snprintf(line, sizeof line, "%.6g %.6g %.4g", kv, a.wall / a.n, a.ns / a.n);
      for (int o = 0; o < 3; ++o) {
        const double m = a.sum[o] / a.n, mr = r.sum[o] / r.n;
        const double e = std::sqrt(a.var[o]) / a.n, er = std::sqrt(r.var[o]) / r.n;
        const double rel = mr != 0 ? (m - mr) / std::fabs(mr) : std::nan("");
        const double rel_err =
            mr != 0 ? (kv == reference ? er : std::sqrt(e * e + er * er)) / std::fabs(mr)
                    : std::nan("");
        pj[kObs[o]] = {{"mean", m}, {"relative_deviation", rel}, {"relative_error", rel_err}};
        len += std::snprintf(line + len, sizeof line - len, " %.5g %.5g", rel, rel_err);
      }
      len += std::snprintf(line + len, sizeof line - len, " %d", a.n);
      // the seed-to-seed spread: the honest error where a run's own block error has not converged
      for (int o = 0; o < 3; ++o) {
        const double mr = r.sum[o] / r.n;
        const double va = seed_variance(a, o), vr = seed_variance(r, o);
        const double sc = (kv == reference ? std::sqrt(vr / r.n) : std::sqrt(va / a.n + vr / r.n)) /
                          std::fabs(mr);
        pj[kObs[o]]["relative_error_scatter"] = std::isfinite(sc) ? json(sc) : json(nullptr);
        len += std::snprintf(line + len, sizeof line - len, " %.5g", sc);
      }
      std::snprintf(line + len, sizeof line - len, "\n");
      t << line;
      sj["points"].push_back(pj);
    }
    out["scenes"].push_back(sj);
  }
  table = t.str();
  return out;
}

}  // namespace analysis
