// What a run is, for its checkpoints: a resume with another identity is refused.
#pragma once

#include <string>

namespace bedload {

struct RunIdentity {
  std::string physics;   // engine physics version (BEDLOAD_PHYSICS)
  std::string manifest;  // hash of the resolved manifest (seed and overrides included)
};

}  // namespace bedload
