// JSON manifest -> Params: the one boundary where input is checked.
// Keys are dotted paths ("flow.shields"); a manifest may nest them as objects
// or write them flat. Unknown keys, wrong types and out-of-range values throw
// ManifestError naming the file, the key, the value and the allowed range.
#pragma once

#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "core/params.hpp"

namespace bedload {

struct ManifestError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

enum class KeyType { Number, Integer, Boolean, Choice };

// One manifest key: documentation and validation in one line of the table.
struct KeySpec {
  const char* name;  // dotted path
  KeyType type;
  const char* fallback;  // default, as JSON text
  double min, max;       // allowed closed range (numbers, integers)
  const char* unit;
  const char* doc;      // meaning and source
  const char* choices;  // for KeyType::Choice: '|'-separated
  void (*store)(Params&,
                const nlohmann::json&);  // writes a checked value into its field (nullptr: none)
  // for a Choice whose values are registered as the program runs (flow.feedback:
  // the fluid models), the list now; choices is then ""
  std::string (*choices_now)() = nullptr;
};

// A Choice key's allowed values, '|'-separated.
std::string choices_of(const KeySpec& k);

const std::vector<KeySpec>& manifest_keys();

// Named presets: (name, [(key, value)]) applied where a manifest sets "fidelity".
const std::vector<std::pair<std::string, std::vector<std::pair<std::string, double>>>>& presets();

// Flattened, fully resolved manifest (every key, defaults filled in).
nlohmann::json resolve_manifest(const nlohmann::json& input, const std::string& origin);

// Apply "--set key=value" overrides (value parsed as JSON, else as a string).
void apply_override(nlohmann::json& input, const std::string& assignment);

Params params_from_resolved(const nlohmann::json& resolved, const std::string& origin);

// Cross-field checks that need derived quantities (sigma too large for the box...).
void check_consistency(const Params& p, const Derived& d, const std::string& origin);

nlohmann::json load_json_file(const std::string& path);
// The same from text (origin names it in messages).
nlohmann::json parse_manifest_text(const std::string& text, const std::string& origin);

// The key table as Markdown (README.md and doc/manifest.md hold it between
// "<!-- keys:begin -->" and "<!-- keys:end -->"; make keys-table writes it there,
// a test compares) and as text (bedload keys).
std::string keys_markdown();
std::string keys_text();
// text with its key-table block replaced by keys_markdown() (ManifestError: no block)
std::string splice_key_table(const std::string& text, const std::string& origin);

}  // namespace bedload
