// The momentum bound (doc/model.md): what a flow forced by stress can carry at a given Θ.
//
// The flow's driving stress is ρ_w U*² over the bed; the pebbles' drag takes at most all of
// it. A carried pebble needs a drag of about μ_eff times its immersed weight, so the carried
// supply is at most σ_max = 3Θ/(2 μ_eff), σ = N πR²/(W L). μ_eff is measured on scenes of
// their own (a few pebbles, every one carried: μ = 1.5 Θ budget/σ), and the bound takes the
// smallest μ_eff those scenes allow (two standard errors down): the most the flow could carry.
//
// Per run the carried supply has a lower bound from its own means (Cauchy-Schwarz on the
// pebbles' velocities): σ_c ≥ πR² W L Q_s² / (2 m E_k). A run lies within the bound when
// that stays within σ_max, and its drag within the stress its bed took, each within two of
// their standard errors.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "lib/laws.hpp"
#include "lib/summaries.hpp"

namespace analysis {

// One Θ of the scenes: μ_eff and a carried pebble's Q_s and Φ_E per unit σ, with errors.
struct CarriedAtTheta {
  double theta = 0;
  int runs = 0;
  double mu = 0, mu_err = 0, q1 = 0, q1_err = 0, e1 = 0, e1_err = 0;
};

struct MomentumScale {
  std::vector<CarriedAtTheta> thetas;  // rising Θ
  double mu_eff = 0;                   // min over Θ of (μ − 2 s.e.)
  laws::Scene scene;                   // the scenes' constants
  double chi = 0, h_b = 0;             // the scenes' bed (roughness spheres' χ and height)
  std::string reading;                 // and their model reading (derived.reading)
  double sigma_max(double theta) const { return 1.5 * theta / mu_eff; }
  // a carried pebble's Q_s and Φ_E per unit σ at Θ, linear between the scenes' Θ; NaN outside
  // them (err: the larger of the two neighbours')
  double q1(double theta, double* err = nullptr) const;
  double e1(double theta, double* err = nullptr) const;
  double mu(double theta, double* err = nullptr) const;  // that Θ's own μ_eff
};

// From the scenes' summaries (momentum balance, forcing by stress); throws when none has a drag
// budget.
MomentumScale momentum_scale(const Table& scenes);

struct RunAgainstBound {
  std::string file, forcing;  // forcing: stress or velocity
  double theta = 0, sigma = 0;
  double theta_taken = 0;  // the stress the bed took in Shields units (Θ under stress forcing)
  double budget = 0, budget_err = 0;
  double sigma_carried = 0, sigma_carried_err = 0;  // the lower bound from Q_s and E_k
  double sigma_max = 0;
  double q_s = 0, q_s_err = 0, q_max = 0, q_max_err = 0;  // q_max NaN outside the scenes' Θ
  double phi_e = 0, phi_e_err = 0, phi_max = 0, phi_max_err = 0;
  bool other_scene = false;   // on another bed (χ, h_b) or reading than the scenes'
  bool sigma_beyond = false;  // the carried supply beyond σ_max (tested or not)
  bool tested = false;  // on the scenes' bed at a Θ where μ_eff was measured (else: the drag)
  bool within = true;
  std::string why;  // what lies beyond, when not within
};

// The runs against the bound in a few numbers: how many were tested and lie within; the closest
// to the bound (largest carried supply over σ_max) and that Θ's own μ_eff; the largest Q_s and
// Φ_E over a lone pebble's times min(σ, σ_max).
struct BoundSummary {
  int tested = 0, within = 0, velocity = 0, budget_within = 0, other_scene = 0,
      other_scene_beyond = 0;
  RunAgainstBound closest;
  double closest_mu = 0, q_ratio_max = 0, phi_ratio_max = 0;
};
BoundSummary summarise_runs(const std::vector<RunAgainstBound>& runs, const MomentumScale& s);

// How far beyond σ_max a paper's value must lie to count: 1, or the largest Q_s of the tested
// runs over a lone pebble's flux times min(σ, σ_max) if larger. σ0 is a flux over a lone
// pebble's (Eq. 23), which carried pebbles that outrun a lone one exceed by up to that factor.
double decisive_margin(const BoundSummary& t);

// Every run of a momentum-conserving flow (others are not bounded so: skipped) against the
// bound, at the stress its bed took: Θ under forcing by stress; under forcing by velocity the
// stress the forcing gave (shields_total), which is what a velocity-forced flow can raise.
std::vector<RunAgainstBound> runs_against_bound(const MomentumScale& s, const Table& runs);

// One of the paper's findings against the bound: the factor is the paper's value over the most
// the bound allows (above 1: beyond the flow's momentum).
struct PaperAgainstBound {
  std::string ref, what;
  double theta_paper = 0, theta = 0;  // the paper's Θ; the Θ it is read at here
  double paper = 0, bound = 0, factor = 0;
};

// The paper's σ0 = a (Θ − Θc) (Eq. 24, a and Θc its bands' values) and σ_m (its
// bands' "about 0.5") at each Θ of its σ_m items, read at the paper's Θ and, when
// theta_c_model > 0, at the matched stage (Θ = Θc(model)(1 + stage)). refs name the first
// screen's items: "bands:sigma_m@0.083", "stage-bands:sigma_m@0.083", "bands:sigma0_slope" (one
// per Θ: the screen takes the smallest factor of a ref).
std::vector<PaperAgainstBound> paper_against_bound(const MomentumScale& s,
                                                   const nlohmann::json& bands,
                                                   double theta_c_model);

// the smallest factor of each ref (a ref's most generous reading)
std::vector<PaperAgainstBound> smallest_per_ref(const std::vector<PaperAgainstBound>& paper);

nlohmann::json bound_json(const MomentumScale& s, const std::vector<RunAgainstBound>& runs,
                          const std::vector<PaperAgainstBound>& paper);
std::string bound_markdown(const MomentumScale& s, const std::vector<RunAgainstBound>& runs,
                           const std::vector<PaperAgainstBound>& paper);

}  // namespace analysis
