// Speed against error: runs that differ only in one knob (time step,
// stiffness, run length...) compared with the reference value of that knob.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace analysis {

// Reads summaries (files or directories); groups them by scene (every
// parameter but the knob and the seed), averages seeds, and reports for each
// knob value the mean wall time and the relative deviation of Q_s, Phi_E and
// C from the reference value, with its standard error twice: from the seeds'
// block errors combined, and from the seed-to-seed spread of the means (the
// honest one where slow fluctuations outlast a run's blocks). Returns JSON;
// `table` receives the gnuplot table.
// `tied`: keys that change together with the knob (dt scaled with k).
// One completed run summary placed along a knob: its scene (every parameter but the knob, the
// tied keys, the seed and the study's bookkeeping, as JSON text), the knob's value, its seed
// and the tied keys' values.
struct KnobPlace {
  nlohmann::json summary;
  std::string file, scene;
  double value = 0;
  long seed = 0;
  nlohmann::json tied;
};

// The completed summaries of `inputs` (files or directories); throws naming a file whose
// parameters lack the knob.
std::vector<KnobPlace> knob_places(const std::vector<std::string>& inputs, const std::string& knob,
                                   const std::vector<std::string>& tied);

nlohmann::json convergence(const std::vector<std::string>& inputs, const std::string& knob,
                           double reference, std::string& table,
                           const std::vector<std::string>& tied = {});

}  // namespace analysis
