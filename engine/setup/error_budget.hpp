// What a study's runs will be worth before they run: the expected standard error of each
// point's mean and the time step's bias, from the measured error model (the bias studies'
// table, bedload-fit bias: reference_data/error_model.json). The rule that chose the presets
// from it: doc/numerics.md, "The error budget".
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <utility>
#include <vector>

namespace bedload {

// One measured scene of the model: one run's own relative scatter over `averaged_s`, the beds'
// relative scatter, and the time step's bias (value -> bias, its standard error), per observable.
struct ErrorScene {
  double sigma = 0, theta = 0, averaged_s = 0;
  struct Obs {
    double within = 0, bed = 0;
    std::vector<double> dt, bias, bias_se;
  };
  Obs q_s, phi_e, cover;
  std::vector<double> stiffness;  // each bias point's contact stiffness (NaN: not recorded)
};

// Reads the scenes of a bias table (bedload-fit bias --out); throws with the path on bad input.
std::vector<ErrorScene> read_error_model(const std::string& path);

// The measured scene nearest to (sigma, theta) in log sigma and log Theta.
const ErrorScene& nearest_scene(const std::vector<ErrorScene>& model, double sigma, double theta);

struct PointError {
  double q_s = 0, phi_e = 0, cover = 0;  // relative standard error of the point's mean
  double bias_q_s = 0, bias_phi_e = 0, bias_cover = 0;  // |bias| + its s.e. at the point's dt
  std::pair<double, double> signed_q_s, signed_phi_e;   // bias - s.e., bias + s.e.
  const ErrorScene* scene = nullptr;
};

// A point averaged over `averaged_s` seconds on each of `seeds` beds: sqrt((bed^2 +
// within^2 * T_model / T) / seeds), the bias read at the measured dt nearest below or at the
// point's among those at the point's stiffness (NaN where the model has none: a dt below every
// measured one, or a stiffness it never ran).
PointError expected_error(const std::vector<ErrorScene>& model, double sigma, double theta,
                          double dt, double stiffness, double averaged_s, int seeds);

struct StudyPoint;

// The lines `bedload plan` prints after a study's cost: for its scenes (points that differ
// only in the seed, counted as that many beds), the expected relative error of a point's mean
// of Q_s, Phi_E and C (median and range over the scenes), the time step's bias where the
// model measured it, and, for an exponent fitted across the study's sigma or Theta, the bound
// on its bias (the range of the points' biases over the log range of the variable) against
// the floor of its statistical error (a pure power law's slope error): the rule holds the
// first below half the second.
std::string plan_errors(const std::vector<StudyPoint>& points, const std::string& origin,
                        const std::vector<ErrorScene>& model, const std::string& model_path);

}  // namespace bedload
