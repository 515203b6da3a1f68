// Fit regression (see regress.hpp).
#include "lib/regress.hpp"

#include <cmath>
#include <map>

#include "core/number_text.hpp"

namespace analysis {

using nlohmann::json;

namespace {

std::map<std::string, json> fits_by_key(const json& doc) {
  std::map<std::string, json> m;
  const json none = json::array();
  const json& fits = doc.contains("fits") && doc["fits"].is_array() ? doc["fits"] : none;
  const json& families =
      doc.contains("families") && doc["families"].is_array() ? doc["families"] : none;
  for (const auto& f : fits)
    m[f.value("law", std::string("?")) + " @ " + f.value("subset", std::string("?"))] = f;
  for (const auto& fam : families) {
    const std::string k = "family chi=" + number_text(fam.value("chi", 0.0), 10) +
                          ",h_b=" + number_text(fam.value("h_b", 0.0), 10);
    json t = json::object();
    for (const char* key : {"theta_c", "theta_i"})
      if (fam.contains(key)) t[key] = fam[key];
    m[k] = t;
  }
  return m;
}

void compare_value(RegressResult& r, const std::string& what, const json& a, const json& b,
                   double rtol) {
  ++r.compared;
  if (a.is_number() != b.is_number()) {
    r.problems.push_back(what + ": recorded " + a.dump() + ", now " + b.dump());
    return;
  }
  if (!a.is_number()) {
    if (a != b) r.problems.push_back(what + ": recorded " + a.dump() + ", now " + b.dump());
    return;
  }
  const double x = a.get<double>(), y = b.get<double>();
  if (std::isnan(x) && std::isnan(y)) return;
  if (!(std::fabs(x - y) <= rtol * std::max(std::fabs(x), std::fabs(y)) + 1e-300))
    r.problems.push_back(what + ": recorded " + number_text(x, 10) + ", now " + number_text(y, 10));
}

// every other field of the two documents, leaf by leaf: covariances, chi2,
// point counts, solver status, notes, the threshold methods, the rock; the
// provenance (who and when) is left out, the inputs by their file names only
// (a record is read from another folder than the one make all wrote)
void compare_tree(RegressResult& r, const std::string& path, const json& a, const json& b,
                  double rtol) {
  if (a.is_object() && b.is_object()) {
    for (auto it = a.begin(); it != a.end(); ++it) {
      if (path.empty() && it.key() == "provenance") continue;
      if (!b.contains(it.key())) {
        r.problems.push_back(path + "/" + it.key() + ": recorded, missing now");
        continue;
      }
      compare_tree(r, path + "/" + it.key(), it.value(), b[it.key()], rtol);
    }
    for (auto it = b.begin(); it != b.end(); ++it)
      if (!a.contains(it.key()) && !(path.empty() && it.key() == "provenance"))
        r.problems.push_back(path + "/" + it.key() + ": new, not in the record");
    return;
  }
  if (a.is_array() && b.is_array()) {
    if (a.size() != b.size()) {
      r.problems.push_back(path + ": " + std::to_string(a.size()) + " entries recorded, " +
                           std::to_string(b.size()) + " now");
      return;
    }
    for (size_t i = 0; i < a.size(); ++i) {
      if (path == "/inputs") {
        auto base = [](const json& e) {
          const std::string f = e.value("file", std::string());
          return f.substr(f.find_last_of('/') == std::string::npos ? 0 : f.find_last_of('/') + 1);
        };
        ++r.compared;
        if (base(a[i]) != base(b[i]))
          r.problems.push_back(path + "[" + std::to_string(i) + "]: recorded " + base(a[i]) +
                               ", now " + base(b[i]));
        continue;
      }
      compare_tree(r, path + "[" + std::to_string(i) + "]", a[i], b[i], rtol);
    }
    return;
  }
  compare_value(r, path, a, b, rtol);
}

}  // namespace

RegressResult regress_fits(const json& recorded, const json& now, double rtol) {
  RegressResult r;
  const auto a = fits_by_key(recorded), b = fits_by_key(now);
  for (const auto& [key, fa] : a) {
    auto it = b.find(key);
    if (it == b.end()) {
      r.problems.push_back(key + ": recorded, not fitted now");
      continue;
    }
    const json& fb = it->second;
    if (key.rfind("family ", 0) == 0) {
      for (auto t = fa.begin(); t != fa.end(); ++t)
        for (const char* v : {"value", "stderr"})
          compare_value(r, key + " " + t.key() + " " + v, t.value().value(v, json()),
                        fb.contains(t.key()) ? fb[t.key()].value(v, json()) : json(), rtol);
      continue;
    }
    compare_value(r, key + " ok", fa.value("ok", json()), fb.value("ok", json()), rtol);
    if (!fa.value("ok", false) || !fb.value("ok", false)) continue;
    for (auto p = fa["parameters"].begin(); p != fa["parameters"].end(); ++p)
      for (const char* v : {"value", "stderr"})
        compare_value(r, key + " " + p.key() + " " + v, p.value().value(v, json()),
                      fb["parameters"].contains(p.key())
                          ? fb["parameters"][p.key()].value(v, json())
                          : json(),
                      rtol);
  }
  for (const auto& [key, fb] : b)
    if (!a.count(key)) r.problems.push_back(key + ": fitted now, not in the record");
  // the whole document beside the keyed fits
  RegressResult whole;
  compare_tree(whole, "", recorded, now, rtol);
  r.compared += whole.compared;
  r.problems.insert(r.problems.end(), whole.problems.begin(), whole.problems.end());
  return r;
}

}  // namespace analysis
