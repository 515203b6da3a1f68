// Claimed errors against the seeds' scatter (see seed_scatter.hpp).
#include "lib/seed_scatter.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <sstream>
#include <tuple>

#include "core/number_text.hpp"

namespace analysis {

using bedload::number_text;

namespace {

// the study: the folder that holds the summary
std::string study_of(const Run& r) {
  const auto slash = r.file.find_last_of('/');
  if (slash == std::string::npos) return ".";
  const std::string dir = r.file.substr(0, slash);
  const auto up = dir.find_last_of('/');
  const std::string name = up == std::string::npos ? dir : dir.substr(up + 1);
  // a study's runs folder (out/STUDY/runs) is named by its study
  if (name == "runs" && up != std::string::npos) {
    const std::string parent = dir.substr(0, up);
    return parent.substr(parent.find_last_of('/') + 1);
  }
  return name;
}

// the scene: the resolved manifest without its seed
std::string scene_of(const Run& r) {
  nlohmann::json p = r.parameters;
  p.erase("seed");
  return p.dump();
}

struct Observable {
  const char* name;
  double Run::*value;
  double Run::*err;
};
constexpr Observable kObservables[] = {{"Q_s", &Run::q_s, &Run::q_s_err},
                                       {"Phi_E", &Run::phi_e, &Run::phi_e_err},
                                       {"C", &Run::cover, &Run::cover_err}};

}  // namespace

std::vector<ScatterRow> seed_scatter(const Table& runs) {
  // a scene's runs, whichever study folder holds them (a study's other beds may lie apart)
  std::map<std::string, std::vector<const Run*>> scenes;
  for (const Run& r : runs.runs) scenes[scene_of(r)].push_back(&r);
  std::map<std::tuple<std::string, std::string, std::string>, std::vector<double>> z;
  for (const auto& [scene, rs] : scenes) {
    std::set<std::string> folders;
    for (const Run* r : rs) folders.insert(study_of(*r));
    std::string label;
    for (const auto& f : folders) label += (label.empty() ? "" : " + ") + f;
    for (size_t a = 0; a < rs.size(); ++a)
      for (size_t b = a + 1; b < rs.size(); ++b) {
        if (rs[a]->seed == rs[b]->seed) continue;
        const std::string regime = rs[a]->sigma_nominal <= 0.6 ? "bedrock" : "cover";
        for (const auto& o : kObservables) {
          const double e = std::hypot(rs[a]->*o.err, rs[b]->*o.err);
          if (!(e > 0) || !std::isfinite(e)) continue;
          z[{label, o.name, regime}].push_back((rs[a]->*o.value - rs[b]->*o.value) / e);
        }
      }
  }
  std::vector<ScatterRow> out;
  for (auto& [key, v] : z) {
    ScatterRow row;
    std::tie(row.study, row.observable, row.regime) = key;
    row.pairs = static_cast<int>(v.size());
    double ss = 0;
    for (double x : v) ss += x * x;
    row.rms_z = std::sqrt(ss / v.size());
    for (double& x : v) x = std::fabs(x);
    std::sort(v.begin(), v.end());
    row.median_abs_z = v.size() % 2 ? v[v.size() / 2]
                                    : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
    out.push_back(row);
  }
  return out;
}

std::string seed_scatter_markdown(const std::vector<ScatterRow>& rows) {
  std::ostringstream m;
  m << "| study | observable | regime | seed pairs | rms z | median abs z |\n"
       "|---|---|---|---|---|---|\n";
  for (const auto& r : rows)
    m << "| " << r.study << " | " << r.observable << " | " << r.regime << " | " << r.pairs
      << " | " << number_text(r.rms_z, 3) << (r.rms_z > 2 ? " (> 2)" : "") << " | "
      << number_text(r.median_abs_z, 3) << " |\n";
  return m.str();
}

}  // namespace analysis
