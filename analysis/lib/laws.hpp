// The paper's laws (Eqs. 2-3, 21-27, 32-34) as pure functions, and one fit
// routine per law over the GSL wrapper. Each fit says the space it works in.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "lib/fit.hpp"

namespace laws {

// Physical constants of the paper's scene (doc/model.md); the tool reads them
// from the summaries' parameters where present.
struct Scene {
  double rho_s = 2500, rho_w = 1000, g = 9.8, radius = 0.05;
};

// Eq. 21, Meyer-Peter-Mueller: 8 rho_s sqrt((rho_s - rho_w)/rho_w g d^3) (Theta - theta_ref)^1.5
double mpm(double theta, double theta_ref, const Scene& s);

// Eq. 22 / 25 / Fig. 8: a (Theta - Theta_c)^n, zero below threshold.
double power_law(double excess, double a, double n);

// Eq. 23: Q_t (1 - exp(-sigma / sigma0)).
double cover_saturation(double sigma, double q_t, double sigma0);

// Eq. 27: Psi sigma^p exp(-sigma / gamma).
double tool_cover(double sigma, double psi, double p, double gamma);

// Eq. 32: F = Phi_E / (g Q_s (Theta - Theta_c)).
double cover_function(double phi_e, double q_s, double excess, double g);
// F's standard error from Φ_E's and Q_s's (finite where Φ_E = 0)
double cover_function_err(double phi_e, double phi_e_err, double q_s, double q_s_err,
                          double excess, double g);

// Eq. 33: A exp(-phi' sigma / (3 sigma0)).
double cover_tail(double sigma, double a, double phi_prime, double sigma0);

// Eq. 34: incision rate I = Phi_E / eps_v, eps_v = k_v sigma_T^2 / (2 Y), m/s.
struct Rock {
  double tensile_strength = 7e6;  // sigma_T, Pa
  double young = 5e10;            // Y, Pa
  double k_v = 1e6;               // -
};
double eps_v(const Rock& r);
double incision_rate(double phi_e, const Rock& r);
constexpr double kSecondsPerYear = 365.25 * 86400;

// Comparison models (Fig. 14): linear cover (Eq. 2) and exponential cover
// (Eq. 3) with Q_s/Q_t = 1 - exp(-sigma/sigma0) from Eq. 23.
double linear_cover(double qs_over_qt);
double exponential_cover(double qs_over_qt, double phi);
// Eq. 26: gravel mass m_s in a mill of diameter D, grains of diameter d -> sigma.
double mill_sigma(double mass, double rho_s, double grain_d, double mill_d);

// ---- fits -------------------------------------------------------------------

struct Points {
  std::vector<double> x, y, err;  // err: the standard error of y
};

// Q = a (x - xc)^n with xc free, in linear space over all points (zeros
// included: they pin the threshold). Returns {a, xc, n}. law: the name the fit
// carries (the law table's). n_fixed: n held at that value, {a, xc} fitted: with few
// points near onset a free n trades off against xc, and a fixed n (1.5, the
// exponent of Eq. 21 and Fig. 8) determines the threshold.
fit::Result fit_threshold(const Points& pts, const std::string& law, const std::string& subset,
                          const double* n_fixed = nullptr);

// a x^n in log-log space (x = Theta - Theta_c > 0, y > 0; other points are
// excluded and listed in notes). n_fixed: fit the prefactor alone.
fit::Result fit_power_law(const Points& pts, const std::string& law, const std::string& subset,
                          const double* n_fixed = nullptr);

// Eq. 23 in linear space. Returns {Q_t, sigma0}.
fit::Result fit_cover_saturation(const Points& pts, const std::string& law,
                                 const std::string& subset);

// y = a + b x, weighted (Eq. 24, m(sigma), Fig. 11 inset).
fit::Result fit_affine(const Points& pts, const std::string& law, const std::string& subset);

// Eq. 27 in linear space, starting from the log-linear least squares of
// ln y = ln Psi + p ln sigma - sigma/gamma. p_fixed: the forced p fit.
fit::Result fit_tool_cover(const Points& pts, const std::string& law, const std::string& subset,
                           const double* p_fixed = nullptr);

// Eq. 33 on points with x = sigma > sigma_min, in log-linear space:
// ln F = ln A - phi' sigma / (3 sigma0). Returns {A, phi'}.
fit::Result fit_cover_tail(const Points& pts, const std::string& law, double sigma0,
                           double sigma_min, const std::string& subset);

// Theta_c combined over sigma (or over beds). With few points per fit, chi2-scaled errors
// are themselves noisy: each is floored at the median error so that no lucky fit dominates,
// and the combined error is never less than the scatter of the estimates.
struct CombinedThreshold {
  double value = NAN, err = NAN, formal_err = NAN, scatter_err = NAN;
};
CombinedThreshold combine_thresholds(const std::vector<double>& values,
                                     const std::vector<double>& errors);

}  // namespace laws
