// Fuzz target for the manifest reader and the study expander (libFuzzer).
//
// Input: optional override lines "set:KEY=VALUE\n" (as --set), then JSON
// text. A JSON object with "base", "sweep", "zip" or "seeds" is expanded as a
// study, anything else is read as a run manifest. Every bad input must end in
// ManifestError (the clear message a user sees); any other exception, a
// crash, a sanitizer report or an accepted value outside its key's range is
// a finding (abort).
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "setup/manifest.hpp"
#include "setup/study.hpp"

using namespace bedload;
using nlohmann::json;

namespace {

[[noreturn]] void finding(const std::string& what) {
  std::fprintf(stderr, "fuzz finding: %s\n", what.c_str());
  std::abort();
}

// A manifest that was accepted: every key within its declared range and the
// derived quantities usable.
void check_accepted(const json& resolved, const Params& p, const Derived& d) {
  for (const KeySpec& k : manifest_keys()) {
    const json& v = resolved.at(k.name);
    if (k.type == KeyType::Number || k.type == KeyType::Integer) {
      if (!v.is_number()) finding(std::string(k.name) + " accepted as a non-number");
      const double x = v.get<double>();
      // sediment.count = -1 means "from sigma" (its declared minimum)
      if (!std::isfinite(x) || x < k.min || x > k.max)
        finding(std::string(k.name) + " accepted out of range: " + v.dump());
      if (k.type == KeyType::Integer && x != std::floor(x))
        finding(std::string(k.name) + " accepted as a fraction");
    }
  }
  if (!(p.dt > 0) || !(p.duration > 0) || !(p.radius > 0))
    finding("accepted a non-positive dt, duration or radius");
  if (d.n_pebbles < 0 || d.n_bedrock < 0) finding("negative particle count");
  if (!(d.n_steps >= 1)) finding("accepted a run with no steps");
  for (double x : {d.mass, d.u_star, d.z0, d.slice, d.steps_per_collision})
    if (!std::isfinite(x)) finding("a derived quantity is not finite");
}

void one_input(const std::string& text) {
  std::vector<std::string> sets;
  size_t at = 0;
  while (text.compare(at, 4, "set:") == 0) {
    const size_t nl = text.find('\n', at);
    if (nl == std::string::npos) break;
    sets.push_back(text.substr(at + 4, nl - at - 4));
    at = nl + 1;
  }
  try {
    json input = parse_manifest_text(text.substr(at), "fuzz");
    const bool study = input.is_object() && (input.contains("base") || input.contains("sweep") ||
                                             input.contains("zip") || input.contains("seeds"));
    if (study) {
      for (const StudyPoint& pt : expand_study(input, "fuzz", sets)) {
        json m = pt.manifest;  // a written point must read back as the same run
        const json resolved = resolve_manifest(m, "fuzz point");
        const Params p = params_from_resolved(resolved, "fuzz point");
        check_accepted(resolved, p, derive(p));
      }
    } else {
      for (const auto& s : sets) apply_override(input, s);
      const json resolved = resolve_manifest(input, "fuzz");
      const Params p = params_from_resolved(resolved, "fuzz");
      const Derived d = derive(p);
      check_consistency(p, d, "fuzz");
      check_accepted(resolved, p, d);
    }
  } catch (const ManifestError&) {
    // the expected way for a bad input to end
  } catch (const std::exception& e) {
    finding(std::string("an exception other than ManifestError escaped: ") + e.what());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, size_t size) {
  one_input(std::string(reinterpret_cast<const char*>(data), size));
  return 0;
}
