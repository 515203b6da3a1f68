// The key table (defaults, units, ranges, sources) and the JSON front end.
#include "setup/manifest.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>

#include "core/contact.hpp"
#include "core/marked_block.hpp"
#include "physics/fluid_models/fluid_model.hpp"

namespace bedload {

using nlohmann::json;

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

// How a key's value reaches its Params field: written beside the key, so that
// a key is declared in one entry (name, type, default, range, unit, source and
// field) and everything else (validation, Params, bedload keys, the docs' key
// tables, the fuzz dictionary) reads it from this table.
#define NUMBER(field) [](Params& p, const json& v) { p.field = v.get<double>(); }
#define INTEGER(field) [](Params& p, const json& v) { p.field = static_cast<int>(v.get<double>()); }
#define FLAG(field) [](Params& p, const json& v) { p.field = v.get<bool>(); }

namespace {
// flow.feedback's text: each model's name and description, in the registry's order
const char* fluid_models_doc() {
  static const std::string doc = [] {
    std::string d = "how the pebbles act on the flow: ";
    const auto& models = fluid_models();
    for (size_t i = 0; i < models.size(); ++i)
      d += std::string(i == 0                   ? ""
                       : i + 1 == models.size() ? " or "
                                                : ", ") +
           models[i]->name() + " (" + models[i]->description() + ")";
    return d;
  }();
  return doc.c_str();
}
}  // namespace

// Defaults follow doc/model.md (the paper's model as this engine implements it); "MODEL" below
// names its sections.
const std::vector<KeySpec>& manifest_keys() {
  static const std::vector<KeySpec> keys = {
      {"box.length_x", KeyType::Number, "2.0", 0.3, 1000, "m",
       "box length along the flow (periodic); doc/model.md Scene", nullptr, NUMBER(box_x)},
      {"box.width_y", KeyType::Number, "1.0", 0.3, 1000, "m",
       "box width (periodic); doc/model.md Scene", nullptr, NUMBER(box_y)},
      {"box.height_z", KeyType::Number, "2.0", 0.2, 1000, "m",
       "box height (no lid: pebbles above it are reported)", nullptr, NUMBER(box_z)},
      {"pebble.radius", KeyType::Number, "0.05", 1e-4, 1.0, "m",
       "R, pebbles and roughness spheres; doc/model.md Scene", nullptr, NUMBER(radius)},
      {"pebble.density", KeyType::Number, "2500", 1, 30000, "kg/m^3", "rho_s; doc/model.md Scene",
       nullptr, NUMBER(density_solid)},
      {"sediment.sigma", KeyType::Number, "0.6", 0, 10, "-",
       "sediment supply sigma = N pi R^2/(WL), Eq. 5", nullptr, NUMBER(sigma)},
      {"sediment.count", KeyType::Integer, "-1", -1, 1e7, "-",
       "N directly (-1: from sediment.sigma; give one of the two)", nullptr, INTEGER(pebble_count)},
      {"sediment.initial_lattice", KeyType::Choice, "\"square\"", 0, 0, "-",
       "start (Sect. 2.5, 'a regular lattice'): square (every layer above the last), staggered "
       "(odd layers shifted by half a spacing in x and y, over the pockets of the layer below) or "
       "rained (not a lattice: pebbles at random places, from the seed, in a loose layer of solid "
       "fraction 0.2 from the lattice's first height up, falling from rest)",
       "square|staggered|rained",
       [](Params& p, const json& v) {
         p.staggered_lattice = v == "staggered";
         p.rained_start = v == "rained";
       }},
      {"sediment.partial_layer", KeyType::Choice, "\"block\"", 0, 0, "-",
       "the lattice's top layer when N does not fill it: block (its sites in order, so it starts "
       "as one solid block along x) or scattered (sites drawn at random over the whole area, from "
       "the seed: no start memory of a block; doc/model.md Scene)",
       "block|scattered", [](Params& p, const json& v) { p.scattered_layer = v == "scattered"; }},
      {"bedrock.chi", KeyType::Number, "0.36", 0, 0.54, "-",
       "roughness density chi = N_b pi R^2/(WL), Eq. 4 (RSA below jamming)", nullptr, NUMBER(chi)},
      {"bedrock.height", KeyType::Number, "0.04", 0, 0.1, "m",
       "h_b, top of the roughness spheres (centres at h_b - R)", nullptr, NUMBER(bedrock_height)},
      {"fluid.density", KeyType::Number, "1000", 0, 30000, "kg/m^3", "rho_w", nullptr,
       NUMBER(density_fluid)},
      {"fluid.viscosity", KeyType::Number, "1e-3", 0, 1e6, "Pa s", "eta_w", nullptr,
       NUMBER(viscosity)},
      {"gravity", KeyType::Number, "9.8", 0, 100, "m/s^2", "g", nullptr, NUMBER(gravity)},
      {"flow.shields", KeyType::Number, "0.083", 0, 1, "-",
       "Shields number Theta, sets U* by Eq. 13", nullptr, NUMBER(shields)},
      {"flow.start_shields", KeyType::Number, "0", 0, 1, "-",
       "a bed that starts mobile: Theta at t = 0, falling linearly to flow.shields over "
       "flow.start_ramp (0: flow.shields from the start); the transient should cover the ramp",
       nullptr, NUMBER(start_shields)},
      {"flow.start_ramp", KeyType::Number, "0", 0, 1e6, "s",
       "duration of the fall from flow.start_shields to flow.shields", nullptr, NUMBER(start_ramp)},
      {"flow.kappa", KeyType::Number, "0.41", 0.01, 1, "-", "von Karman constant, Eq. 11", nullptr,
       NUMBER(kappa)},
      {"flow.z0_over_radius", KeyType::Number, "0.0666666666666666667", 1e-6, 1, "-",
       "z0/R (paper z0 = R/15), Eq. 11", nullptr, NUMBER(z0_over_radius)},
      {"flow.feedback", KeyType::Choice, "\"momentum_balance\"", 0, 0, "-", fluid_models_doc(), "",
       [](Params& p, const json& v) { p.fluid_model = find_fluid_model(v.get<std::string>()); },
       fluid_model_names},
      {"flow.fluid_interval", KeyType::Number, "0.01", 1e-5, 1, "s",
       "momentum_balance: simulated time between two fluid solves (the drag the pebbles received "
       "meanwhile is the fluid's momentum sink)",
       nullptr, NUMBER(fluid_interval)},
      {"flow.fluid_inertia", KeyType::Boolean, "false", 0, 0, "-",
       "momentum_balance: keep the fluid's inertia rho eps du/dt (true; the 2 m column then needs "
       "longer than a run to adjust to its bed, doc/model.md) or solve the steady balance at every "
       "solve, the drag linearised (false, default)",
       nullptr, FLAG(fluid_inertia)},
      {"flow.mixing_phi_max", KeyType::Number, "0.6", 0, 1, "-",
       "momentum_balance: phi_m of the mixing length l = kappa int (1 - phi/phi_m) dz, the packing "
       "at which the bed stops the flow's mixing (0.6, near the 0.61 of Maurin et al. 2015; 0: the "
       "run determines it, the running mean of its densest slice's phi, doc/model.md)",
       nullptr, NUMBER(mixing_phi_max)},
      {"flow.forcing", KeyType::Choice, "\"stress\"", 0, 0, "-",
       "momentum_balance: what drives the column at its top, z = box.height_z: stress (the shear "
       "stress rho U*^2, so that the bed as a whole takes Theta) or velocity (the speed of the "
       "clear-water log law, Eq. 11, so that Theta is the Shields number of the undisturbed flow, "
       "Eqs. 12-13, and the stress the bed takes grows with its drag; doc/model.md)",
       "stress|velocity", [](Params& p, const json& v) { p.velocity_forcing = v == "velocity"; }},
      {"flow.roughness_drag", KeyType::Boolean, "false", 0, 0, "-",
       "momentum_balance: the roughness spheres are drag elements of the fluid (the drag law on "
       "the fluid's speed over their exposed part, its frontal area) and count in the mixing "
       "length's phi, over a hydraulically smooth plane (z0 = 0.13 nu/u_w, Nikuradse); false: the "
       "wall law with flow.z0_over_radius stands for the whole bedrock (doc/model.md)",
       nullptr, FLAG(roughness_drag)},
      {"flow.fluctuations", KeyType::Boolean, "false", 0, 0, "-",
       "momentum_balance: each pebble feels a turbulent eddy besides the mean flow, drawn from "
       "the column's Reynolds stress R at its height (w' = r1 u_R, u' = (r3 - r1) u_R, u_R = "
       "sqrt(R/rho_w), normal r from the seed) and renewed after 0.33 l/u_R (Maurin et al. 2015); "
       "the drag it changes is the fluid's too (doc/model.md)",
       nullptr, FLAG(fluctuations)},
      {"flow.lift_coefficient", KeyType::Number, "0", 0, 2, "-",
       "C_L of a vertical lift 1/2 rho_w C_L pi R^2 (u_T^2 - u_B^2), u_T and u_B the flow's speed "
       "relative to the pebble at its top and bottom (Wiberg & Smith 1985 use 0.2; 0: no lift, "
       "the paper's model)",
       nullptr, NUMBER(lift_coefficient)},
      {"flow.drag_scale", KeyType::Number, "1", 0.1, 10, "-",
       "a factor on the drag coefficient of Eqs. 14-15 (1: the paper's sphere law, C_D = "
       "24/Re_p + 0.4); for sensitivity studies (angular natural pebbles take more drag than "
       "spheres) and for the physics guard's deliberate change (doc/tests.md)",
       nullptr, NUMBER(drag_scale)},
      {"flow.stress_scale", KeyType::Number, "1", 0.1, 10, "-",
       "a factor on the shear stress rho_w U*^2 that the flow applies at the scene's Theta (1: "
       "Eq. 13's; the flow then acts at Theta x factor while the scene, its outputs and its fits "
       "keep the nominal Theta); for sensitivity to a stress known only to a factor (a flume's "
       "bed stress is measured to about 10 %) and for the physics guard's deliberate change of "
       "Theta (doc/tests.md)",
       nullptr, NUMBER(stress_scale)},
      {"flow.feedback_counts_fixed", KeyType::Boolean, "false", 0, 0, "-",
       "roughness spheres count in phi (doc/model.md: mobile only)", nullptr,
       FLAG(feedback_counts_fixed)},
      {"flow.solid_fraction_shape", KeyType::Choice, "\"exact_caps\"", 0, 0, "-",
       "how a pebble's volume enters the slices' phi: exact_caps (the sphere's volume inside each "
       "slice) or column (spread evenly over its height 2R); Sect. 2.3 says 'average solid "
       "fraction in slices'",
       "exact_caps|column",
       [](Params& p, const json& v) {
         p.phi_shape = v == "column" ? PhiShape::Column : PhiShape::ExactCaps;
       }},
      {"flow.log_origin", KeyType::Choice, "\"bedrock\"", 0, 0, "-",
       "origin of the Eq. 11 log law: bedrock (z from the plane z = 0, the paper's text) or "
       "bed_surface (from the top of the highest slice with phi >= phi_b, less "
       "flow.log_origin_depth; beyond the text, doc/model.md)",
       "bedrock|bed_surface",
       [](Params& p, const json& v) {
         p.log_origin = v == "bed_surface" ? LogOrigin::BedSurface : LogOrigin::Bedrock;
       }},
      {"flow.log_origin_depth", KeyType::Number, "0", 0, 10, "R",
       "bed_surface: the origin lies this far (in R) below the top of the dense region", nullptr,
       NUMBER(log_origin_depth)},
      {"flow.phi_b", KeyType::Number, "0.5", 0, 1, "-", "solid-fraction threshold phi_b", nullptr,
       NUMBER(phi_b)},
      {"flow.solid_fraction_moments", KeyType::Boolean, "true", 0, 0, "-",
       "exact O(N) moment method for phi when 2R/slice is whole (else slice sweep); same numbers "
       "to rounding",
       nullptr, FLAG(solid_fraction_moments)},
      {"flow.slice_over_radius", KeyType::Number, "0.285714285714285714", 0.01, 10, "-",
       "slice height / R (paper R/3.5)", nullptr, NUMBER(slice_over_radius)},
      {"contact.stiffness", KeyType::Number, "2e8", 1e2, 1e12, "N/m", "k, Eq. 8", nullptr,
       NUMBER(stiffness)},
      {"contact.damping_mode", KeyType::Choice, "\"per_pair_restitution\"", 0, 0, "-",
       "how Gamma is set (doc/model.md Contacts)",
       "bedrock_restitution|per_pair_restitution|literal",
       [](Params& p, const json& v) {
         p.damping_mode = v == "literal"                ? DampingMode::Literal
                          : v == "per_pair_restitution" ? DampingMode::PerPairRestitution
                                                        : DampingMode::BedrockRestitution;
       }},
      {"contact.restitution", KeyType::Number, "0.1", 0.001, 0.999, "-",
       "e for the restitution modes, Eq. 9 (default 0.1, chosen by the calibration score; the "
       "paper states 0.3, its printed Gamma gives 0.085: doc/model.md)",
       nullptr, NUMBER(restitution)},
      {"contact.damping", KeyType::Number, "2e4", 0, 1e9, "kg/s",
       "Gamma for damping_mode literal (paper's printed value)", nullptr, NUMBER(damping_literal)},
      {"contact.friction", KeyType::Number, "0.6", 0, 10, "-", "mu, Coulomb cap of Eq. 10", nullptr,
       NUMBER(friction)},
      {"contact.tangential_damping", KeyType::Number, "5", 0, 1e9, "kg/s",
       "G, regularisation of Eq. 10 (paper's printed value)", nullptr, NUMBER(tangential_damping)},
      {"contact.edge_correction", KeyType::Boolean, "true", 0, 0, "-",
       "weight the damping term by the in-contact fraction of a step (doc/numerics.md)", nullptr,
       FLAG(edge_correction)},
      {"time.dt", KeyType::Number, "1e-6", 1e-9, 1e-2, "s", "time step (paper 1e-6)", nullptr,
       NUMBER(dt)},
      {"time.duration", KeyType::Number, "20", 1e-5, 1e6, "s",
       "simulated time (at least one output.window)", nullptr, NUMBER(duration)},
      {"time.transient", KeyType::Number, "5", 0, 1e6, "s",
       "time discarded before the means (< duration)", nullptr, NUMBER(transient)},
      {"time.adaptive", KeyType::Boolean, "false", 0, 0, "-",
       "detect the end of the transient (MSER on q_s, at least time.transient) and stop once Q_s "
       "and Phi_E reach time.target_rel_error (time.duration is then the maximum)",
       nullptr, FLAG(adaptive)},
      {"time.target_rel_error", KeyType::Number, "0.02", 1e-4, 1, "-",
       "relative standard error of Q_s and Phi_E at which an adaptive run stops", nullptr,
       NUMBER(target_rel_error)},
      {"time.force_dt", KeyType::Boolean, "false", 0, 0, "-",
       "accept a dt beyond the stability bound", nullptr, FLAG(force_dt)},
      {"neighbors.skin_over_radius", KeyType::Number, "0.1", 0.001, 2, "-", "Verlet-list skin / R",
       nullptr, NUMBER(skin_over_radius)},
      {"neighbors.near_skin_over_radius", KeyType::Number, "0.01", 0, 2, "-",
       "near lists drawn from the Verlet list: twice the largest allowance a pebble may travel "
       "before they are redrawn / R (each pebble's own allowance follows its speed; 0 or not above "
       "25 dt: scan the whole list every step; results are the same)",
       nullptr, NUMBER(near_skin_over_radius)},
      {"output.window", KeyType::Number, "0.1", 1e-5, 1e6, "s",
       "q_s window delta t, Eq. 17 (paper 100 ms)", nullptr, NUMBER(window)},
      {"output.sample_interval", KeyType::Number, "0.01", 1e-6, 1e6, "s",
       "cover, profile and health sampling", nullptr, NUMBER(sample_interval)},
      {"output.snapshot_interval", KeyType::Number, "1.0", 0, 1e6, "s",
       "particle snapshots (0: final state only)", nullptr, NUMBER(snapshot_interval)},
      {"output.cover_threshold", KeyType::Number, "0.1", 0, 1, "-",
       "static if speed < this x the largest speed, Eq. 18", nullptr, NUMBER(cover_threshold)},
      {"output.cover_speed_floor", KeyType::Number, "0.01", 0, 100, "m/s",
       "static also needs speed < this floor at least: a pebble slower than the floor is static "
       "whatever the largest speed (a bed at rest reads C = sigma; 0: the paper's relative rule "
       "alone), Eq. 18",
       nullptr, NUMBER(cover_speed_floor)},
      {"output.impact_energy", KeyType::Choice, "\"mobile_impacts\"", 0, 0, "-",
       "Eq. 19-20 reading: all_contacts (damping work of every pebble-bedrock contact) or "
       "mobile_impacts (only contacts a pebble began while mobile by the Eq. 18 rule, over their "
       "first output.impact_duration)",
       "all_contacts|mobile_impacts",
       [](Params& p, const json& v) {
         p.impact_energy =
             v == "mobile_impacts" ? ImpactEnergy::MobileImpacts : ImpactEnergy::AllContacts;
       }},
      {"output.impact_duration", KeyType::Number, "0", 0, 1e6, "T_coll",
       "mobile_impacts: count each contact's first this many bedrock collision times (0: the whole "
       "contact)",
       nullptr, NUMBER(impact_duration)},
      {"output.progress", KeyType::Boolean, "true", 0, 0, "-",
       "progress lines on stderr for runs longer than a few seconds", nullptr, FLAG(progress)},
      {"fidelity", KeyType::Choice, "\"custom\"", 0, 0, "-",
       "preset of time.dt, time.duration, time.transient (keys given explicitly win); see "
       "doc/manifest.md, Fidelity presets",
       "custom|paper|long|standard|fast", nullptr},
      {"seed", KeyType::Integer, "1", 0, 9.007199254740992e15, "-",
       "random seed (the roughness placement; a scattered partial layer, a rained start and the "
       "turbulent fluctuations draw from it too)",
       nullptr, [](Params& p, const json& v) { p.seed = v.get<std::uint64_t>(); }},
  };
  return keys;
}
#undef NUMBER
#undef INTEGER
#undef FLAG

// Fidelity presets: defaults for the keys that trade cost against error,
// chosen from the speed-against-error study (doc/manifest.md, Fidelity presets).
const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>& presets() {
  static const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>> p =
      {
          {"paper", {{"time.dt", 1e-6}, {"time.duration", 60.0}, {"time.transient", 5.0}}},
          {"long", {{"time.dt", 2e-6}, {"time.duration", 30.0}, {"time.transient", 5.0}}},
          {"standard", {{"time.dt", 2e-6}, {"time.duration", 10.0}, {"time.transient", 2.0}}},
          {"fast", {{"time.dt", 5e-6}, {"time.duration", 15.0}, {"time.transient", 4.0}}},
      };
  return p;
}

namespace {

void flatten(const json& j, const std::string& prefix, std::map<std::string, json>& out) {
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string key = prefix.empty() ? it.key() : prefix + "." + it.key();
    if (it.value().is_object())
      flatten(it.value(), key, out);
    else
      out[key] = it.value();
  }
}

}  // namespace

std::string choices_of(const KeySpec& k) { return k.choices_now ? k.choices_now() : k.choices; }

namespace {

const KeySpec* find_key(const std::string& name) {
  for (const auto& k : manifest_keys())
    if (name == k.name) return &k;
  return nullptr;
}

std::string range_text(const KeySpec& k) {
  std::ostringstream s;
  switch (k.type) {
    case KeyType::Boolean:
      return "true or false";
    case KeyType::Choice:
      s << "one of " << choices_of(k);
      return s.str();
    case KeyType::Integer:
      s << "an integer in [" << k.min << ", " << k.max << "]";
      return s.str();
    case KeyType::Number:
      s << "a number in [" << k.min << ", " << k.max << "]";
      return s.str();
  }
  return "";
}

[[noreturn]] void reject(const std::string& origin, const KeySpec& k, const json& v,
                         const std::string& why) {
  throw ManifestError(origin + ": key '" + k.name + "' = " + v.dump() + ": " + why +
                      "; allowed: " + range_text(k) + " (" + k.unit + ")");
}

void check_value(const std::string& origin, const KeySpec& k, const json& v) {
  switch (k.type) {
    case KeyType::Boolean:
      if (!v.is_boolean()) reject(origin, k, v, "not a boolean");
      return;
    case KeyType::Choice: {
      if (!v.is_string()) reject(origin, k, v, "not a string");
      const std::string s = v.get<std::string>();
      std::string all = choices_of(k);
      std::stringstream ss(all);
      std::string c;
      while (std::getline(ss, c, '|'))
        if (c == s) return;
      reject(origin, k, v, "unknown choice");
    }
    case KeyType::Integer:
    case KeyType::Number: {
      if (!v.is_number()) reject(origin, k, v, "not a number");
      const double x = v.get<double>();
      if (!std::isfinite(x)) reject(origin, k, v, "not finite");
      if (k.type == KeyType::Integer && std::floor(x) != x) reject(origin, k, v, "not an integer");
      if (x < k.min || x > k.max) reject(origin, k, v, "out of range");
      return;
    }
  }
}

}  // namespace

json parse_manifest_text(const std::string& text, const std::string& origin) {
  try {
    return json::parse(text, nullptr, true, /*ignore_comments=*/true);
  } catch (const json::exception& e) {  // syntax, or a number beyond double (out_of_range)
    throw ManifestError(origin + ": not valid JSON: " + e.what());
  }
}

json load_json_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ManifestError(path + ": cannot open manifest");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_manifest_text(ss.str(), path);
}

void apply_override(json& input, const std::string& assignment) {
  if (!input.is_object())
    throw ManifestError("--set: a manifest is a JSON object, this one is not");
  if (input.contains("__overrides__") && !input["__overrides__"].is_object())
    throw ManifestError(
        "--set: '__overrides__' is reserved for --set and must be an object of keys");
  try {
    (void)json(assignment).dump();  // the text ends up in messages and outputs as JSON
  } catch (const json::exception&) {
    throw ManifestError("--set: the assignment is not valid UTF-8 text");
  }
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0)
    throw ManifestError("--set '" + assignment + "': expected key.path=value");
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  json value;
  try {
    value = json::parse(text);
  } catch (const json::exception&) {
    value = text;  // bare words are strings: --set contact.damping_mode=literal
  }
  // Write as a flat key; resolve_manifest flattens nested input first, so a
  // flat override wins over a nested value.
  input["__overrides__"][key] = value;
}

json resolve_manifest(const json& input, const std::string& origin) {
  if (!input.is_object()) throw ManifestError(origin + ": a manifest is a JSON object");
  std::map<std::string, json> given;
  json body = input;
  json overrides = json::object();
  if (body.contains("__overrides__")) {
    if (!body["__overrides__"].is_object())
      throw ManifestError(origin +
                          ": '__overrides__' is reserved for --set and must be an object of keys");
    overrides = body["__overrides__"];
    body.erase("__overrides__");
  }
  // Keys starting with '_' are comments or provenance (e.g. "_comment", "_study").
  for (auto it = body.begin(); it != body.end();) {
    if (!it.key().empty() && it.key()[0] == '_')
      it = body.erase(it);
    else
      ++it;
  }
  flatten(body, "", given);
  for (auto it = overrides.begin(); it != overrides.end(); ++it) {
    if (!find_key(it.key()))
      throw ManifestError("--set: unknown key '" + it.key() + "' (see 'bedload keys')");
    given[it.key()] = it.value();
  }
  for (const auto& [name, v] : given) {
    const KeySpec* k = find_key(name);
    if (!k) throw ManifestError(origin + ": unknown key '" + name + "' (see 'bedload keys')");
    check_value(origin, *k, v);
  }
  if (given.count("sediment.sigma") && given.count("sediment.count") &&
      given["sediment.count"].get<double>() >= 0)
    throw ManifestError(origin + ": give one of 'sediment.sigma' and 'sediment.count', not both");
  if (given.count("fidelity") && given["fidelity"] != "custom") {
    for (const auto& [name, values] : presets())
      if (given["fidelity"] == name)
        for (const auto& [key, v] : values)
          if (!given.count(key)) given[key] = v;
  }
  json resolved = json::object();
  for (const auto& k : manifest_keys()) {
    auto it = given.find(k.name);
    resolved[k.name] = it != given.end() ? it->second : json::parse(k.fallback);
  }
  return resolved;
}

Params params_from_resolved(const json& r, const std::string& origin) {
  Params p;
  for (const KeySpec& k : manifest_keys()) {
    if (!k.store) continue;  // read by resolve_manifest itself (fidelity)
    if (!r.contains(k.name))
      throw ManifestError(origin + ": resolved manifest lacks '" + k.name + "'");
    k.store(p, r.at(k.name));
  }
  return p;
}

void check_consistency(const Params& p, const Derived& d, const std::string& origin) {
  auto fail = [&](const std::string& msg) { throw ManifestError(origin + ": " + msg); };
  if (p.density_solid <= p.density_fluid)
    fail("pebble.density must exceed fluid.density (immersed weight would not pull down)");
  if (p.transient >= p.duration)
    fail("time.transient = " + std::to_string(p.transient) +
         " must be below time.duration = " + std::to_string(p.duration));
  if (p.window > p.duration)
    fail("output.window = " + std::to_string(p.window) + " s must not exceed time.duration = " +
         std::to_string(p.duration) + " s (a run needs at least one window)");
  if (p.window < p.dt) fail("output.window must be at least time.dt");
  if (p.sample_interval < p.dt) fail("output.sample_interval must be at least time.dt");
  if (p.start_shields > 0 && !(p.start_ramp > 0))
    fail(
        "flow.start_shields needs flow.start_ramp > 0 (the time over which Theta falls to "
        "flow.shields)");
  if (const std::string why = p.fluid_model->check(p, d); !why.empty()) fail(why);
  if (!p.fluid_model->keeps_column() && p.velocity_forcing)
    fail("flow.forcing = velocity needs a fluid column: flow.feedback = momentum_balance");
  if (!p.fluid_model->keeps_column() && p.roughness_drag)
    fail("flow.roughness_drag = true needs a fluid column: flow.feedback = momentum_balance");
  if (!p.fluid_model->keeps_column() && p.fluctuations)
    fail(
        "flow.fluctuations = true needs a fluid column (its Reynolds stress): flow.feedback = "
        "momentum_balance");
  if (p.bedrock_height > 2 * p.radius)
    fail("bedrock.height must be at most 2 pebble.radius (roughness spheres sit on z = 0)");
  // neighbour grid needs 3 cells per periodic direction
  const double cutoff = 2 * p.radius * (1 + 0.5 * p.skin_over_radius);
  if (p.box_x < 3 * cutoff || p.box_y < 3 * cutoff)
    fail("box.length_x and box.width_y must each be at least " + std::to_string(3 * cutoff) +
         " m (3 neighbour cells of 2R + skin)");
  // the list must reach the pairs the contact-edge weighting looks at
  const double margin = p.edge_correction ? edge_margin(p.dt) : 0.0;
  if (p.skin_over_radius * p.radius <= 2 * margin) {
    std::ostringstream msg;
    msg << "neighbors.skin_over_radius = " << p.skin_over_radius
        << " is too small for time.dt = " << p.dt
        << ": the skin must exceed 2 x 25 dt = " << 2 * margin << " m (allowed: skin_over_radius > "
        << 2 * margin / p.radius << ")";
    fail(msg.str());
  }
  // lattice capacity: layers of spacing 2.02 R from z = 8 cm (scaled with R) up to the lid
  const double a = 2.02 * p.radius;
  const long per_layer =
      static_cast<long>(std::floor(p.box_x / a)) * static_cast<long>(std::floor(p.box_y / a));
  const double z_first = 1.6 * p.radius;  // 8 cm for R = 5 cm (paper Sect. 2.5)
  const long layers = static_cast<long>(std::floor((p.box_z - p.radius - z_first) / a)) + 1;
  // a site may be skipped where it would touch a roughness sphere; keep a margin
  const long capacity = std::max(0L, layers) * per_layer;
  if (d.n_pebbles > 0.85 * capacity) {
    std::ostringstream s;
    s << "sediment supply too large for the box: N = " << d.n_pebbles
      << " pebbles (sigma = " << d.n_pebbles * kPi * p.radius * p.radius / (p.box_x * p.box_y)
      << ") but the initial lattice holds about " << static_cast<long>(0.85 * capacity)
      << "; allowed sediment.sigma up to "
      << 0.85 * capacity * kPi * p.radius * p.radius / (p.box_x * p.box_y)
      << " for this box (raise box.height_z)";
    fail(s.str());
  }
  if (d.pebble_pebble.restitution == 0 || d.pebble_plane.restitution == 0)
    fail(
        "contact damping is overdamped for some contact type (Gamma^2 >= 4 m* k): lower "
        "contact.damping or raise contact.restitution");
  const double bound = stable_dt_bound(p, d);
  if (p.dt > bound && !p.force_dt) {
    std::ostringstream s;
    s << "time.dt = " << p.dt << " s exceeds the stability bound " << bound
      << " s for contact.stiffness = " << p.stiffness
      << " (see doc/numerics.md); lower time.dt or set time.force_dt = true";
    fail(s.str());
  }
}

std::string keys_text() {
  std::ostringstream s;
  for (const auto& k : manifest_keys())
    s << k.name << " = " << json::parse(k.fallback).dump() << "  [" << k.unit
      << "]  allowed: " << range_text(k) << "\n    " << k.doc << "\n";
  return s.str();
}

std::string splice_key_table(const std::string& text, const std::string& origin) {
  std::string out = text;
  if (!splice_marked_block(out, "keys", keys_markdown()))
    throw ManifestError(
        origin + ": no '<!-- keys:begin -->' ... '<!-- keys:end -->' block for the key table");
  return out;
}

std::string keys_markdown() {
  std::ostringstream s;
  s << "| key | default | allowed | unit | meaning |\n|---|---|---|---|---|\n";
  for (const auto& k : manifest_keys()) {
    s << "| `" << k.name << "` | `" << json::parse(k.fallback).dump() << "` | ";
    switch (k.type) {
      case KeyType::Boolean:
        s << "true, false";
        break;
      case KeyType::Choice: {
        std::string c = choices_of(k);
        for (auto& ch : c)
          if (ch == '|') ch = ',';
        s << c;
        break;
      }
      default:
        s << "[" << k.min << ", " << k.max << "]";
    }
    s << " | " << k.unit << " | " << k.doc << " |\n";
  }
  return s.str();
}

}  // namespace bedload
