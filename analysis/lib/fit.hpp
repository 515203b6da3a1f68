// Weighted nonlinear least squares with GSL (gsl_multifit_nlinear, trust
// region, Levenberg-Marquardt with geodesic acceleration off, finite-difference
// Jacobian). One wrapper for every law: a model y = f(x; p), data with
// standard errors, starting values. Standard errors come from the covariance
// (J^T J)^-1 scaled by the reduced chi^2 when dof > 0.
#pragma once

#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fit {

// A fit that cannot give a number worth printing: names the law, the subset and why.
struct FitError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// the law fitted: y(x) for parameters p
using Curve = std::function<double(double x, const std::vector<double>& p)>;

struct Problem {
  std::string law;     // e.g. "eq22_power_law"
  std::string subset;  // e.g. "sigma=0.6"
  std::string space;   // how the data were transformed before fitting, e.g. "log-log"
  std::vector<std::string> names;
  std::vector<double> x, y, err;  // err: the standard error of each y (> 0)
  std::vector<double> start;
  Curve curve;
};

struct Result {
  std::string law, subset, space;
  std::vector<std::string> names;
  std::vector<double> value, stderr_;           // stderr scaled by sqrt(chi2/dof) when dof > 0
  std::vector<std::vector<double>> covariance;  // scaled like stderr_
  double chi2 = 0;
  int dof = 0;
  int n_points = 0;
  int iterations = 0;
  std::string status;              // "converged" (only status a Result carries)
  double max_correlation = 0;      // largest |correlation| between two parameters
  std::vector<std::string> notes;  // e.g. points excluded and why
  std::vector<double> grid;        // the distinct x of the points, where a law's rule reads them
  double reduced_chi2() const { return dof > 0 ? chi2 / dof : 0.0; }
};

// Throws FitError when there are fewer points than parameters, a value is not
// finite, a sigma is not positive, the solver does not converge, or the
// parameters are degenerate (|correlation| > 0.9999 or a singular Jacobian).
Result solve(const Problem& pb);

// Weighted linear least squares y = a + b x with GSL (gsl_fit_wlinear):
// used for starting values; returns {a, b}.
std::vector<double> linear_start(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& sigma);

}  // namespace fit
