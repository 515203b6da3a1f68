// Reading the engine's run summaries into a table of runs.
#pragma once

#include <cmath>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "core/window_series.hpp"

namespace analysis {

struct Run {
  std::string file;
  std::string hash;                               // FNV-1a 64 of the file's bytes, hex
  double theta = 0, sigma = 0, chi = 0, h_b = 0;  // sigma: realised N pi R^2 / (W L)
  double sigma_nominal = 0;                       // as requested (groups runs)
  double q_s = 0, q_s_err = 0;                    // kg/(m s)
  double phi_e = 0, phi_e_err = 0;                // W/m^2
  double cover = 0, cover_err = 0;
  // the momentum budget: drag on the pebbles / (rho_w U*^2 W L), and (momentum balance) the fluid's
  // stress on the bedrock / rho_w U*^2; NaN where the summary has none (older engines, other
  // feedbacks)
  double drag_budget = NAN, drag_budget_err = NAN, bed_fluid_stress = NAN;
  double shields_total = NAN;  // the stress the bed took in Shields units (NaN: not recorded)
  // the engine's direct outputs beside Q_s, Phi_E and C (NaN: not recorded): impacts on the
  // bedrock per area and time, 1/(m^2 s); the pebbles' kinetic energy, J; the power dissipated
  // in pebble-pebble contacts and by friction on the bedrock, W/m^2
  double impact_rate = NAN, kinetic_energy = NAN, pair_dissipation = NAN, bed_friction = NAN;
  double g = 9.8, rho_s = 2500, rho_w = 1000, radius = 0.05;
  long long seed = 0;   // the run's random seed (ensembles group by it)
  std::string reading;  // the model reading the run used (derived.reading), "" for older engines
  std::string engine;   // the engine's version and git describe
  // the engine's physics stamp (the hash of its reference scenes' fingerprints and its keys'
  // defaults, engine/setup/physics_stamp.hpp), "" if not recorded
  std::string physics;
  nlohmann::json parameters;  // the run's resolved manifest (families: analyze.cpp)
  // every window series' time mean and its error, indexed as bedload::window_series()
  // (engine/core/window_series.hpp); NaN where the summary gives none
  std::vector<double> series_mean, series_err;
  double mean(bedload::Series s) const { return series_mean[bedload::index_of(s)]; }
  double err(bedload::Series s) const { return series_err[bedload::index_of(s)]; }
};

struct Table {
  std::vector<Run> runs;
  std::vector<std::string> skipped;  // "file: why"
  // what every summary read cost, skipped ones too (the report's compute section)
  double simulated_s = 0, wall_s = 0;
};

// The summary files named by paths: files as given, directories searched
// recursively for *.summary.json; sorted. Throws for a path that does not exist.
std::vector<std::string> summary_files(const std::vector<std::string>& paths);

// Files and directories (searched recursively for *.summary.json). Runs that
// did not complete are skipped (listed in skipped); a file that is not a run
// summary at all (damaged, truncated, HDF5, other JSON) throws, naming it.
Table read_summaries(const std::vector<std::string>& paths);

// Run from one summary's JSON; throws std::runtime_error naming the missing field.
Run run_from_summary(const nlohmann::json& j, const std::string& file);

// Throws std::runtime_error, listing the stamps, when the runs do not all
// share one physics version (an unrecorded stamp counts as one more).
void require_one_physics(const Table& t);

std::string fnv1a64_hex(const std::string& bytes);

}  // namespace analysis
