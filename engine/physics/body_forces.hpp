// Body forces: immersed weight, drag and viscous torque (Eqs. 6, 14-16).
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

void body_forces(const Model& m, State& s);  // weight, drag, viscous torque, then plane_forces

}  // namespace bedload
