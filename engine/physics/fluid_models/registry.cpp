// The fluid models flow.feedback can name: one line each below.
#include <stdexcept>

#include "physics/fluid_models/fluid_model.hpp"

// X(the function in the model's file that returns it)
#define BEDLOAD_FLUID_MODELS(X) \
  X(two_region_model)           \
  X(momentum_balance_model)     \
  X(no_feedback_model)

namespace bedload {

#define BEDLOAD_DECLARE(f) const FluidModel& f();
BEDLOAD_FLUID_MODELS(BEDLOAD_DECLARE)
#undef BEDLOAD_DECLARE

namespace {
std::vector<const FluidModel*>& registry() {
#define BEDLOAD_LIST(f) &f(),
  static std::vector<const FluidModel*> models = {BEDLOAD_FLUID_MODELS(BEDLOAD_LIST)};
#undef BEDLOAD_LIST
  return models;
}
}  // namespace

const std::vector<const FluidModel*>& fluid_models() { return registry(); }

const FluidModel* find_fluid_model(const std::string& name) {
  for (const FluidModel* m : registry())
    if (name == m->name()) return m;
  return nullptr;
}

std::string fluid_model_names() {
  std::string names;
  for (const FluidModel* m : registry())
    names += (names.empty() ? "" : "|") + std::string(m->name());
  return names;
}

void register_fluid_model(const FluidModel& model) {
  if (find_fluid_model(model.name()))
    throw std::invalid_argument(std::string("a fluid model named '") + model.name() +
                                "' exists already");
  registry().push_back(&model);
}

std::string FluidModel::reading(const Params&) const { return std::string("; feedback ") + name(); }

void FluidModel::shear_velocity_changed(const Model&, State& s) const {
  s.flow.set_origin(s.flow.origin, s.flowing);
}

}  // namespace bedload
