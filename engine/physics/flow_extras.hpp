// Forces of the flow beyond the mean drag, each switched on by its own key:
// turbulent fluctuations (flow.fluctuations, the eddy model of Maurin et al.
// 2015, doi:10.1063/1.4935703) and lift (flow.lift_coefficient, after Wiberg
// & Smith 1985, doi:10.1029/WR021i008p01357). doc/model.md, "Beyond the mean drag".
#pragma once

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

// true when a run needs flow_extra_forces at all
bool has_flow_extras(const Params& p);

// The fluid's x speed at the point height z (not a pebble's volume mean):
// the column's slice centres interpolated (in ln z) where the model keeps a column
// (the wall law below the first centre), else the flow table.
double point_speed(const Model& m, const State& s, double z);

// Sizes the eddies and seeds their stream (at setup, after the fluid model's prepare).
void prepare_eddies(const Model& m, State& s);

// After body_forces: renews the eddies that ended and adds the drag they
// change (the pebble's actual drag, so the fluid loses exactly it), then the lift.
void flow_extra_forces(const Model& m, State& s);

}  // namespace bedload
