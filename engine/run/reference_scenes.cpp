// The reference scenes and their fingerprints (reference_scenes.hpp).
#include "run/reference_scenes.hpp"

#include <cstring>
#include <sstream>

#include "run/run.hpp"
#include "setup/manifest.hpp"

namespace bedload {

using nlohmann::json;

const std::vector<ReferenceScene>& reference_scenes() {
  // 50 pebbles in a 0.4 m x 0.4 m box (sigma = 2.45, three lattice layers)
  // falling onto the roughness and each other, in the flow: every kind of
  // contact, the feedback and the drag take part
  auto falling = [](const char* feedback) {
    return json{{"sediment", {{"count", 50}}},
                {"box", {{"length_x", 0.4}, {"width_y", 0.4}}},
                {"time", {{"dt", 1e-5}, {"duration", 0.3}, {"transient", 0.1}}},
                {"flow", {{"feedback", feedback}}},
                {"output", {{"progress", false}}}};
  };
  // the keys of the recorded studies (pipeline/studies: the standard preset's
  // dt, Theta, sigma, chi, h_b, seed, no snapshots) under the default model,
  // flowing and at rest
  auto campaign = [](double shields, double sigma) {
    return json{{"box", {{"length_x", 0.4}, {"width_y", 0.4}}},
                {"sediment", {{"sigma", sigma}}},
                {"bedrock", {{"chi", 0.2}, {"height", 0.06}}},
                {"flow", {{"shields", shields}}},
                {"time", {{"dt", 2e-6}, {"duration", 0.3}, {"transient", 0.1}}},
                {"output", {{"progress", false}, {"snapshot_interval", 0}}},
                {"seed", 7}};
  };
  static const std::vector<ReferenceScene> scenes = {
      {"momentum_balance", falling("momentum_balance")},
      {"two_region", falling("two_region")},
      {"campaign", campaign(0.061, 1.0)},
      {"campaign_at_rest", campaign(0.0, 0.3)},
  };
  return scenes;
}

namespace {
void mix_bits(std::uint64_t& h, double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  for (int k = 0; k < 8; ++k) {
    h ^= (b >> (8 * k)) & 0xff;
    h *= 1099511628211ull;
  }
}
}  // namespace

std::uint64_t state_fingerprint(const State& s) {
  std::uint64_t h = 1469598103934665603ull;
  for (auto* v :
       {&s.peb.x, &s.peb.y, &s.peb.z, &s.peb.vx, &s.peb.vy, &s.peb.vz, &s.peb.wx, &s.peb.wy,
        &s.peb.wz, &s.column.u})  // (the fluid column is empty under the two-region rule)
    for (double x : *v) mix_bits(h, x);
  return h;
}

std::uint64_t summary_fingerprint(const json& summary) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char* q : {"Q_s", "Phi_E", "cover"})
    for (const char* f : {"mean", "stderr"}) mix_bits(h, summary.at(q).at(f).get<double>());
  return h;
}

std::string fingerprints_now(const std::vector<std::string>& overrides) {
  std::ostringstream out;
  for (const ReferenceScene& scene : reference_scenes()) {
    json in = scene.manifest;
    for (const std::string& o : overrides) apply_override(in, o);
    const std::string origin = "reference scene " + scene.name;
    const Params p = params_from_resolved(resolve_manifest(in, origin), origin);
    check_consistency(p, derive(p), origin);
    const RunResult r = run_simulation(p, {});
    out << scene.name << " " << std::hex << state_fingerprint(r.state) << std::dec << "\n";
    out << scene.name << ".summary " << std::hex << summary_fingerprint(r.summary) << std::dec
        << "\n";
  }
  return out.str();
}

}  // namespace bedload
