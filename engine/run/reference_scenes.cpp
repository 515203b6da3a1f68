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
  // the other modes the studies and the readings use (pipeline/studies, pipeline/readings):
  // the paper's rule with the bed-surface origin, the column phi, e = 0.3 at the bedrock,
  // every contact's energy, a staggered start; the momentum balance with inertia, its own
  // phi_m, each impact's first collision time, the printed Gamma, a rained and ramped start;
  // an adaptive run
  auto modes = [&](bool paper_rule) {
    json m = falling(paper_rule ? "two_region" : "momentum_balance");
    if (paper_rule) {
      m["flow"]["log_origin"] = "bed_surface";
      m["flow"]["log_origin_depth"] = 0.47;
      m["flow"]["solid_fraction_shape"] = "column";
      m["contact"] = {{"damping_mode", "bedrock_restitution"}, {"restitution", 0.3}};
      m["output"]["impact_energy"] = "all_contacts";
      m["sediment"]["initial_lattice"] = "staggered";
    } else {
      m["flow"]["fluid_inertia"] = true;
      m["flow"]["mixing_phi_max"] = 0;
      m["flow"]["start_shields"] = 0.15;
      m["flow"]["start_ramp"] = 0.1;
      m["output"]["impact_duration"] = 1;
      m["contact"] = {{"damping_mode", "literal"}};
      m["sediment"]["initial_lattice"] = "rained";
    }
    return m;
  };
  json adaptive = campaign(0.083, 0.6);
  adaptive["time"] = {{"dt", 1e-5},
                      {"duration", 0.6},
                      {"transient", 0.05},
                      {"adaptive", true},
                      {"target_rel_error", 0.5}};
  adaptive["output"]["window"] = 0.01;
  static const std::vector<ReferenceScene> scenes = {
      {"momentum_balance", falling("momentum_balance")},
      {"two_region", falling("two_region")},
      {"campaign", campaign(0.061, 1.0)},
      {"campaign_at_rest", campaign(0.0, 0.3)},
      {"two_region_modes", modes(true)},
      {"momentum_balance_modes", modes(false)},
      {"adaptive", adaptive},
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
