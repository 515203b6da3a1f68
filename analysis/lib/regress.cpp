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
  for (const auto& f : doc.at("fits"))
    m[f.value("law", std::string("?")) + " @ " + f.value("subset", std::string("?"))] = f;
  for (const auto& fam : doc.at("families")) {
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
  return r;
}

}  // namespace analysis
