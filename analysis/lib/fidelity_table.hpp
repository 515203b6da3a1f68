// The fidelity table: for each reading of the model, the numbers by which a
// change of the flow's physics is judged (doc/model.md, "Fidelity beyond the
// text"), from its calibration and fidelity runs: the saturation ratios, Phi_E
// along sigma at Theta 0.083, the Eq. 27 fit there (p, sigma_m), the
// thresholds on the bedrock and under a thick cover, the range of Theta_total
// and of the budget, and a thick bed's flux over Meyer-Peter-Mueller.
#pragma once

#include <string>
#include <vector>

#include "lib/summaries.hpp"

namespace analysis {

struct FidelityRow {
  std::string reading;
  double q_ratio_083 = NAN, q_ratio_043 = NAN;  // Q_s(sigma 4) / Q_s(sigma 1)
  std::vector<double> phi_e_083;                // at sigma 0.1, 0.3, 0.6, 1, 2 (NaN: no run)
  double phi_e_061_06 = NAN;                    // Phi_E at (0.061, 0.6)
  double p = NAN, p_err = NAN, sigma_m = NAN, sigma_m_err = NAN;  // Eq. 27 at Theta 0.083
  double theta_c_bedrock = NAN, theta_c_bedrock_err = NAN;        // sigma 0.3
  double theta_c_cover = NAN, theta_c_cover_err = NAN;            // sigma 4
  double shields_total_min = NAN, shields_total_max = NAN;        // Theta_total/Theta, range
  double budget_min = NAN, budget_max = NAN;
  double mpm_ratio = NAN;  // Q_s(0.083, sigma 4) / MPM(0.083, Theta_c 0.047)
  // a fit outside its law's domain (fit_domain.hpp) is printed "(invalid)"
  bool p_invalid = false, theta_c_bedrock_invalid = false, theta_c_cover_invalid = false;
  std::string problems;  // fits that failed or left their domain, why
};

// sigma at which phi_e_083 is read
const std::vector<double>& fidelity_sigmas();

FidelityRow fidelity_row(const std::string& reading, const Table& runs);

// One Markdown table, a row per reading.
std::string fidelity_markdown(const std::vector<FidelityRow>& rows);

}  // namespace analysis
