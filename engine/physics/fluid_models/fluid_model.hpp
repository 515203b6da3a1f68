// How the pebbles act back on the flow (Sect. 2.3): the key flow.feedback
// names one fluid model. Each model is one file in this folder and one line
// of registry.cpp; a run reads the name once (setup/manifest.cpp stores the
// model in Params::fluid_model) and the time step calls the model's hooks.
// Models hold no state of their own: what they evolve lives in State (the
// flow table, the slices' mask, the fluid column) so that checkpoints and
// observables see it. May include core/ and physics/ only.
#pragma once

#include <string>
#include <vector>

#include "core/model.hpp"
#include "core/state.hpp"

namespace bedload {

class FluidModel {
 public:
  virtual ~FluidModel() = default;
  // the value of flow.feedback that chooses it
  virtual const char* name() const = 0;
  // one sentence for the key table (what the pebbles do to the flow)
  virtual const char* description() const = 0;
  // a manifest's cross-field checks: the message naming the key and the
  // allowed range, or "" when the parameters suit the model
  virtual std::string check(const Params&, const Derived&) const { return ""; }
  // the model's part of a run's reading line (run.cpp), from "; feedback"
  virtual std::string reading(const Params&) const;
  // at setup, after the neighbour lists and before the first forces
  virtual void prepare(const Model&, State&) const {}
  // every step, after the neighbour lists and before the forces
  virtual void before_forces(const Model&, State&) const {}
  // every step, after the forces (the drag the pebbles received is known)
  virtual void after_forces(const Model&, State&) const {}
  // the shear velocity s.flow.u_star changed (a bed that starts mobile): by
  // default the log law's table follows it
  virtual void shear_velocity_changed(const Model&, State& s) const;
  // the model keeps the fluid column of State (its speeds and stresses are
  // observables, and it collects the pebbles' drag into the momentum budget itself)
  virtual bool keeps_column() const { return false; }
};

// The registered models (registry.cpp), in the key table's order.
const std::vector<const FluidModel*>& fluid_models();
// The model named `name`, or nullptr.
const FluidModel* find_fluid_model(const std::string& name);
// Their names, '|'-separated (the key's allowed values).
std::string fluid_model_names();
// Adds a model beside the built-in ones (an extension, a test's toy model); a
// name already taken is refused (std::invalid_argument). The model must outlive its runs.
void register_fluid_model(const FluidModel& model);

}  // namespace bedload
