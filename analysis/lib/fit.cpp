// The GSL wrapper (see fit.hpp).
#include "lib/fit.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_fit.h>
#include <gsl/gsl_matrix.h>
#include <gsl/gsl_multifit_nlinear.h>
#include <gsl/gsl_vector.h>

#include <cmath>
#include <memory>
#include <sstream>

namespace fit {

namespace {

struct Data {
  const Problem* pb;
  std::vector<double> p;  // scratch
};

int residuals(const gsl_vector* params, void* data, gsl_vector* f) {
  Data* d = static_cast<Data*>(data);
  const Problem& pb = *d->pb;
  for (size_t k = 0; k < d->p.size(); ++k) d->p[k] = gsl_vector_get(params, k);
  for (size_t i = 0; i < pb.x.size(); ++i) {
    const double r = (pb.y[i] - pb.curve(pb.x[i], d->p)) / pb.err[i];
    if (!std::isfinite(r)) return GSL_EDOM;  // the solver steps back from here
    gsl_vector_set(f, i, r);
  }
  return GSL_SUCCESS;
}

[[noreturn]] void fail(const Problem& pb, const std::string& why) {
  throw FitError(pb.law + " [" + pb.subset + "]: " + why);
}

struct GslOff {
  GslOff() { gsl_set_error_handler_off(); }  // every status is checked instead of aborting
};
const GslOff gsl_off;

}  // namespace

std::vector<double> linear_start(const std::vector<double>& x, const std::vector<double>& y,
                                 const std::vector<double>& sigma) {
  const size_t n = x.size();
  if (n < 2) throw FitError("linear start: fewer than 2 points");
  std::vector<double> w(n);
  for (size_t i = 0; i < n; ++i) w[i] = 1.0 / (sigma[i] * sigma[i]);
  double c0, c1, c00, c01, c11, chisq;
  if (gsl_fit_wlinear(x.data(), 1, w.data(), 1, y.data(), 1, n, &c0, &c1, &c00, &c01, &c11,
                      &chisq) != GSL_SUCCESS ||
      !std::isfinite(c0) || !std::isfinite(c1))
    throw FitError("linear start: degenerate data (all x equal?)");
  return {c0, c1};
}

Result solve(const Problem& pb) {
  const size_t n = pb.x.size(), p = pb.start.size();
  if (pb.y.size() != n || pb.err.size() != n) fail(pb, "x, y and sigma differ in length");
  if (pb.names.size() != p) fail(pb, "parameter names and starting values differ in number");
  if (n < p) {
    std::ostringstream s;
    s << "only " << n << " points for " << p << " parameters";
    fail(pb, s.str());
  }
  for (size_t i = 0; i < n; ++i) {
    if (!std::isfinite(pb.x[i]) || !std::isfinite(pb.y[i]) || !std::isfinite(pb.err[i])) {
      std::ostringstream s;
      s << "point " << i << " is not finite (x = " << pb.x[i] << ", y = " << pb.y[i]
        << ", sigma = " << pb.err[i] << ")";
      fail(pb, s.str());
    }
    if (!(pb.err[i] > 0)) {
      std::ostringstream s;
      s << "point " << i << " has a standard error " << pb.err[i] << " (must be > 0)";
      fail(pb, s.str());
    }
  }
  for (double v : pb.start)
    if (!std::isfinite(v)) fail(pb, "a starting value is not finite");

  Data data{&pb, std::vector<double>(p)};
  gsl_multifit_nlinear_fdf fdf;
  fdf.f = residuals;
  fdf.df = nullptr;  // finite-difference Jacobian
  fdf.fvv = nullptr;
  fdf.n = n;
  fdf.p = p;
  fdf.params = &data;
  gsl_multifit_nlinear_parameters params = gsl_multifit_nlinear_default_parameters();
  std::unique_ptr<gsl_multifit_nlinear_workspace, void (*)(gsl_multifit_nlinear_workspace*)> w(
      gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &params, n, p),
      gsl_multifit_nlinear_free);
  if (!w) fail(pb, "cannot allocate the GSL workspace");
  std::unique_ptr<gsl_vector, void (*)(gsl_vector*)> x0(gsl_vector_alloc(p), gsl_vector_free);
  int info = 0, status = 0;
  size_t iters = 0;
  const int max_iter = 500;  // bounded: a degenerate problem must not hang
  // When the start is already the optimum (a linear start for a linear model)
  // GSL cannot make progress on its first step and reports it as a failure;
  // a second try from a slightly moved start tells the two cases apart.
  for (int attempt = 0; attempt < 2; ++attempt) {
    for (size_t k = 0; k < p; ++k)
      gsl_vector_set(x0.get(), k, pb.start[k] * (attempt ? 1.001 : 1.0) + (attempt ? 1e-6 : 0.0));
    if (gsl_multifit_nlinear_init(x0.get(), &fdf, w.get()) != GSL_SUCCESS)
      fail(pb, "the model is not finite at the starting values");
    status = gsl_multifit_nlinear_driver(max_iter, 1e-10, 1e-10, 1e-12, nullptr, nullptr, &info,
                                         w.get());
    iters = gsl_multifit_nlinear_niter(w.get());
    if (status == GSL_SUCCESS || iters > 1) break;
  }
  if (status != GSL_SUCCESS) {
    std::ostringstream s;
    s << "the solver did not converge (" << gsl_strerror(status) << " after " << iters
      << " iterations)";
    fail(pb, s.str());
  }
  Result r;
  r.law = pb.law;
  r.subset = pb.subset;
  r.space = pb.space;
  r.names = pb.names;
  r.n_points = static_cast<int>(n);
  r.dof = static_cast<int>(n - p);
  r.iterations = static_cast<int>(iters);
  r.status = "converged";
  gsl_vector* f = gsl_multifit_nlinear_residual(w.get());
  double chisq = 0;
  gsl_blas_ddot(f, f, &chisq);
  r.chi2 = chisq;
  std::unique_ptr<gsl_matrix, void (*)(gsl_matrix*)> cov(gsl_matrix_alloc(p, p), gsl_matrix_free);
  gsl_matrix* jac = gsl_multifit_nlinear_jac(w.get());
  // a column of J that is (numerically) zero: that parameter does not act on the data
  if (gsl_multifit_nlinear_covar(jac, 1e-12, cov.get()) != GSL_SUCCESS)
    fail(pb, "cannot compute the covariance");
  const double scale = r.dof > 0 ? std::max(1e-300, chisq / r.dof) : 1.0;
  gsl_vector* sol = gsl_multifit_nlinear_position(w.get());
  r.value.resize(p);
  r.stderr_.resize(p);
  r.covariance.assign(p, std::vector<double>(p));
  for (size_t a = 0; a < p; ++a) {
    r.value[a] = gsl_vector_get(sol, a);
    for (size_t b = 0; b < p; ++b) r.covariance[a][b] = gsl_matrix_get(cov.get(), a, b) * scale;
  }
  for (size_t a = 0; a < p; ++a) {
    const double v = r.covariance[a][a];
    if (!(v > 0) || !std::isfinite(v) || !std::isfinite(r.value[a])) {
      std::ostringstream s;
      s << "parameter " << pb.names[a] << " is not determined by the data (singular Jacobian)";
      fail(pb, s.str());
    }
    r.stderr_[a] = std::sqrt(v);
  }
  for (size_t a = 0; a < p; ++a)
    for (size_t b = a + 1; b < p; ++b)
      r.max_correlation = std::max(r.max_correlation,
                                   std::fabs(r.covariance[a][b] / (r.stderr_[a] * r.stderr_[b])));
  if (r.max_correlation > 0.9999) {
    std::ostringstream s;
    s << "parameters are degenerate (largest |correlation| = " << r.max_correlation
      << "): the data cannot separate them";
    fail(pb, s.str());
  }
  return r;
}

}  // namespace fit
