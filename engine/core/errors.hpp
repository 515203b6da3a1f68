// The engine's two kinds of failure besides bad input (ManifestError).
#pragma once

#include <stdexcept>

namespace bedload {

// The state went non-finite or a contact overlap exploded: the message names
// the step, the pebble and the cause.
struct NumericalError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace bedload
