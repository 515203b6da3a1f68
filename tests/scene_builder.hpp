// Test helper: small hand-made scenes on top of the engine's own stages.
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "physics/neighbors.hpp"
#include "physics/step.hpp"
#include "run/observables.hpp"
#include "setup/manifest.hpp"

namespace bedload::test {

// Defaults with "no fluid, no gravity" unless the overrides say otherwise.
inline Params vacuum_params(const nlohmann::json& overrides = nlohmann::json::object()) {
  nlohmann::json in = {{"fluid", {{"density", 0.0}, {"viscosity", 0.0}}},
                       {"gravity", 0.0},
                       {"flow", {{"shields", 0.0}, {"feedback", "none"}}},
                       {"bedrock", {{"chi", 0.0}}},
                       {"sediment", {{"count", 0}}},
                       {"output", {{"progress", false}}}};
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    const auto dot = it.key().find('.');
    if (dot == std::string::npos)
      in[it.key()] = it.value();
    else
      in[it.key().substr(0, dot)][it.key().substr(dot + 1)] = it.value();
  }
  if (!in["sediment"].contains("count")) in["sediment"]["count"] = 0;
  return params_from_resolved(resolve_manifest(in, "test"), "test");
}

struct Body {
  double x, y, z, vx = 0, vy = 0, vz = 0, wx = 0, wy = 0, wz = 0;
};

// A state with the given pebbles and roughness spheres (centres given).
inline State custom_state(const Model& m, const std::vector<Body>& pebbles,
                          const std::vector<Body>& spheres = {}) {
  State s;
  s.peb.resize(static_cast<int>(pebbles.size()));
  for (size_t i = 0; i < pebbles.size(); ++i) {
    const Body& b = pebbles[i];
    s.peb.x[i] = b.x;
    s.peb.y[i] = b.y;
    s.peb.z[i] = b.z;
    s.peb.vx[i] = b.vx;
    s.peb.vy[i] = b.vy;
    s.peb.vz[i] = b.vz;
    s.peb.wx[i] = b.wx;
    s.peb.wy[i] = b.wy;
    s.peb.wz[i] = b.wz;
  }
  s.bed.n = static_cast<int>(spheres.size());
  for (const Body& b : spheres) {
    s.bed.x.push_back(b.x);
    s.bed.y.push_back(b.y);
    s.bed.z.push_back(b.z);
  }
  prepare_state(m, s);
  return s;
}

inline Model model_of(const Params& p) {
  Model m = make_model(p);
  m.d.n_pebbles = 0;  // custom scenes set their own
  return m;
}

}  // namespace bedload::test
