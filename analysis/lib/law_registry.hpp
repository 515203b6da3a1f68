// The law table: one entry per law the fit chain fits, the one place a law's name is written.
// An entry says which runs it groups (its stage), which points it takes, how it is fitted (its
// curve and held parameters), what it derives from its parameters (with propagated errors), its
// domain rule and the figure tables it feeds. The chain (analyze.cpp) fits, stage by stage, every
// entry of the stage in table order; a law added with register_law() is fitted with the others.
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lib/fit.hpp"
#include "lib/laws.hpp"

namespace analysis {

// The built-in laws, in the order the chain fits them within a stage.
enum class LawId {
  threshold,         // Q_s = a (Theta - Theta_c)^n per sigma, near onset
  threshold_n_held,  // the same with n held at 1.5
  eq22,              // Q_s = f (Theta - Theta_c)^n per sigma
  eq25,              // Phi_E = Phi_1 (Theta - Theta_c)^m per sigma
  eq25_m,            // m linear in sigma
  eq23,              // Q_s = Q_t (1 - exp(-sigma / sigma0)) per Theta
  eq27,              // Phi_E = Psi sigma^p exp(-sigma / gamma) per Theta
  eq27_p_held,       // the same with p held at 1
  eq33,              // F = A exp(-phi' sigma / (3 sigma0)) per Theta, sigma > 1
  eq24,              // sigma0 affine in Theta - Theta_c
  fig8,              // Q_t = a (Theta - Theta_c)^beta
  fig8_beta_held,    // the same with beta held at 1.5
  fig11,             // max over sigma of Phi_E affine in Theta - Theta_c
  registered         // a law added by register_law()
};

// Which runs a law groups, in the order the chain takes the stages.
enum class Stage {
  threshold_per_sigma,  // before Theta_c is known: each sigma's runs near onset
  per_sigma,            // each sigma's runs, in Theta - Theta_c
  across_sigma,         // one value per sigma from the per-sigma fits
  per_theta,            // each Theta's runs, in sigma
  across_theta          // one value per Theta from the per-Theta fits
};

// The points a stage offers its laws.
enum class Input {
  onset_flux,           // (Theta, Q_s): the zero-flux points and the first 4 that move
  excess_flux,          // (Theta - Theta_c, Q_s)
  excess_energy,        // (Theta - Theta_c, Phi_E)
  m_of_sigma,           // (sigma, Eq. 25's m)
  sigma_flux,           // (realised sigma, Q_s)
  sigma_energy,         // (realised sigma, Phi_E)
  cover_function,       // (realised sigma, F of Eq. 32), above the threshold
  sigma0_of_excess,     // (Theta - Theta_c, Eq. 23's sigma0)
  q_t_of_excess,        // (Theta - Theta_c, Eq. 23's Q_t)
  max_energy_of_excess  // (Theta - Theta_c, max over sigma of Phi_E)
};

struct Law;

// What a stage hands the law it fits: the points of its group, the group's subset name, and the
// fits made so far in this group (a law may need another's result: Eq. 33 takes Eq. 23's sigma0).
struct LawInput {
  std::function<const laws::Points&(Input)> points;
  std::string subset;
  std::function<const fit::Result*(LawId)> earlier;
  double tail_sigma_min = 1.0;  // Eq. 33's lower bound in sigma
  bool excess_known = true;     // false: no Theta_c, so no Theta - Theta_c
};

struct ValueWithError {
  double value, stderr_;
};

// A value computed from a fit's parameters, its error propagated through their covariance.
struct DerivedValue {
  std::string name;
  std::function<ValueWithError(const fit::Result&)> of;
};

struct Law {
  LawId id = LawId::registered;
  std::string name;  // the fits document's "law"
  Stage stage = Stage::per_sigma;
  Input input = Input::excess_flux;
  std::string curve;                                 // the law, as a formula
  std::vector<std::pair<std::string, double>> held;  // parameters held, with their values
  std::function<fit::Result(const Law&, const laws::Points&, const LawInput&)> fit;
  // whether the law is fitted in this group at all (default: always)
  std::function<bool(const LawInput&)> applies;
  // the law's own domain rule: the problems of a converged fit (parameters, derived values,
  // the smallest moving Theta of its points where that is the threshold's ceiling); every law
  // also has the shared rule that a result's error must not exceed its value
  std::function<void(const nlohmann::json& fit, double moving_theta,
                     std::vector<std::string>& problems)>
      domain;
  std::vector<DerivedValue> derived;
  std::vector<std::string> feeds;  // the figure tables (tables/NAME.dat) its results go to
};

// The parameter `name` of a fit's result, with its error and its index (either may be null);
// throws std::logic_error when the fit has no such parameter.
double parameter(const fit::Result& r, const std::string& name, double* err = nullptr,
                 size_t* index = nullptr);

// Every law, built-in first, in the order the chain fits them within a stage.
const std::vector<Law>& law_table();
const Law& law(LawId id);
const std::string& law_name(LawId id);
// The entry of a law's name; nullptr for a name the table does not hold.
const Law* find_law(const std::string& name);
// Adds a law to the table (a study's own law, or a toy law in the tests); its name must be new.
void register_law(Law law);

// The fit of `law` on the input, recorded as the fits document records it: its JSON (with its
// derived values and its domain marked) and, when it converged, the result.
struct Attempt {
  nlohmann::json json;
  std::optional<fit::Result> result;
};
Attempt attempt_law(const Law& law, const LawInput& in, double moving_theta);

// Fit result as JSON (law, subset, space, parameters with errors, covariance, chi2/dof...).
nlohmann::json result_json(const fit::Result& r);

}  // namespace analysis
