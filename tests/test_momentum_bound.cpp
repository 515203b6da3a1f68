// The momentum bound (lib/momentum_bound.hpp) on hand-made runs whose answers are arithmetic:
// μ_eff from the scenes' drag budgets, the carried supply's lower bound from Q_s and the kinetic
// energy, a run that carries more than the flow can drag, and the paper's σ0 against σ_max.
#include <gtest/gtest.h>

#include <cmath>

#include "core/window_series.hpp"
#include "lib/momentum_bound.hpp"

using nlohmann::json;

namespace {

constexpr double kPi = 3.14159265358979323846;

// a run of the default scene (R 0.05 m, ρs 2500, a 2 m × 1 m bed) with the given means
analysis::Run run(double theta, double sigma, double budget, double q_s, double kinetic,
                  const std::string& forcing = "stress") {
  analysis::Run r;
  r.file = "theta" + std::to_string(theta) + "_sigma" + std::to_string(sigma);
  r.theta = theta;
  r.sigma = sigma;
  r.chi = 0.36;
  r.h_b = 0.04;
  r.drag_budget = budget;
  r.drag_budget_err = 0.001;
  r.q_s = q_s;
  r.q_s_err = 0.01 * q_s;
  r.phi_e = 10 * sigma;
  r.phi_e_err = 0.1;
  r.kinetic_energy = kinetic;
  r.shields_total = theta;
  r.reading = "the default";
  r.parameters = {{"flow.feedback", "momentum_balance"},
                  {"flow.forcing", forcing},
                  {"box.width_y", 1.0},
                  {"box.length_x", 2.0}};
  const size_t n = bedload::window_series().size();
  r.series_mean.assign(n, NAN);
  r.series_err.assign(n, NAN);
  r.series_err[bedload::index_of(bedload::Series::kinetic)] = 0.01 * kinetic;
  return r;
}

// scenes at Θ 0.1 and 0.2 whose pebbles each need 0.5 and 0.6 of their immersed weight:
// budget = μ σ / (1.5 Θ)
analysis::Table scenes() {
  analysis::Table t;
  for (double sigma : {0.05, 0.1}) {
    t.runs.push_back(run(0.1, sigma, 0.5 * sigma / 0.15, 100 * sigma, 1));
    t.runs.push_back(run(0.2, sigma, 0.6 * sigma / 0.3, 300 * sigma, 1));
  }
  return t;
}

// the kinetic energy that makes the carried supply's lower bound exactly `carried` at this Q_s
double kinetic_for(double carried, double q_s) {
  const double mass = 2500 * 4.0 / 3.0 * kPi * std::pow(0.05, 3);
  return kPi * 0.05 * 0.05 * 2.0 * q_s * q_s / (2 * mass * carried);
}

}  // namespace

TEST(MomentumBound, MuEffIsTheDragACarriedPebbleNeedsOverItsWeight) {
  const auto s = analysis::momentum_scale(scenes());
  ASSERT_EQ(s.thetas.size(), 2u);
  EXPECT_NEAR(s.thetas[0].mu, 0.5, 1e-12);
  EXPECT_NEAR(s.thetas[1].mu, 0.6, 1e-12);
  EXPECT_NEAR(s.thetas[0].q1, 100, 1e-9);
  // the smallest μ two of its standard errors down (0.001 budget error each, two runs)
  EXPECT_LT(s.mu_eff, 0.5);
  EXPECT_GT(s.mu_eff, 0.49);
  EXPECT_NEAR(s.sigma_max(0.1), 0.15 / s.mu_eff, 1e-12);
  EXPECT_NEAR(s.q1(0.15), 200, 1e-9) << "linear between the scenes' Θ";
  EXPECT_TRUE(std::isnan(s.q1(0.3))) << "none outside them";
  analysis::Table none;
  EXPECT_THROW(analysis::momentum_scale(none), std::invalid_argument);
}

TEST(MomentumBound, ARunCarryingMoreThanTheFlowCanDragLiesBeyond) {
  const auto s = analysis::momentum_scale(scenes());
  const double smax = s.sigma_max(0.15);
  analysis::Table t;
  t.runs.push_back(run(0.15, 2.0, 0.9, 50, kinetic_for(0.5 * smax, 50)));  // within
  t.runs.push_back(run(0.15, 2.0, 0.9, 50, kinetic_for(1.5 * smax, 50)));  // carries 1.5 σ_max
  t.runs.push_back(run(0.15, 2.0, 1.2, 50, kinetic_for(0.5 * smax, 50)));  // drag above ρw U*²
  t.runs.push_back(run(0.5, 2.0, 0.9, 50, kinetic_for(1.5 * smax, 50)));   // Θ not measured
  t.runs.push_back(run(0.15, 0.1, 0.3, 100 * 0.1, kinetic_for(0.09, 10)));  // carried ≤ σ
  t.runs[4].chi = 0.08;                                                        // another bed
  const auto b = analysis::runs_against_bound(s, t);
  ASSERT_EQ(b.size(), 5u);
  EXPECT_NEAR(b[0].sigma_carried, 0.5 * smax, 1e-9);
  EXPECT_TRUE(b[0].within) << b[0].why;
  EXPECT_FALSE(b[1].within);
  EXPECT_NE(b[1].why.find("carried sigma"), std::string::npos) << b[1].why;
  EXPECT_FALSE(b[2].within);
  EXPECT_NE(b[2].why.find("drag above"), std::string::npos) << b[2].why;
  EXPECT_FALSE(b[3].tested) << "no μ_eff measured at Θ 0.5";
  EXPECT_TRUE(b[3].within) << "only its drag is held there";
  EXPECT_TRUE(b[4].other_scene);
  EXPECT_FALSE(b[4].tested);
  const auto sum = analysis::summarise_runs(b, s);
  EXPECT_EQ(sum.tested, 3);
  EXPECT_EQ(sum.within, 1);
}

TEST(MomentumBound, UnderForcingByVelocityTheBoundIsAtTheStressTheBedTook) {
  const auto s = analysis::momentum_scale(scenes());
  analysis::Table t;
  // forced by velocity, the bed took 0.2 in Shields units at a nominal Θ of 0.1: the drag may be
  // twice ρw U*² and the carried supply up to σ_max(0.2)
  t.runs.push_back(run(0.1, 2.0, 1.8, 50, kinetic_for(0.9 * s.sigma_max(0.2), 50), "velocity"));
  t.runs[0].shields_total = 0.2;
  t.runs[0].reading = "the default, forced by velocity";
  const auto b = analysis::runs_against_bound(s, t);
  ASSERT_EQ(b.size(), 1u);
  EXPECT_TRUE(b[0].tested);
  EXPECT_DOUBLE_EQ(b[0].sigma_max, s.sigma_max(0.2));
  EXPECT_TRUE(b[0].within) << b[0].why;
  t.runs[0].shields_total = 0.1;  // the same run, had the bed taken only Θ
  EXPECT_FALSE(analysis::runs_against_bound(s, t)[0].within);
}

TEST(MomentumBound, ThePapersSigma0AndPeakAgainstTheBound) {
  const auto s = analysis::momentum_scale(scenes());
  const json bands = {
      {"items",
       {{{"id", "theta_c"}, {"paper", 0.012}},
        {{"id", "sigma0_slope"}, {"paper", 20}},
        {{"id", "sigma_m@0.1"}, {"paper", 0.5}, {"fit", {{"where", {{"theta", 0.1}}}}}}}}};
  const auto p = analysis::paper_against_bound(s, bands, 0.024);
  // at the paper's Θ 0.1: σ0 = 20 × 0.088 = 1.76 against 0.15/μ; at the matched stage, Θ = 0.2
  ASSERT_EQ(p.size(), 4u);
  EXPECT_EQ(p[0].ref, "bands:sigma0_slope");
  EXPECT_NEAR(p[0].paper, 1.76, 1e-12);
  EXPECT_NEAR(p[0].factor, 1.76 / s.sigma_max(0.1), 1e-12);
  EXPECT_EQ(p[1].ref, "bands:sigma_m@0.1");
  EXPECT_EQ(p[2].ref, "stage-bands:sigma0_slope");
  EXPECT_NEAR(p[2].theta, 0.2, 1e-12);
  EXPECT_NEAR(p[2].factor, 1.76 / s.sigma_max(0.2), 1e-12);
  EXPECT_EQ(p[3].ref, "stage-bands:sigma_m@0.1");
  EXPECT_EQ(analysis::smallest_per_ref(p).size(), 4u);
  // the report marks only what lies beyond by more than the margin: a run whose Q_s is 3 times
  // a lone pebble's ceiling makes the margin 3
  analysis::BoundSummary t;
  EXPECT_DOUBLE_EQ(analysis::decisive_margin(t), 1.0);
  t.q_ratio_max = 3;
  EXPECT_DOUBLE_EQ(analysis::decisive_margin(t), 3.0);
  const json j = analysis::bound_json(s, {}, p);
  for (const json& b : j.at("by_ref")) EXPECT_GT(b.at("factor").get<double>(), 1.0);
}
