// The threshold, measured (see threshold_study.hpp).
#include "lib/threshold_study.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lib/analyze.hpp"
#include "lib/law_registry.hpp"
#include "lib/laws.hpp"

namespace analysis {

using nlohmann::json;

namespace {

std::string start_of(const Run& r) {
  const json& p = r.parameters;
  return p.contains("flow.start_shields") && p["flow.start_shields"].is_number() &&
                 p["flow.start_shields"].get<double>() > 0
             ? "moving"
             : "rest";
}

// the sigma a fit's subset names ("...,sigma=0.3")
double sigma_of(const std::string& subset) {
  const auto at = subset.rfind("sigma=");
  return at == std::string::npos ? NAN : std::stod(subset.substr(at + 6));
}

json fit_summary(const json& f) {
  if (!f.value("ok", false)) return {{"ok", false}, {"problem", f.value("problem", "")}};
  json o = {{"ok", true},
            {"theta_c", f["parameters"]["theta_c"]["value"]},
            {"theta_c_err", f["parameters"]["theta_c"]["stderr"]},
            {"domain", f.value("domain", "")},
            {"n_points", f.value("n_points", 0)}};
  if (f["parameters"].contains("n")) {
    o["n"] = f["parameters"]["n"]["value"];
    o["n_err"] = f["parameters"]["n"]["stderr"];
  }
  if (f.contains("domain_problems")) o["domain_problems"] = f["domain_problems"];
  return o;
}

// one group (a start and a run length): per sigma, the held and the free threshold fits
json fit_group(const std::vector<Run>& runs) {
  Table t;
  t.runs = runs;
  const Output out = analyze(t, Options{});
  std::map<double, json> per_sigma;
  for (const json& f : out.fits.at("fits")) {
    const std::string law = f.value("law", "");
    const std::string& free = law_name(LawId::threshold);
    if (law != free && law != law_name(LawId::threshold_n_held)) continue;
    const double s = sigma_of(f.value("subset", ""));
    json& e = per_sigma[s];
    e["sigma"] = s;
    e[law == free ? "free" : "held"] = fit_summary(f);
  }
  json arr = json::array();
  for (auto& [s, e] : per_sigma) arr.push_back(e);
  return arr;
}

bool held_valid(const json& e) {
  return e.contains("held") && e["held"].value("ok", false) &&
         e["held"].value("domain", "") == "valid";
}

// the held thresholds of one group's sigma range, combined over sigma
json combined(const json& per_sigma, bool bedrock) {
  std::vector<double> v, err;
  json used = json::array();
  for (const json& e : per_sigma) {
    const double s = e["sigma"].get<double>();
    if ((s <= kBedrockSigmaMax) != bedrock || !held_valid(e)) continue;
    v.push_back(e["held"]["theta_c"].get<double>());
    err.push_back(e["held"]["theta_c_err"].get<double>());
    used.push_back(s);
  }
  if (v.empty()) return {{"value", nullptr}, {"sigmas", used}};
  const laws::CombinedThreshold c = laws::combine_thresholds(v, err);
  return {{"value", c.value}, {"stderr", c.err}, {"sigmas", used}};
}

}  // namespace

json threshold_study(const Table& runs) {
  // start -> seed -> run length -> runs
  std::map<std::string, std::map<long long, std::map<double, std::vector<Run>>>> groups;
  for (const Run& r : runs.runs)
    groups[start_of(r)][r.seed][r.parameters.value("time.duration", 0.0)].push_back(r);
  json out = {{"groups", json::array()}, {"thresholds", json::object()}};
  for (const auto& [start, by_seed] : groups) {
    // per seed, the combined thresholds against run length
    std::map<long long, json> series;
    for (const auto& [seed, by_length] : by_seed)
      for (const auto& [length, rs] : by_length) {
        json g = {{"start", start}, {"seed", seed}, {"duration_s", length}, {"runs", rs.size()}};
        g["per_sigma"] = fit_group(rs);
        g["bedrock"] = combined(g["per_sigma"], true);
        g["cover"] = combined(g["per_sigma"], false);
        series[seed].push_back(g);
        out["groups"].push_back(g);
      }
    // the bed with the most run lengths carries the drift with run length
    long long main_seed = series.begin()->first;
    for (const auto& [seed, sr] : series)
      if (sr.size() > series[main_seed].size()) main_seed = seed;
    const json& sr = series[main_seed];
    const double shortest = sr.front()["duration_s"].get<double>();
    json th = json::object();
    for (const char* where : {"bedrock", "cover"}) {
      const json& last = sr.back()[where];
      json t = last;
      t["seed"] = main_seed;
      t["duration_s"] = sr.back()["duration_s"];
      if (sr.size() >= 2) {
        const json& prev = sr[sr.size() - 2][where];
        t["previous_duration_s"] = sr[sr.size() - 2]["duration_s"];
        t["previous_value"] = prev["value"];
        if (last["value"].is_number() && prev["value"].is_number()) {
          const double d = std::fabs(last["value"].get<double>() - prev["value"].get<double>());
          t["converged"] = d <= last["stderr"].get<double>();
        }
      }
      // the beds' scatter at the shortest run length, where every bed ran
      std::vector<double> beds;
      for (const auto& [seed, s2] : series)
        for (const json& g : s2)
          if (g["duration_s"].get<double>() == shortest && g[where]["value"].is_number())
            beds.push_back(g[where]["value"].get<double>());
      if (beds.size() >= 2 && last["value"].is_number()) {
        double m = 0, v = 0;
        for (double x : beds) m += x / beds.size();
        for (double x : beds) v += (x - m) * (x - m) / (beds.size() - 1);
        t["beds"] = beds.size();
        t["beds_mean_at_shortest"] = m;
        t["bed_sd"] = std::sqrt(v);
        t["fit_stderr"] = last["stderr"];
        t["stderr"] = std::hypot(last["stderr"].get<double>(), std::sqrt(v));
      }
      th[where] = t;
    }
    out["thresholds"][start] = th;
  }
  // the fits document's form, for --theta-c-from: the bedrock's threshold from rest
  const json& bed = out["thresholds"].value("rest", json::object()).value("bedrock", json{});
  json fam = json::object();
  if (bed.is_object() && bed["value"].is_number())
    fam["theta_c"] = {{"value", bed["value"]},
                      {"stderr", bed["stderr"]},
                      {"method",
                       "the bedrock's threshold from rest, measured (the threshold study, "
                       "bedload-fit thresholds): Q_s = a (Theta - Theta_c)^1.5 per sigma <= 0.6, "
                       "combined over sigma, at the longest run length; its error with the "
                       "beds' scatter where several beds ran"}};
  out["families"] = json::array({fam});
  return out;
}

namespace {
std::string num(const json& v, const json& e, const char* f = "%.4f") {
  if (!v.is_number()) return "—";
  char b[64];
  if (e.is_number())
    std::snprintf(b, sizeof b, (std::string(f) + " ± " + f).c_str(), v.get<double>(),
                  e.get<double>());
  else
    std::snprintf(b, sizeof b, f, v.get<double>());
  return b;
}
std::string fit_cell(const json& f) {
  if (!f.is_object() || !f.value("ok", false)) return "no fit";
  std::string c = num(f["theta_c"], f["theta_c_err"]);
  if (f.contains("n")) c += ", n " + num(f["n"], f["n_err"], "%.2f");
  if (f.value("domain", "") != "valid") c += " (invalid)";
  return c;
}
}  // namespace

std::string threshold_markdown(const json& study) {
  std::ostringstream m;
  m << "| start | bed | run length (s) | σ | Θc, n held at 1.5 | Θc free (n) |\n"
    << "|---|---|---|---|---|---|\n";
  for (const json& g : study.at("groups"))
    for (const json& e : g["per_sigma"]) {
      char s[32];
      std::snprintf(s, sizeof s, "%g", e["sigma"].get<double>());
      m << "| " << g["start"].get<std::string>() << " | " << g["seed"].get<long long>() << " | "
        << g["duration_s"].get<double>() << " | " << s << " | " << fit_cell(e.value("held", json{}))
        << " | " << fit_cell(e.value("free", json{})) << " |\n";
    }
  m << "\n| start | bed | run length (s) | bedrock (σ ≤ 0.6) | cover (σ > 0.6) |\n"
    << "|---|---|---|---|---|\n";
  for (const json& g : study.at("groups"))
    m << "| " << g["start"].get<std::string>() << " | " << g["seed"].get<long long>() << " | "
      << g["duration_s"].get<double>() << " | "
      << num(g["bedrock"]["value"], g["bedrock"].value("stderr", json{})) << " | "
      << num(g["cover"]["value"], g["cover"].value("stderr", json{})) << " |\n";
  // the thresholds: the longest run of the bed with the most lengths, the drift from the
  // length before, the beds' scatter and the error with it
  m << "\n| start | where | Θc (error with the beds') | bed, run length | the length before | "
       "within one error | beds' sd (beds) |\n|---|---|---|---|---|---|---|\n";
  for (const auto& [start, th] : study.at("thresholds").items())
    for (const char* where : {"bedrock", "cover"}) {
      const json& t = th[where];
      m << "| " << start << " | " << where << " | " << num(t["value"], t.value("stderr", json{}))
        << " | " << t.value("seed", 0LL) << ", " << t.value("duration_s", 0.0) << " s | ";
      if (t.contains("previous_value"))
        m << num(t["previous_value"], json{}) << " at " << t["previous_duration_s"].get<double>()
          << " s | " << (t.value("converged", false) ? "yes" : "no") << " | ";
      else
        m << "— | — | ";
      if (t.contains("bed_sd"))
        m << num(t["bed_sd"], json{}) << " (" << t["beds"].get<int>() << ") |\n";
      else
        m << "— |\n";
    }
  return m.str();
}

json stage_study(const json& study, const json& templ, const std::vector<double>& stages) {
  const json& fam = study.at("families").at(0);
  if (!fam.contains("theta_c"))
    throw std::invalid_argument("the threshold study gives no bedrock threshold from rest");
  const double tc = fam["theta_c"]["value"].get<double>();
  json s = templ;
  if (!s.contains("sweep") || s["sweep"].contains("flow.shields"))
    throw std::invalid_argument("the stage template must sweep without flow.shields");
  json thetas = json::array();
  for (double st : stages) thetas.push_back(std::round(tc * (1 + st) * 1e4) / 1e4);
  s["sweep"]["flow.shields"] = thetas;
  s["_comment"] = templ.value("_comment", "") + " [Theta = Theta_c (1 + stage) with the measured " +
                  "bedrock threshold Theta_c = " + num(fam["theta_c"]["value"], json{}) + "]";
  return s;
}

}  // namespace analysis
