// Each run's claimed standard error against the scatter of seeds at the same scene.
//
// Two runs that differ only in their seed (another bed and start) differ by
// z = (x_a − x_b) / √(e_a² + e_b²) in units of their claimed errors. Over every such
// pair of a study, rms(z) is 1 when the errors hold the seeds' scatter, above 1 when the
// seeds scatter more than the errors claim (the beds' share, which no run's own error can
// hold, or an error estimate that is too small), below 1 when the errors are too large.
// Per study, observable (Q_s, Φ_E, C) and regime (the bedrock, σ ≤ 0.6; a cover, σ > 0.6).
#pragma once

#include <string>
#include <vector>

#include "lib/summaries.hpp"

namespace analysis {

struct ScatterRow {
  std::string study, observable, regime;
  int pairs = 0;
  double rms_z = 0;
  double median_abs_z = 0;
};

// A scene's runs are paired whichever folders hold them; a row's study names those folders.
// Pairs where both errors are zero (a value with no scatter, e.g. a full cover) are left out.
std::vector<ScatterRow> seed_scatter(const Table& runs);

std::string seed_scatter_markdown(const std::vector<ScatterRow>& rows);

}  // namespace analysis
