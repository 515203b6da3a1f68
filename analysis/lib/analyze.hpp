// From a table of runs to every fit of the paper (Eqs. 21-27, 32-34), as
// JSON plus whitespace tables for gnuplot.
#pragma once

#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "lib/law_registry.hpp"
#include "lib/laws.hpp"
#include "lib/summaries.hpp"

namespace analysis {

struct Options {
  std::optional<double> theta_c;  // fix the threshold instead of fitting it
  double tail_sigma_min = 1.0;    // Eq. 33 uses sigma above this
  double exp_cover_phi = 1.0;     // phi of the exponential cover model (Fig. 14 curves)
  laws::Rock rock;
};

struct Output {
  nlohmann::json fits;                        // the fits.json document
  std::map<std::string, std::string> tables;  // name.dat -> text
  int failures = 0;
};

Output analyze(const Table& t, const Options& opt);

// The first family's threshold in a fits document (or the threshold study's, which has the same
// form): what --theta-c-from reads and what a study fitted with it carries; none if no family has
// one.
std::optional<double> first_theta_c(const nlohmann::json& fits);

}  // namespace analysis
