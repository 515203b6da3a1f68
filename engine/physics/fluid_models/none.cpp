// flow.feedback = none: the log law of Eq. 11 everywhere, whatever the pebbles
// (a reference for the other models; the drag still acts on the pebbles).
#include "physics/fluid_models/fluid_model.hpp"

namespace bedload {

namespace {
class NoFeedback final : public FluidModel {
 public:
  const char* name() const override { return "none"; }
  const char* description() const override { return "the log law everywhere"; }
};
}  // namespace

const FluidModel& no_feedback_model() {
  static const NoFeedback model;
  return model;
}

}  // namespace bedload
