// Summary reading (see summaries.hpp).
#include "lib/summaries.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

namespace analysis {

using nlohmann::json;
namespace fs = std::filesystem;

std::string fnv1a64_hex(const std::string& bytes) {
  unsigned long long h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", h);
  return buf;
}

namespace {
double number(const json& j, const char* key, const std::string& file) {
  if (!j.contains(key) || !j.at(key).is_number())
    throw std::runtime_error(file + ": missing or non-numeric '" + key + "'");
  return j.at(key).get<double>();
}
void mean_of(const json& j, const char* key, const std::string& file, double& mean, double& err) {
  if (!j.contains(key)) throw std::runtime_error(file + ": missing '" + key + "'");
  const json& m = j.at(key);
  mean = m.at("mean").is_number() ? m.at("mean").get<double>() : std::nan("");
  err = m.at("stderr").is_number() ? m.at("stderr").get<double>() : std::nan("");
}
// NaN where the summary has none (older engines, other feedbacks)
void optional_mean(const json& j, const char* key, double& mean, double* err) {
  if (!j.contains(key) || !j.at(key).is_object()) return;
  const json& m = j.at(key);
  if (!m.contains("mean") || !m.at("mean").is_number()) return;
  mean = m.at("mean").get<double>();
  if (err && m.contains("stderr") && m.at("stderr").is_number())
    *err = m.at("stderr").get<double>();
}
// the series no fit can do without
bool required(bedload::Series s) {
  using bedload::Series;
  return s == Series::q_s || s == Series::phi_e || s == Series::cover;
}
// every window series' time mean (engine/core/window_series.hpp), by the table's summary keys
void read_series_means(const json& j, const std::string& file, Run& r) {
  const std::vector<bedload::SeriesEntry>& all = bedload::window_series();
  r.series_mean.assign(all.size(), NAN);
  r.series_err.assign(all.size(), NAN);
  for (size_t k = 0; k < all.size(); ++k) {
    if (!bedload::has_time_mean(all[k])) continue;
    if (k < bedload::index_of(bedload::Series::count) && required(bedload::Series(k)))
      mean_of(j, all[k].summary_key, file, r.series_mean[k], r.series_err[k]);
    else
      optional_mean(j, all[k].summary_key, r.series_mean[k], &r.series_err[k]);
  }
}
}  // namespace

Run run_from_summary(const json& j, const std::string& file) {
  Run r;
  r.file = file;
  const json& p = j.at("parameters");
  r.parameters = p;
  r.theta = number(p, "flow.shields", file);
  r.sigma_nominal = number(p, "sediment.sigma", file);
  r.chi = number(p, "bedrock.chi", file);
  r.h_b = number(p, "bedrock.height", file);
  r.g = number(p, "gravity", file);
  r.rho_s = number(p, "pebble.density", file);
  r.rho_w = number(p, "fluid.density", file);
  r.radius = number(p, "pebble.radius", file);
  r.sigma = number(j.at("derived"), "sigma_actual", file);
  if (p.contains("seed") && p.at("seed").is_number()) r.seed = p.at("seed").get<long long>();
  if (j.at("derived").contains("reading"))
    r.reading = j.at("derived").at("reading").get<std::string>();
  if (j.contains("provenance")) {
    const json& pv = j.at("provenance");
    r.physics = pv.value("physics", std::string());
    r.engine = pv.value("version", std::string("?")) + " (" +
               pv.value("git_describe", std::string("?")) + ", physics " +
               (r.physics.empty() ? std::string("not recorded") : r.physics) + ")";
  }
  read_series_means(j, file, r);
  using bedload::Series;
  r.q_s = r.mean(Series::q_s), r.q_s_err = r.err(Series::q_s);
  r.phi_e = r.mean(Series::phi_e), r.phi_e_err = r.err(Series::phi_e);
  r.cover = r.mean(Series::cover), r.cover_err = r.err(Series::cover);
  r.drag_budget = r.mean(Series::drag_budget), r.drag_budget_err = r.err(Series::drag_budget);
  r.bed_fluid_stress = r.mean(Series::bed_fluid_stress);
  r.impact_rate = r.mean(Series::impacts);
  r.kinetic_energy = r.mean(Series::kinetic);
  r.pair_dissipation = r.mean(Series::pair_dissipation);
  r.bed_friction = r.mean(Series::bed_friction);
  // Theta_total is no window series: the engine's summary derives it from two of them
  optional_mean(j, "shields_total", r.shields_total, nullptr);
  return r;
}

std::vector<std::string> summary_files(const std::vector<std::string>& paths) {
  std::vector<std::string> files;
  for (const auto& p : paths) {
    if (fs::is_directory(p)) {
      for (const auto& e : fs::recursive_directory_iterator(p)) {
        const std::string name = e.path().string();
        if (e.is_regular_file() && name.size() > 13 &&
            name.substr(name.size() - 13) == ".summary.json")
          files.push_back(name);
      }
    } else if (fs::is_regular_file(p)) {
      files.push_back(p);
    } else {
      throw std::runtime_error(p + ": no such file or directory");
    }
  }
  std::sort(files.begin(), files.end());
  return files;
}

Table read_summaries(const std::vector<std::string>& paths) {
  Table t;
  for (const auto& f : summary_files(paths)) {
    std::ifstream in(f, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string bytes = ss.str();
    json j;
    try {
      j = json::parse(bytes);
    } catch (const json::parse_error& e) {
      // summaries are written whole (temporary name, then rename): a damaged one
      // means something is wrong with the files, which no fit should paper over
      const bool hdf5 = bytes.compare(0, 8, "\x89HDF\r\n\x1a\n") == 0;
      throw std::runtime_error(
          f + (hdf5 ? ": an HDF5 file, not a run summary (bedload summary FILE.h5 prints the "
                      "summary it holds)"
                    : ": not a run summary (not valid JSON: truncated or foreign)"));
    }
    if (!j.is_object() || !j.contains("status") || !j.contains("parameters"))
      throw std::runtime_error(f + ": not a run summary (JSON without 'status' and 'parameters')");
    t.simulated_s += j.value("simulated_s", 0.0);
    t.wall_s += j.value("wall_s", 0.0);
    const std::string status = j.value("status", "?");
    if (status != "completed") {
      t.skipped.push_back(f + ": run status '" + status + "'");
      continue;
    }
    try {
      Run r = run_from_summary(j, f);
      r.hash = fnv1a64_hex(bytes);
      t.runs.push_back(r);
    } catch (const std::exception& e) {
      t.skipped.push_back(e.what());
    }
  }
  return t;
}

void require_one_physics(const Table& t) {
  std::map<std::string, std::vector<std::string>> by;
  for (const Run& r : t.runs)
    by[r.physics.empty() ? "(not recorded)" : r.physics].push_back(r.file);
  if (by.size() <= 1) return;
  std::string msg =
      "the runs were made by engines with different physics, which one fit must not mix:";
  for (const auto& [stamp, files] : by)
    msg += "\n  physics " + stamp + ": " + std::to_string(files.size()) + " runs, e.g. " +
           files.front();
  msg +=
      "\nrerun the stale ones (make reruns them when their manifests are re-expanded by the "
      "current engine)";
  throw std::runtime_error(msg);
}

}  // namespace analysis
