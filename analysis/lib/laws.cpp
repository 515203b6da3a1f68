// The laws and their fits (see laws.hpp).
#include "lib/laws.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/number_text.hpp"

namespace laws {

double mpm(double theta, double theta_ref, const Scene& s) {
  const double d = 2 * s.radius;
  const double ex = theta - theta_ref;
  if (ex <= 0) return 0.0;
  return 8 * s.rho_s * std::sqrt((s.rho_s - s.rho_w) / s.rho_w * s.g * d * d * d) *
         std::pow(ex, 1.5);
}

double power_law(double excess, double a, double n) {
  return excess > 0 ? a * std::pow(excess, n) : 0.0;
}

double cover_saturation(double sigma, double q_t, double sigma0) {
  return q_t * (1 - std::exp(-sigma / sigma0));
}

double tool_cover(double sigma, double psi, double p, double gamma) {
  return psi * std::pow(sigma, p) * std::exp(-sigma / gamma);
}

double cover_function(double phi_e, double q_s, double excess, double g) {
  return phi_e / (g * q_s * excess);
}

double cover_function_err(double phi_e, double phi_e_err, double q_s, double q_s_err,
                          double excess, double g) {
  // absolute, not relative, so that a bed that delivers nothing (Φ_E = 0) has a finite error
  const double scale = g * q_s * excess;
  return std::hypot(phi_e_err / scale, phi_e / scale * q_s_err / q_s);
}

double cover_tail(double sigma, double a, double phi_prime, double sigma0) {
  return a * std::exp(-phi_prime * sigma / (3 * sigma0));
}

double eps_v(const Rock& r) {
  return r.k_v * r.tensile_strength * r.tensile_strength / (2 * r.young);
}
double incision_rate(double phi_e, const Rock& r) { return phi_e / eps_v(r); }

double linear_cover(double q) { return q < 1 ? 1 - q : 0.0; }
double exponential_cover(double q, double phi) { return std::exp(-phi * q); }
double mill_sigma(double mass, double rho_s, double d, double mill_d) {
  return 6 * mass / (rho_s * M_PI * d * mill_d * mill_d);
}

namespace {

// Reject what no fit can use, before any starting value is computed.
void check_points(const Points& p, const std::string& law, const std::string& subset) {
  auto fail = [&](const std::string& why) {
    throw fit::FitError(law + " [" + subset + "]: " + why);
  };
  if (p.x.size() != p.y.size() || p.x.size() != p.err.size())
    fail("x, y and sigma differ in length");
  for (size_t i = 0; i < p.x.size(); ++i)
    if (!std::isfinite(p.x[i]) || !std::isfinite(p.y[i]) || !std::isfinite(p.err[i])) {
      std::ostringstream s;
      s << "point " << i << " is not finite (x = " << p.x[i] << ", y = " << p.y[i]
        << ", sigma = " << p.err[i] << ")";
      fail(s.str());
    }
}

std::string count_note(int n, const std::string& why) {
  std::ostringstream s;
  s << n << " point(s) excluded: " << why;
  return s.str();
}

// the intercept of a line of slope n through (x, y), weighted by 1/sigma^2: the weighted mean
// of y - n x, or `none` without points (a start value for a fit with its exponent held)
double intercept_at_slope(const std::vector<double>& x, const std::vector<double>& y,
                          const std::vector<double>& sigma, double n, double none) {
  double s = 0, w = 0;
  for (size_t i = 0; i < x.size(); ++i) {
    const double wi = 1 / (sigma[i] * sigma[i]);
    s += wi * (y[i] - n * x[i]);
    w += wi;
  }
  return w > 0 ? s / w : none;
}

}  // namespace

fit::Result fit_threshold(const Points& pts, const std::string& law, const std::string& subset,
                          const double* n_fixed) {
  fit::Problem pb;
  pb.law = law;
  check_points(pts, pb.law, subset);
  pb.subset = subset;
  pb.space = "linear";
  pb.names = {"a", "theta_c", "n"};
  // zero-flux points carry a zero standard error: floor every sigma at 1 % of
  // the largest flux so that they pin the threshold without infinite weight
  double ymax = 0;
  for (double v : pts.y) ymax = std::max(ymax, v);
  if (!(ymax > 0)) throw fit::FitError(pb.law + " [" + subset + "]: no point with positive flux");
  pb.x = pts.x;
  pb.y = pts.y;
  for (double s : pts.err) pb.err.push_back(std::max(s, 0.01 * ymax));
  // start: threshold halfway between the last zero and the first positive point
  std::vector<size_t> order(pts.x.size());
  for (size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](size_t a, size_t b) { return pts.x[a] < pts.x[b]; });
  double last_zero = pts.x[order.front()] - 1e-3, first_pos = pts.x[order.back()];
  for (size_t i : order)
    if (pts.y[i] > 3 * pts.err[i] && pts.y[i] > 0) {
      first_pos = pts.x[i];
      break;
    }
  for (size_t i : order)
    if (pts.x[i] < first_pos && !(pts.y[i] > 3 * pts.err[i])) last_zero = pts.x[i];
  const double xc0 = 0.5 * (last_zero + first_pos);
  // n and a from the log-log line through the positive points above xc0
  Points pos;
  for (size_t i = 0; i < pts.x.size(); ++i)
    if (pts.x[i] > xc0 && pts.y[i] > 0) {
      pos.x.push_back(std::log(pts.x[i] - xc0));
      pos.y.push_back(std::log(pts.y[i]));
      pos.err.push_back(std::max(pts.err[i], 0.01 * ymax) / pts.y[i]);
    }
  if (n_fixed) {
    // a from the mean of ln y - n ln(x - xc0) over those points
    const double n = *n_fixed;
    pb.names = {"a", "theta_c"};
    const double ln_a = pos.x.empty() ? 0.0 : intercept_at_slope(pos.x, pos.y, pos.err, n, 0.0);
    pb.start = {pos.x.empty() ? ymax : std::exp(ln_a), xc0};
    pb.curve = [n](double x, const std::vector<double>& p) { return power_law(x - p[1], p[0], n); };
    return fit::solve(pb);
  }
  double a0 = ymax, n0 = 1.5;
  if (pos.x.size() >= 2) {
    const auto ab = fit::linear_start(pos.x, pos.y, pos.err);
    a0 = std::exp(ab[0]);
    n0 = ab[1];
  }
  pb.start = {a0, xc0, n0};
  pb.curve = [](double x, const std::vector<double>& p) { return power_law(x - p[1], p[0], p[2]); };
  return fit::solve(pb);
}

fit::Result fit_power_law(const Points& pts, const std::string& law, const std::string& subset,
                          const double* n_fixed) {
  check_points(pts, law, subset);
  fit::Problem pb;
  pb.law = law;
  pb.subset = subset;
  pb.space = "log-log";
  int below = 0, nonpos = 0;
  for (size_t i = 0; i < pts.x.size(); ++i) {
    if (!(pts.x[i] > 0)) {
      ++below;
      continue;
    }
    if (!(pts.y[i] > 0)) {
      ++nonpos;
      continue;
    }
    pb.x.push_back(std::log(pts.x[i]));
    pb.y.push_back(std::log(pts.y[i]));
    pb.err.push_back(pts.err[i] / pts.y[i]);  // error of ln y
  }
  std::vector<std::string> notes;
  if (below)
    notes.push_back(count_note(below, "at or below the threshold (log of Theta - Theta_c <= 0)"));
  if (nonpos) notes.push_back(count_note(nonpos, "zero or negative value (no log taken)"));
  if (n_fixed) {
    const double n = *n_fixed;
    pb.names = {"ln_a"};
    pb.start = {intercept_at_slope(pb.x, pb.y, pb.err, n, 0.0)};
    pb.curve = [n](double x, const std::vector<double>& p) { return p[0] + n * x; };
  } else {
    pb.names = {"ln_a", "n"};
    pb.start = pb.x.size() >= 2 ? fit::linear_start(pb.x, pb.y, pb.err) : std::vector<double>{0, 1};
    pb.curve = [](double x, const std::vector<double>& p) { return p[0] + p[1] * x; };
  }
  fit::Result r = fit::solve(pb);
  r.notes.insert(r.notes.end(), notes.begin(), notes.end());
  return r;
}

fit::Result fit_cover_saturation(const Points& pts, const std::string& law,
                                 const std::string& subset) {
  check_points(pts, law, subset);
  fit::Problem pb;
  pb.law = law;
  pb.subset = subset;
  pb.space = "linear";
  pb.names = {"Q_t", "sigma0"};
  pb.x = pts.x;
  pb.y = pts.y;
  pb.err = pts.err;
  // start: Q_t from the largest values, sigma0 from the initial slope Q_t / sigma0
  double ymax = 0, slope = 0;
  for (size_t i = 0; i < pts.x.size(); ++i) {
    ymax = std::max(ymax, pts.y[i]);
    if (pts.x[i] > 0) slope = std::max(slope, pts.y[i] / pts.x[i]);
  }
  const double q0 = 1.05 * ymax;
  pb.start = {q0, slope > 0 ? q0 / slope : 1.0};
  pb.curve = [](double x, const std::vector<double>& p) { return cover_saturation(x, p[0], p[1]); };
  return fit::solve(pb);
}

fit::Result fit_affine(const Points& pts, const std::string& law, const std::string& subset) {
  check_points(pts, law, subset);
  fit::Problem pb;
  pb.law = law;
  pb.subset = subset;
  pb.space = "linear";
  pb.names = {"intercept", "slope"};
  pb.x = pts.x;
  pb.y = pts.y;
  pb.err = pts.err;
  pb.start =
      pts.x.size() >= 2 ? fit::linear_start(pts.x, pts.y, pts.err) : std::vector<double>{0, 0};
  pb.curve = [](double x, const std::vector<double>& p) { return p[0] + p[1] * x; };
  return fit::solve(pb);
}

fit::Result fit_tool_cover(const Points& pts, const std::string& law, const std::string& subset,
                           const double* p_fixed) {
  check_points(pts, law, subset);
  fit::Problem pb;
  pb.law = law;
  pb.subset = subset;
  pb.space = "linear";
  int nonpos = 0;
  std::vector<double> lx, ly, ls, xs;
  for (size_t i = 0; i < pts.x.size(); ++i) {
    if (!(pts.x[i] > 0) || !(pts.y[i] > 0)) {
      ++nonpos;
      continue;
    }
    pb.x.push_back(pts.x[i]);
    pb.y.push_back(pts.y[i]);
    pb.err.push_back(pts.err[i]);
  }
  // start: ln y = c0 + p ln s - s / gamma by weighted linear least squares,
  // solved as a 3x3 normal system (2x2 when p is fixed)
  const size_t n = pb.x.size();
  double psi0 = 1, p0 = p_fixed ? *p_fixed : 2, g0 = 0.2;
  if (n >= 3) {
    double A[3][3] = {{0}}, b[3] = {0};
    for (size_t i = 0; i < n; ++i) {
      const double w = std::pow(pb.y[i] / pb.err[i], 2);
      const double row[3] = {1, std::log(pb.x[i]), -pb.x[i]};
      const double t = std::log(pb.y[i]) - (p_fixed ? *p_fixed * row[1] : 0);
      for (int a = 0; a < 3; ++a) {
        b[a] += w * row[a] * t;
        for (int c = 0; c < 3; ++c) A[a][c] += w * row[a] * row[c];
      }
    }
    if (p_fixed) {  // unknowns c0 and 1/gamma (rows 0 and 2)
      const double det = A[0][0] * A[2][2] - A[0][2] * A[2][0];
      if (std::fabs(det) > 0) {
        const double c0 = (b[0] * A[2][2] - A[0][2] * b[2]) / det;
        const double ig = (A[0][0] * b[2] - A[2][0] * b[0]) / det;
        psi0 = std::exp(c0);
        if (ig > 0) g0 = 1 / ig;
      }
    } else {  // Cramer's rule on the 3x3 system
      auto det3 = [](double m[3][3]) {
        return m[0][0] * (m[1][1] * m[2][2] - m[1][2] * m[2][1]) -
               m[0][1] * (m[1][0] * m[2][2] - m[1][2] * m[2][0]) +
               m[0][2] * (m[1][0] * m[2][1] - m[1][1] * m[2][0]);
      };
      const double d = det3(A);
      if (std::fabs(d) > 0) {
        double sol[3];
        for (int k = 0; k < 3; ++k) {
          double M[3][3];
          for (int a = 0; a < 3; ++a)
            for (int c = 0; c < 3; ++c) M[a][c] = c == k ? b[a] : A[a][c];
          sol[k] = det3(M) / d;
        }
        psi0 = std::exp(sol[0]);
        p0 = sol[1];
        if (sol[2] > 0) g0 = 1 / sol[2];
      }
    }
  }
  if (p_fixed) {
    const double pf = *p_fixed;
    pb.names = {"Psi", "gamma"};
    pb.start = {psi0, g0};
    pb.curve = [pf](double x, const std::vector<double>& p) {
      return tool_cover(x, p[0], pf, p[1]);
    };
  } else {
    pb.names = {"Psi", "p", "gamma"};
    pb.start = {psi0, p0, g0};
    pb.curve = [](double x, const std::vector<double>& p) {
      return tool_cover(x, p[0], p[1], p[2]);
    };
  }
  fit::Result r = fit::solve(pb);
  if (nonpos) r.notes.push_back(count_note(nonpos, "sigma or Phi_E not positive"));
  return r;
}

fit::Result fit_cover_tail(const Points& pts, const std::string& law, double sigma0,
                           double sigma_min, const std::string& subset) {
  check_points(pts, law, subset);
  fit::Problem pb;
  pb.law = law;
  pb.subset = subset;
  pb.space = "log-linear";
  pb.names = {"ln_A", "phi_prime"};
  int skipped = 0, nonpos = 0;
  for (size_t i = 0; i < pts.x.size(); ++i) {
    if (!(pts.x[i] > sigma_min)) {
      ++skipped;
      continue;
    }
    if (!(pts.y[i] > 0)) {
      ++nonpos;
      continue;
    }
    pb.x.push_back(pts.x[i]);
    pb.y.push_back(std::log(pts.y[i]));
    pb.err.push_back(pts.err[i] / pts.y[i]);
  }
  const double c = 1 / (3 * sigma0);
  if (pb.x.size() >= 2) {
    const auto ab = fit::linear_start(pb.x, pb.y, pb.err);
    pb.start = {ab[0], -ab[1] / c};
  } else {
    pb.start = {0, 1};
  }
  pb.curve = [c](double x, const std::vector<double>& p) { return p[0] - p[1] * c * x; };
  fit::Result r = fit::solve(pb);
  if (skipped) r.notes.push_back(count_note(skipped, "sigma at or below the tail's lower bound"));
  if (nonpos) r.notes.push_back(count_note(nonpos, "F not positive (no log taken)"));
  return r;
}

CombinedThreshold combine_thresholds(const std::vector<double>& values,
                                     const std::vector<double>& errors) {
  CombinedThreshold c;
  if (values.empty()) return c;
  double wsum = 0, wv = 0;
  std::vector<double> sorted = errors;
  std::sort(sorted.begin(), sorted.end());
  const double floor_err = sorted[sorted.size() / 2];
  std::vector<double> w(values.size());
  for (size_t i = 0; i < w.size(); ++i) {
    const double e = std::max(errors[i], floor_err);
    w[i] = 1 / (e * e);
    wsum += w[i];
    wv += w[i] * values[i];
  }
  const double mean = wv / wsum;
  double scatter = 0;
  for (size_t i = 0; i < w.size(); ++i) scatter += w[i] * std::pow(values[i] - mean, 2);
  const size_t k = w.size();
  c.value = mean;
  c.formal_err = 1 / std::sqrt(wsum);
  c.scatter_err = k > 1 ? std::sqrt(scatter / wsum / (k - 1)) : 0.0;
  c.err = std::max(c.formal_err, c.scatter_err);
  return c;
}

}  // namespace laws
