// The analysis chain. Groups runs by roughness family (chi, h_b), then by
// sigma (for laws in Theta) and by Theta (for laws in sigma).
#include "lib/analyze.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <map>
#include <sstream>

#include "core/number_text.hpp"
#include "lib/fit_domain.hpp"
#include "lib/law_registry.hpp"

namespace analysis {

using nlohmann::json;

namespace {

constexpr int kOnsetPoints = 4;  // transport points used by the threshold fit

double round_to(double v, double q) { return std::round(v / q) * q; }

json json_number(double v) { return std::isfinite(v) ? json(v) : json(nullptr); }

// A whitespace table with a header line gnuplot skips; blocks separated by two blank lines.
struct DatTable {
  std::ostringstream s;
  explicit DatTable(const std::string& header) { s << "# " << header << "\n"; }
  // every block carries one undefined row so that gnuplot's `index` counts
  // it even when a fit failed and the block has no other data
  void block(const std::string& title) { s << "\n\n# " << title << "\nNaN NaN NaN\n"; }
  void comment(const std::string& text) { s << "# " << text << "\n"; }
  void row(const std::vector<double>& v) {
    for (size_t i = 0; i < v.size(); ++i)
      s << (i ? " " : "") << (std::isfinite(v[i]) ? format_number("%.10g", v[i]) : "NaN");
    s << "\n";
  }
};

// A family: the runs that share every parameter but Theta, sigma and the seed.
// The roughness (chi, h_b) always names it; any other parameter that differs
// among the runs (e.g. contact.restitution in a restitution study) joins its
// name as ",key=value".
struct Family {
  double chi, h_b;
  std::string extra;  // ",key=value..." of the other parameters that vary
  std::vector<Run> runs;
};

// the keys, besides the swept ones and the roughness, whose values differ among the runs
std::vector<std::string> varying_keys(const Table& t) {
  static const std::vector<std::string> not_family = {
      "flow.shields", "sediment.sigma", "sediment.count", "seed", "bedrock.chi", "bedrock.height"};
  std::vector<std::string> keys;
  if (t.runs.empty() || !t.runs[0].parameters.is_object()) return keys;
  for (auto it = t.runs[0].parameters.begin(); it != t.runs[0].parameters.end(); ++it) {
    if (std::find(not_family.begin(), not_family.end(), it.key()) != not_family.end()) continue;
    for (const Run& r : t.runs)
      if (!r.parameters.contains(it.key()) || r.parameters[it.key()] != it.value()) {
        keys.push_back(it.key());
        break;
      }
  }
  return keys;
}

std::string family_extra(const Run& r, const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) {
    const json v = r.parameters.value(k, json());
    s += "," + k + "=" +
         (v.is_number()   ? format_number("%g", v.get<double>())
          : v.is_string() ? v.get<std::string>()
                          : v.dump());
  }
  return s;
}

// The tables the chain writes for the figures (one DatTable each).
struct Tables {
  DatTable runs{
      "theta excess sigma chi h_b Q_s Q_s_err Phi_E Phi_E_err cover cover_err F F_err "
      "incision_m_per_yr incision_err"};
  DatTable mpm{
      "theta Q_mpm_0.047 Q_mpm_theta_c Q_mpm_0.012 theta_c   (Eq. 21, kg/(m s); 0.012: the paper's "
      "Theta_c, Sect. 4.1)"};
  DatTable n_of_sigma{"sigma f f_err n n_err   (Eq. 22, Fig. 6 inset / 7b)"};
  DatTable qs_theta{"excess Q_s Q_s_err theta   blocks: sigma"};
  DatTable qs_sigma{"sigma Q_s Q_s_err   blocks: theta (data); then eq23 curves"};
  DatTable sigma0{"excess sigma0 sigma0_err Q_t Q_t_err   (Eqs. 23-24, Fig. 8)"};
  DatTable m_of_sigma{"sigma Phi1 Phi1_err m m_err   (Eq. 25)"};
  DatTable phi_theta{"excess Phi_E Phi_E_err theta   blocks: sigma"};
  DatTable phi_sigma{"sigma Phi_E Phi_E_err   blocks: theta; then eq27 curves"};
  DatTable max_phi{"excess max_Phi_E err sigma_at_max   (Fig. 11 inset)"};
  DatTable c11{"excess Phi_E   affine fit of the Fig. 11 inset, from its zero (Theta_i) up"};
  DatTable table2{
      "theta excess Psi Psi_err p p_err gamma gamma_err sigma_m sigma_m_err reduced_chi2 "
      "reduced_chi2_p1   (Table 2)"};
  DatTable cover{"sigma F F_err C C_err   blocks: theta (Eq. 32, Fig. 15); then eq33 curves"};
  DatTable table3{"theta excess A A_err phi_prime phi_prime_err sigma0   (Table 3)"};
  DatTable fig14{"sigma F_linear F_exponential F_eq33   blocks: theta (Eqs. 2, 3, 33)"};
  // fitted curves, one block per group in the order of the data blocks (empty if the fit failed)
  DatTable c22{"excess Q_s   Eq. 22 fit, blocks: sigma"};
  DatTable c25{"excess Phi_E   Eq. 25 fit, blocks: sigma"};
  DatTable c23{"sigma Q_s   Eq. 23 fit, blocks: theta"};
  DatTable c27{"sigma Phi_E Phi_E_p1   Eq. 27 fit (free p, p = 1), blocks: theta"};
  DatTable c33{"sigma F   Eq. 33 fit, blocks: theta"};
  DatTable eq27_by_family;
  explicit Tables(const std::string& first_extra_key)
      : eq27_by_family((first_extra_key.empty() ? std::string("family") : first_extra_key) +
                       " theta p p_err gamma gamma_err sigma_m sigma_m_err   (Eq. 27 per family; "
                       "written when a "
                       "parameter besides Theta and sigma varies)") {}
};

std::vector<double> log_grid(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a * std::pow(b / a, i / (n - 1.0)));
  return v;
}

// One family's runs, grouped for the laws in Theta (by sigma) and in sigma (by Theta).
struct Groups {
  std::map<double, std::vector<Run>> by_sigma, by_theta;
  explicit Groups(const Family& fam) {
    for (const Run& r : fam.runs) {
      by_sigma[round_to(r.sigma_nominal, 1e-4)].push_back(r);
      by_theta[round_to(r.theta, 1e-6)].push_back(r);
    }
    for (auto& [k, v] : by_sigma)
      std::sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.theta < b.theta; });
    for (auto& [k, v] : by_theta)
      std::sort(v.begin(), v.end(), [](auto& a, auto& b) { return a.sigma < b.sigma; });
  }
};

// What the laws in sigma hand to the laws across Theta (Eq. 24, Fig. 8, Fig. 11 inset).
struct AcrossTheta {
  laws::Points sigma0, q_t, max_phi_e;
};

// The chain for one table of runs: every fit is recorded (converged or not)
// in the fits document, in the order the steps below make them.
class Chain {
 public:
  Chain(const Table& t, const Options& opt)
      : t_(t),
        opt_(opt),
        extra_keys_(varying_keys(t)),
        tables_(extra_keys_.empty() ? "" : extra_keys_[0]) {}

  Output run() {
    describe_inputs();
    for (const Family& fam : families()) fit_family(fam);
    finish();
    return std::move(out_);
  }

 private:
  const Table& t_;
  const Options& opt_;
  const std::vector<std::string> extra_keys_;
  Tables tables_;
  Output out_;
  json& doc() { return out_.fits; }

  // Fits every law of `stage` (the law table, in its order) that applies to this group and
  // records each, converged or not; returns the built-in laws' converged results.
  // moving_theta: the smallest Theta with sustained transport, the ceiling of a threshold
  std::map<LawId, fit::Result> fit_stage(Stage stage, const std::map<Input, laws::Points>& points,
                                         const std::string& subset, bool excess_known = true,
                                         double moving_theta = std::nan("")) {
    std::map<LawId, fit::Result> done;
    LawInput in;
    in.subset = subset;
    in.tail_sigma_min = opt_.tail_sigma_min;
    in.excess_known = excess_known;
    in.earlier = [&done](LawId id) -> const fit::Result* {
      const auto it = done.find(id);
      return it == done.end() ? nullptr : &it->second;
    };
    for (const Law& l : law_table()) {
      if (l.stage != stage) continue;
      in.points = [&](Input i) -> const laws::Points& {
        const auto it = points.find(i);
        if (it == points.end())
          throw std::logic_error(l.name + ": takes points its stage does not offer");
        return it->second;
      };
      if (l.applies && !l.applies(in)) continue;
      Attempt a = attempt_law(l, in, moving_theta);
      doc()["fits"].push_back(a.json);
      if (!a.result)
        ++out_.failures;
      else if (l.id != LawId::registered)
        done.emplace(l.id, std::move(*a.result));
    }
    return done;
  }

  void describe_inputs() {
    json inputs = json::array();
    for (const auto& r : t_.runs) inputs.push_back({{"file", r.file}, {"fnv1a64", r.hash}});
    doc()["inputs"] = inputs;
    std::map<std::string, int> readings, engines;
    for (const auto& r : t_.runs) {
      ++readings[r.reading.empty() ? "(not recorded)" : r.reading];
      ++engines[r.engine.empty() ? "(not recorded)" : r.engine];
    }
    doc()["readings"] = readings;  // reading -> number of runs
    doc()["engines"] = engines;    // engine version -> number of runs
    doc()["skipped_inputs"] = t_.skipped;
    doc()["fits"] = json::array();
    doc()["families"] = json::array();
  }

  // families: the roughness, and any other parameter that differs among the runs
  std::vector<Family> families() const {
    std::vector<Family> fams;
    for (const Run& r : t_.runs) {
      const std::string extra = family_extra(r, extra_keys_);
      auto it = std::find_if(fams.begin(), fams.end(), [&](const Family& f) {
        return std::fabs(f.chi - r.chi) < 1e-9 && std::fabs(f.h_b - r.h_b) < 1e-9 &&
               f.extra == extra;
      });
      if (it == fams.end())
        fams.push_back({r.chi, r.h_b, extra, {r}});
      else
        it->runs.push_back(r);
    }
    return fams;
  }

  void fit_family(const Family& fam) {
    const std::string tag =
        "chi=" + format_number("%g", fam.chi) + ",h_b=" + format_number("%g", fam.h_b) + fam.extra;
    json fj = {{"chi", fam.chi}, {"h_b", fam.h_b}, {"runs", fam.runs.size()}};
    if (!extra_keys_.empty()) {
      fj["family"] = tag;
      for (const auto& k : extra_keys_)
        fj["parameters"][k] = fam.runs[0].parameters.value(k, json());
      tables_.table2.comment("family: " + tag);
    }
    const Groups g(fam);
    double theta_c = 0, theta_c_err = 0;
    // without a threshold (a study at one or two Theta, say) the laws in Theta - Theta_c and F
    // are left out, and what needs no threshold is still fitted: the run tables, Eqs. 23 and 27
    const bool have_threshold = threshold_of_motion(tag, g, fj, theta_c, theta_c_err);
    if (!have_threshold) {
      ++out_.failures;
      theta_c = theta_c_err = std::nan("");
    }
    run_tables(fam, g, theta_c);
    if (have_threshold)
      fit_stage(Stage::across_sigma, {{Input::m_of_sigma, laws_in_theta(tag, g, theta_c)}}, tag);
    const AcrossTheta across = laws_in_sigma(fam, tag, g, theta_c);
    if (have_threshold) laws_across_theta(tag, across, theta_c, theta_c_err, fj);
    doc()["families"].push_back(fj);
  }

  // Eq. 22's threshold at one sigma, Q = a (Theta - Theta_c)^n near onset only:
  // every point up to the 4th with sustained transport (Q_s > 3 standard
  // errors); far above threshold Eq. 22 is only approximate and would pull
  // Theta_c (FitsChain test)
  bool threshold_at_sigma(const std::string& tag, double s, const std::vector<Run>& rs, json& e,
                          double& theta_c, double& err) {
    laws::Points p;
    double first = std::nan("");
    int sustained = 0;
    for (const Run& r : rs) {
      if (sustained >= kOnsetPoints) break;
      p.x.push_back(r.theta);
      p.y.push_back(r.q_s);
      p.err.push_back(r.q_s_err);
      if (r.q_s > 3 * r.q_s_err && r.q_s > 0) {
        if (std::isnan(first)) first = r.theta;
        ++sustained;
      }
    }
    e["first_sustained_theta"] = json_number(first);
    if (rs.size() < 4) return false;
    const std::string sub = tag + ",sigma=" + format_number("%g", s);
    std::vector<double> th, q, qe;
    for (const Run& run : rs)
      th.push_back(run.theta), q.push_back(run.q_s), qe.push_back(run.q_s_err);
    const double onset = onset_theta(th, q, qe);
    e["onset_theta"] = json_number(onset);
    // with n free and, beside it (never combined), n held at 1.5: a threshold the points
    // determine where a free n trades off against it
    const auto fits =
        fit_stage(Stage::threshold_per_sigma, {{Input::onset_flux, p}}, sub, true, onset);
    // the held fit's threshold, recorded beside: the family's where no free fit is valid
    const auto h = fits.find(LawId::threshold_n_held);
    if (h != fits.end()) {
      double he;
      e["held_theta_c"] = parameter(h->second, "theta_c", &he);
      e["held_theta_c_err"] = he;
      e["held_domain"] =
          domain_problems(result_json(h->second), onset).empty() ? "valid" : "invalid";
    }
    const auto r = fits.find(LawId::threshold);
    if (r == fits.end()) return false;
    theta_c = parameter(r->second, "theta_c", &err);
    e["theta_c"] = theta_c;
    e["theta_c_err"] = err;
    // only a threshold within its law's domain enters the family's combination
    const auto problems = domain_problems(result_json(r->second), onset);
    e["domain"] = problems.empty() ? "valid" : "invalid";
    if (!problems.empty()) e["domain_problems"] = problems;
    return problems.empty();
  }

  // Theta_c: per sigma, Q = a (Theta - Theta_c)^n near onset, then combined over sigma
  bool threshold_of_motion(const std::string& tag, const Groups& g, json& fj, double& theta_c,
                           double& theta_c_err) {
    json tc = {{"per_sigma", json::array()}};
    std::vector<double> tc_values, tc_errors;
    double all_moving = std::nan("");
    for (const auto& [s, rs] : g.by_sigma) {
      json e = {{"sigma", s}, {"points", rs.size()}};
      double v, err;
      const bool fitted = threshold_at_sigma(tag, s, rs, e, v, err);
      const double first = e.contains("onset_theta") && e["onset_theta"].is_number()
                               ? e["onset_theta"].get<double>()
                               : std::nan("");
      // the family's ceiling: the Theta from which every sigma moves (per sigma the thresholds
      // differ, bedrock against cover, and the combination lies between them)
      if (std::isfinite(first) && !(first <= all_moving)) all_moving = first;
      if (fitted) {
        tc_values.push_back(v);
        tc_errors.push_back(err);
      }
      tc["per_sigma"].push_back(e);
    }
    // no valid free fit: the valid held fits (n = 1.5 determines the threshold on the points
    // where a free n trades off against it)
    const bool held_only = tc_values.empty();
    if (held_only)
      for (const json& e : tc["per_sigma"])
        if (e.value("held_domain", "") == "valid") {
          tc_values.push_back(e["held_theta_c"].get<double>());
          tc_errors.push_back(e["held_theta_c_err"].get<double>());
        }
    const laws::CombinedThreshold combined = laws::combine_thresholds(tc_values, tc_errors);
    if (!tc_values.empty()) {
      tc["combined_error_formal"] = combined.formal_err;
      tc["combined_error_scatter"] = combined.scatter_err;
    }
    if (opt_.theta_c) {
      theta_c = *opt_.theta_c;
      theta_c_err = 0;
      tc["method"] = "given on the command line (--theta-c)";
    } else if (!tc_values.empty()) {
      theta_c = combined.value;
      theta_c_err = combined.err;
      tc["method"] =
          std::string(
              "inverse-variance mean over sigma of Theta_c from Q = a (Theta - "
              "Theta_c)^n fitted in linear space with ") +
          (held_only ? "n held at 1.5 (no free fit of any sigma within its domain)"
                     : "Theta_c and n free") +
          ", on the zero-flux points and the first 4 points with sustained transport (Q_s > "
          "3 standard errors), the fits within their law's domain only (a free fit: n >= 1, "
          "Theta_c not within its error of a grid point); per-sigma errors floored at their "
          "median, combined error at least the scatter of the estimates";
    } else {
      fj["problem"] =
          "no threshold: no sigma has 4 or more Theta points with a converged fit within its "
          "law's domain; give --theta-c";
      return false;
    }
    tc["value"] = theta_c;
    tc["stderr"] = theta_c_err;
    if (!opt_.theta_c) mark_domain(tc, threshold_problems(theta_c, theta_c_err, all_moving));
    fj["theta_c"] = tc;
    return true;
  }

  // per run: Eq. 32's F and Eq. 34's incision; MPM (Eq. 21) per Theta
  void run_tables(const Family& fam, const Groups& g, double theta_c) {
    const laws::Scene scene{fam.runs[0].rho_s, fam.runs[0].rho_w, fam.runs[0].g,
                            fam.runs[0].radius};
    for (const Run& r : fam.runs) {
      const double ex = r.theta - theta_c;
      double F = std::nan(""), Fe = std::nan("");
      if (ex > 0 && r.q_s > 0) {
        F = laws::cover_function(r.phi_e, r.q_s, ex, r.g);
        Fe = laws::cover_function_err(r.phi_e, r.phi_e_err, r.q_s, r.q_s_err, ex, r.g);
      }
      const double inc = laws::incision_rate(r.phi_e, opt_.rock) * laws::kSecondsPerYear;
      const double inc_e = laws::incision_rate(r.phi_e_err, opt_.rock) * laws::kSecondsPerYear;
      tables_.runs.row({r.theta, ex, r.sigma, r.chi, r.h_b, r.q_s, r.q_s_err, r.phi_e, r.phi_e_err,
                        r.cover, r.cover_err, F, Fe, inc, inc_e});
    }
    for (const auto& [th, rs] : g.by_theta)
      tables_.mpm.row({th, laws::mpm(th, 0.047, scene), laws::mpm(th, theta_c, scene),
                       laws::mpm(th, 0.012, scene), theta_c});
  }

  // Eq. 22 and Eq. 25 per sigma, in Theta - Theta_c; returns m(sigma) for its affine fit
  laws::Points laws_in_theta(const std::string& tag, const Groups& g, double theta_c) {
    laws::Points m_of_sigma;
    for (const auto& [s, rs] : g.by_sigma) {
      const std::string sub = tag + ",sigma=" + format_number("%g", s);
      laws::Points q, e;
      tables_.qs_theta.block(tag + " sigma = " + format_number("%g", s));
      tables_.phi_theta.block(tag + " sigma = " + format_number("%g", s));
      for (const Run& r : rs) {
        q.x.push_back(r.theta - theta_c);
        q.y.push_back(r.q_s);
        q.err.push_back(r.q_s_err);
        e.x.push_back(r.theta - theta_c);
        e.y.push_back(r.phi_e);
        e.err.push_back(r.phi_e_err);
        tables_.qs_theta.row({r.theta - theta_c, r.q_s, r.q_s_err, r.theta});
        tables_.phi_theta.row({r.theta - theta_c, r.phi_e, r.phi_e_err, r.theta});
      }
      double xmax = 0;
      for (double v : q.x) xmax = std::max(xmax, v);
      tables_.c22.block(tag + " sigma = " + format_number("%g", s));
      tables_.c25.block(tag + " sigma = " + format_number("%g", s));
      const auto fits =
          fit_stage(Stage::per_sigma, {{Input::excess_flux, q}, {Input::excess_energy, e}}, sub);
      if (fits.count(LawId::eq22)) transport_law(fits.at(LawId::eq22), s, xmax);
      if (fits.count(LawId::eq25)) energy_law(fits.at(LawId::eq25), s, xmax, m_of_sigma);
    }
    return m_of_sigma;
  }

  // Eq. 22 at one sigma, Q_s = f (Theta - Theta_c)^n: its tables
  void transport_law(const fit::Result& r, double s, double xmax) {
    double la_e, n_e;
    const double la = parameter(r, "ln_a", &la_e), n = parameter(r, "n", &n_e);
    tables_.n_of_sigma.row({s, std::exp(la), std::exp(la) * la_e, n, n_e});
    if (xmax > 0)
      for (double x : log_grid(1e-3, xmax, 40))
        tables_.c22.row({x, laws::power_law(x, std::exp(la), n)});
  }

  // Eq. 25 at one sigma, Phi_E = Phi_1 (Theta - Theta_c)^m: its tables; m joins m(sigma)
  void energy_law(const fit::Result& r, double s, double xmax, laws::Points& m_of_sigma) {
    double la_e, m_e;
    const double la = parameter(r, "ln_a", &la_e), m = parameter(r, "n", &m_e);
    tables_.m_of_sigma.row({s, std::exp(la), std::exp(la) * la_e, m, m_e});
    m_of_sigma.x.push_back(s);
    m_of_sigma.y.push_back(m);
    m_of_sigma.err.push_back(m_e);
    if (xmax > 0)
      for (double x : log_grid(1e-3, xmax, 40))
        tables_.c25.row({x, laws::power_law(x, std::exp(la), m)});
  }

  // Eqs. 23, 27, 32-33 per Theta, in sigma
  AcrossTheta laws_in_sigma(const Family& fam, const std::string& tag, const Groups& g,
                            double theta_c) {
    AcrossTheta across;
    for (const auto& [th, rs] : g.by_theta) {
      const double ex = th - theta_c;
      const std::string sub = tag + ",theta=" + format_number("%g", th);
      laws::Points q, e, f;
      tables_.qs_sigma.block(tag + " theta = " + format_number("%g", th));
      tables_.phi_sigma.block(tag + " theta = " + format_number("%g", th));
      tables_.cover.block(tag + " theta = " + format_number("%g", th));
      double best = -1, best_err = 0, best_sigma = 0;
      for (const Run& r : rs) {
        q.x.push_back(r.sigma);
        q.y.push_back(r.q_s);
        q.err.push_back(r.q_s_err);
        e.x.push_back(r.sigma);
        e.y.push_back(r.phi_e);
        e.err.push_back(r.phi_e_err);
        tables_.qs_sigma.row({r.sigma, r.q_s, r.q_s_err});
        tables_.phi_sigma.row({r.sigma, r.phi_e, r.phi_e_err});
        if (r.phi_e > best) {
          best = r.phi_e;
          best_err = r.phi_e_err;
          best_sigma = r.sigma;
        }
        if (ex > 0 && r.q_s > 0) {
          const double F = laws::cover_function(r.phi_e, r.q_s, ex, r.g);
          const double Fe =
              laws::cover_function_err(r.phi_e, r.phi_e_err, r.q_s, r.q_s_err, ex, r.g);
          f.x.push_back(r.sigma);
          f.y.push_back(F);
          f.err.push_back(Fe);
          tables_.cover.row({r.sigma, F, Fe, r.cover, r.cover_err});
        }
      }
      tables_.c23.block(tag + " theta = " + format_number("%g", th));
      tables_.c27.block(tag + " theta = " + format_number("%g", th));
      tables_.c33.block(tag + " theta = " + format_number("%g", th));
      double smax = 0;
      for (double v : q.x) smax = std::max(smax, v);
      if (ex <= 0) continue;                        // below the threshold: no transport laws
      const bool excess_known = std::isfinite(ex);  // false without a threshold
      if (excess_known && best > 0 && rs.size() >= 2) {
        across.max_phi_e.x.push_back(ex);
        across.max_phi_e.y.push_back(best);
        across.max_phi_e.err.push_back(best_err);
        tables_.max_phi.row({ex, best, best_err, best_sigma});
      }
      const auto fits =
          fit_stage(Stage::per_theta,
                    {{Input::sigma_flux, q}, {Input::sigma_energy, e}, {Input::cover_function, f}},
                    sub, excess_known);
      const auto fitted = [&](LawId id) {
        const auto it = fits.find(id);
        return it == fits.end() ? nullptr : &it->second;
      };
      double sigma0 = std::nan("");
      if (const auto* r = fitted(LawId::eq23)) sigma0 = cover_saturation(*r, ex, smax, across);
      if (const auto* r = fitted(LawId::eq27))
        tool_cover(fam, *r, fitted(LawId::eq27_p_held), th, ex, smax);
      if (const auto* r = fitted(LawId::eq33)) cover_tail(tag, *r, th, ex, smax, sigma0);
    }
    return across;
  }

  // Eq. 23 at one Theta: its tables and the values across Theta; returns sigma0
  double cover_saturation(const fit::Result& r, double ex, double smax, AcrossTheta& across) {
    double s0e, qte;
    const double sigma0 = parameter(r, "sigma0", &s0e);
    const double qt = parameter(r, "Q_t", &qte);
    across.sigma0.x.push_back(ex);
    across.sigma0.y.push_back(sigma0);
    across.sigma0.err.push_back(s0e);
    across.q_t.x.push_back(ex);
    across.q_t.y.push_back(qt);
    across.q_t.err.push_back(qte);
    tables_.sigma0.row({ex, sigma0, s0e, qt, qte});
    for (int i = 0; i <= 80; ++i)
      tables_.c23.row({smax * i / 80.0, laws::cover_saturation(smax * i / 80.0, qt, sigma0)});
    return sigma0;
  }

  // Eq. 27 at one Theta, free p and p = 1 (tool1, when it converged): Table 2 and the curves
  void tool_cover(const Family& fam, const fit::Result& tool, const fit::Result* tool1, double th,
                  double ex, double smax) {
    double pe, ge, psie;
    const double p = parameter(tool, "p", &pe), g = parameter(tool, "gamma", &ge),
                 psi = parameter(tool, "Psi", &psie);
    const ValueWithError sigma_m = law(LawId::eq27).derived.at(0).of(tool);
    for (int i = 1; i <= 80; ++i) {
      const double x = smax * i / 80.0;
      tables_.c27.row(
          {x, laws::tool_cover(x, psi, p, g),
           tool1 ? laws::tool_cover(x, tool1->value[0], 1.0, tool1->value[1]) : std::nan("")});
    }
    tables_.table2.row({th, ex, psi, psie, p, pe, g, ge, sigma_m.value, sigma_m.stderr_,
                        tool.reduced_chi2(), tool1 ? tool1->reduced_chi2() : std::nan("")});
    if (!extra_keys_.empty()) {
      const json v = fam.runs[0].parameters.value(extra_keys_[0], json());
      tables_.eq27_by_family.row({v.is_number() ? v.get<double>() : std::nan(""), th, p, pe, g, ge,
                                  sigma_m.value, sigma_m.stderr_});
    }
  }

  // Eq. 33 at one Theta: Table 3 and the cover models of Fig. 14
  void cover_tail(const std::string& tag, const fit::Result& r, double th, double ex, double smax,
                  double sigma0) {
    double lae, ppe;
    const double la = parameter(r, "ln_A", &lae), pp = parameter(r, "phi_prime", &ppe);
    tables_.table3.row({th, ex, std::exp(la), std::exp(la) * lae, pp, ppe, sigma0});
    for (int i = 0; i <= 40; ++i) {
      const double x = opt_.tail_sigma_min + (smax - opt_.tail_sigma_min) * i / 40.0;
      tables_.c33.row({x, laws::cover_tail(x, std::exp(la), pp, sigma0)});
    }
    tables_.fig14.block(tag + " theta = " + format_number("%g", th));
    for (double s = 0.02; s <= 4.0001; s += 0.02) {
      const double ratio = 1 - std::exp(-s / sigma0);
      tables_.fig14.row({s, laws::linear_cover(ratio),
                         laws::exponential_cover(ratio, opt_.exp_cover_phi),
                         laws::cover_tail(s, std::exp(la), pp, sigma0)});
    }
  }

  // Eq. 24, Fig. 8 (free and beta = 1.5) and the Fig. 11 inset with its zero, Theta_i
  void laws_across_theta(const std::string& tag, const AcrossTheta& a, double theta_c,
                         double theta_c_err, json& fj) {
    const auto fits = fit_stage(Stage::across_theta,
                                {{Input::sigma0_of_excess, a.sigma0},
                                 {Input::q_t_of_excess, a.q_t},
                                 {Input::max_energy_of_excess, a.max_phi_e}},
                                tag);
    if (fits.count(LawId::fig11))
      impact_threshold(fits.at(LawId::fig11), a.max_phi_e, theta_c, theta_c_err, fj);
  }

  // the Fig. 11 inset: max over sigma of Phi_E, affine in Theta - Theta_c, and its zero Theta_i
  void impact_threshold(const fit::Result& fit11, const laws::Points& max_phi_e, double theta_c,
                        double theta_c_err, json& fj) {
    const fit::Result* r = &fit11;
    // zero crossing: Theta_i = Theta_c - intercept / slope, error by propagation
    double be, ae;
    const double b = parameter(*r, "intercept", &be), s = parameter(*r, "slope", &ae);
    const double x0 = -b / s;
    const double var = (be * be) / (s * s) + (b * b) * (ae * ae) / std::pow(s, 4) -
                       2 * b / std::pow(s, 3) * r->covariance[0][1];
    double xhi = 0;
    for (double v : max_phi_e.x) xhi = std::max(xhi, v);
    for (int i = 0; i <= 10; ++i) {
      const double x = x0 + (xhi - x0) * i / 10.0;
      tables_.c11.row({x, b + s * x});
    }
    const double ti = theta_c + x0, tie = std::sqrt(std::max(0.0, var) + theta_c_err * theta_c_err);
    fj["theta_i"] = {
        {"value", ti},
        {"stderr", tie},
        {"excess", x0},
        {"method", "zero of the affine fit of max over sigma of Phi_E against Theta - Theta_c"}};
    // the impact threshold: positive, and known better than its own size
    mark_domain(fj["theta_i"], threshold_problems(ti, tie, std::nan(""), "Theta_i"));
  }

  void finish() {
    doc()["rock"] = {{"tensile_strength_Pa", opt_.rock.tensile_strength},
                     {"young_Pa", opt_.rock.young},
                     {"k_v", opt_.rock.k_v},
                     {"eps_v_J_per_m3", laws::eps_v(opt_.rock)}};
    doc()["failures"] = out_.failures;
    auto& out = out_.tables;
    out["runs.dat"] = tables_.runs.s.str();
    out["mpm.dat"] = tables_.mpm.s.str();
    out["eq22_n_of_sigma.dat"] = tables_.n_of_sigma.s.str();
    out["qs_vs_theta.dat"] = tables_.qs_theta.s.str();
    out["qs_vs_sigma.dat"] = tables_.qs_sigma.s.str();
    out["eq24_sigma0.dat"] = tables_.sigma0.s.str();
    out["eq25_m_of_sigma.dat"] = tables_.m_of_sigma.s.str();
    out["phie_vs_theta.dat"] = tables_.phi_theta.s.str();
    out["phie_vs_sigma.dat"] = tables_.phi_sigma.s.str();
    out["fig11_max_phie.dat"] = tables_.max_phi.s.str();
    out["table2.dat"] = tables_.table2.s.str();
    if (!extra_keys_.empty()) out["eq27_by_family.dat"] = tables_.eq27_by_family.s.str();
    out["cover_function.dat"] = tables_.cover.s.str();
    out["table3.dat"] = tables_.table3.s.str();
    out["fig14_cover_models.dat"] = tables_.fig14.s.str();
    out["curves_eq22.dat"] = tables_.c22.s.str();
    out["curves_fig11.dat"] = tables_.c11.s.str();
    out["curves_eq25.dat"] = tables_.c25.s.str();
    out["curves_eq23.dat"] = tables_.c23.s.str();
    out["curves_eq27.dat"] = tables_.c27.s.str();
    out["curves_eq33.dat"] = tables_.c33.s.str();
  }
};

}  // namespace

// The steps in order: inputs, then per family the threshold of motion, the
// per-run tables, the laws in Theta (Eqs. 22, 25), the laws in sigma (Eqs.
// 23, 27, 32-33) and those across Theta (Eq. 24, Fig. 8, Fig. 11 inset).
std::optional<double> first_theta_c(const json& fits) {
  for (const auto& fam : fits.at("families"))
    if (fam.contains("theta_c") && fam["theta_c"].contains("value"))
      return fam["theta_c"]["value"].get<double>();
  return std::nullopt;
}

Output analyze(const Table& t, const Options& opt) { return Chain(t, opt).run(); }

}  // namespace analysis
