// Long-term incision (bedload-fit longterm) against closed forms: a delta
// distribution, a two-point distribution, the threshold, zero and Gaussian
// parameter errors, and the time outside what the runs cover.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <tuple>

#include "lib/longterm.hpp"

using namespace analysis;
using namespace analysis::longterm;
using nlohmann::json;

namespace {

// fits.json with Eq. 25 branches at sigma 0.5 and 1: Phi_E = exp(ln_a) (Theta - 0.02)^n
json synthetic_fits(double var_ln_a = 0, double var_n = 0, double theta_c_err = 0) {
  json fits = {
      {"families",
       {{{"chi", 0.36}, {"h_b", 0.04}, {"theta_c", {{"value", 0.02}, {"stderr", theta_c_err}}}}}},
      {"fits", json::array()}};
  for (const auto& [sigma, ln_a, n] : {std::tuple{0.5, 8.0, 1.5}, std::tuple{1.0, 7.0, 1.2}})
    fits["fits"].push_back(
        {{"law", "eq25_power_law"},
         {"subset", "chi=0.36,h_b=0.04,sigma=" + std::string(sigma == 0.5 ? "0.5" : "1")},
         {"ok", true},
         {"parameters", {{"ln_a", {{"value", ln_a}}}, {"n", {{"value", n}}}}},
         {"parameter_order", {"ln_a", "n"}},
         {"covariance", {{var_ln_a, 0.0}, {0.0, var_n}}}});
  return fits;
}

double phi_law(double theta, double sigma) {  // the same law by hand
  const double ex = theta - 0.02;
  if (ex <= 0) return 0;
  const double a = std::exp(8.0) * std::pow(ex, 1.5), b = std::exp(7.0) * std::pow(ex, 1.2);
  return a + (sigma - 0.5) / 0.5 * (b - a);
}

double per_year(double phi) { return phi / laws::eps_v(laws::Rock{}) * laws::kSecondsPerYear; }

Table synthetic_runs() {
  Table t;
  for (double theta : {0.0, 0.04, 0.08})
    for (double sigma : {0.5, 1.0}) {
      Run r;
      r.theta = theta, r.sigma = r.sigma_nominal = sigma;
      r.phi_e = phi_law(theta, sigma), r.phi_e_err = 0.05 * r.phi_e + 0.01;
      r.q_s = 100 * theta * sigma, r.q_s_err = 1;
      t.runs.push_back(r);
    }
  return t;
}

json run(const std::vector<Condition>& cs, const json& fits, int draws = 200) {
  const Table runs = synthetic_runs();
  const Eq25Surface law = eq25_surface(fits, 0.08);
  const RunGrid grid = run_grid(runs);
  const CoverModels cover = cover_models(law.theta_c, grid, runs, 1.0);
  Options opt;
  opt.draws = draws;
  return mean_incision(cs, law, grid, cover, opt);
}

}  // namespace

TEST(Longterm, ADeltaDistributionGivesTheInstantaneousRate) {
  const json j = run({{3.0, 0.06, 0.7}}, synthetic_fits());
  EXPECT_NEAR(j["law"]["mean_m_per_yr"].get<double>(), per_year(phi_law(0.06, 0.7)),
              1e-12 * per_year(phi_law(0.06, 0.7)));
  // on a run of the grid the grid route is that run's own rate
  const json g = run({{1.0, 0.04, 1.0}}, synthetic_fits());
  EXPECT_NEAR(g["grid"]["mean_m_per_yr"].get<double>(), per_year(phi_law(0.04, 1.0)), 1e-9);
}

TEST(Longterm, ATwoPointDistributionGivesTheDurationWeightedMean) {
  const json j = run({{1.0, 0.05, 0.5}, {3.0, 0.07, 1.0}}, synthetic_fits());
  const double expect = (1 * per_year(phi_law(0.05, 0.5)) + 3 * per_year(phi_law(0.07, 1.0))) / 4;
  EXPECT_NEAR(j["law"]["mean_m_per_yr"].get<double>(), expect, 1e-12 * expect);
}

TEST(Longterm, BelowTheThresholdContributesZero) {
  const json only_low = run({{5.0, 0.015, 1.0}}, synthetic_fits());
  EXPECT_EQ(only_low["law"]["mean_m_per_yr"].get<double>(), 0.0);
  EXPECT_EQ(only_low["grid"]["mean_m_per_yr"].get<double>(), 0.0);
  EXPECT_EQ(only_low["time_below_threshold_fraction"].get<double>(), 1.0);
  const json mixed = run({{1.0, 0.06, 1.0}, {3.0, 0.01, 1.0}}, synthetic_fits());
  EXPECT_NEAR(mixed["law"]["mean_m_per_yr"].get<double>(), per_year(phi_law(0.06, 1.0)) / 4, 1e-9);
}

TEST(Longterm, AZeroCovarianceGivesZeroSpread) {
  const json j = run({{1.0, 0.06, 0.7}, {2.0, 0.03, 0.5}}, synthetic_fits());
  EXPECT_EQ(j["law"]["stderr_m_per_yr"].get<double>(), 0.0);
}

TEST(Longterm, AGaussianErrorOfLnAGivesTheLognormalSpread) {
  // at sigma = 0.5 only the first branch counts: I = C exp(ln a) with ln a ~ N(8, s^2),
  // so the draws' standard deviation is C e^8 e^{s^2/2} sqrt(e^{s^2} - 1)
  const double s = 0.2;
  const json j = run({{1.0, 0.06, 0.5}}, synthetic_fits(s * s), 40000);
  const double central = per_year(phi_law(0.06, 0.5));
  const double expect = central * std::exp(s * s / 2) * std::sqrt(std::exp(s * s) - 1);
  EXPECT_NEAR(j["law"]["stderr_m_per_yr"].get<double>(), expect, 0.02 * expect);
  // and its 68 % interval is that of ln a: central e^{-s} to central e^{+s}
  EXPECT_NEAR(j["law"]["interval_68_m_per_yr"][0].get<double>(), central * std::exp(-s),
              0.01 * central);
  EXPECT_NEAR(j["law"]["interval_68_m_per_yr"][1].get<double>(), central * std::exp(s),
              0.01 * central);
}

TEST(Longterm, TimeOutsideTheRunsIsReportedNotExtrapolated) {
  const json j = run({{1.0, 0.06, 0.7}, {1.0, 0.06, 3.0}, {2.0, 0.2, 0.7}}, synthetic_fits());
  EXPECT_NEAR(j["law"]["time_outside_fraction"].get<double>(), 0.75, 1e-12);
  EXPECT_NEAR(j["law"]["mean_m_per_yr"].get<double>(), per_year(phi_law(0.06, 0.7)), 1e-9);
  ASSERT_FALSE(j["warnings"].empty());
  EXPECT_NE(j["warnings"][0].get<std::string>().find("75.0 % of the time"), std::string::npos);
}

TEST(Longterm, ConditionsFileErrorsNameTheLine) {
  const std::string path = testing::TempDir() + "/conditions.csv";
  std::ofstream(path) << "# a record\nduration,theta,sigma\n1,0.05,0.5\n2,high,0.5\n";
  try {
    read_conditions(path);
    FAIL() << "a bad number was accepted";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find(":4: 'high' is not a number (theta)"), std::string::npos)
        << e.what();
  }
  std::ofstream(path) << "time,theta,sigma\n1,0.05,0.5\n";
  EXPECT_THROW(read_conditions(path), std::invalid_argument);
}

TEST(Longterm, LognormalBinsHaveTheMedianAndTheGeometricSpread) {
  Parametric p;
  p.theta_median = 0.04, p.theta_gsd = 1.5, p.sigma_value = 0.6, p.bins = 2000;
  const auto cs = discretise(p);
  ASSERT_EQ(cs.size(), 2000u);
  double mean_log = 0, var_log = 0;
  for (const auto& c : cs) mean_log += std::log(c.theta) / cs.size();
  for (const auto& c : cs) var_log += std::pow(std::log(c.theta) - mean_log, 2) / cs.size();
  EXPECT_NEAR(std::exp(mean_log), 0.04, 1e-6);
  EXPECT_NEAR(std::exp(std::sqrt(var_log)), 1.5, 0.01);
  for (const auto& c : cs) EXPECT_EQ(c.sigma, 0.6);
}
