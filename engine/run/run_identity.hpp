// What a run is, for its checkpoints: a resume with another identity is refused.
#pragma once

#include <string>

namespace bedload {

struct RunIdentity {
  std::string physics;   // the engine's physics stamp (setup/physics_stamp.hpp)
  std::string manifest;  // hash of the resolved manifest (seed and overrides included)
};

}  // namespace bedload
