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
  mean_of(j, "Q_s", file, r.q_s, r.q_s_err);
  mean_of(j, "Phi_E", file, r.phi_e, r.phi_e_err);
  mean_of(j, "cover", file, r.cover, r.cover_err);
  auto optional_mean = [&](const char* key, double& v, double* e) {
    if (!j.contains(key) || !j[key].is_object() || !j[key]["mean"].is_number()) return;
    v = j[key]["mean"].get<double>();
    if (e && j[key]["stderr"].is_number()) *e = j[key]["stderr"].get<double>();
  };
  optional_mean("drag_budget", r.drag_budget, &r.drag_budget_err);
  optional_mean("bed_fluid_stress", r.bed_fluid_stress, nullptr);
  optional_mean("shields_total", r.shields_total, nullptr);
  optional_mean("impact_rate", r.impact_rate, nullptr);
  optional_mean("kinetic_energy", r.kinetic_energy, nullptr);
  optional_mean("pair_dissipation_power", r.pair_dissipation, nullptr);
  optional_mean("bed_friction_power", r.bed_friction, nullptr);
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
