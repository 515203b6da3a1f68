// Long-term incision (see longterm.hpp).
#include "lib/longterm.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "lib/law_registry.hpp"

namespace analysis::longterm {

using nlohmann::json;

namespace {

// splitmix64 and Box-Muller: the same draws with any standard library
struct Normal {
  std::uint64_t s;
  explicit Normal(std::uint64_t seed) : s(seed) {}
  double uniform() {
    std::uint64_t z = (s += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return (static_cast<double>(z >> 11) + 0.5) * 0x1.0p-53;  // (0, 1)
  }
  double operator()() {
    return std::sqrt(-2 * std::log(uniform())) * std::cos(6.283185307179586 * uniform());
  }
};

// inverse of the standard normal CDF (Acklam's rational approximation, |error| < 1.2e-9)
double normal_quantile(double p) {
  static const double a[] = {-3.969683028665376e+01, 2.209460984245205e+02,  -2.759285104469687e+02,
                             1.383577518672690e+02,  -3.066479806614716e+01, 2.506628277459239e+00};
  static const double b[] = {-5.447609879822406e+01, 1.615858368580409e+02, -1.556989798598866e+02,
                             6.680131188771972e+01, -1.328068155288572e+01};
  static const double c[] = {-7.784894002430293e-03, -3.223964580411365e-01, -2.400758277161838e+00,
                             -2.549732539343734e+00, 4.374664141464968e+00,  2.938163982698783e+00};
  static const double d[] = {7.784695709041462e-03, 3.224671290700398e-01, 2.445134137142996e+00,
                             3.754408661907416e+00};
  const double lo = 0.02425;
  if (p < lo) {
    const double q = std::sqrt(-2 * std::log(p));
    return (((((c[0] * q + c[1]) * q + c[2]) * q + c[3]) * q + c[4]) * q + c[5]) /
           ((((d[0] * q + d[1]) * q + d[2]) * q + d[3]) * q + 1);
  }
  if (p > 1 - lo) return -normal_quantile(1 - p);
  const double q = p - 0.5, r = q * q;
  return (((((a[0] * r + a[1]) * r + a[2]) * r + a[3]) * r + a[4]) * r + a[5]) * q /
         (((((b[0] * r + b[1]) * r + b[2]) * r + b[3]) * r + b[4]) * r + 1);
}

// linear interpolation in x over sorted xs; nullopt outside [xs.front, xs.back]
std::optional<double> interpolate(const std::vector<double>& xs, const std::vector<double>& ys,
                                  double x) {
  if (xs.empty() || x < xs.front() - 1e-12 || x > xs.back() + 1e-12) return std::nullopt;
  if (xs.size() == 1) return ys[0];
  const size_t j =
      std::min<size_t>(xs.size() - 2, std::upper_bound(xs.begin(), xs.end(), x) - xs.begin() - 1);
  const double f = std::clamp((x - xs[j]) / (xs[j + 1] - xs[j]), 0.0, 1.0);
  return ys[j] + f * (ys[j + 1] - ys[j]);
}

double parameter(const json& fit, const std::string& name) {
  return fit.at("parameters").at(name).at("value").get<double>();
}

double per_year(double phi_e, const laws::Rock& rock) {
  return laws::incision_rate(phi_e, rock) * laws::kSecondsPerYear;
}

// of the draws: mean, standard deviation, the 95 % and the 68 % central intervals (the
// intervals are what to quote when a few draws of a nonlinear law go far out: the standard
// deviation follows those, the percentiles do not)
struct Moments {
  double mean = 0, sd = 0, lo = 0, hi = 0, lo68 = 0, hi68 = 0;
};
Moments moments(std::vector<double> v) {
  Moments m;
  if (v.empty()) return m;
  // about the first value, so that equal values give exactly 0
  double shift = 0;
  for (double x : v) shift += x - v[0];
  shift /= v.size();
  m.mean = v[0] + shift;
  for (double x : v) m.sd += (x - v[0] - shift) * (x - v[0] - shift);
  m.sd = v.size() > 1 ? std::sqrt(m.sd / (v.size() - 1)) : 0.0;
  std::sort(v.begin(), v.end());
  m.lo = v[static_cast<size_t>(0.025 * (v.size() - 1))];
  m.hi = v[static_cast<size_t>(0.975 * (v.size() - 1))];
  m.lo68 = v[static_cast<size_t>(0.16 * (v.size() - 1))];
  m.hi68 = v[static_cast<size_t>(0.84 * (v.size() - 1))];
  return m;
}

}  // namespace

std::vector<Condition> read_conditions(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::invalid_argument(path + ": cannot open");
  std::vector<Condition> out;
  int col[3] = {-1, -1, -1};  // duration, theta, sigma
  std::string line;
  for (int no = 1; std::getline(in, line); ++no) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string c; std::getline(ss, c, ',');) {
      c.erase(0, c.find_first_not_of(" \t\r"));
      c.erase(c.find_last_not_of(" \t\r") + 1);
      cells.push_back(c);
    }
    if (col[0] < 0) {  // the header
      for (size_t k = 0; k < cells.size(); ++k) {
        if (cells[k] == "duration") col[0] = static_cast<int>(k);
        if (cells[k] == "theta") col[1] = static_cast<int>(k);
        if (cells[k] == "sigma") col[2] = static_cast<int>(k);
      }
      if (col[0] < 0 || col[1] < 0 || col[2] < 0)
        throw std::invalid_argument(path + ":" + std::to_string(no) +
                                    ": the header must name the columns duration, theta and sigma");
      continue;
    }
    Condition c;
    double* field[3] = {&c.duration, &c.theta, &c.sigma};
    for (int k = 0; k < 3; ++k) {
      const size_t at = static_cast<size_t>(col[k]);
      size_t used = 0;
      try {
        if (at >= cells.size()) throw std::invalid_argument("");
        *field[k] = std::stod(cells[at], &used);
      } catch (...) {
        used = 0;
      }
      if (at >= cells.size() || used != cells[at].size() || !std::isfinite(*field[k]))
        throw std::invalid_argument(path + ":" + std::to_string(no) + ": '" +
                                    (at < cells.size() ? cells[at] : "") + "' is not a number (" +
                                    (k == 0   ? "duration"
                                     : k == 1 ? "theta"
                                              : "sigma") +
                                    ")");
    }
    if (c.duration < 0 || c.theta < 0 || c.sigma < 0)
      throw std::invalid_argument(path + ":" + std::to_string(no) +
                                  ": duration, theta and sigma must be >= 0");
    out.push_back(c);
  }
  if (out.empty()) throw std::invalid_argument(path + ": no conditions");
  return out;
}

std::vector<Condition> discretise(const Parametric& p) {
  if (!(p.theta_median > 0) || !(p.theta_gsd >= 1) || p.bins < 1)
    throw std::invalid_argument(
        "lognormal Theta needs a median > 0 and a geometric standard deviation >= 1");
  auto quantiles = [&](double median, double gsd) {
    std::vector<double> v(p.bins);
    for (int i = 0; i < p.bins; ++i)
      v[i] = median * std::pow(gsd, normal_quantile((i + 0.5) / p.bins));
    return v;
  };
  const std::vector<double> theta = quantiles(p.theta_median, p.theta_gsd);
  std::vector<Condition> out;
  if (p.sigma_kind == Parametric::Sigma::Lognormal) {
    if (!(p.sigma_median > 0) || !(p.sigma_gsd >= 1))
      throw std::invalid_argument("lognormal sigma needs a median > 0 and gsd >= 1");
    for (double t : theta)
      for (double s : quantiles(p.sigma_median, p.sigma_gsd)) out.push_back({1.0, t, s});
  } else {
    for (double t : theta)
      out.push_back({1.0, t,
                     p.sigma_kind == Parametric::Sigma::Tied ? p.tie_a * std::pow(t, p.tie_b)
                                                             : p.sigma_value});
  }
  return out;
}

std::optional<double> Eq25Surface::phi_e(double theta, double sigma) const {
  if (branches.empty() || sigma < branches.front().sigma - 1e-9 ||
      sigma > branches.back().sigma + 1e-9 || theta > theta_max + 1e-9)
    return std::nullopt;
  const double ex = theta - theta_c;
  if (ex <= 0) return 0.0;  // below the threshold of motion
  std::vector<double> s, v;
  for (const auto& b : branches)
    s.push_back(b.sigma), v.push_back(std::exp(b.ln_a) * std::pow(ex, b.n));
  return interpolate(s, v, sigma);
}

Eq25Surface eq25_surface(const json& fits, double theta_max) {
  Eq25Surface out;
  out.theta_max = theta_max;
  for (const auto& fam : fits.at("families")) {
    if (!fam.contains("theta_c") || !fam["theta_c"].contains("value")) continue;
    out.theta_c = fam["theta_c"]["value"].get<double>();
    out.theta_c_err = fam["theta_c"].value("stderr", 0.0);
    char tag[128];
    std::snprintf(tag, sizeof tag, "chi=%g,h_b=%g,sigma=", fam.at("chi").get<double>(),
                  fam.at("h_b").get<double>());
    for (const auto& f : fits.at("fits")) {
      const std::string sub = f.value("subset", "");
      if (f.value("law", "") != law_name(LawId::eq25) || !f.value("ok", false) ||
          sub.rfind(tag, 0) != 0)
        continue;
      PowerLawBranch b;
      b.sigma = std::stod(sub.substr(std::string(tag).size()));
      b.ln_a = parameter(f, "ln_a");
      b.n = parameter(f, "n");
      const auto& order = f.at("parameter_order");
      const auto& cov = f.at("covariance");
      const int ia = order[0] == "ln_a" ? 0 : 1, in = 1 - ia;
      b.cov[0][0] = cov[ia][ia].get<double>(),
      b.cov[0][1] = b.cov[1][0] = cov[ia][in].get<double>();
      b.cov[1][1] = cov[in][in].get<double>();
      out.branches.push_back(b);
    }
    break;
  }
  if (out.branches.empty())
    throw std::invalid_argument("the fits hold no converged Eq. 25 power law (eq25_power_law)");
  std::sort(out.branches.begin(), out.branches.end(),
            [](const auto& a, const auto& b) { return a.sigma < b.sigma; });
  return out;
}

namespace {
// along sigma in the two rows around theta, then along Theta; value(row) picks the column
template <class Column>
std::optional<double> on_grid(const std::vector<RunGrid::Row>& rows, double theta, double sigma,
                              Column column) {
  if (rows.empty() || theta < rows.front().theta - 1e-12 || theta > rows.back().theta + 1e-12)
    return std::nullopt;
  size_t j = 0;
  while (j + 1 < rows.size() && rows[j + 1].theta <= theta + 1e-12) ++j;
  const auto a = interpolate(rows[j].sigma, column(rows[j]), sigma);
  if (!a) return std::nullopt;
  if (j + 1 == rows.size() || std::fabs(theta - rows[j].theta) < 1e-12) return a;
  const auto b = interpolate(rows[j + 1].sigma, column(rows[j + 1]), sigma);
  if (!b) return std::nullopt;
  const double f = (theta - rows[j].theta) / (rows[j + 1].theta - rows[j].theta);
  return *a + f * (*b - *a);
}
}  // namespace

std::optional<double> RunGrid::phi_e(double theta, double sigma) const {
  return on_grid(rows, theta, sigma,
                 [](const Row& r) -> const std::vector<double>& { return r.phi_e; });
}

std::optional<double> RunGrid::q_s(double theta, double sigma) const {
  return on_grid(rows, theta, sigma,
                 [](const Row& r) -> const std::vector<double>& { return r.q_s; });
}

std::optional<double> RunGrid::q_max(double theta) const {
  std::vector<double> t, q;
  for (const Row& r : rows)
    t.push_back(r.theta), q.push_back(*std::max_element(r.q_s.begin(), r.q_s.end()));
  return interpolate(t, q, theta);
}

RunGrid run_grid(const Table& runs) {
  // runs at one (Theta, sigma) are averaged with inverse-variance weights
  std::map<std::pair<long long, long long>, std::vector<const Run*>> cells;
  for (const Run& r : runs.runs)
    cells[{std::llround(r.theta * 1e6), std::llround(r.sigma_nominal * 1e4)}].push_back(&r);
  RunGrid g;
  for (const auto& [key, rs] : cells) {
    double w = 0, v = 0, q = 0;
    for (const Run* r : rs) {
      const double wi = r->phi_e_err > 0 ? 1 / (r->phi_e_err * r->phi_e_err) : 1e12;
      w += wi, v += wi * r->phi_e;
      q += r->q_s / rs.size();
    }
    const double theta = key.first * 1e-6;
    if (g.rows.empty() || std::fabs(g.rows.back().theta - theta) > 1e-12)
      g.rows.push_back({theta, {}, {}, {}, {}});
    g.rows.back().sigma.push_back(key.second * 1e-4);
    g.rows.back().phi_e.push_back(v / w);
    g.rows.back().phi_e_err.push_back(std::sqrt(1 / w));
    g.rows.back().q_s.push_back(q);
  }
  return g;
}

std::optional<double> CoverModels::phi_e(int kind, double theta, double sigma) const {
  const double ex = theta - theta_c;
  if (ex <= 0) return 0.0;
  const auto q = grid->q_s(theta, sigma);
  const auto q_t = grid->q_max(theta);
  if (!q || !q_t) return std::nullopt;
  const double rel = *q_t > 0 ? std::clamp(*q / *q_t, 0.0, 1.0) : 0.0;
  const double cover = kind == 0 ? 1 - rel : std::exp(-phi * rel);
  return k * g * std::max(0.0, *q) * ex * cover;
}

CoverModels cover_models(double theta_c, const RunGrid& grid, const Table& runs, double exp_phi) {
  CoverModels c;
  c.phi = exp_phi;
  c.theta_c = theta_c;
  c.grid = &grid;
  // K: the runs' F = Phi_E / (g Q_s (Theta - Theta_c)) at the smallest sigma of each Theta
  std::map<long long, std::vector<const Run*>> by_theta;
  for (const Run& r : runs.runs) by_theta[std::llround(r.theta * 1e6)].push_back(&r);
  double w = 0, sum = 0;
  for (auto& [t, rs] : by_theta) {
    const Run* low =
        *std::min_element(rs.begin(), rs.end(), [](auto a, auto b) { return a->sigma < b->sigma; });
    const double ex = low->theta - c.theta_c;
    if (ex <= 0.01 || !(low->q_s > 0) || !(low->phi_e > 0)) continue;
    const double F = laws::cover_function(low->phi_e, low->q_s, ex, low->g);
    const double rel = std::hypot(low->phi_e_err / low->phi_e, low->q_s_err / low->q_s);
    const double wi = 1 / std::pow(std::max(rel, 1e-3) * F, 2);
    w += wi, sum += wi * F;
    c.g = low->g;
  }
  if (w == 0) {
    c.why = "no run above the threshold at small sigma to set K";
    return c;
  }
  c.k = sum / w;
  c.k_err = std::sqrt(1 / w);
  c.ok = true;
  return c;
}

namespace {
// the law with every fitted parameter drawn once from its Gaussian
Eq25Surface draw(const Eq25Surface& s, Normal& rng) {
  Eq25Surface d = s;
  d.theta_c = s.theta_c + s.theta_c_err * rng();
  for (auto& b : d.branches) {
    // Cholesky of the 2 x 2 covariance
    const double l00 = std::sqrt(std::max(0.0, b.cov[0][0]));
    const double l10 = l00 > 0 ? b.cov[1][0] / l00 : 0.0;
    const double l11 = std::sqrt(std::max(0.0, b.cov[1][1] - l10 * l10));
    const double z0 = rng(), z1 = rng();
    b.ln_a += l00 * z0;
    b.n += l10 * z0 + l11 * z1;
  }
  return d;
}
RunGrid draw(const RunGrid& g, Normal& rng) {
  RunGrid d = g;
  for (auto& row : d.rows)
    for (size_t k = 0; k < row.phi_e.size(); ++k) row.phi_e[k] += row.phi_e_err[k] * rng();
  return d;
}

// duration-weighted mean of I over the conditions the route covers, and the share of time it does
// not
template <class PhiOf>
std::pair<double, double> weighted_mean(const std::vector<Condition>& cs, PhiOf phi,
                                        const laws::Rock& rock) {
  double inside = 0, outside = 0, sum = 0;
  for (const Condition& c : cs) {
    const std::optional<double> v = phi(c);
    if (!v) {
      outside += c.duration;
      continue;
    }
    inside += c.duration;
    sum += c.duration * per_year(*v, rock);
  }
  return {inside > 0 ? sum / inside : std::nan(""), outside / (inside + outside)};
}

json route_json(double central, double outside, const Moments& m, const std::string& method) {
  return {{"mean_m_per_yr", central},
          {"mean_mm_per_yr", central * 1e3},
          {"stderr_m_per_yr", m.sd},
          {"interval_95_m_per_yr", {m.lo, m.hi}},
          {"interval_68_m_per_yr", {m.lo68, m.hi68}},
          {"time_outside_fraction", outside},
          {"method", method}};
}
}  // namespace

json mean_incision(const std::vector<Condition>& cs, const Eq25Surface& law, const RunGrid& grid,
                   const CoverModels& cover, const Options& opt, std::string* table) {
  double total = 0, below = 0;
  for (const Condition& c : cs) {
    total += c.duration;
    if (c.theta <= law.theta_c) below += c.duration;
  }
  if (!(total > 0))
    throw std::invalid_argument("the conditions last no time (every duration is 0)");
  auto law_phi = [&](const Eq25Surface& s) {
    return [&s](const Condition& c) { return s.phi_e(c.theta, c.sigma); };
  };
  auto grid_phi = [&](const RunGrid& g) {
    return [&g, &law](const Condition& c) -> std::optional<double> {
      if (c.theta <= law.theta_c) return 0.0;  // below the threshold: zero, as the law route
      return g.phi_e(c.theta, c.sigma);
    };
  };
  const auto [law_mean, law_out] = weighted_mean(cs, law_phi(law), opt.rock);
  const auto [grid_mean, grid_out] = weighted_mean(cs, grid_phi(grid), opt.rock);
  std::vector<double> law_draws, grid_draws;
  Normal rng(opt.seed);
  for (int k = 0; k < opt.draws; ++k) {
    const Eq25Surface s = draw(law, rng);
    law_draws.push_back(weighted_mean(cs, law_phi(s), opt.rock).first);
    const RunGrid g = draw(grid, rng);
    grid_draws.push_back(weighted_mean(cs, grid_phi(g), opt.rock).first);
  }
  json out = {
      {"conditions", cs.size()},
      {"duration_total", total},
      {"time_below_threshold_fraction", below / total},
      {"theta_c", law.theta_c},
      {"eps_v_J_per_m3", laws::eps_v(opt.rock)},
      {"draws", opt.draws},
      {"law",
       route_json(
           law_mean, law_out, moments(law_draws),
           "Eq. 25 fits (one power law in Theta - Theta_c per sigma, linear in sigma between "
           "them), "
           "I = Phi_E / eps_v (Eq. 34); error: the fits' parameters and Theta_c drawn from their "
           "Gaussians (fit covariance), standard deviation of the mean over the draws")},
      {"grid",
       route_json(
           grid_mean, grid_out, moments(grid_draws),
           "Phi_E of the runs, linear in sigma along each Theta of the run grid, then in Theta; "
           "error: each run's Phi_E drawn from its standard error")}};
  json warnings = json::array();
  for (const auto& [name, frac] :
       {std::pair<const char*, double>{"law", law_out}, {"grid", grid_out}})
    if (frac > 0) {
      char w[256];
      std::snprintf(
          w, sizeof w,
          "%s route: %.1f %% of the time lies outside what the runs cover (not extrapolated; "
          "the mean is over the rest)",
          name, 100 * frac);
      warnings.push_back(w);
    }
  if (cover.ok) {
    json models = json::object();
    for (int kind = 0; kind < 2; ++kind) {
      const auto [mean, out_frac] = weighted_mean(
          cs, [&](const Condition& c) { return cover.phi_e(kind, c.theta, c.sigma); }, opt.rock);
      models[kind == 0 ? "linear" : "exponential"] = {
          {"mean_m_per_yr", mean},
          {"mean_mm_per_yr", mean * 1e3},
          {"time_outside_fraction", out_frac},
          {"paper_cover_over_this", mean > 0 ? law_mean / mean : std::nan("")}};
    }
    models["calibration"] = {
        {"K", cover.k},
        {"K_stderr", cover.k_err},
        {"exponential_phi", cover.phi},
        {"note",
         "Phi_E = K g Q_s (Theta - Theta_c) F, F = 1 - Q_s/Q_t (Sklar & Dietrich 2004) "
         "or exp(-phi Q_s/Q_t) (Turowski et al. 2007); Q_s from the run grid, Q_t the "
         "largest Q_s the runs reach at that Theta, K the runs' F at their smallest sigma; "
         "central values"}};
    out["cover_models"] = models;
  } else {
    out["cover_models"] = {{"unavailable", cover.why}};
    warnings.push_back("cover models: " + cover.why);
  }
  out["warnings"] = warnings;
  if (table) {
    std::ostringstream t;
    t << "# duration theta sigma I_law I_grid I_linear I_exponential   (m/yr; NaN: outside what "
         "the runs cover)\n";
    for (const Condition& c : cs) {
      auto cell = [&](std::optional<double> v) {
        return v ? per_year(*v, opt.rock) : std::nan("");
      };
      const auto lv = law.phi_e(c.theta, c.sigma);
      const std::optional<double> gv =
          c.theta <= law.theta_c ? std::optional<double>(0.0) : grid.phi_e(c.theta, c.sigma);
      t << c.duration << " " << c.theta << " " << c.sigma << " " << cell(lv) << " " << cell(gv)
        << " " << (cover.ok ? cell(cover.phi_e(0, c.theta, c.sigma)) : std::nan("")) << " "
        << (cover.ok ? cell(cover.phi_e(1, c.theta, c.sigma)) : std::nan("")) << "\n";
    }
    *table = t.str();
  }
  return out;
}

IncisionTable incision_table(const Eq25Surface& law, const std::vector<double>& theta,
                             const std::vector<double>& sigma, const Options& opt) {
  IncisionTable t;
  t.theta = theta;
  t.sigma = sigma;
  const size_t n = theta.size() * sigma.size();
  t.incision.assign(n, std::nan(""));
  t.incision_err.assign(n, std::nan(""));
  t.phi_e.assign(n, std::nan(""));
  std::vector<std::vector<double>> samples(n);
  Normal rng(opt.seed);
  std::vector<Eq25Surface> draws;
  for (int k = 0; k < opt.draws; ++k) draws.push_back(draw(law, rng));
  for (size_t i = 0; i < theta.size(); ++i)
    for (size_t j = 0; j < sigma.size(); ++j) {
      const size_t at = i * sigma.size() + j;
      const auto v = law.phi_e(theta[i], sigma[j]);
      if (!v) continue;
      t.phi_e[at] = *v;
      t.incision[at] = per_year(*v, opt.rock);
      std::vector<double> s;
      for (const auto& d : draws)
        s.push_back(per_year(d.phi_e(theta[i], sigma[j]).value_or(0.0), opt.rock));
      t.incision_err[at] = moments(s).sd;
    }
  return t;
}

}  // namespace analysis::longterm
