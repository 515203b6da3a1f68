// Scoring a reading (see score.hpp).
#include "lib/score.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <stdexcept>

#include "core/number_text.hpp"
#include "lib/laws.hpp"

namespace analysis {

using nlohmann::json;

namespace {

const Run* scene(const Table& t, const json& at) {
  const double theta = at.at(0).get<double>(), sigma = at.at(1).get<double>();
  for (const Run& r : t.runs)
    if (std::fabs(r.theta - theta) < 1e-9 && std::fabs(r.sigma_nominal - sigma) < 1e-9) return &r;
  return nullptr;
}

void quantity(const Run& r, const std::string& q, double& v, double& e) {
  if (q == "Q_s") {
    v = r.q_s;
    e = r.q_s_err;
  } else if (q == "Phi_E") {
    v = r.phi_e;
    e = r.phi_e_err;
  } else if (q == "cover") {
    v = r.cover;
    e = r.cover_err;
  } else
    throw std::invalid_argument("unknown quantity '" + q + "' (Q_s, Phi_E, cover)");
}

std::string scene_text(const json& at) {
  char b[64];
  std::snprintf(b, sizeof b, "Theta %g, sigma %g", at.at(0).get<double>(), at.at(1).get<double>());
  return b;
}

// Eq. 21 with (Theta - 0.047) replaced by (Theta - Theta_c) (Sect. 4.1)
double mpm_rescaled(const Run& r, double theta_c) {
  return laws::mpm(r.theta, theta_c, laws::Scene{r.rho_s, r.rho_w, r.g, r.radius});
}

}  // namespace

double band_score(double value, double paper, double lo, double hi, bool log) {
  if (log) {
    if (!(value > 0)) return -INFINITY;
    const double v = std::log10(value), p = std::log10(paper);
    return v >= p ? (v - p) / (std::log10(hi) - p) : (v - p) / (p - std::log10(lo));
  }
  if (value >= paper)
    return hi > paper ? (value - paper) / (hi - paper) : (value > paper ? INFINITY : 0.0);
  return paper > lo ? (value - paper) / (paper - lo) : -INFINITY;
}

double error_score(const ScoreRow& r) {
  // the standard error over the band's half-width on the value's side of the paper (in decades
  // for a log band); a side of zero width (the paper at the band's edge) borrows the other's
  double below = r.paper - r.lo, above = r.hi - r.paper, err = r.err;
  if (r.log) {
    if (!(r.value > 0)) return INFINITY;
    below = std::log10(r.paper / r.lo);
    above = std::log10(r.hi / r.paper);
    err = r.err / (r.value * std::log(10.0));
  }
  double side = r.value >= r.paper ? above : below;
  if (!(side > 0)) side = r.value >= r.paper ? below : above;
  return side > 0 ? err / side : INFINITY;
}

std::vector<ScoreRow> score_reading(const json& findings, const Table& runs) {
  const double theta_c = findings.value("theta_c", 0.012);
  std::vector<ScoreRow> rows;
  for (const json& f : findings.at("items")) {
    ScoreRow row;
    row.id = f.at("id").get<std::string>();
    row.what = f.value("what", "");
    row.source = f.value("source", "");
    row.paper = f.at("paper").get<double>();
    row.lo = f.at("band").at(0).get<double>();
    row.hi = f.at("band").at(1).get<double>();
    row.log = f.value("log", false);
    const std::string kind = f.at("kind").get<std::string>();
    auto need = [&](const char* key) -> const Run* {
      const Run* r = scene(runs, f.at(key));
      if (!r)
        row.detail += (row.detail.empty() ? "no run at " : "; no run at ") + scene_text(f.at(key));
      return r;
    };
    bool ok = false;
    if (kind == "ratio") {
      // den: one scene, or a list of scenes whose largest value is the denominator
      const Run* a = need("num");
      const json& den = f.at("den");
      const Run* b = nullptr;
      double vb = 0, eb = 0;
      for (const json& at : den.at(0).is_array() ? den : json::array({den})) {
        const Run* r = scene(runs, at);
        if (!r) {
          row.detail += (row.detail.empty() ? "no run at " : "; no run at ") + scene_text(at);
          b = nullptr;
          break;
        }
        double v, e;
        quantity(*r, f.at("quantity"), v, e);
        if (!b || v > vb) {
          b = r;
          vb = v;
          eb = e;
        }
      }
      if (a && b) {
        double va, ea;
        quantity(*a, f.at("quantity"), va, ea);
        row.value = va / vb;
        row.err = std::fabs(row.value) * std::hypot(ea / va, eb / vb);
        ok = std::isfinite(row.value);
        if (!ok) row.detail = "denominator is zero";
      }
    } else if (kind == "value") {
      if (const Run* a = need("at")) {
        quantity(*a, f.at("quantity"), row.value, row.err);
        ok = true;
      }
    } else if (kind == "cover_function") {
      if (const Run* a = need("at")) {
        const double scale = a->g * a->q_s * (a->theta - theta_c);
        row.value = a->phi_e / scale;
        row.err = std::fabs(row.value) * std::hypot(a->phi_e_err / a->phi_e, a->q_s_err / a->q_s);
        ok = std::isfinite(row.value);
        if (!ok) row.detail = "Q_s or Phi_E is zero";
      }
    } else if (kind == "threshold_linear") {
      const Run* a = need("at");
      const Run* b = need("at2");
      if (a && b && !(b->q_s > 3 * b->q_s_err && b->q_s > 0.1)) {
        // no transport at the upper Theta: the threshold lies above it
        row.value = b->theta;
        row.err = 0;
        row.detail = "no transport at the upper Theta: the threshold is at least this";
        ok = true;
      } else if (a && b) {
        // the Theta at which the line through the two (Theta, Q_s) points is zero
        const double slope = (b->q_s - a->q_s) / (b->theta - a->theta);
        row.value = a->theta - a->q_s / slope;
        const double d = b->theta - a->theta;  // d(value)/dQ_a and d(value)/dQ_b
        const double dqa = -d * b->q_s / ((b->q_s - a->q_s) * (b->q_s - a->q_s));
        const double dqb = d * a->q_s / ((b->q_s - a->q_s) * (b->q_s - a->q_s));
        row.err = std::hypot(dqa * a->q_s_err, dqb * b->q_s_err);
        ok = std::isfinite(row.value) && slope > 0;
        if (!ok) row.detail = "Q_s does not grow with Theta";
      }
    } else if (kind == "mpm_ratio") {
      if (const Run* a = need("at")) {
        const double ref = mpm_rescaled(*a, theta_c);
        row.value = a->q_s / ref;
        row.err = a->q_s_err / ref;
        ok = ref > 0;
      }
    } else {
      throw std::invalid_argument(row.id + ": unknown kind '" + kind + "'");
    }
    if (!ok) {
      row.verdict = "missing";
      if (row.detail.empty()) row.detail = "not computable";
      rows.push_back(row);
      continue;
    }
    row.score = band_score(row.value, row.paper, row.lo, row.hi, row.log);
    row.err_score = error_score(row);
    // undetermined: the error is wider than the band, and the value is not
    // more than two errors outside it
    if (row.err_score > 1 && std::fabs(row.score) - 1 <= 2 * row.err_score)
      row.verdict = "undetermined";
    else
      row.verdict = std::fabs(row.score) <= 1 ? "in band" : "out";
    rows.push_back(row);
  }
  return rows;
}

ReadingScore summarise(const std::string& name, std::vector<ScoreRow> rows) {
  ReadingScore s;
  s.name = name;
  for (const auto& r : rows) {
    if (r.verdict == "in band")
      ++s.in_band;
    else if (r.verdict == "out")
      ++s.out;
    else if (r.verdict == "undetermined")
      ++s.undetermined;
    else
      ++s.missing;
  }
  s.rows = std::move(rows);
  return s;
}

double median_abs_score(const ReadingScore& r) {
  std::vector<double> a;
  for (const auto& row : r.rows)
    if (row.verdict != "missing") a.push_back(std::fabs(row.score));
  if (a.empty()) return NAN;
  std::sort(a.begin(), a.end());
  const size_t n = a.size();
  return n % 2 ? a[n / 2] : 0.5 * (a[n / 2 - 1] + a[n / 2]);
}

namespace {}  // namespace

std::string score_markdown(const std::vector<ReadingScore>& readings, const json& findings) {
  std::ostringstream o;
  o << "Each cell: our value and its score, (ours - paper) / (paper to the band edge on that "
       "side), in log10 "
       "where the band is logarithmic; |score| <= 1 is in band (**bold**), `?` marks a value whose "
       "standard "
       "error is wider than its band (undetermined, counted apart).\n\n";
  o << "| finding | paper | band |";
  for (const auto& r : readings) o << " " << r.name << " |";
  o << "\n|---|---|---|";
  for (size_t i = 0; i < readings.size(); ++i) o << "---|";
  o << "\n";
  const auto& items = findings.at("items");
  for (size_t k = 0; k < items.size(); ++k) {
    const json& f = items[k];
    o << "| " << f.value("what", f.at("id").get<std::string>()) << " | "
      << report_number(f.at("paper").get<double>()) << " | ["
      << report_number(f.at("band").at(0).get<double>()) << ", "
      << report_number(f.at("band").at(1).get<double>()) << "]"
      << (f.value("log", false) ? " log" : "") << " |";
    for (const auto& r : readings) {
      const ScoreRow& row = r.rows.at(k);
      if (row.verdict == "missing") {
        o << " missing |";
        continue;
      }
      const std::string cell = report_number(row.value) + " (" + report_number(row.score) + ")";
      if (row.verdict == "in band")
        o << " **" << cell << "** |";
      else if (row.verdict == "undetermined")
        o << " " << cell << " ? |";
      else
        o << " " << cell << " |";
    }
    o << "\n";
  }
  o << "| **in band / out / undetermined / missing** | | |";
  for (const auto& r : readings)
    o << " " << r.in_band << " / " << r.out << " / " << r.undetermined << " / " << r.missing
      << " |";
  o << "\n| **median abs(score)** | | |";
  for (const auto& r : readings) o << " " << report_number(median_abs_score(r)) << " |";
  o << "\n";
  return o.str();
}

}  // namespace analysis
