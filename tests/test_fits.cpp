// The analysis tools on synthetic data from known parameters.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <functional>

#include "lib/analyze.hpp"
#include "lib/check.hpp"
#include "lib/ensemble.hpp"
#include "lib/fidelity_table.hpp"
#include "lib/fit_domain.hpp"
#include "lib/laws.hpp"
#include "setup/scene.hpp"  // bedload::Rng, a portable generator

using laws::Points;

namespace {

struct Noise {
  bedload::Rng rng;
  explicit Noise(std::uint64_t seed) : rng(seed) {}
  double normal() {
    const double u1 = rng.uniform() + 1e-300, u2 = rng.uniform();
    return std::sqrt(-2 * std::log(u1)) * std::cos(2 * M_PI * u2);
  }
};

// y = f(x) with relative noise rel (and that as its standard error)
Points synth(const std::vector<double>& x, const std::function<double(double)>& f, double rel,
             Noise& nz) {
  Points p;
  for (double v : x) {
    const double y = f(v);
    p.x.push_back(v);
    p.y.push_back(y * (1 + rel * nz.normal()));
    p.err.push_back(rel * y);
  }
  return p;
}

std::vector<double> range(double a, double b, int n) {
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(a + (b - a) * i / (n - 1));
  return v;
}

// The synthetic data of the tests below, one function per law: each test and
// the error calibration over seeds draw from the same
Points power_law_data(Noise& nz) {
  return synth(
      range(0.005, 0.1, 12), [](double x) { return 900 * std::pow(x, 1.5); }, 0.05, nz);
}
Points threshold_data(Noise& nz) {
  Points p;
  for (double th : range(0.0, 0.11, 23)) {
    const double q = laws::power_law(th - 0.012, 2500, 1.5);
    const double err = 0.03 * q + 0.05;
    p.x.push_back(th);
    p.y.push_back(std::max(0.0, q + err * nz.normal()));
    p.err.push_back(err);
  }
  return p;
}
Points saturation_data(Noise& nz) {
  return synth(
      range(0.1, 4, 15), [](double s) { return laws::cover_saturation(s, 60, 0.9); }, 0.03, nz);
}
Points affine_data(Noise& nz, int n) {
  Points p;
  for (double x : range(0.015, 0.071, n)) {
    p.x.push_back(x);
    p.y.push_back(20 * x + 0.05 + 0.02 * nz.normal());
    p.err.push_back(0.02);
  }
  return p;
}
Points tool_cover_data(Noise& nz) {
  return synth(
      range(0.1, 3.0, 25), [](double s) { return laws::tool_cover(s, 5000, 2.7, 0.19); }, 0.05, nz);
}
constexpr double kTailSigma0 = 0.7;
Points cover_tail_data(Noise& nz) {
  return synth(
      range(0.2, 4, 20), [](double s) { return laws::cover_tail(s, 0.8, 4.65, kTailSigma0); }, 0.04,
      nz);
}

double value(const fit::Result& r, const std::string& name, double* err) {
  for (size_t i = 0; i < r.names.size(); ++i)
    if (r.names[i] == name) {
      *err = r.stderr_[i];
      return r.value[i];
    }
  ADD_FAILURE() << "no parameter " << name;
  return 0;
}

// within 3 standard errors of the truth; that the errors are the right size
// is Fits.StandardErrorsMatchTheScatterOverSeeds's (an error inflated tenfold
// would make this check weaker, and that one fail)
#define EXPECT_WITHIN_3_SIGMA(r, name, truth)                                          \
  do {                                                                                 \
    double e_;                                                                         \
    const double v_ = value(r, name, &e_);                                             \
    EXPECT_LT(std::fabs(v_ - (truth)), 3 * e_) << name << " = " << v_ << " +- " << e_; \
  } while (0)

}  // namespace

TEST(Fits, PowerLawRecoversExponentInLogLogSpace) {
  Noise nz(1);
  const fit::Result r = laws::fit_power_law(power_law_data(nz), "eq22_power_law", "synthetic");
  EXPECT_EQ(r.space, "log-log");
  EXPECT_WITHIN_3_SIGMA(r, "n", 1.5);
  EXPECT_WITHIN_3_SIGMA(r, "ln_a", std::log(900.0));
  EXPECT_EQ(r.dof, 10);
}

TEST(Fits, PowerLawStandardErrorsHaveTheRightCoverage) {
  // over many seeds, |n - 1.5| < 1 sigma about 68 % and < 2 sigma about 95 % of the time
  int in1 = 0, in2 = 0;
  const int trials = 400;
  for (int s = 0; s < trials; ++s) {
    Noise nz(100 + s);
    const Points p = synth(
        range(0.005, 0.1, 10), [](double x) { return 50 * std::pow(x, 1.5); }, 0.1, nz);
    const fit::Result r = laws::fit_power_law(p, "eq22_power_law", "coverage");
    double e;
    const double n = value(r, "n", &e);
    in1 += std::fabs(n - 1.5) < e;
    in2 += std::fabs(n - 1.5) < 2 * e;
  }
  // t distribution with 8 dof: 66 % and 92 %; binomial spread over 400 trials ~ 2.4 %
  EXPECT_NEAR(in1 / double(trials), 0.66, 0.07);
  EXPECT_NEAR(in2 / double(trials), 0.92, 0.04);
}

TEST(Fits, StandardErrorsMatchTheScatterOverSeeds) {
  // every law's fit on the synthetic data of the tests here, over 60 seeds:
  // the median reported standard error of each parameter must be within a
  // factor 2 of the RMS deviation of the estimates from the truth (a correct
  // error gives about 0.8-1.1 here, chi2-scaled with few degrees of freedom);
  // an error inflated or shrunk 2x is caught, 10x by far
  struct Case {
    const char* law;
    std::vector<std::pair<const char*, double>> truth;
    std::function<fit::Result(Noise&)> fit;
  };
  const std::vector<Case> cases = {
      {"eq22_power_law",
       {{"n", 1.5}, {"ln_a", std::log(900.0)}},
       [](Noise& nz) {
         return laws::fit_power_law(power_law_data(nz), "eq22_power_law", "scatter");
       }},
      {"eq23_cover_saturation",
       {{"Q_t", 60.0}, {"sigma0", 0.9}},
       [](Noise& nz) {
         return laws::fit_cover_saturation(saturation_data(nz), "eq23_cover_saturation", "scatter");
       }},
      {"eq24_sigma0_affine",
       {{"slope", 20.0}, {"intercept", 0.05}},
       [](Noise& nz) {
         return laws::fit_affine(affine_data(nz, 6), "eq24_sigma0_affine", "scatter");
       }},
      {"eq27_tool_cover",
       {{"p", 2.7}, {"gamma", 0.19}, {"Psi", 5000.0}},
       [](Noise& nz) {
         return laws::fit_tool_cover(tool_cover_data(nz), "eq27_tool_cover", "scatter");
       }},
      {"eq33_cover_tail",
       {{"phi_prime", 4.65}, {"ln_A", std::log(0.8)}},
       [](Noise& nz) {
         return laws::fit_cover_tail(cover_tail_data(nz), "eq33_cover_tail", kTailSigma0, 1.0,
                                     "scatter");
       }},
      {"threshold_power_law",
       {{"theta_c", 0.012}, {"n", 1.5}},
       [](Noise& nz) {
         return laws::fit_threshold(threshold_data(nz), "threshold_power_law", "scatter");
       }},
      {"threshold_power_law_n_1.5",
       {{"theta_c", 0.012}},
       [](Noise& nz) {
         const double n = 1.5;
         return laws::fit_threshold(threshold_data(nz), "threshold_power_law_n_1.5", "scatter", &n);
       }},
  };
  for (const Case& c : cases)
    for (const auto& [name, truth] : c.truth) {
      std::vector<double> errors;
      double sq = 0;
      const int seeds = 60;
      for (int k = 0; k < seeds; ++k) {
        Noise nz(1000 + k);
        const fit::Result r = c.fit(nz);
        double e;
        const double v = value(r, name, &e);
        sq += (v - truth) * (v - truth);
        errors.push_back(e);
      }
      std::sort(errors.begin(), errors.end());
      const double rms = std::sqrt(sq / seeds), median = errors[seeds / 2];
      EXPECT_GT(median, rms / 2) << c.law << " " << name << ": errors too small";
      EXPECT_LT(median, 2 * rms) << c.law << " " << name << ": errors too large";
      std::printf("%s %s: median stderr / rms deviation = %.2f\n", c.law, name, median / rms);
    }
}

TEST(Fits, ThresholdFitRecoversThetaCWithZeroFluxPoints) {
  Noise nz(2);
  const fit::Result r = laws::fit_threshold(threshold_data(nz), "threshold_power_law", "synthetic");
  EXPECT_WITHIN_3_SIGMA(r, "theta_c", 0.012);
  EXPECT_WITHIN_3_SIGMA(r, "n", 1.5);
}

// n held at 1.5: the law's name says so, n is no parameter, and on four points above onset
// (no zero-flux point), where a free n trades off against the threshold, Theta_c is found
// within its error and with an error smaller than the free fit's.
TEST(Fits, ThresholdFitWithTheExponentHeldFindsThetaCFromPointsAboveOnset) {
  Noise nz(2);
  laws::Points above;
  for (double th : {0.03, 0.04, 0.05, 0.065}) {
    const double q = laws::power_law(th - 0.012, 2500, 1.5), err = 0.05 * q;
    above.x.push_back(th);
    above.y.push_back(q + err * nz.normal());
    above.err.push_back(err);
  }
  const double n = 1.5;
  const fit::Result held = laws::fit_threshold(above, "threshold_power_law_n_1.5", "synthetic", &n);
  EXPECT_EQ(held.law, "threshold_power_law_n_1.5");
  EXPECT_EQ(held.names, (std::vector<std::string>{"a", "theta_c"}));
  EXPECT_WITHIN_3_SIGMA(held, "theta_c", 0.012);
  const fit::Result free = laws::fit_threshold(above, "threshold_power_law", "synthetic");
  double e_held, e_free;
  value(held, "theta_c", &e_held);
  value(free, "theta_c", &e_free);
  EXPECT_LT(e_held, e_free / 2) << "held " << e_held << ", free " << e_free;
}

TEST(Fits, CoverSaturationRecoversQtAndSigma0) {
  Noise nz(3);
  const fit::Result r =
      laws::fit_cover_saturation(saturation_data(nz), "eq23_cover_saturation", "synthetic");
  EXPECT_WITHIN_3_SIGMA(r, "Q_t", 60.0);
  EXPECT_WITHIN_3_SIGMA(r, "sigma0", 0.9);
}

TEST(Fits, AffineRecoversSlopeAndIntercept) {
  Noise nz(4);
  const fit::Result r = laws::fit_affine(affine_data(nz, 4), "eq24_sigma0_affine", "synthetic");
  EXPECT_WITHIN_3_SIGMA(r, "slope", 20.0);
  EXPECT_WITHIN_3_SIGMA(r, "intercept", 0.05);
}

TEST(Fits, ToolCoverRecoversTable2LikeParametersAndBeatsForcedP1) {
  Noise nz(5);
  const Points p = tool_cover_data(nz);
  const fit::Result r = laws::fit_tool_cover(p, "eq27_tool_cover", "synthetic");
  EXPECT_WITHIN_3_SIGMA(r, "p", 2.7);
  EXPECT_WITHIN_3_SIGMA(r, "gamma", 0.19);
  EXPECT_WITHIN_3_SIGMA(r, "Psi", 5000.0);
  const double one = 1;
  const fit::Result r1 = laws::fit_tool_cover(p, "eq27_tool_cover_p_fixed", "synthetic", &one);
  EXPECT_GT(r1.reduced_chi2(), 10 * r.reduced_chi2());
}

TEST(Fits, CoverTailRecoversPhiPrimeAboveSigmaOne) {
  Noise nz(6);
  const fit::Result r =
      laws::fit_cover_tail(cover_tail_data(nz), "eq33_cover_tail", kTailSigma0, 1.0, "synthetic");
  EXPECT_WITHIN_3_SIGMA(r, "phi_prime", 4.65);
  EXPECT_WITHIN_3_SIGMA(r, "ln_A", std::log(0.8));
  EXPECT_LT(r.n_points, 20);  // points at sigma <= 1 were left out
  EXPECT_FALSE(r.notes.empty());
}

TEST(Fits, MeyerPeterMullerMatchesItsFormula) {
  const laws::Scene s;
  // 8 rho_s sqrt(1.5 g d^3) (0.083 - 0.047)^1.5 with d = 0.1 m
  EXPECT_NEAR(laws::mpm(0.083, 0.047, s),
              8 * 2500 * std::sqrt(1.5 * 9.8 * 1e-3) * std::pow(0.036, 1.5), 1e-9);
  EXPECT_EQ(laws::mpm(0.04, 0.047, s), 0.0);
  EXPECT_GT(laws::mpm(0.04, 0.012, s), 0.0);
}

TEST(Fits, CoverFunctionErrorIsFiniteWhereNothingReachesTheBedrock) {
  // F = Φ_E / (g Q_s ex): error from both, in quadrature; at Φ_E = 0 the relative form is 0/0
  const double g = 9.8, ex = 0.05, q = 20, qe = 2, phi = 30, phie = 3;
  const double F = laws::cover_function(phi, q, ex, g);
  EXPECT_NEAR(laws::cover_function_err(phi, phie, q, qe, ex, g), F * std::hypot(0.1, 0.1), 1e-12);
  EXPECT_DOUBLE_EQ(laws::cover_function_err(0, 0.5, q, qe, ex, g), 0.5 / (g * q * ex));
  EXPECT_DOUBLE_EQ(laws::cover_function_err(0, 0, q, qe, ex, g), 0.0);
}

TEST(Fits, IncisionReproducesThePapersExample) {
  const laws::Rock rock;
  EXPECT_NEAR(laws::eps_v(rock), 4.9e8, 1.0);
  const double i = laws::incision_rate(40, rock);
  EXPECT_NEAR(i * laws::kSecondsPerYear, 2.58, 0.005);  // m/yr
  EXPECT_NEAR(i * 86400 * 1e3, 7.05, 0.005);            // mm/day
}

TEST(Fits, ComparisonModelsAndMillMapping) {
  EXPECT_DOUBLE_EQ(laws::linear_cover(0.25), 0.75);
  EXPECT_DOUBLE_EQ(laws::linear_cover(1.5), 0.0);
  EXPECT_DOUBLE_EQ(laws::exponential_cover(0.5, 2.0), std::exp(-1.0));
  EXPECT_NEAR(laws::mill_sigma(0.15, 2500, 0.0057, 0.2), 6 * 0.15 / (2500 * M_PI * 0.0057 * 0.04),
              1e-12);
}

// ---- hard cases ---------------------------------------------------------------

TEST(FitsHard, PowerLawJustAboveThresholdStillFitsOrFailsClearly) {
  Noise nz(7);
  const Points p = synth(
      range(1e-5, 2e-4, 8), [](double x) { return 900 * std::pow(x, 1.5); }, 0.05, nz);
  const fit::Result r = laws::fit_power_law(p, "eq22_power_law", "near-threshold");
  EXPECT_WITHIN_3_SIGMA(r, "n", 1.5);
}

TEST(FitsHard, AllZeroFluxIsReportedNotLogged) {
  Points p{{0.005, 0.01, 0.02}, {0, 0, 0}, {0.1, 0.1, 0.1}};
  try {
    laws::fit_power_law(p, "eq22_power_law", "sigma=0.1");
    FAIL() << "no exception";
  } catch (const fit::FitError& e) {
    const std::string w = e.what();
    EXPECT_NE(w.find("eq22_power_law [sigma=0.1]"), std::string::npos) << w;
    EXPECT_NE(w.find("only 0 points"), std::string::npos) << w;
  }
  EXPECT_THROW(laws::fit_threshold({{0.0, 0.01}, {0, 0}, {0, 0}}, "threshold_power_law", "s"),
               fit::FitError);
}

TEST(FitsHard, SingleSigmaPointCannotFitTwoParameters) {
  try {
    laws::fit_cover_saturation({{0.5}, {10}, {1}}, "eq23_cover_saturation", "theta=0.083");
    FAIL() << "no exception";
  } catch (const fit::FitError& e) {
    EXPECT_NE(std::string(e.what()).find("only 1 points for 2 parameters"), std::string::npos)
        << e.what();
  }
}

TEST(FitsHard, NaNInInputIsRejectedWithItsIndex) {
  Points p{{0.01, 0.02, 0.03}, {1, std::nan(""), 3}, {0.1, 0.1, 0.1}};
  try {
    laws::fit_affine(p, "eq24_sigma0_affine", "x");
    FAIL() << "no exception";
  } catch (const fit::FitError& e) {
    EXPECT_NE(std::string(e.what()).find("point 1 is not finite"), std::string::npos) << e.what();
  }
}

TEST(FitsHard, DuplicatedPointsGiveTheSameFit) {
  Noise nz(8);
  Points p = synth(
      range(0.005, 0.1, 8), [](double x) { return 900 * std::pow(x, 1.5); }, 0.05, nz);
  const fit::Result r = laws::fit_power_law(p, "eq22_power_law", "once");
  Points d = p;
  d.x.insert(d.x.end(), p.x.begin(), p.x.end());
  d.y.insert(d.y.end(), p.y.begin(), p.y.end());
  d.err.insert(d.err.end(), p.err.begin(), p.err.end());
  const fit::Result r2 = laws::fit_power_law(d, "eq22_power_law", "twice");
  EXPECT_NEAR(r2.value[1], r.value[1], 1e-8);
  EXPECT_LT(r2.stderr_[1], r.stderr_[1]);
}

TEST(FitsHard, DegenerateParametersAreReportedQuickly) {
  // every point at the same x: slope and intercept cannot be separated
  Points p{{0.05, 0.05, 0.05, 0.05}, {1.0, 1.1, 0.9, 1.05}, {0.1, 0.1, 0.1, 0.1}};
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_THROW(laws::fit_affine(p, "eq24_sigma0_affine", "degenerate"), fit::FitError);
  // and a nearly degenerate one: x spread by 1e-9
  Points q{
      {0.05, 0.05 + 1e-9, 0.05 + 2e-9, 0.05 + 3e-9}, {1.0, 1.1, 0.9, 1.05}, {0.1, 0.1, 0.1, 0.1}};
  try {
    laws::fit_affine(q, "eq24_sigma0_affine", "nearly");
    FAIL() << "no exception";
  } catch (const fit::FitError& e) {
    EXPECT_NE(std::string(e.what()).find("degenerate"), std::string::npos) << e.what();
  }
  EXPECT_LT(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(), 5.0);
}

// ---- the whole chain on a synthetic study ---------------------------------------

TEST(FitsChain, AnalyzeRecoversThresholdAndSigma0) {
  // Runs generated from Eqs. 23 and 27 with Theta_c = 0.012 and sigma0 = 0.6
  // for every Theta, so that Eq. 22 holds exactly at each sigma too (with
  // sigma0 = a (Theta - Theta_c), Eqs. 22 and 23 cannot both hold: the
  // threshold fit is then biased by about 0.0015; see README).
  Noise nz(9);
  analysis::Table t;
  for (double th : {0.0, 0.006, 0.010, 0.014, 0.027, 0.043, 0.061, 0.083, 0.11})
    for (double s : {0.1, 0.2, 0.3, 0.5, 0.7, 1.0, 1.5, 2.0, 2.5, 3.0, 4.0}) {
      analysis::Run r;
      r.file = "synthetic";
      r.theta = th;
      r.sigma = r.sigma_nominal = s;
      r.chi = 0.36;
      r.h_b = 0.04;
      const double ex = th - 0.012;
      const double qt = laws::power_law(ex, 3000, 1.5);
      const double q = ex > 0 ? laws::cover_saturation(s, qt, 0.6) : 0.0;
      r.q_s_err = 0.03 * q + 1e-3;
      r.q_s = std::max(0.0, q + r.q_s_err * nz.normal());
      const double phi = ex > 0 ? laws::tool_cover(s, 4000 * ex, 2.5, 0.2) : 0.0;
      r.phi_e_err = 0.04 * phi + 1e-3;
      r.phi_e = std::max(0.0, phi + r.phi_e_err * nz.normal());
      t.runs.push_back(r);
    }
  const analysis::Output o = analysis::analyze(t, {});
  const auto& fam = o.fits["families"][0];
  const double tc = fam["theta_c"]["value"], tce = fam["theta_c"]["stderr"];
  EXPECT_LT(std::fabs(tc - 0.012), 3 * tce) << tc << " +- " << tce;
  bool found = false;
  for (const auto& f : o.fits["fits"])
    if (f["law"] == "eq24_sigma0_affine" && f["ok"] == true) {
      found = true;
      const double a = f["parameters"]["slope"]["value"], ae = f["parameters"]["slope"]["stderr"];
      const double b = f["parameters"]["intercept"]["value"],
                   be = f["parameters"]["intercept"]["stderr"];
      EXPECT_LT(std::fabs(a), 3 * ae) << a << " +- " << ae;
      EXPECT_LT(std::fabs(b - 0.6), 3 * be) << b << " +- " << be;
    }
  EXPECT_TRUE(found);
  EXPECT_FALSE(o.tables.at("table2.dat").empty());
  EXPECT_NE(o.tables.at("runs.dat").find("# theta excess sigma"), std::string::npos);
}

// The fidelity table reads its numbers from the runs and the chain's fits:
// synthetic runs from Eq. 27 with p = 2.5, gamma = 0.2 (sigma_m = 0.5) and a
// threshold at 0.012 give them back, and the ratios and ranges are the runs'.
TEST(FitsChain, TheFidelityRowReadsTheRunsAndTheFits) {
  Noise nz(4);
  analysis::Table t;
  for (double th : {0.005, 0.015, 0.027, 0.043, 0.061, 0.083})
    for (double s : {0.1, 0.2, 0.3, 0.5, 0.6, 1.0, 2.0, 4.0}) {
      analysis::Run r;
      r.file = "synthetic";
      r.theta = th;
      r.sigma = r.sigma_nominal = s;
      r.chi = 0.36;
      r.h_b = 0.04;
      const double ex = th - 0.012;
      const double q = ex > 0 ? laws::cover_saturation(s, laws::power_law(ex, 3000, 1.5), 0.6) : 0;
      r.q_s_err = 0.02 * q + 1e-3;
      r.q_s = std::max(0.0, q + r.q_s_err * nz.normal());
      const double phi = ex > 0 ? laws::tool_cover(s, 4000 * ex, 2.5, 0.2) : 0.0;
      r.phi_e_err = 0.02 * phi + 1e-4;
      r.phi_e = std::max(0.0, phi + r.phi_e_err * nz.normal());
      r.drag_budget = s;  // stand-ins with known ranges
      r.shields_total = th * (1 + s);
      t.runs.push_back(r);
    }
  const analysis::FidelityRow row = analysis::fidelity_row("synthetic", t);
  EXPECT_LT(std::fabs(row.p - 2.5), 3 * row.p_err) << row.p << " +- " << row.p_err;
  EXPECT_LT(std::fabs(row.sigma_m - 0.5), 3 * row.sigma_m_err) << row.sigma_m;
  EXPECT_LT(std::fabs(row.theta_c_bedrock - 0.012), 0.004) << row.theta_c_bedrock;
  const auto at = [&](double th, double s) {
    for (const auto& r : t.runs)
      if (r.theta == th && r.sigma_nominal == s) return r;
    return analysis::Run{};
  };
  EXPECT_DOUBLE_EQ(row.q_ratio_083, at(0.083, 4.0).q_s / at(0.083, 1.0).q_s);
  EXPECT_DOUBLE_EQ(row.phi_e_083[0], at(0.083, 0.1).phi_e);
  EXPECT_DOUBLE_EQ(row.phi_e_061_06, at(0.061, 0.6).phi_e);
  EXPECT_DOUBLE_EQ(row.budget_min, 0.1);
  EXPECT_DOUBLE_EQ(row.budget_max, 4.0);
  EXPECT_DOUBLE_EQ(row.shields_total_max, 5.0);
  EXPECT_DOUBLE_EQ(row.shields_total_min, 1.1);
  EXPECT_NE(analysis::fidelity_markdown({row}).find("| synthetic |"), std::string::npos);
}

// Fits that mean something (analysis/lib/fit_domain.cpp): a converged fit outside its law's
// physical domain is marked invalid, and a check reads it as "invalid", never as a pass.
namespace {
nlohmann::json converged(const std::string& law, const nlohmann::json& pars) {
  return {{"law", law}, {"subset", "s"}, {"ok", true}, {"parameters", pars}};
}
nlohmann::json par(double v, double e) { return {{"value", v}, {"stderr", e}}; }
}  // namespace

TEST(FitDomain, EachRuleFiresAloneAndAValidFitPasses) {
  using analysis::domain_problems;
  const auto thr = [](double tc, double tce, double n) {
    return converged("threshold_power_law",
                     {{"a", par(3000, 5000)}, {"theta_c", par(tc, tce)}, {"n", par(n, 0.2)}});
  };
  // a good threshold fit, its prefactor poorly known (a scale: not judged)
  EXPECT_TRUE(domain_problems(thr(0.040, 0.002, 1.5), 0.05).empty());
  EXPECT_EQ(domain_problems(thr(-0.050, 0.002, 1.5), 0.05).size(), 1u);       // below still water
  EXPECT_EQ(domain_problems(thr(0.060, 0.002, 1.5), 0.05).size(), 1u);        // above the onset
  EXPECT_EQ(domain_problems(thr(0.040, 0.050, 1.5), 0.05).size(), 1u);        // error > value
  EXPECT_EQ(domain_problems(thr(0.040, 0.002, 4.2 + 1.0), 0.05).size(), 1u);  // n outside
  // below the range, and below 1 (the free fit's own rule): two problems
  EXPECT_EQ(domain_problems(thr(0.040, 0.002, 0.3), 0.05).size(), 2u);
  EXPECT_EQ(domain_problems(thr(0.040, 0.002, 0.8), 0.05).size(), 1u);  // n below 1 alone
  // the free fit's Theta_c within its error of a grid point: pinned there, not located
  auto on_grid = thr(0.0405, 0.002, 1.5);
  on_grid["grid"] = {0.035, 0.04, 0.045};
  EXPECT_EQ(domain_problems(on_grid, 0.05).size(), 1u);
  on_grid["parameters"]["theta_c"] = par(0.0425, 0.002);  // 0.0025 from each point: located
  EXPECT_TRUE(domain_problems(on_grid, 0.05).empty());
  // the held fit (n = 1.5 given) has neither rule
  auto held_on_grid = converged("threshold_power_law_n_1.5",
                                {{"a", par(3000, 5000)}, {"theta_c", par(0.0405, 0.002)}});
  held_on_grid["grid"] = {0.035, 0.04, 0.045};
  EXPECT_TRUE(domain_problems(held_on_grid, 0.05).empty());
  EXPECT_TRUE(domain_problems(thr(0.060, 0.002, 1.5)).empty());  // no onset known: no ceiling
  const auto tool = [](double p, double pe) {
    return converged("eq27_tool_cover",
                     {{"Psi", par(100, 500)}, {"p", par(p, pe)}, {"gamma", par(0.2, 0.05)}});
  };
  EXPECT_TRUE(domain_problems(tool(2.5, 0.4)).empty());
  EXPECT_EQ(domain_problems(tool(-0.9, 0.3)).size(), 1u);  // no tools effect
  EXPECT_EQ(domain_problems(tool(0.1, 3.0)).size(), 1u);   // p unknown
  EXPECT_EQ(domain_problems(converged("eq23_cover_saturation",
                                      {{"Q_t", par(20, 1)}, {"sigma0", par(0.5, 0.9)}}))
                .size(),
            1u);
  EXPECT_EQ(
      domain_problems(converged("eq22_power_law", {{"ln_a", par(0, 3)}, {"n", par(0.1, 0.01)}}))
          .size(),
      1u);  // ln_a = 0 +- 3 says nothing; n = 0.1 is no transport law
  EXPECT_TRUE(domain_problems({{"law", "eq22_power_law"}, {"ok", false}}).empty());
}

TEST(FitDomain, OnsetIsWhereEveryPointUpMoves) {
  // a settling pebble's flux at Theta = 0.005 is not the onset: 0.05 is
  const std::vector<double> th{0, 0.005, 0.01, 0.043, 0.05, 0.061, 0.083};
  const std::vector<double> q{0, 0.55, 0.06, 0.25, 1.09, 2.2, 4.7};
  const std::vector<double> qe{0.01, 0.03, 0.03, 0.18, 0.24, 0.17, 0.27};
  EXPECT_DOUBLE_EQ(analysis::onset_theta(th, q, qe), 0.05);
  EXPECT_TRUE(std::isnan(analysis::onset_theta({0.01, 0.02}, {1.0, 0.0}, {0.1, 0.1})));
}

TEST(FitDomain, TheChainMarksEveryFitAndTheCheckSaysInvalid) {
  // Eq. 27 data that fall with sigma from the first point: p < 0, outside the domain
  analysis::Table t;
  Noise nz(5);
  for (double th : {0.0, 0.02, 0.03, 0.04, 0.05, 0.06, 0.083})
    for (double s : {0.1, 0.3, 0.6, 1.0, 2.0, 4.0}) {
      analysis::Run r;
      r.file = "synthetic";
      r.theta = th;
      r.sigma = r.sigma_nominal = s;
      r.chi = 0.36;
      r.h_b = 0.04;
      const double ex = th - 0.012;
      const double q = ex > 0 ? laws::cover_saturation(s, laws::power_law(ex, 3000, 1.5), 0.6) : 0;
      r.q_s_err = 0.02 * q + 1e-3;
      r.q_s = std::max(0.0, q + r.q_s_err * nz.normal());
      const double phi = ex > 0 ? 4000 * ex * std::exp(-s / 0.4) : 0.0;
      r.phi_e_err = 0.02 * phi + 1e-4;
      r.phi_e = std::max(0.0, phi + r.phi_e_err * nz.normal());
      t.runs.push_back(r);
    }
  const analysis::Output o = analysis::analyze(t, {});
  int marked = 0, tool_invalid = 0;
  for (const auto& f : o.fits["fits"]) {
    if (!f["ok"].get<bool>()) continue;
    ++marked;
    EXPECT_TRUE(f.contains("domain")) << f["law"];
    if (f["law"] == "eq27_tool_cover" && f["domain"] == "invalid") ++tool_invalid;
  }
  EXPECT_GT(marked, 10);
  EXPECT_GT(tool_invalid, 3);
  EXPECT_EQ(o.fits["families"][0]["theta_c"]["domain"], "valid");
  const nlohmann::json bands = {
      {"items",
       {{{"id", "p"},
         {"study", "s"},
         {"fit", {{"law", "eq27_tool_cover"}, {"where", {{"theta", 0.083}}}}},
         {"parameter", "p"},
         {"band", {-100, 100}}},  // a band that any number passes
        {{"id", "theta_c"}, {"study", "s"}, {"family", "theta_c"}, {"band", {0.0, 0.03}}}}}};
  const auto rows = analysis::check_bands(bands, {{"s", o.fits}});
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].verdict, "invalid") << rows[0].detail;
  EXPECT_EQ(rows[1].verdict, "pass") << rows[1].detail;
  EXPECT_NE(analysis::report_markdown(rows, "t", "").find("1 invalid"), std::string::npos);
  EXPECT_FALSE(rows[0].known_invalid);
  nlohmann::json known = bands;
  known["items"][0]["known_invalid"] = true;  // a baseline made from an invalid fit says so
  EXPECT_TRUE(analysis::check_bands(known, {{"s", o.fits}})[0].known_invalid);
}

// The seed-ensemble guard's statistics (analysis/lib/ensemble.cpp).
TEST(Ensemble, WelchMatchesATextbookValueAndIdenticalSamplesGiveOne) {
  EXPECT_DOUBLE_EQ(analysis::welch_p(3.0, 0.5, 5, 3.0, 0.7, 5), 1.0);
  // t = 2 / sqrt(4/10 + 9/12) = 1.8650, Welch-Satterthwaite dof = 19.19: two-sided p = 0.0775
  EXPECT_NEAR(analysis::welch_p(20, 2, 10, 22, 3, 12), 0.0775, 0.0010);
}

TEST(Ensemble, WelchFalseAlarmRateIsAlphaForNormalSamples) {
  // two 5-value samples of one normal law: p < alpha in a fraction alpha of the trials
  Noise nz(7);
  const int trials = 4000;
  int below5 = 0, below1 = 0;
  for (int t = 0; t < trials; ++t) {
    double m[2], s[2];
    for (int k = 0; k < 2; ++k) {
      double x[5], sum = 0, ss = 0;
      for (double& v : x) sum += (v = 10 + nz.normal());
      m[k] = sum / 5;
      for (double v : x) ss += (v - m[k]) * (v - m[k]);
      s[k] = std::sqrt(ss / 4);
    }
    const double p = analysis::welch_p(m[0], s[0], 5, m[1], s[1], 5);
    below5 += p < 0.05;
    below1 += p < 0.01;
  }
  // Welch is slightly conservative at equal n; binomial spread 0.34 % and 0.16 %
  EXPECT_NEAR(below5 / double(trials), 0.05, 0.012);
  EXPECT_NEAR(below1 / double(trials), 0.01, 0.006);
}

TEST(Ensemble, ShiftedMeanFailsAndUnsteadyQuantitiesAreListedUnguarded) {
  using nlohmann::json;
  auto quantity = [](std::vector<double> v) {
    double m = 0, ss = 0;
    for (double x : v) m += x;
    m /= v.size();
    for (double x : v) ss += (x - m) * (x - m);
    return json{{"values", v},   {"mean", m},       {"sd", std::sqrt(ss / (v.size() - 1))},
                {"n", v.size()}, {"guarded", true}, {"why", ""}};
  };
  json base = {{"quantities",
                {{"a", quantity({1.00, 1.02, 0.98, 1.01, 0.99})},
                 {"b", quantity({2.0, 2.1, 1.9, 2.05, 1.95})}}}};
  base["quantities"]["c"] = {{"guarded", false}, {"why", "spread over seeds 80 % of the mean"}};
  json same = base, moved = base;
  moved["quantities"]["a"] = quantity({1.10, 1.12, 1.08, 1.11, 1.09});  // +10 %, 14 sd of the mean
  const auto c0 = analysis::compare_ensembles(base, same, 0.01);
  EXPECT_EQ(c0.guarded, 2);
  EXPECT_EQ(c0.failed, 0);
  EXPECT_DOUBLE_EQ(c0.per_test_alpha, 0.005);
  const auto c1 = analysis::compare_ensembles(base, moved, 0.01);
  EXPECT_EQ(c1.failed, 1);
  EXPECT_NE(c1.markdown.find("`c`: spread over seeds 80 %"), std::string::npos);
  moved["quantities"].erase("b");  // a guarded quantity the new ensemble could not fit
  EXPECT_EQ(analysis::compare_ensembles(base, moved, 0.01).failed, 2);
}

TEST(Ensemble, DetectableShiftIsWhereWelchReachesAlphaAndPowerRaisesIt) {
  // equal spreads and sizes: the shift caught half the time puts Welch's p exactly at alpha / m
  const double sd = 0.3, alpha = 0.01;
  const int n = 5, m = 20;
  const double d50 = analysis::detectable_shift(sd, n, m, alpha, 0.5);
  EXPECT_NEAR(analysis::welch_p(1.0, sd, n, 1.0 + d50, sd, n), alpha / m, 1e-9);
  // closed form: t_{1 - 0.05/2, 8} = 2.3060 at one quantity, alpha 0.05
  EXPECT_NEAR(analysis::detectable_shift(1.0, 5, 1, 0.05, 0.5), 2.3060 * std::sqrt(0.4), 1e-3);
  // 9 times in 10 needs more; more seeds need less
  EXPECT_GT(analysis::detectable_shift(sd, n, m, alpha, 0.9), d50);
  EXPECT_LT(analysis::detectable_shift(sd, 2 * n, m, alpha, 0.5), d50);
}

TEST(Ensemble, BaselinesOfAnotherPhysicsAreRefusedAndTheGuardTableCounts) {
  using nlohmann::json;
  json q = {{"values", {1.0, 1.1, 0.9}}, {"mean", 1.0}, {"sd", 0.1}, {"n", 3},
            {"guarded", true},           {"why", ""}};
  json base = {
      {"engine_physics", "aaaaaaaaaaaa"}, {"seeds", {1, 2, 3}}, {"quantities", {{"x", q}}}};
  json now = base;
  EXPECT_NO_THROW(analysis::compare_ensembles(base, now, 0.01));
  now["engine_physics"] = "bbbbbbbbbbbb";
  EXPECT_THROW(analysis::compare_ensembles(base, now, 0.01), std::invalid_argument);
  // the generated guard table counts what is guarded
  const std::string md = analysis::guard_markdown(base, 0.01);
  EXPECT_NE(md.find("holds 1 quantities and guards 1: 1 of its 1 fitted values"),
            std::string::npos);
  EXPECT_NE(md.find("| `x` | 1 ± 0.1 |"), std::string::npos);
}
