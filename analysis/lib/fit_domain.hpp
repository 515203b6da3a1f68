// The physical domain of each fitted law. A converged fit outside it (a threshold at or below
// zero or above the first Theta that moves, an exponent no transport law has, an error larger
// than its value) is a result to flag, not a number to compare: the checks read it as
// "invalid", never as a pass. The ranges, and why, are in doc/tests.md ("Fits that mean
// something").
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace analysis {

// the transport laws' exponents (Eq. 22's n, Eq. 25's m, the threshold law's n, Fig. 8's beta):
// the literature's run 1-3 (Meyer-Peter-Mueller 1.5, the paper 1.5-2.5); outside this range
// a fit has found a shape no law has
inline constexpr double kExponentMin = 0.5, kExponentMax = 5.0;

// Why a converged fit (result_json's shape) leaves its law's domain; empty when it does not:
// no result (parameter or derived value) with an error larger than itself, then the law's own
// rule from the law table (law_registry.hpp).
// smallest_moving_theta: the ceiling of a threshold (NaN when not known), onset_theta below.
std::vector<std::string> domain_problems(const nlohmann::json& fit,
                                         double smallest_moving_theta = std::nan(""));

// The vocabulary of the law table's domain rules (law_registry.cpp): a parameter of `pars`
// (absent: no problem) outside [lo, hi], or not above zero, adds a problem naming `what`.
void require_range(std::vector<std::string>& out, const nlohmann::json& pars,
                   const std::string& name, double lo, double hi, const std::string& what);
void require_positive(std::vector<std::string>& out, const nlohmann::json& pars,
                      const std::string& name, const std::string& what);

// The same for a threshold given as a value and its error (a family's combined Theta_c).
// name: how the problems call it ("Theta_c", "Theta_i").
std::vector<std::string> threshold_problems(double theta_c, double err,
                                            double smallest_moving_theta,
                                            const std::string& name = "Theta_c");

// The smallest Theta from which every point up carries sustained transport (Q_s above 3 of its
// standard errors): a settling pebble's flux at one small Theta is not the onset. thetas
// ascending, one flux and error per Theta; NaN when the largest Theta does not move.
double onset_theta(const std::vector<double>& thetas, const std::vector<double>& q_s,
                   const std::vector<double>& q_s_err);

// Writes "domain": "valid" | "invalid" and, when invalid, "domain_problems" into `j`.
void mark_domain(nlohmann::json& j, const std::vector<std::string>& problems);

// true when `j` carries "domain": "invalid"; `why` gets the problems joined by "; "
bool marked_invalid(const nlohmann::json& j, std::string& why);

}  // namespace analysis
