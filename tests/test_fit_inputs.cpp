// The points each fit of the chain takes (analysis/lib/analyze.cpp), law by law, against a
// hand-made record: 29 fake runs of one family whose values are chosen so that which runs each
// fit must take, and in which space with which standard errors, is known by hand. Each fit of
// the fits document is redone here on the points listed by hand (the linear laws in closed
// form, the others with the GSL wrapper on a curve written here) and must agree in its number
// of points, parameters, errors and chi2: a point dropped, added or weighted otherwise moves
// them far beyond the tolerances. The fits document records no points, only n_points; that and
// the fitted numbers are what is observed (no accessor was added to the chain).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "lib/analyze.hpp"
#include "lib/fit.hpp"

using nlohmann::json;

namespace {

// ---- the record ---------------------------------------------------------------------------
//
// Theta_c is held at 0.02 (Options::theta_c) for the laws downstream of it, so that every
// excess is known exactly: 0.03, 0.045 and 0.065 move (excess 0.01, 0.025, 0.045), 0.02 is at
// the threshold (excess 0: below for every law) and the rest below.
//  - sigma 0.3 and 1 carry the threshold fits (8 Theta each; every other sigma has 3 or fewer,
//    too few for one). At 0.3 the flux is sustained (Q_s > 3 errors) from 0.008 up: the 4th
//    sustained point is 0.03, so the fit takes Theta 0 ... 0.03 (6 points) and the onset is
//    0.008. At 1 a settling pebble moves at 0.005, then nothing until 0.02: sustained at 0.005,
//    0.02, 0.03, 0.045, so the fit takes Theta 0 ... 0.045 (7 points); the first sustained Theta
//    is 0.005 but the onset is 0.02.
//  - sigma 0.1 has one run (Theta 0.03) with Q_s = Phi_E = 0: its Eq. 22 and 25 fits have no
//    point; it joins Eq. 23 at Theta 0.03 (linear space: a zero counts) but neither Eq. 27
//    (Phi_E not positive) nor Eq. 32's F (Q_s not positive).
//  - the realised sigma differs from the nominal one (0.298 for 0.3, 1.003 for 1, ...): the laws
//    in sigma take the realised one, so 1.003 is above Eq. 33's lower bound 1 while a nominal 1
//    would not be.
constexpr double kThetaC = 0.02;
constexpr double kSigmaMin = 1.0;  // Options::tail_sigma_min
constexpr double kG = 9.8;         // Run::g
const std::string kFam = "chi=0.36,h_b=0.04";

struct Row {
  double theta, sigma_nominal, sigma, q_s, q_s_err, phi_e, phi_e_err;
};
const std::vector<Row> kRecord = {
    // the threshold groups below and at Theta_c
    {0.0, 0.3, 0.298, 0, 0, 0, 0.1},
    {0.005, 0.3, 0.298, 0, 0, 0, 0.1},
    {0.008, 0.3, 0.298, 0.012, 0.003, 0.5, 0.2},
    {0.015, 0.3, 0.298, 0.04, 0.012, 3, 0.5},
    {0.02, 0.3, 0.298, 0.6, 0.03, 20, 1.5},
    {0.0, 1, 1.003, 0, 0, 0, 0.1},
    {0.005, 1, 1.003, 0.25, 0.04, 2, 0.3},
    {0.008, 1, 1.003, 0, 0.005, 0, 0.1},
    {0.015, 1, 1.003, 0.03, 0.015, 1, 0.4},
    {0.02, 1, 1.003, 1.2, 0.05, 8, 0.6},
    // above Theta_c: every sigma
    {0.03, 0.1, 0.1, 0, 0.5, 0, 0.002},
    {0.03, 0.3, 0.298, 2.16, 0.063, 185, 5.7},
    {0.03, 0.6, 0.604, 3.43, 0.11, 246, 7.3},
    {0.03, 1, 1.003, 4.68, 0.15, 120, 3.7},
    {0.03, 1.5, 1.497, 5.33, 0.14, 30.7, 0.92},
    {0.03, 2, 2.006, 5.89, 0.16, 5.57, 0.17},
    {0.03, 3, 2.991, 5.81, 0.18, 0.123, 0.0079},
    {0.045, 0.3, 0.298, 5.77, 0.15, 370, 11},
    {0.045, 0.6, 0.604, 9.34, 0.26, 463, 14},
    {0.045, 1, 1.003, 12.6, 0.34, 242, 7.1},
    {0.045, 1.5, 1.497, 14.7, 0.37, 57.9, 1.8},
    {0.045, 2, 2.006, 15.1, 0.41, 10.6, 0.32},
    {0.045, 3, 2.991, 16.2, 0.43, 0.243, 0.012},
    {0.065, 0.3, 0.298, 11.9, 0.31, 617, 18},
    {0.065, 0.6, 0.604, 20.3, 0.52, 792, 23},
    {0.065, 1, 1.003, 25.9, 0.69, 381, 12},
    {0.065, 1.5, 1.497, 30.6, 0.77, 98.1, 2.9},
    {0.065, 2, 2.006, 31.9, 0.83, 17.2, 0.52},
    {0.065, 3, 2.991, 34.5, 0.88, 0.432, 0.016},
};
const std::vector<double> kMoving = {0.03, 0.045, 0.065};  // the Theta above Theta_c
const std::vector<double> kSigmas = {0.1, 0.3, 0.6, 1, 1.5, 2, 3};

analysis::Table record() {
  analysis::Table t;
  for (const Row& w : kRecord) {
    analysis::Run r;
    r.file = "fake";
    r.theta = w.theta;
    r.sigma_nominal = w.sigma_nominal;
    r.sigma = w.sigma;
    r.q_s = w.q_s;
    r.q_s_err = w.q_s_err;
    r.phi_e = w.phi_e;
    r.phi_e_err = w.phi_e_err;
    r.cover = 0.1 * w.sigma;
    r.cover_err = 0.01;
    r.chi = 0.36;
    r.h_b = 0.04;
    r.g = kG;
    t.runs.push_back(r);
  }
  return t;
}

// the chain on the record, Theta_c held (the laws downstream) and fitted (the threshold)
const analysis::Output& held() {
  static const analysis::Output o = [] {
    analysis::Options opt;
    opt.theta_c = kThetaC;
    return analysis::analyze(record(), opt);
  }();
  return o;
}
const analysis::Output& fitted() {
  static const analysis::Output o = analysis::analyze(record(), {});
  return o;
}

const Row& at(double theta, double sigma_nominal) {
  for (const Row& w : kRecord)
    if (w.theta == theta && w.sigma_nominal == sigma_nominal) return w;
  throw std::logic_error("no run at Theta " + std::to_string(theta) + ", sigma " +
                         std::to_string(sigma_nominal));
}

std::string sub_sigma(const std::string& s) { return kFam + ",sigma=" + s; }
std::string sub_theta(const std::string& t) { return kFam + ",theta=" + t; }

// the one fit of the document with this law and subset
json fit_of(const analysis::Output& o, const std::string& law, const std::string& subset) {
  json found;
  int n = 0;
  for (const auto& f : o.fits["fits"])
    if (f["law"] == law && f["subset"] == subset) {
      found = f;
      ++n;
    }
  EXPECT_EQ(n, 1) << law << " [" << subset << "]";
  return found;
}

// ---- the fits redone on the points listed by hand -----------------------------------------

struct Pts {
  std::vector<double> x, y, s;  // in the fit's space; s: the standard error of y there
  void add(double xv, double yv, double sv) {
    x.push_back(xv);
    y.push_back(yv);
    s.push_back(sv);
  }
};

struct Expected {
  std::vector<std::string> names;
  std::vector<double> value, err;
  std::vector<std::vector<double>> cov;
  double chi2 = 0;
  int n = 0, dof = 0;
  double par(const std::string& name, double* e = nullptr) const {
    for (size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) {
        if (e) *e = err[i];
        return value[i];
      }
    throw std::logic_error("no parameter " + name);
  }
};

// the covariance (J^T W J)^-1 scaled by chi2/dof when dof > 0, as fit.hpp documents
void scale_errors(Expected& e) {
  const double scale = e.dof > 0 ? e.chi2 / e.dof : 1.0;
  e.err.resize(e.value.size());
  for (size_t a = 0; a < e.value.size(); ++a) {
    for (auto& v : e.cov[a]) v *= scale;
    e.err[a] = std::sqrt(e.cov[a][a]);
  }
}

// weighted linear least squares y = sum_k p_k basis_k(x), in closed form (Gauss-Jordan on the
// normal equations): no GSL
Expected linear_fit(const Pts& p, const std::vector<std::function<double(double)>>& basis,
                    const std::vector<std::string>& names) {
  const size_t k = basis.size(), n = p.x.size();
  std::vector<std::vector<double>> a(k, std::vector<double>(2 * k, 0.0));
  std::vector<double> b(k, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const double w = 1 / (p.s[i] * p.s[i]);
    for (size_t r = 0; r < k; ++r) {
      b[r] += w * basis[r](p.x[i]) * p.y[i];
      for (size_t c = 0; c < k; ++c) a[r][c] += w * basis[r](p.x[i]) * basis[c](p.x[i]);
    }
  }
  for (size_t r = 0; r < k; ++r) a[r][k + r] = 1;
  for (size_t c = 0; c < k; ++c) {  // invert [A | I] -> [I | A^-1]
    const double piv = a[c][c];
    for (auto& v : a[c]) v /= piv;
    for (size_t r = 0; r < k; ++r)
      if (r != c) {
        const double f = a[r][c];
        for (size_t j = 0; j < 2 * k; ++j) a[r][j] -= f * a[c][j];
      }
  }
  Expected e;
  e.names = names;
  e.n = static_cast<int>(n);
  e.dof = static_cast<int>(n - k);
  e.cov.assign(k, std::vector<double>(k));
  e.value.assign(k, 0.0);
  for (size_t r = 0; r < k; ++r)
    for (size_t c = 0; c < k; ++c) {
      e.cov[r][c] = a[r][k + c];
      e.value[r] += a[r][k + c] * b[c];
    }
  for (size_t i = 0; i < n; ++i) {
    double m = 0;
    for (size_t r = 0; r < k; ++r) m += e.value[r] * basis[r](p.x[i]);
    e.chi2 += std::pow((p.y[i] - m) / p.s[i], 2);
  }
  scale_errors(e);
  return e;
}

Expected line(const Pts& p, const std::string& a, const std::string& b) {
  return linear_fit(p, {[](double) { return 1.0; }, [](double x) { return x; }}, {a, b});
}

// a nonlinear law: the GSL wrapper on the points and a curve written here
Expected nonlinear_fit(const Pts& p, const fit::Curve& curve, const std::vector<double>& start,
                       const std::vector<std::string>& names) {
  fit::Problem pb;
  pb.law = "by hand";
  pb.x = p.x;
  pb.y = p.y;
  pb.err = p.s;
  pb.start = start;
  pb.names = names;
  pb.curve = curve;
  const fit::Result r = fit::solve(pb);
  Expected e;
  e.names = names;
  e.value = r.value;
  e.err = r.stderr_;
  e.cov = r.covariance;
  e.chi2 = r.chi2;
  e.n = r.n_points;
  e.dof = r.dof;
  return e;
}

// the chain's fit against the one redone here: a point more or less changes n_points, another
// weight or value moves the parameters and chi2 by far more than these tolerances
void expect_fit(const json& f, const Expected& e, const std::string& domain) {
  const std::string what = f.value("law", "?") + " [" + f.value("subset", "?") + "]";
  ASSERT_TRUE(f.value("ok", false)) << what << ": " << f.dump();
  EXPECT_EQ(f["n_points"].get<int>(), e.n) << what;
  EXPECT_EQ(f["dof"].get<int>(), e.dof) << what;
  EXPECT_EQ(f["parameter_order"].get<std::vector<std::string>>(), e.names) << what;
  EXPECT_NEAR(f["chi2"].get<double>(), e.chi2, 1e-5 * e.chi2 + 1e-9) << what;
  for (size_t i = 0; i < e.names.size(); ++i) {
    const json& p = f["parameters"][e.names[i]];
    EXPECT_NEAR(p["value"].get<double>(), e.value[i], 1e-6 * std::fabs(e.value[i]) + 1e-12)
        << what << " " << e.names[i];
    EXPECT_NEAR(p["stderr"].get<double>(), e.err[i], 1e-4 * e.err[i]) << what << " " << e.names[i];
  }
  EXPECT_EQ(f.value("domain", ""), domain) << what << ": " << f.dump();
}

std::vector<std::string> notes(const json& f) {
  return f.value("notes", std::vector<std::string>{});
}

// Eq. 22 / 25 at one sigma: the runs at these Theta, x = ln(Theta - Theta_c), y = ln Q,
// error of ln Q = err / Q
Pts power_law_points(double sigma_nominal, const std::vector<double>& thetas, bool energy) {
  Pts p;
  for (double th : thetas) {
    const Row& w = at(th, sigma_nominal);
    const double y = energy ? w.phi_e : w.q_s, s = energy ? w.phi_e_err : w.q_s_err;
    p.add(std::log(th - kThetaC), std::log(y), s / y);
  }
  return p;
}

// Eq. 23 at one Theta in linear space: x = the realised sigma
Expected eq23(double theta, const std::vector<double>& sigmas) {
  Pts p;
  double qmax = 0;
  for (double s : sigmas) {
    const Row& w = at(theta, s);
    p.add(w.sigma, w.q_s, w.q_s_err);
    qmax = std::max(qmax, w.q_s);
  }
  return nonlinear_fit(
      p, [](double x, const std::vector<double>& c) { return c[0] * (1 - std::exp(-x / c[1])); },
      {qmax, 0.7}, {"Q_t", "sigma0"});
}
const std::vector<double> kEq23Sigmas[3] = {
    {0.1, 0.3, 0.6, 1, 1.5, 2, 3}, {0.3, 0.6, 1, 1.5, 2, 3}, {0.3, 0.6, 1, 1.5, 2, 3}};

// Eq. 25 at one sigma: Phi_E at the three Theta above the threshold
Expected eq25(double s) { return line(power_law_points(s, kMoving, true), "ln_a", "n"); }

// the threshold at one sigma in linear space: x = Theta, y = Q_s, every error floored at 1 % of
// the largest flux among the points (the zero-flux points have a zero error)
Pts threshold_points(double sigma_nominal, const std::vector<double>& thetas) {
  double ymax = 0;
  for (double th : thetas) ymax = std::max(ymax, at(th, sigma_nominal).q_s);
  Pts p;
  for (double th : thetas) {
    const Row& w = at(th, sigma_nominal);
    p.add(th, w.q_s, std::max(w.q_s_err, 0.01 * ymax));
  }
  return p;
}
const std::vector<double> kThreshold03 = {0, 0.005, 0.008, 0.015, 0.02, 0.03};
const std::vector<double> kThreshold1 = {0, 0.005, 0.008, 0.015, 0.02, 0.03, 0.045};

double power(double x, double a, double n) { return x > 0 ? a * std::pow(x, n) : 0.0; }

Expected threshold_free(double s, const std::vector<double>& thetas) {
  return nonlinear_fit(
      threshold_points(s, thetas),
      [](double x, const std::vector<double>& c) { return power(x - c[1], c[0], c[2]); },
      {1500, 0.013, 1.5}, {"a", "theta_c", "n"});
}
Expected threshold_held(double s, const std::vector<double>& thetas) {
  return nonlinear_fit(
      threshold_points(s, thetas),
      [](double x, const std::vector<double>& c) { return power(x - c[1], c[0], 1.5); },
      {1500, 0.013}, {"a", "theta_c"});
}

}  // namespace

// ---- the inventory --------------------------------------------------------------------------

// Every fit the chain makes on the record, and no other: a threshold fit only where a sigma has
// 4 or more Theta (0.3 and 1), a failed fit where a law has no point (sigma 0.1), the laws in
// sigma only above Theta_c (0.02 itself is at the threshold: none there).
TEST(FitInputs, TheChainFitsTheseLawsOnTheseSubsetsAndNoOther) {
  std::vector<std::string> want;
  auto add = [&](const std::string& law, const std::string& sub, bool ok) {
    want.push_back(law + " [" + sub + "] " + (ok ? "ok" : "failed"));
  };
  for (const char* s : {"0.3", "1"}) {
    add("threshold_power_law", sub_sigma(s), true);
    add("threshold_power_law_n_1.5", sub_sigma(s), true);
  }
  for (const char* s : {"0.1", "0.3", "0.6", "1", "1.5", "2", "3"}) {
    add("eq22_power_law", sub_sigma(s), std::string(s) != "0.1");
    add("eq25_power_law", sub_sigma(s), std::string(s) != "0.1");
  }
  add("eq25_m_linear_in_sigma", kFam, true);
  for (const char* t : {"0.03", "0.045", "0.065"})
    for (const char* law :
         {"eq23_cover_saturation", "eq27_tool_cover", "eq27_tool_cover_p_fixed", "eq33_cover_tail"})
      add(law, sub_theta(t), true);
  for (const char* law : {"eq24_sigma0_affine", "fig8_qt_power_law", "fig8_qt_power_law_beta_1.5",
                          "fig11_max_phi_e_affine"})
    add(law, kFam, true);
  std::vector<std::string> got;
  for (const auto& f : held().fits["fits"])
    got.push_back(f["law"].get<std::string>() + " [" + f["subset"].get<std::string>() + "] " +
                  (f["ok"].get<bool>() ? "ok" : "failed"));
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, want);
  EXPECT_EQ(held().fits["failures"].get<int>(), 2);  // Eqs. 22 and 25 at sigma 0.1
  EXPECT_NE(fit_of(held(), "eq22_power_law", sub_sigma("0.1"))["problem"].get<std::string>().find(
                "only 0 points"),
            std::string::npos);
}

// ---- the threshold of motion -----------------------------------------------------------------

// The onset selection per sigma: the points up to the 4th sustained one (zeros included), the
// first sustained Theta and the onset (from which every point up moves) recorded beside.
TEST(FitInputs, ThresholdTakesTheZerosAndThePointsUpToTheFourthSustained) {
  const json& per = held().fits["families"][0]["theta_c"]["per_sigma"];
  ASSERT_EQ(per.size(), kSigmas.size());
  const std::vector<int> runs = {1, 8, 3, 8, 3, 3, 3};
  for (size_t i = 0; i < per.size(); ++i) {
    EXPECT_DOUBLE_EQ(per[i]["sigma"].get<double>(), kSigmas[i]);
    EXPECT_EQ(per[i]["points"].get<int>(), runs[i]) << kSigmas[i];
    // too few Theta for a threshold: neither an onset nor a fit
    EXPECT_EQ(per[i].contains("onset_theta"), runs[i] >= 4) << kSigmas[i];
    EXPECT_EQ(per[i].contains("theta_c"), runs[i] >= 4) << kSigmas[i];
  }
  // sigma 0.3: sustained from 0.008 (0.012 > 3 x 0.003); sigma 1: the settling pebble at 0.005
  // is the first sustained Theta, the onset is 0.02; sigma 0.6 ... 3 move from 0.03
  EXPECT_EQ(per[0]["first_sustained_theta"], nullptr);
  EXPECT_DOUBLE_EQ(per[1]["first_sustained_theta"].get<double>(), 0.008);
  EXPECT_DOUBLE_EQ(per[1]["onset_theta"].get<double>(), 0.008);
  EXPECT_DOUBLE_EQ(per[3]["first_sustained_theta"].get<double>(), 0.005);
  EXPECT_DOUBLE_EQ(per[3]["onset_theta"].get<double>(), 0.02);
  for (int i : {2, 4, 5, 6}) EXPECT_DOUBLE_EQ(per[i]["first_sustained_theta"].get<double>(), 0.03);

  // sigma 0.3: the fitted threshold (about 0.014) lies above this sigma's onset 0.008: invalid,
  // and named so against 0.008 (the onset, not the first sustained Theta nor the family's)
  const json f03 = fit_of(held(), "threshold_power_law", sub_sigma("0.3"));
  expect_fit(f03, threshold_free(0.3, kThreshold03), "invalid");
  const auto problems = f03.value("domain_problems", std::vector<std::string>{});
  ASSERT_EQ(problems.size(), 1u) << f03.dump();
  EXPECT_NE(problems[0].find("above the smallest moving Theta 0.008"), std::string::npos)
      << problems[0];
  // sigma 1: about 0.0138, below the onset 0.02 but above the settling pebble's 0.005: valid
  const json f1 = fit_of(held(), "threshold_power_law", sub_sigma("1"));
  const Expected e1 = threshold_free(1, kThreshold1);
  expect_fit(f1, e1, "valid");
  EXPECT_GT(e1.par("theta_c"), 0.005);
  EXPECT_LT(e1.par("theta_c"), 0.02);
  // what the chain keeps of each: its value and error
  EXPECT_DOUBLE_EQ(per[1]["theta_c"].get<double>(),
                   f03["parameters"]["theta_c"]["value"].get<double>());
  EXPECT_DOUBLE_EQ(per[3]["theta_c_err"].get<double>(),
                   f1["parameters"]["theta_c"]["stderr"].get<double>());
}

TEST(FitInputs, ThresholdWithNHeldAt1p5TakesTheSamePoints) {
  const json f03 = fit_of(held(), "threshold_power_law_n_1.5", sub_sigma("0.3"));
  const Expected e03 = threshold_held(0.3, kThreshold03);
  expect_fit(f03, e03, "invalid");  // above the onset 0.008 too
  EXPECT_GT(e03.par("theta_c"), 0.008);
  expect_fit(fit_of(held(), "threshold_power_law_n_1.5", sub_sigma("1")),
             threshold_held(1, kThreshold1), "valid");
}

// The family's Theta_c: of the fits of sigma 0.3 and 1 (the only ones), sigma 0.3's lies above
// its onset 0.008 (invalid), so only sigma 1's enters: its value and error, no scatter; judged
// against the family's onset, the largest of the two (0.02).
TEST(FitInputs, CombinedThresholdTakesTheValidFittedSigmasOnly) {
  double eb;
  const double b = threshold_free(1, kThreshold1).par("theta_c", &eb);
  const json& tc = fitted().fits["families"][0]["theta_c"];
  EXPECT_EQ(tc["per_sigma"][1]["domain"], "invalid");
  EXPECT_EQ(tc["per_sigma"][3]["domain"], "valid");
  EXPECT_NEAR(tc["value"].get<double>(), b, 1e-7);
  EXPECT_NEAR(tc["combined_error_formal"].get<double>(), eb, 1e-4 * eb);
  EXPECT_EQ(tc["combined_error_scatter"].get<double>(), 0.0);
  EXPECT_NEAR(tc["stderr"].get<double>(), eb, 1e-4 * eb);
  EXPECT_EQ(tc["domain"], "valid");  // 0 < b < 0.02, and known better than its size
  // held: the given value, errorless, and the fitted sigmas reported beside
  const json& tch = held().fits["families"][0]["theta_c"];
  EXPECT_EQ(tch["value"].get<double>(), kThetaC);
  EXPECT_EQ(tch["stderr"].get<double>(), 0.0);
  EXPECT_FALSE(tch.contains("domain"));
  EXPECT_NEAR(tch["combined_error_formal"].get<double>(), eb, 1e-4 * eb);
}

// ---- the laws in Theta ---------------------------------------------------------------------

// Eq. 22 at each sigma: Q_s at the three Theta above Theta_c in log-log space; at sigma 0.3 and
// 1 the five Theta at or below it are left out and counted in a note; at 0.1 nothing is left.
TEST(FitInputs, Eq22TakesTheFluxAboveTheThresholdInLogLog) {
  const std::vector<double> sig = {0.3, 0.6, 1.0, 1.5, 2.0, 3.0};
  const std::vector<std::string> names = {"0.3", "0.6", "1", "1.5", "2", "3"};
  for (size_t i = 0; i < sig.size(); ++i) {
    const double s = sig[i];
    const std::string sub = sub_sigma(names[i]);
    const json f = fit_of(held(), "eq22_power_law", sub);
    expect_fit(f, line(power_law_points(s, kMoving, false), "ln_a", "n"), "valid");
    EXPECT_EQ(f["space"], "log-log");
    if (s == 0.3 || s == 1) {
      EXPECT_EQ(notes(f), std::vector<std::string>{
                              "5 point(s) excluded: at or below the threshold (log of Theta - "
                              "Theta_c <= 0)"});
    } else {
      EXPECT_TRUE(notes(f).empty()) << sub;
    }
  }
}

// Eq. 25 the same with Phi_E; then m(sigma): each converged exponent at its nominal sigma,
// weighted by its error (an m that does not change with sigma: the slope is smaller than its
// error, flagged invalid)
TEST(FitInputs, Eq25TakesTheEnergyAboveTheThresholdAndMOfSigmaEachExponent) {
  const std::vector<double> sig = {0.3, 0.6, 1.0, 1.5, 2.0, 3.0};
  const std::vector<std::string> names = {"0.3", "0.6", "1", "1.5", "2", "3"};
  Pts m;
  for (size_t i = 0; i < sig.size(); ++i) {
    const Expected e = eq25(sig[i]);
    expect_fit(fit_of(held(), "eq25_power_law", sub_sigma(names[i])), e, "valid");
    double me;
    const double mv = e.par("n", &me);
    m.add(sig[i], mv, me);
  }
  const json f = fit_of(held(), "eq25_m_linear_in_sigma", kFam);
  expect_fit(f, line(m, "intercept", "slope"), "invalid");
  ASSERT_TRUE(f.contains("domain_problems"));
  EXPECT_NE(f["domain_problems"][0].get<std::string>().find("slope's error"), std::string::npos);
}

// ---- the laws in sigma ---------------------------------------------------------------------

// Eq. 23 at each Theta above Theta_c: Q_s against the realised sigma in linear space, every run
// of that Theta (at 0.03 the zero flux of sigma 0.1 too).
TEST(FitInputs, Eq23TakesEveryRunOfItsThetaAtItsRealisedSigma) {
  const char* names[3] = {"0.03", "0.045", "0.065"};
  for (int i = 0; i < 3; ++i) {
    const json f = fit_of(held(), "eq23_cover_saturation", sub_theta(names[i]));
    expect_fit(f, eq23(kMoving[i], kEq23Sigmas[i]), "valid");
    EXPECT_EQ(f["space"], "linear");
  }
}

// Eq. 27 at each Theta, free p and p = 1: Phi_E against the realised sigma in linear space,
// where Phi_E > 0 (the run at sigma 0.1 left out, in a note)
TEST(FitInputs, Eq27TakesThePositiveEnergyOfItsTheta) {
  const char* names[3] = {"0.03", "0.045", "0.065"};
  for (int i = 0; i < 3; ++i) {
    Pts p;
    for (double s : {0.3, 0.6, 1.0, 1.5, 2.0, 3.0}) {
      const Row& w = at(kMoving[i], s);
      p.add(w.sigma, w.phi_e, w.phi_e_err);
    }
    const Expected free_p = nonlinear_fit(p,
                                          [](double x, const std::vector<double>& c) {
                                            return c[0] * std::pow(x, c[1]) * std::exp(-x / c[2]);
                                          },
                                          {2e4, 2.4, 0.2}, {"Psi", "p", "gamma"});
    const json f = fit_of(held(), "eq27_tool_cover", sub_theta(names[i]));
    expect_fit(f, free_p, "valid");
    // sigma_m = p gamma, recorded with the fit
    EXPECT_NEAR(f["derived"]["sigma_m"]["value"].get<double>(),
                free_p.par("p") * free_p.par("gamma"), 1e-6);
    const Expected p1 = nonlinear_fit(
        p, [](double x, const std::vector<double>& c) { return c[0] * x * std::exp(-x / c[1]); },
        {5000, 0.28}, {"Psi", "gamma"});
    const json f1 = fit_of(held(), "eq27_tool_cover_p_fixed", sub_theta(names[i]));
    expect_fit(f1, p1, "valid");
    const std::vector<std::string> want =
        i == 0 ? std::vector<std::string>{"1 point(s) excluded: sigma or Phi_E not positive"}
               : std::vector<std::string>{};
    EXPECT_EQ(notes(f), want);
    EXPECT_EQ(notes(f1), want);
  }
}

// Eq. 33 at each Theta: F = Phi_E / (g Q_s (Theta - Theta_c)) at the realised sigma above 1
// (1.003 included), ln F in log-linear space with the error of ln F = the relative errors of
// Phi_E and Q_s in quadrature, and sigma0 from Eq. 23 at the same Theta.
TEST(FitInputs, Eq33TakesFAboveSigmaOneWithItsThetasSigma0) {
  const char* names[3] = {"0.03", "0.045", "0.065"};
  for (int i = 0; i < 3; ++i) {
    const double th = kMoving[i], ex = th - kThetaC;
    const double sigma0 = eq23(th, kEq23Sigmas[i]).par("sigma0");
    Pts p;
    for (double s : {1.0, 1.5, 2.0, 3.0}) {
      const Row& w = at(th, s);
      ASSERT_GT(w.sigma, kSigmaMin);
      const double F = w.phi_e / (kG * w.q_s * ex);
      const double rel = std::hypot(w.phi_e_err / w.phi_e, w.q_s_err / w.q_s);
      p.add(w.sigma, std::log(F), rel);
    }
    // ln F = ln A - phi' sigma / (3 sigma0): linear in (ln A, phi')
    const Expected e =
        linear_fit(p, {[](double) { return 1.0; }, [=](double x) { return -x / (3 * sigma0); }},
                   {"ln_A", "phi_prime"});
    const json f = fit_of(held(), "eq33_cover_tail", sub_theta(names[i]));
    expect_fit(f, e, "valid");
    EXPECT_EQ(f["space"], "log-linear");
    EXPECT_EQ(notes(f), std::vector<std::string>{
                            "2 point(s) excluded: sigma at or below the tail's lower bound"});
  }
}

// ---- the laws across Theta -----------------------------------------------------------------

// Eq. 24: sigma0 of each Theta's Eq. 23 against Theta - Theta_c, weighted by its error
TEST(FitInputs, Eq24TakesSigma0OfEachTheta) {
  Pts p;
  for (int i = 0; i < 3; ++i) {
    double e;
    const double v = eq23(kMoving[i], kEq23Sigmas[i]).par("sigma0", &e);
    p.add(kMoving[i] - kThetaC, v, e);
  }
  expect_fit(fit_of(held(), "eq24_sigma0_affine", kFam), line(p, "intercept", "slope"), "valid");
}

// Fig. 8: Q_t of each Theta's Eq. 23 against Theta - Theta_c in log-log space, free and with
// beta = 1.5 (ln a alone: the weighted mean of ln Q_t - 1.5 ln(Theta - Theta_c))
TEST(FitInputs, Fig8TakesQtOfEachTheta) {
  Pts p, p15;
  for (int i = 0; i < 3; ++i) {
    double e;
    const double v = eq23(kMoving[i], kEq23Sigmas[i]).par("Q_t", &e);
    const double lx = std::log(kMoving[i] - kThetaC);
    p.add(lx, std::log(v), e / v);
    p15.add(lx, std::log(v) - 1.5 * lx, e / v);
  }
  expect_fit(fit_of(held(), "fig8_qt_power_law", kFam), line(p, "ln_a", "n"), "valid");
  expect_fit(fit_of(held(), "fig8_qt_power_law_beta_1.5", kFam),
             linear_fit(p15, {[](double) { return 1.0; }}, {"ln_a"}), "valid");
}

// The Fig. 11 inset: the largest Phi_E over sigma at each Theta (sigma 0.6 at all three) with
// its error, against Theta - Theta_c; its zero Theta_i = Theta_c - intercept / slope
TEST(FitInputs, Fig11TakesTheLargestEnergyOfEachTheta) {
  Pts p;
  for (double th : kMoving) {
    const Row& w = at(th, 0.6);
    for (const Row& o : kRecord)
      if (o.theta == th) {
        ASSERT_LE(o.phi_e, w.phi_e);
      }
    p.add(th - kThetaC, w.phi_e, w.phi_e_err);
  }
  const Expected e = line(p, "intercept", "slope");
  expect_fit(fit_of(held(), "fig11_max_phi_e_affine", kFam), e, "valid");
  const double b = e.par("intercept"), s = e.par("slope");
  const double var = e.cov[0][0] / (s * s) + b * b * e.cov[1][1] / std::pow(s, 4) -
                     2 * b / std::pow(s, 3) * e.cov[0][1];
  const json& ti = held().fits["families"][0]["theta_i"];
  EXPECT_NEAR(ti["value"].get<double>(), kThetaC - b / s, 1e-8);
  EXPECT_NEAR(ti["stderr"].get<double>(), std::sqrt(var), 1e-4 * std::sqrt(var));
  EXPECT_EQ(ti["domain"], "valid");
}

// ==== the figures' data tables ================================================================
//
// FigureTables.*: every figure make report-recorded draws, its data file against the summaries
// (reference_data/summaries) and the fits documents it comes from, recomputed here from the
// summaries' JSON (not through the chain's reader). They exist only when BEDLOAD_RECORDED names
// the folder the report was drawn into (the CTest Pipeline.ReportFromTheRecords makes it:
// FigureTables.MatchTheirSources runs them after it); without it they are not registered.
namespace {

namespace ft {

std::string recorded() {
  const char* d = std::getenv("BEDLOAD_RECORDED");
  return d ? d : "";
}
std::string source(const std::string& rel) { return std::string(BEDLOAD_SOURCE_DIR) + "/" + rel; }

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}
json read_json(const std::string& path) { return json::parse(slurp(path)); }

// a summary, read here from its JSON
struct Summary {
  double theta, sigma_nominal, sigma, chi, h_b, g, rho_s, rho_w, radius;
  double q, qe, phi, phie, cover, cover_err;
  json j;
};
double mean(const json& j, const char* key) { return j.at(key).at("mean").get<double>(); }
double err(const json& j, const char* key) { return j.at(key).at("stderr").get<double>(); }
Summary summary(const std::string& path) {
  Summary s;
  s.j = read_json(path);
  const json& p = s.j.at("parameters");
  s.theta = p.at("flow.shields");
  s.sigma_nominal = p.at("sediment.sigma");
  s.chi = p.at("bedrock.chi");
  s.h_b = p.at("bedrock.height");
  s.g = p.at("gravity");
  s.rho_s = p.at("pebble.density");
  s.rho_w = p.at("fluid.density");
  s.radius = p.at("pebble.radius");
  s.sigma = s.j.at("derived").at("sigma_actual");
  s.q = mean(s.j, "Q_s"), s.qe = err(s.j, "Q_s");
  s.phi = mean(s.j, "Phi_E"), s.phie = err(s.j, "Phi_E");
  s.cover = mean(s.j, "cover"), s.cover_err = err(s.j, "cover");
  return s;
}
// the recorded summaries of these studies, in file order
std::vector<Summary> summaries(const std::vector<std::string>& studies) {
  std::vector<Summary> out;
  for (const auto& st : studies) {
    std::vector<std::string> files;
    for (const auto& e :
         std::filesystem::directory_iterator(source("reference_data/summaries/" + st)))
      if (e.path().string().size() > 13 &&
          e.path().string().compare(e.path().string().size() - 13, 13, ".summary.json") == 0)
        files.push_back(e.path().string());
    std::sort(files.begin(), files.end());
    for (const auto& f : files) out.push_back(summary(f));
  }
  return out;
}
const std::vector<Summary>& paper_runs() {
  static const auto s = summaries({"theta_sweep", "sigma_sweep"});
  return s;
}
const std::vector<Summary>& roughness_runs() {
  static const auto s = summaries({"roughness_chi", "roughness_hb"});
  return s;
}
const json& paper_fits() {
  static const json j = read_json(recorded() + "/paper/fits.json");
  return j;
}
const json& roughness_fits() {
  static const json j = read_json(recorded() + "/roughness/fits.json");
  return j;
}
double theta_c() { return paper_fits()["families"][0]["theta_c"]["value"].get<double>(); }
const std::string kPaper = "chi=0.36,h_b=0.04";

// a data table: the rows before the first block (title ""), then one block per "# title"
// after two blank lines; the placeholder row of a block (all NaN) is left out
struct Block {
  std::string title;
  std::vector<std::vector<double>> rows;
};
std::vector<Block> table(const std::string& rel) {
  std::istringstream in(slurp(recorded() + "/" + rel));
  std::vector<Block> out(1);
  std::string line;
  int blank = 0;
  bool header = true;
  while (std::getline(in, line)) {
    if (line.empty()) {
      ++blank;
      continue;
    }
    if (line[0] == '#') {
      if (blank >= 2)
        out.push_back({line.substr(2), {}});
      else if (!header)
        out.back().title += line;  // a comment inside a block
      blank = 0;
      header = false;
      continue;
    }
    header = false;
    blank = 0;
    std::istringstream ls(line);
    std::vector<double> row;
    std::string cell;
    bool any = false;
    while (ls >> cell) {
      row.push_back(std::strtod(cell.c_str(), nullptr));
      any = any || std::isfinite(row.back());
    }
    if (any) out.back().rows.push_back(row);
  }
  return out;
}
const Block* find_block(const std::vector<Block>& t, const std::string& title) {
  for (const auto& b : t)
    if (b.title == title) return &b;
  return nullptr;
}
std::string g_text(double v) {
  char b[64];
  std::snprintf(b, sizeof b, "%g", v);
  return b;
}

bool close(double a, double b, double rel) {
  if (std::isnan(a) || std::isnan(b)) return std::isnan(a) && std::isnan(b);
  return std::fabs(a - b) <= rel * std::max(std::fabs(a), std::fabs(b)) + 1e-12;
}
bool row_less(const std::vector<double>& a, const std::vector<double>& b) {
  for (size_t i = 0; i < std::min(a.size(), b.size()); ++i) {
    const double x = std::isnan(a[i]) ? HUGE_VAL : a[i], y = std::isnan(b[i]) ? HUGE_VAL : b[i];
    if (x != y) return x < y;
  }
  return a.size() < b.size();
}
// the rows as a set: the same rows, each within rel, whatever their order
void expect_rows(std::vector<std::vector<double>> got, std::vector<std::vector<double>> want,
                 const std::string& what, double rel = 1e-8) {
  std::sort(got.begin(), got.end(), row_less);
  std::sort(want.begin(), want.end(), row_less);
  ASSERT_EQ(got.size(), want.size()) << what;
  int shown = 0;
  for (size_t i = 0; i < got.size(); ++i) {
    ASSERT_EQ(got[i].size(), want[i].size()) << what << " row " << i;
    for (size_t k = 0; k < got[i].size(); ++k)
      if (!close(got[i][k], want[i][k], rel) && shown++ < 5)
        ADD_FAILURE() << what << ": row " << i << " column " << k + 1 << " is " << got[i][k]
                      << ", its source gives " << want[i][k];
  }
}

// the fits of a document by law (ok ones), keyed by their subset
std::map<std::string, json> fits(const json& doc, const std::string& law) {
  std::map<std::string, json> out;
  for (const auto& f : doc["fits"])
    if (f["law"] == law && f.value("ok", false)) out[f["subset"].get<std::string>()] = f;
  return out;
}
double pv(const json& f, const char* name) { return f["parameters"][name]["value"].get<double>(); }
double pe(const json& f, const char* name) { return f["parameters"][name]["stderr"].get<double>(); }
// the value after "sigma=" or "theta=" of a subset
double subset_value(const std::string& sub) { return std::stod(sub.substr(sub.rfind('=') + 1)); }

// the summaries grouped as the tables' blocks: by nominal sigma or by Theta, keyed by the text
// of the block title
template <class Key>
std::map<std::string, std::vector<const Summary*>> groups(const std::vector<Summary>& s, Key key,
                                                          const char* what) {
  std::map<std::string, std::vector<const Summary*>> out;
  for (const auto& r : s) out[kPaper + " " + what + " = " + g_text(key(r))].push_back(&r);
  return out;
}
auto by_sigma() {
  return groups(
      paper_runs(), [](const Summary& r) { return r.sigma_nominal; }, "sigma");
}
auto by_theta() {
  return groups(
      paper_runs(), [](const Summary& r) { return r.theta; }, "theta");
}

double mpm(double theta, double ref, const Summary& s) {
  const double d = 2 * s.radius, ex = theta - ref;
  return ex > 0 ? 8 * s.rho_s * std::sqrt((s.rho_s - s.rho_w) / s.rho_w * s.g * d * d * d) *
                      std::pow(ex, 1.5)
                : 0.0;
}
double per_year(double phi_e) {
  const json& rock = paper_fits()["rock"];
  const double eps = rock["k_v"].get<double>() *
                     std::pow(rock["tensile_strength_Pa"].get<double>(), 2) /
                     (2 * rock["young_Pa"].get<double>());
  return phi_e / eps * 365.25 * 86400;
}
// the (data) rows of a table file's blocks with these titles, the others must be empty
void expect_blocks(const std::string& file,
                   const std::map<std::string, std::vector<std::vector<double>>>& want,
                   double rel = 1e-8) {
  const auto t = table(file);
  std::set<std::string> seen;
  for (const auto& b : t) {
    if (b.title.empty() && b.rows.empty()) continue;
    const auto it = want.find(b.title);
    if (it == want.end()) {
      EXPECT_TRUE(b.rows.empty()) << file << ": block '" << b.title << "' has rows from nowhere";
      continue;
    }
    seen.insert(b.title);
    expect_rows(b.rows, it->second, file + " [" + b.title + "]", rel);
  }
  for (const auto& [title, rows] : want)
    if (!rows.empty()) {
      EXPECT_TRUE(seen.count(title)) << file << ": no block '" << title << "'";
    }
}

// ---- one test per figure ----

// Fig. 1: the final snapshot of the fig05 run, the data files of the record copied whole; as many
// pebbles and roughness spheres as that run's summary counts, the spheres at its centre height
void fig01() {
  const Summary s = summary(source("reference_data/summaries/fig05/p0000.summary.json"));
  for (const char* f : {"fig01_pebbles.dat", "fig01_bedrock.dat"})
    EXPECT_EQ(slurp(recorded() + "/figures/data/" + f),
              slurp(source("reference_data/summaries/figure_data/") + f))
        << f;
  const auto peb = table("figures/data/fig01_pebbles.dat");
  const auto bed = table("figures/data/fig01_bedrock.dat");
  EXPECT_EQ(peb[0].rows.size(), s.j["derived"]["n_pebbles"].get<size_t>());
  ASSERT_EQ(bed[0].rows.size(), s.j["derived"]["n_bedrock_spheres"].get<size_t>());
  for (const auto& r : bed[0].rows)
    EXPECT_NEAR(r[2], s.j["derived"]["roughness_centre_z_m"].get<double>(), 1e-9);
}

// Fig. 3: the fig03 run's series; its windows after the transient average to the summary's means
void fig03() {
  const Summary s = summary(source("reference_data/summaries/fig03/p0000.summary.json"));
  const auto t = table("fig03/runs/p0000.series.dat");
  const double transient = s.j["transient_s"];
  double n = 0, q = 0, phi = 0, cov = 0, imp = 0;
  for (const auto& r : t[0].rows)
    if (r[0] > transient + 1e-9) n += 1, q += r[1], phi += r[2], imp += r[5], cov += r[6];
  EXPECT_EQ(n, s.j["Q_s"]["windows"].get<double>());
  EXPECT_NEAR(q / n, s.q, 1e-8 * std::fabs(s.q));
  EXPECT_NEAR(phi / n, s.phi, 1e-8 * std::fabs(s.phi));
  EXPECT_NEAR(cov / n, s.cover, 1e-8);
  EXPECT_NEAR(imp / n, mean(s.j, "impact_rate"), 1e-8 * mean(s.j, "impact_rate"));
}

// Fig. 4: Eq. 21 at each Theta of the paper's runs with the threshold of the fits, and Q_s(Theta)
// as in Fig. 6
void fig04() {
  const double tc = theta_c();
  std::map<double, const Summary*> thetas;
  for (const auto& r : paper_runs()) thetas[r.theta] = &r;
  std::vector<std::vector<double>> want;
  for (const auto& [th, r] : thetas)
    want.push_back({th, mpm(th, 0.047, *r), mpm(th, tc, *r), mpm(th, 0.012, *r), tc});
  expect_rows(table("paper/tables/mpm.dat")[0].rows, want, "mpm.dat");
  std::map<std::string, std::vector<std::vector<double>>> blocks;
  for (const auto& [title, rs] : by_sigma())
    for (const Summary* r : rs) blocks[title].push_back({r->theta - tc, r->q, r->qe, r->theta});
  expect_blocks("paper/tables/qs_vs_theta.dat", blocks);
}

// Fig. 6: Eq. 22's f = exp(ln a) and n per sigma with their errors, and its curves
void fig06() {
  std::vector<std::vector<double>> want;
  std::map<std::string, std::vector<std::vector<double>>> curves;
  const auto t = table("paper/tables/curves_eq22.dat");
  for (const auto& [sub, f] : fits(paper_fits(), "eq22_power_law")) {
    const double a = std::exp(pv(f, "ln_a")), n = pv(f, "n");
    want.push_back({subset_value(sub), a, a * pe(f, "ln_a"), n, pe(f, "n")});
    const std::string title = kPaper + " sigma = " + g_text(subset_value(sub));
    const Block* b = find_block(t, title);
    ASSERT_NE(b, nullptr) << title;
    for (const auto& r : b->rows) curves[title].push_back({r[0], a * std::pow(r[0], n)});
    EXPECT_EQ(b->rows.size(), 40u) << title;
  }
  expect_rows(table("paper/tables/eq22_n_of_sigma.dat")[0].rows, want, "eq22_n_of_sigma.dat");
  expect_blocks("paper/tables/curves_eq22.dat", curves);
}

// Fig. 7: Q_s(sigma) per Theta at the realised sigma, and Eq. 23's curves up to the largest sigma
void fig07() {
  std::map<std::string, std::vector<std::vector<double>>> data, curves;
  const auto by = by_theta();
  for (const auto& [title, rs] : by)
    for (const Summary* r : rs) data[title].push_back({r->sigma, r->q, r->qe});
  expect_blocks("paper/tables/qs_vs_sigma.dat", data);
  for (const auto& [sub, f] : fits(paper_fits(), "eq23_cover_saturation")) {
    const std::string title = kPaper + " theta = " + g_text(subset_value(sub));
    double smax = 0;
    for (const Summary* r : by.at(title)) smax = std::max(smax, r->sigma);
    for (int i = 0; i <= 80; ++i) {
      const double x = smax * i / 80.0;
      curves[title].push_back({x, pv(f, "Q_t") * (1 - std::exp(-x / pv(f, "sigma0")))});
    }
  }
  expect_blocks("paper/tables/curves_eq23.dat", curves);
}

// Fig. 8: sigma0 and Q_t of each Theta's Eq. 23 fit against Theta - Theta_c
void fig08() {
  std::vector<std::vector<double>> want;
  for (const auto& [sub, f] : fits(paper_fits(), "eq23_cover_saturation"))
    want.push_back({subset_value(sub) - theta_c(), pv(f, "sigma0"), pe(f, "sigma0"), pv(f, "Q_t"),
                    pe(f, "Q_t")});
  EXPECT_GE(want.size(), 3u);
  expect_rows(table("paper/tables/eq24_sigma0.dat")[0].rows, want, "eq24_sigma0.dat");
}

// Figs. 9 and 15: Eq. 32's F from each run above the threshold, with the cover, and Eq. 33's
// curves (sigma0 from the same Theta's Eq. 23)
void fig09_15() {
  const double tc = theta_c();
  std::map<std::string, std::vector<std::vector<double>>> data, curves;
  for (const auto& [title, rs] : by_theta())
    for (const Summary* r : rs) {
      const double ex = r->theta - tc;
      if (!(ex > 0 && r->q > 0)) continue;
      const double F = r->phi / (r->g * r->q * ex);
      // absolute, so that a bed that delivers nothing (Φ_E = 0) has a finite error
      const double Fe = std::hypot(r->phie / (r->g * r->q * ex), F * r->qe / r->q);
      data[title].push_back({r->sigma, F, Fe, r->cover, r->cover_err});
    }
  expect_blocks("paper/tables/cover_function.dat", data);
  const auto eq23 = fits(paper_fits(), "eq23_cover_saturation");
  const auto t33 = table("paper/tables/curves_eq33.dat");
  for (const auto& [sub, f] : fits(paper_fits(), "eq33_cover_tail")) {
    const double s0 = pv(eq23.at(sub), "sigma0"), A = std::exp(pv(f, "ln_A"));
    const std::string title = kPaper + " theta = " + g_text(subset_value(sub));
    const Block* b = find_block(t33, title);
    ASSERT_NE(b, nullptr) << title;
    EXPECT_EQ(b->rows.size(), 41u) << title;
    for (const auto& r : b->rows)
      curves[title].push_back({r[0], A * std::exp(-pv(f, "phi_prime") * r[0] / (3 * s0))});
  }
  expect_blocks("paper/tables/curves_eq33.dat", curves);
}

// Fig. 10: Phi_E(sigma) per Theta and Eq. 27's curves, free p and p = 1
void fig10() {
  std::map<std::string, std::vector<std::vector<double>>> data, curves;
  const auto by = by_theta();
  for (const auto& [title, rs] : by)
    for (const Summary* r : rs) data[title].push_back({r->sigma, r->phi, r->phie});
  expect_blocks("paper/tables/phie_vs_sigma.dat", data);
  const auto p1 = fits(paper_fits(), "eq27_tool_cover_p_fixed");
  for (const auto& [sub, f] : fits(paper_fits(), "eq27_tool_cover")) {
    const std::string title = kPaper + " theta = " + g_text(subset_value(sub));
    double smax = 0;
    for (const Summary* r : by.at(title)) smax = std::max(smax, r->sigma);
    for (int i = 1; i <= 80; ++i) {
      const double x = smax * i / 80.0;
      const double y = pv(f, "Psi") * std::pow(x, pv(f, "p")) * std::exp(-x / pv(f, "gamma"));
      const auto it = p1.find(sub);
      const double y1 = it == p1.end()
                            ? std::nan("")
                            : pv(it->second, "Psi") * x * std::exp(-x / pv(it->second, "gamma"));
      curves[title].push_back({x, y, y1});
    }
  }
  expect_blocks("paper/tables/curves_eq27.dat", curves);
}

// Fig. 11: Phi_E(Theta) per sigma, Eq. 25's curves, the largest Phi_E over sigma per Theta and
// the inset's affine fit from its zero up
void fig11() {
  const double tc = theta_c();
  std::map<std::string, std::vector<std::vector<double>>> data, curves;
  for (const auto& [title, rs] : by_sigma())
    for (const Summary* r : rs) data[title].push_back({r->theta - tc, r->phi, r->phie, r->theta});
  expect_blocks("paper/tables/phie_vs_theta.dat", data);
  const auto t25 = table("paper/tables/curves_eq25.dat");
  for (const auto& [sub, f] : fits(paper_fits(), "eq25_power_law")) {
    const std::string title = kPaper + " sigma = " + g_text(subset_value(sub));
    const Block* b = find_block(t25, title);
    ASSERT_NE(b, nullptr) << title;
    for (const auto& r : b->rows)
      curves[title].push_back({r[0], std::exp(pv(f, "ln_a")) * std::pow(r[0], pv(f, "n"))});
  }
  expect_blocks("paper/tables/curves_eq25.dat", curves);
  std::vector<std::vector<double>> max_rows;
  double xhi = 0;
  for (const auto& [title, rs] : by_theta()) {
    const double ex = rs[0]->theta - tc;
    if (!(ex > 0) || rs.size() < 2) continue;
    const Summary* best = rs[0];
    for (const Summary* r : rs)
      if (r->phi > best->phi) best = r;
    if (!(best->phi > 0)) continue;
    max_rows.push_back({ex, best->phi, best->phie, best->sigma});
    xhi = std::max(xhi, ex);
  }
  expect_rows(table("paper/tables/fig11_max_phie.dat")[0].rows, max_rows, "fig11_max_phie.dat");
  const json f = fits(paper_fits(), "fig11_max_phi_e_affine").at(kPaper);
  const double b = pv(f, "intercept"), s = pv(f, "slope"), x0 = -b / s;
  std::vector<std::vector<double>> line;
  for (int i = 0; i <= 10; ++i) {
    const double x = x0 + (xhi - x0) * i / 10.0;
    line.push_back({x, b + s * x});
  }
  expect_rows(table("paper/tables/curves_fig11.dat")[0].rows, line, "curves_fig11.dat", 1e-7);
}

// Fig. 12: the roughness spheres of the first roughness_chi runs at chi = 0.08 and 0.52, copied
// from the record, as many as those runs' summaries count
void fig12() {
  for (const char* chi : {"0.08", "0.52"}) {
    const std::string f = std::string("fig12_bedrock_chi") + chi + ".dat";
    EXPECT_EQ(slurp(recorded() + "/figures/data/" + f),
              slurp(source("reference_data/summaries/figure_data/") + f));
    std::optional<Summary> first;
    for (const auto& r : summaries({"roughness_chi"}))
      if (g_text(r.chi) == chi) {
        first = r;
        break;
      }
    ASSERT_TRUE(first) << chi;
    EXPECT_EQ(table("figures/data/" + f)[0].rows.size(),
              first->j["derived"]["n_bedrock_spheres"].get<size_t>())
        << f;
  }
}

// Fig. 13: the roughness studies' runs table, every column from its summary, the excess over the
// paper's Theta_c (--theta-c-from)
void fig13() {
  const double tc = theta_c();
  EXPECT_EQ(roughness_fits()["families"][0]["theta_c"]["value"].get<double>(), tc);
  std::vector<std::vector<double>> want;
  for (const auto& r : roughness_runs()) {
    const double ex = r.theta - tc;
    double F = std::nan(""), Fe = std::nan("");
    if (ex > 0 && r.q > 0) {
      F = r.phi / (r.g * r.q * ex);
      Fe = std::hypot(r.phie / (r.g * r.q * ex), F * r.qe / r.q);
    }
    want.push_back({r.theta, ex, r.sigma, r.chi, r.h_b, r.q, r.qe, r.phi, r.phie, r.cover,
                    r.cover_err, F, Fe, per_year(r.phi), per_year(r.phie)});
  }
  expect_rows(table("roughness/tables/runs.dat")[0].rows, want, "roughness runs.dat");
}

// Fig. 14: per Theta with an Eq. 33 fit, the linear and exponential cover models (phi = 1) on
// Q_s/Q_t = 1 - exp(-sigma/sigma0) and Eq. 33 itself
void fig14() {
  const auto eq23 = fits(paper_fits(), "eq23_cover_saturation");
  std::map<std::string, std::vector<std::vector<double>>> want;
  for (const auto& [sub, f] : fits(paper_fits(), "eq33_cover_tail")) {
    const double s0 = pv(eq23.at(sub), "sigma0"), A = std::exp(pv(f, "ln_A"));
    const std::string title = kPaper + " theta = " + g_text(subset_value(sub));
    for (int i = 1; i <= 200; ++i) {
      const double s = 0.02 * i, ratio = 1 - std::exp(-s / s0);
      want[title].push_back({s, ratio < 1 ? 1 - ratio : 0.0, std::exp(-ratio),
                             A * std::exp(-pv(f, "phi_prime") * s / (3 * s0))});
    }
  }
  EXPECT_FALSE(want.empty());
  expect_blocks("paper/tables/fig14_cover_models.dat", want, 1e-7);
}

// the long-term example: the conditions of the hydrograph in order, and I from the Eq. 25 law
// (per sigma branch, linear in sigma between them, zero at or below Theta_c, none above the
// largest Theta of the runs), as Phi_E / eps_v per year
void longterm() {
  std::istringstream csv(slurp(source("reference_data/hydrograph_example.csv")));
  std::vector<std::vector<double>> cond;
  std::string line;
  while (std::getline(csv, line)) {
    if (line.empty() || line[0] == '#' || line[0] == 'd') continue;
    std::vector<double> c;
    std::istringstream ls(line);
    std::string cell;
    while (std::getline(ls, cell, ',')) c.push_back(std::stod(cell));
    cond.push_back(c);
  }
  const auto rows = table("longterm/example.dat")[0].rows;
  ASSERT_EQ(rows.size(), cond.size());
  std::vector<std::pair<double, json>> branches;
  for (const auto& [sub, f] : fits(paper_fits(), "eq25_power_law"))
    branches.push_back({subset_value(sub), f});
  std::sort(branches.begin(), branches.end(),
            [](const auto& a, const auto& b) { return a.first < b.first; });
  double theta_max = 0;
  for (const auto& r : paper_runs()) theta_max = std::max(theta_max, r.theta);
  const double tc = theta_c();
  int checked = 0, moving = 0;
  for (size_t i = 0; i < rows.size(); ++i) {
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(rows[i][k], cond[i][k], 1e-9) << "row " << i;
    const double th = cond[i][1], s = cond[i][2];
    double want = std::nan("");
    if (s >= branches.front().first - 1e-9 && s <= branches.back().first + 1e-9 &&
        th <= theta_max + 1e-9) {
      if (th - tc <= 0) {
        want = 0;
      } else {
        size_t j = 0;
        while (j + 2 < branches.size() && branches[j + 1].first <= s) ++j;
        auto phi = [&](const json& f) {
          return std::exp(pv(f, "ln_a")) * std::pow(th - tc, pv(f, "n"));
        };
        const double f = std::clamp(
            (s - branches[j].first) / (branches[j + 1].first - branches[j].first), 0.0, 1.0);
        want = per_year(phi(branches[j].second) +
                        f * (phi(branches[j + 1].second) - phi(branches[j].second)));
        ++moving;
      }
    }
    if (!close(rows[i][3], want, 2e-5) && checked++ < 5)
      ADD_FAILURE() << "longterm/example.dat row " << i << " (Theta " << th << ", sigma " << s
                    << "): I_law " << rows[i][3] << ", the Eq. 25 fits give " << want;
  }
  EXPECT_GT(moving, 20);
}

// Fig. 5: the fig05 run's profiles; the mobile solid fraction integrates to the pebbles' volume
// per bed area (sigma 4R/3) and the fixed one to the roughness spheres' caps above z = 0
void fig05() {
  const Summary s = summary(source("reference_data/summaries/fig05/p0000.summary.json"));
  const auto t = table("fig05/runs/p0000.profiles.dat");
  const double dz = s.j["derived"]["slice_m"], zc = s.j["derived"]["roughness_centre_z_m"];
  double mobile = 0, fixed = 0;
  for (const auto& r : t[0].rows) mobile += r[1] * dz, fixed += r[2] * dz;
  const double R = s.radius, h = R + zc;  // the cap of each sphere above z = 0
  const double area = s.j["parameters"]["box.length_x"].get<double>() *
                      s.j["parameters"]["box.width_y"].get<double>();
  const double caps =
      s.j["derived"]["n_bedrock_spheres"].get<double>() * M_PI * h * h * (3 * R - h) / 3 / area;
  EXPECT_NEAR(mobile, s.sigma * 4 * R / 3, 1e-6 * mobile);
  EXPECT_NEAR(fixed, caps, 1e-6 * caps);
}

}  // namespace ft

class FigureTest : public ::testing::Test {
 public:
  explicit FigureTest(void (*f)()) : f_(f) {}
  void TestBody() override { f_(); }

 private:
  void (*f_)();
};

const bool kFigureTablesRegistered = [] {
  if (ft::recorded().empty()) return false;
  const std::vector<std::pair<const char*, void (*)()>> tests = {
      {"Fig01SnapshotIsTheRecordsAndCountsItsRun", ft::fig01},
      {"Fig03SeriesAveragesToTheSummary", ft::fig03},
      {"Fig04MpmAndQsOfThetaFromTheRunsAndThetaC", ft::fig04},
      {"Fig05ProfilesIntegrateToTheRunsVolumes", ft::fig05},
      {"Fig06Eq22ParametersAndCurvesFromItsFits", ft::fig06},
      {"Fig07QsOfSigmaAndEq23CurvesFromRunsAndFits", ft::fig07},
      {"Fig08Sigma0AndQtFromEachEq23Fit", ft::fig08},
      {"Fig09And15CoverFunctionFromTheRunsAndEq33Curves", ft::fig09_15},
      {"Fig10PhiEOfSigmaAndEq27CurvesFromRunsAndFits", ft::fig10},
      {"Fig11PhiEOfThetaMaxOverSigmaAndCurves", ft::fig11},
      {"Fig12SpheresAreTheRecordsAndCountTheirRuns", ft::fig12},
      {"Fig13RoughnessRunsTableFromTheSummaries", ft::fig13},
      {"Fig14CoverModelsFromEq23AndEq33Fits", ft::fig14},
      {"LongtermIncisionFromTheEq25Fits", ft::longterm},
  };
  for (const auto& [name, f] : tests) {
    auto* fn = f;
    ::testing::RegisterTest("FigureTables", name, nullptr, nullptr, __FILE__, __LINE__,
                            [fn]() -> ::testing::Test* { return new FigureTest(fn); });
  }
  return true;
}();

}  // namespace
