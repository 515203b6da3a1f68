// bedload-baseline: a bands file from one fits.json, for regression checks of
// our own results (make regen-baselines). Each converged fit parameter and the
// family thresholds become an item with band value +- 4 standard errors (a fit
// outside its law's domain too, marked known_invalid)
// (at least 1e-12): the runs are chaotic, so a different compiler or CPU moves
// results within their statistical error, not bit for bit.
#include <cmath>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "lib/check.hpp"
#include "tools/tool_args.hpp"

using nlohmann::json;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: bedload-baseline FITS.json > bands.json\n";
    return 2;
  }
  json f;
  try {
    f = analysis::tools::read_json_file(argv[1]);
  } catch (const std::exception& e) {
    std::cerr << "bedload-baseline: " << e.what() << "\n";
    return 2;
  }
  json items = json::array();
  auto band = [](double v, double e) {
    const double w = std::max(4 * e, 1e-12);
    return json::array({v - w, v + w});
  };
  // a fit outside its law's domain (fit_domain.hpp) is kept as an item that reads "invalid"
  // (shown, never a pass) and marked known_invalid, so that --strict fails only on a fit that
  // was valid in the baseline and is not now
  const auto known_invalid = [](const json& j) { return j.value("domain", "") == "invalid"; };
  for (const auto& fam : f.at("families"))
    for (const char* key : {"theta_c", "theta_i"})
      if (fam.contains(key) && fam[key].contains("value"))
        items.push_back({{"id", key},
                         {"what", std::string(key) + " (baseline)"},
                         {"study", "quick"},
                         {"family", key},
                         {"paper", nullptr},
                         {"band", band(fam[key]["value"], fam[key]["stderr"])},
                         {"known_invalid", known_invalid(fam[key])},
                         {"source", "our run, make regen-baselines"}});
  for (const auto& r : f.at("fits")) {
    if (!r.at("ok").get<bool>()) continue;
    for (auto it = r["parameters"].begin(); it != r["parameters"].end(); ++it) {
      const std::string sub = r["subset"];
      items.push_back({{"id", r["law"].get<std::string>() + ":" + it.key() + "@" + sub},
                       {"what", r["law"].get<std::string>() + " " + it.key()},
                       {"study", "quick"},
                       {"fit", {{"law", r["law"]}, {"where", analysis::subset_keys(sub)}}},
                       {"parameter", it.key()},
                       {"paper", nullptr},
                       {"band", band(it.value()["value"], it.value()["stderr"])},
                       {"known_invalid", known_invalid(r)},
                       {"source", "our run, make regen-baselines"}});
    }
  }
  std::cout << json{{"source",
                     std::string("baselines from ") + argv[1] +
                         " (value +- 4 standard errors); regenerate with make regen-baselines"},
                    {"items", items}}
                   .dump(2)
            << "\n";
  return 0;
}
