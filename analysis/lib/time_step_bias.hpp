// The bias of a numerical knob (the time step, the stiffness), measured on
// paired runs: every seed run at the reference value and at each other value,
// same bed and same start, so that the bed-to-bed part of the scatter cancels
// in each pair's difference.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace analysis {

// One observable of the bias table: its name in the summaries, and the bias
// it should resolve (relative; the table gives the seeds that takes).
struct BiasObservable {
  std::string name;
  double target;
};

// Q_s (3 %), Phi_E, C, the impact rate, the energy per impact and the
// pebbles' kinetic energy (5 % each). The energy per impact is Phi_E over
// the impact rate, run by run.
const std::vector<BiasObservable>& bias_observables();

// Reads summaries (files or directories) and groups them into scenes (every
// parameter but the knob, the tied keys and the seed). In each scene, each
// knob value is paired seed by seed with the reference value; per observable:
// the relative bias mean(x - r) / mean(r), its standard error from the
// pairs' scatter (and, for comparison, the unpaired one), the reference
// runs' own relative error (median of stderr / mean: one run's statistical
// error), and the seeds a 2-standard-error resolution of the target takes.
// Per scene, `scatter` splits the reference runs' seed scatter into one run's own
// fluctuations (half the variance of the pair differences at the nearest other knob value)
// and the beds' part (the rest), the two terms of the error budget (doc/numerics.md).
// A seed without its reference run is left out of the pairs. `table`
// receives a gnuplot table, one block per scene.
nlohmann::json paired_bias(const std::vector<std::string>& inputs, const std::string& knob,
                           double reference, const std::vector<std::string>& tied,
                           std::string& table);

// The table of paired_bias's result as Markdown: a row per knob value and scene, the bias of
// each observable in per cent with its standard error, and a last row per scene with one
// run's error and the seeds each target takes.
std::string bias_markdown(const nlohmann::json& bias);

}  // namespace analysis
