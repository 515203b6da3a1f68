// Fit regression: two fits.json documents made from the same summaries must
// give the same fitted values; this guards the analysis code and the fits,
// apart from the engine (reference_data/summaries/, make fit-regression).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace analysis {

struct RegressResult {
  int compared = 0;                   // values compared
  std::vector<std::string> problems;  // "what: recorded vs now"
};

// Every fit (by law and subset: ok flag, parameters and standard errors) and
// every family threshold (theta_c, theta_i by chi and h_b) of `recorded`
// against `now`, then every other field of the two documents (covariances,
// chi2, point counts, status, notes, methods, the rock; the inputs by file
// name; not the provenance), numbers within relative tolerance rtol (absolute
// 1e-300 for zeros), text exactly. Any other JSON document (bedload-fit
// longterm's) is compared field by field the same way.
RegressResult regress_fits(const nlohmann::json& recorded, const nlohmann::json& now, double rtol);

}  // namespace analysis
