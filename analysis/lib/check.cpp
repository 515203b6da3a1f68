// Band checks and the report (see check.hpp).
#include "lib/check.hpp"

#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"
#include "lib/fit_domain.hpp"

namespace analysis {

using nlohmann::json;

json subset_keys(const std::string& subset) {
  json keys = json::object();
  std::stringstream in(subset);
  for (std::string pair; std::getline(in, pair, ',');) {
    const auto eq = pair.find('=');
    if (eq == std::string::npos) continue;
    const std::string key = pair.substr(0, eq), value = pair.substr(eq + 1);
    char* end = nullptr;
    const double x = std::strtod(value.c_str(), &end);
    if (!value.empty() && end && *end == '\0')
      keys[key] = x;
    else
      keys[key] = value;
  }
  return keys;
}

bool subset_matches(const std::string& subset, const json& where) {
  const json keys = subset_keys(subset);
  for (auto it = where.begin(); it != where.end(); ++it) {
    if (!keys.contains(it.key())) return false;
    const json& have = keys[it.key()];
    if (it.value().is_number() && have.is_number()) {
      const double a = it.value().get<double>(), b = have.get<double>();
      if (std::fabs(a - b) > 1e-9 * std::max(std::fabs(a), std::fabs(b))) return false;
    } else if (it.value() != have) {
      return false;
    }
  }
  return true;
}

namespace {
// finds {value, stderr} for an item; returns false with a reason. `invalid` gets the reasons
// the fit left its law's domain (fit_domain.hpp), empty when it did not.
bool lookup(const json& item, const json& fits, double& v, double& e, std::string& why,
            std::string& invalid) {
  invalid.clear();
  if (item.contains("family")) {
    const std::string key = item["family"];
    for (const auto& fam : fits.at("families")) {
      if (fam.contains(key) && fam[key].contains("value")) {
        v = fam[key]["value"];
        e = fam[key].value("stderr", 0.0);
        if (marked_invalid(fam[key], invalid) && invalid.empty()) invalid = "marked invalid";
        return true;
      }
    }
    why = "no family holds '" + key + "'";
    return false;
  }
  const json& f = item.at("fit");
  const std::string law = f.at("law");
  const json where = f.value("where", json::object());
  const std::string par = item.at("parameter");
  const json* found = nullptr;
  int matches = 0;
  for (const auto& r : fits.at("fits"))
    if (r["law"] == law && subset_matches(r["subset"].get<std::string>(), where)) {
      found = &r;
      ++matches;
    }
  if (matches > 1)
    throw std::invalid_argument("band item '" + item.at("id").get<std::string>() +
                                "': " + std::to_string(matches) + " fits of " + law + " match " +
                                where.dump() + "; name the fit by more of its subset's keys");
  if (!found) {
    // a law fitted with these keys but never at these values: missing (not attempted there);
    // keys no fit of the law has: a band that names its fit wrongly, an error
    bool keys_known = false, law_known = false;
    for (const auto& r : fits.at("fits")) {
      if (r["law"] != law) continue;
      law_known = true;
      const json keys = subset_keys(r["subset"].get<std::string>());
      bool all = true;
      for (auto it = where.begin(); it != where.end(); ++it) all = all && keys.contains(it.key());
      keys_known = keys_known || all;
    }
    if (law_known && !keys_known)
      throw std::invalid_argument("band item '" + item.at("id").get<std::string>() +
                                  "': no fit of " + law + " has the keys of " + where.dump());
    why = "no fit " + law + (where.empty() ? "" : " where " + where.dump());
    return false;
  }
  const json& r = *found;
  if (!r["ok"].get<bool>()) {
    why = "fit failed: " + r["problem"].get<std::string>();
    return false;
  }
  for (const char* block : {"parameters", "derived"}) {
    if (r.contains(block) && r[block].contains(par)) {
      v = r[block][par]["value"];
      e = r[block][par]["stderr"];
      if (marked_invalid(r, invalid) && invalid.empty()) invalid = "marked invalid";
      return true;
    }
  }
  why = "fit " + law + " has no parameter '" + par + "'";
  return false;
}
}  // namespace

std::vector<CheckRow> check_bands(const json& bands, const std::map<std::string, json>& fits) {
  std::vector<CheckRow> rows;
  for (const auto& item : bands.at("items")) {
    CheckRow r;
    r.id = item.at("id");
    r.what = item.value("what", "");
    r.source = item.value("source", "");
    r.study = item.value("study", "");
    r.figure = item.value("figure", "");
    r.known_invalid = item.value("known_invalid", false);
    r.paper = item.contains("paper") && item["paper"].is_number() ? item["paper"].get<double>()
                                                                  : std::nan("");
    auto it = fits.find(r.study);
    std::string why, invalid;
    const bool found =
        it != fits.end() && lookup(item, it->second, r.value, r.stderr_, why, invalid);
    // a value compared in other units (at a matched stage, a slope per unit Θc)
    r.value *= item.value("scale", 1.0);
    r.stderr_ *= item.value("scale", 1.0);
    if (it == fits.end()) {
      r.verdict = "missing";
      r.detail = "study '" + r.study + "' was not run";
    } else if (!found) {
      r.verdict = "missing";
      r.detail = why;
    } else if (!invalid.empty()) {
      // outside its law's domain: neither a pass nor a fail, whatever the band says
      r.verdict = "invalid";
      r.detail = "fit outside its domain: " + invalid;
      if (item.contains("band"))
        r.band_text = "[" + number_text(item["band"][0].get<double>()) + ", " +
                      number_text(item["band"][1].get<double>()) + "]";
    } else if (item.contains("band")) {
      const double lo = item["band"][0], hi = item["band"][1];
      r.band_text = "[" + number_text(lo) + ", " + number_text(hi) + "]";
      r.verdict = (r.value >= lo && r.value <= hi) ? "pass" : "FAIL";
      // a value whose error is wider than the band says nothing either way,
      // unless it lies more than two of its errors outside the band
      const double outside = r.value < lo ? lo - r.value : (r.value > hi ? r.value - hi : 0.0);
      if (r.stderr_ > 0.5 * (hi - lo) && !(outside > 2 * r.stderr_)) {
        r.verdict = "undetermined";
        r.detail = "standard error " + number_text(r.stderr_) +
                   " wider than the band's half-width " + number_text(0.5 * (hi - lo));
      }
    } else {
      const double pe = item.at("paper_error");
      const double tol = 3 * std::sqrt(pe * pe + r.stderr_ * r.stderr_);
      r.band_text = number_text(r.paper) + " ± " + number_text(tol) + " (3σ combined)";
      r.verdict = std::fabs(r.value - r.paper) <= tol ? "pass" : "FAIL";
      if (r.stderr_ > 3 * pe && !(std::fabs(r.value - r.paper) - 3 * pe > 2 * r.stderr_)) {
        r.verdict = "undetermined";
        r.detail = "standard error " + number_text(r.stderr_) +
                   " more than 3 x the paper's error " + number_text(pe);
      }
    }
    if (item.contains("band_why"))
      r.detail += (r.detail.empty() ? "" : "; ") + item["band_why"].get<std::string>();
    rows.push_back(r);
  }
  return rows;
}

std::string report_markdown(const std::vector<CheckRow>& rows, const std::string& title,
                            const std::string& preamble, const std::string& verdict) {
  int pass = 0, fail = 0, undetermined = 0, invalid = 0, missing = 0;
  for (const auto& r : rows)
    (r.verdict == "pass"           ? pass
     : r.verdict == "FAIL"         ? fail
     : r.verdict == "undetermined" ? undetermined
     : r.verdict == "invalid"      ? invalid
                                   : missing)++;
  std::ostringstream s;
  s << "# " << title << "\n\n" << (verdict.empty() ? preamble : verdict) << "\n\n";
  s << "**" << pass << " pass, " << fail << " fail, " << undetermined << " undetermined, "
    << invalid << " invalid, " << missing << " missing** (of " << rows.size()
    << "; undetermined: our standard error is wider than the band, so the "
       "value neither passes nor fails; invalid: the fit left its law's physical domain, a "
       "threshold at or below zero or above the first Theta that moves, an exponent outside "
       "[0.5, 5], an error larger than its value)\n\n";
  s << "| id | quantity | paper | ours | band | verdict | figure | study | source | note "
       "|\n|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    s << "| " << r.id << " | " << r.what << " | "
      << (std::isfinite(r.paper) ? number_text(r.paper) : "—") << " | ";
    if (r.verdict == "missing")
      s << "—";
    else
      s << number_text(r.value) << " ± " << number_text(r.stderr_);
    s << " | " << r.band_text << " | " << (r.verdict == "FAIL" ? "**FAIL**" : r.verdict) << " | "
      << r.figure << " | " << r.study << " | " << r.source << " | " << r.detail << " |\n";
  }
  if (!verdict.empty())
    s << "\n<details>\n<summary>How these numbers were made: the model reading, the engines, the "
         "bands</summary>\n\n"
      << preamble << "\n\n</details>\n";
  return s.str();
}

std::string figures_markdown(const std::vector<CheckRow>& rows,
                             const std::vector<std::pair<std::string, std::string>>& figures) {
  std::ostringstream s;
  s << "## The figures\n\n";
  for (const auto& [fig, caption] : figures) {
    std::string match, miss;
    for (const auto& r : rows) {
      if (r.figure != fig) continue;
      std::string& to = r.verdict == "pass" ? match : miss;
      to += (to.empty() ? "" : ", ") + r.id + (r.verdict == "pass" ? "" : " (" + r.verdict + ")");
    }
    s << "### " << caption << "\n\n![" << fig << "](figures/" << fig << ".png)\n\n";
    if (match.empty() && miss.empty()) {
      s << "No report item is read off this figure; compare it by eye with the paper's (grey, "
           "dashed where drawn).\n\n";
    } else {
      s << "- Matches the paper: " << (match.empty() ? "nothing checked here" : match) << ".\n";
      s << "- Does not: " << (miss.empty() ? "nothing checked here" : miss) << ".\n\n";
    }
  }
  return s.str();
}

}  // namespace analysis
