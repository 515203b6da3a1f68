// Long-term incision (beyond the paper, Sect. 4.4's proposal): the mean
// incision rate over a distribution of flows and supplies, by two routes on
// the same input, with uncertainties, and what the linear and exponential
// cover models give on it.
//
//  - law route: Phi_E(Theta, sigma) from the Eq. 25 fits, one power law in
//    Theta - Theta_c per sigma of the theta sweep, linear in sigma between
//    them; I = Phi_E / eps_v (Eq. 34). Its error by sampling: every fit's
//    (ln a, n) from its Gaussian with the fit covariance, Theta_c from its own.
//  - grid route: I of the runs themselves, linear in sigma along each Theta
//    of the run grid, then linear in Theta; its error by sampling each run's
//    Phi_E from its standard error.
//  - cover models (Fig. 14, Eqs. 2-3): Phi_E = K g Q_s (Theta - Theta_c) F
//    with F = 1 - Q_s/Q_t (linear) or exp(-phi Q_s/Q_t) (exponential), Q_s
//    from the run grid as above, Q_t the largest Q_s the runs reach at that
//    Theta (the capacity), K the runs' own F at their smallest sigma.
// Conditions outside what the runs cover (Theta above the largest run or
// sigma outside the sigma groups) are not extrapolated: they are left out of
// the mean and their share of the time is reported with a warning; Theta at
// or below Theta_c contributes zero.
#pragma once

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "lib/laws.hpp"
#include "lib/summaries.hpp"

namespace analysis::longterm {

// One flow condition and how long it lasts (any unit: only the weights matter).
struct Condition {
  double duration = 0, theta = 0, sigma = 0;
};

// CSV with the columns duration, theta, sigma (a header line names them, in
// any order; '#' lines are comments). Throws naming the line.
std::vector<Condition> read_conditions(const std::string& path);

// A parametric distribution, discretised by equal-probability bins (their
// midpoints): Theta lognormal (median, geometric standard deviation); sigma
// fixed, lognormal of its own (independent), or tied to Theta as a Theta^b.
struct Parametric {
  double theta_median = 0, theta_gsd = 1;
  enum class Sigma { Fixed, Lognormal, Tied } sigma_kind = Sigma::Fixed;
  double sigma_value = 0;                  // Fixed
  double sigma_median = 0, sigma_gsd = 1;  // Lognormal
  double tie_a = 0, tie_b = 1;             // Tied: sigma = a Theta^b
  int bins = 200;                          // per variable
};
std::vector<Condition> discretise(const Parametric& p);

// Phi_E from the Eq. 25 fits of one roughness family.
struct PowerLawBranch {
  double sigma = 0, ln_a = 0, n = 0;
  double cov[2][2] = {{0, 0}, {0, 0}};  // of (ln a, n)
};
struct Eq25Surface {
  double theta_c = 0, theta_c_err = 0;
  double theta_max = 0;                  // largest Theta of the runs the fits used
  std::vector<PowerLawBranch> branches;  // by sigma, increasing
  // W/m^2; nullopt outside the sigma range of the branches or above theta_max
  std::optional<double> phi_e(double theta, double sigma) const;
};
// From a fits.json (the first family with Eq. 25 fits) and the largest Theta of its runs.
Eq25Surface eq25_surface(const nlohmann::json& fits, double theta_max);

// Phi_E and Q_s of the runs, on their (Theta, sigma) rows.
struct RunGrid {
  struct Row {
    double theta;
    std::vector<double> sigma, phi_e, phi_e_err, q_s;  // by sigma, increasing
  };
  std::vector<Row> rows;  // by Theta, increasing
  std::optional<double> phi_e(double theta, double sigma) const;
  std::optional<double> q_s(double theta, double sigma) const;
  // the largest Q_s of the rows around theta (the transport capacity the runs reach), linear in
  // Theta
  std::optional<double> q_max(double theta) const;
};
RunGrid run_grid(const Table& runs);

// The cover models, calibrated on the same runs.
struct CoverModels {
  bool ok = false;
  std::string why;  // when not ok
  double theta_c = 0, k = 0, k_err = 0, phi = 1, g = 9.8;
  const RunGrid* grid = nullptr;
  // W/m^2 (0 at or below Theta_c, nullopt outside the grid); kind 0 linear, 1 exponential
  std::optional<double> phi_e(int kind, double theta, double sigma) const;
};
CoverModels cover_models(double theta_c, const RunGrid& grid, const Table& runs, double exp_phi);

struct Options {
  int draws = 2000;          // samples for the errors
  std::uint64_t seed = 1;    // of the sampling (the result is reproducible)
  double exp_cover_phi = 1;  // phi of the exponential cover model
  laws::Rock rock;
};

// The year's (or the record's) mean incision by every route, as JSON, and a
// per-condition table (duration theta sigma I_law I_grid I_linear I_exponential, m/yr).
nlohmann::json mean_incision(const std::vector<Condition>& conditions, const Eq25Surface& law,
                             const RunGrid& grid, const CoverModels& cover, const Options& opt,
                             std::string* table = nullptr);

// I(Theta, sigma) on a regular grid from the law route: value and sampled
// standard error (NaN outside the runs' range), m/yr.
struct IncisionTable {
  std::vector<double> theta, sigma;            // axes
  std::vector<double> incision, incision_err;  // (theta x sigma), sigma fastest, m/yr
  std::vector<double> phi_e;                   // W/m^2, same layout
};
IncisionTable incision_table(const Eq25Surface& law, const std::vector<double>& theta,
                             const std::vector<double>& sigma, const Options& opt);

}  // namespace analysis::longterm
