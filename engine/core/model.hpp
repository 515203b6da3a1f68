// The model of a run: constant after setup (physics/step.hpp, make_model).
// Parameters, derived quantities and the laws in the form the kernels take
// them; the fluid model the run chose is p.fluid_model (physics/fluid_models).
#pragma once

#include "core/contact.hpp"
#include "core/fluid.hpp"
#include "core/params.hpp"

namespace bedload {

struct Model {
  Params p;
  Derived d;
  ContactLaw pair_law, sphere_law, plane_law;
  DragLaw drag;
  double rot_drag = 0;  // 8 pi eta_w R^3, N m s (Eq. 16)
  double inv_mass = 0, inv_inertia = 0;
  double edge_margin = 0;       // m, contacts are evaluated down to delta > -edge_margin
  ApproachFilter approach;      // and only those whose normal approach can reach the edge weight
  int slices_per_diameter = 0;  // 2R / slice when whole (moment method), else 0
};

}  // namespace bedload
