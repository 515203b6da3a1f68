// Parameter studies: a base manifest and the keys it sweeps, expanded into
// one run manifest per point plus a make fragment listing them.
//
// Study file (pipeline/studies/NAME.json):
//   { "base":  { ...manifest keys... },
//     "sweep": { "flow.shields": [0.027, 0.043], "sediment.sigma": [0.5, 1.0] },
//     "zip":   false,      // true: sweep lists are paired, not crossed
//     "seeds": [1],        // every point once per seed
//     "seed_per_point": false }  // true: each point's seed mixes the listed one with the
//                                // study's name and the point's swept values (its own bed)
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace bedload {

struct StudyPoint {
  std::string name;  // p000, p001, ...
  nlohmann::json manifest;
};

// The keys a study file may hold (besides "_..." comments).
const std::vector<std::string>& study_keys();

// libFuzzer dictionary for the manifest and study reader: every manifest key,
// every choice value, the study keys and the tokens of the input format
// (tests/fuzz/manifest.dict is this text; make keys-table writes it).
std::string fuzz_dictionary();

// Each manifest is validated like a run's; errors name the study and the point.
// `sets` ("key=value", as --set) apply to every point, after the sweep.
std::vector<StudyPoint> expand_study(const nlohmann::json& study, const std::string& origin,
                                     const std::vector<std::string>& sets = {});

// Writes DIR/runs/<point>.json and DIR/points.mk (make variables and rules).
void write_study(const std::vector<StudyPoint>& points, const std::string& study_name,
                 const std::string& dir);

}  // namespace bedload
