// The physics stamp: 12 hex digits that name what the engine does. It is the
// hash of the reference scenes' fingerprints (reference_data/physics_fingerprints.txt,
// compiled in; the determinism test holds the engine to them, run/reference_scenes.hpp)
// and of every key's name and default. No source text enters it: a rewrite
// that keeps every bit keeps the stamp, and with it every recorded run.
#pragma once

#include <string>

namespace bedload {

// "name=default" per line for every key of the table, in its order.
std::string physics_keys_text();
// The stamp of a fingerprint text and a key text.
std::string physics_stamp_of(const std::string& fingerprints, const std::string& keys);
// This engine's stamp: the stored fingerprints and its key table.
const std::string& physics_stamp();
// The stored fingerprints, as compiled in.
const char* stored_fingerprints();

}  // namespace bedload
