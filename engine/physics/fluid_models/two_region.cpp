// flow.feedback = two_region: the paper's rule as its text gives it (Sect. 2.3).
// V_f = 0 in the slices whose solid fraction reaches phi_b, the log law of
// Eq. 11 elsewhere; the mask is kept exact by physics/solid_fraction.cpp.
// No momentum is taken from the flow.
#include "physics/fluid_models/fluid_model.hpp"
#include "physics/solid_fraction.hpp"

namespace bedload {

namespace {
class TwoRegion final : public FluidModel {
 public:
  const char* name() const override { return "two_region"; }
  const char* description() const override {
    return "the paper's rule as its text gives it: V_f = 0 in slices where phi >= phi_b, the log "
           "law "
           "elsewhere";
  }
  // the paper's rule is the reading's default: the line names no feedback
  std::string reading(const Params&) const override { return ""; }
  void prepare(const Model& m, State& s) const override { compute_solid_fraction(m, s); }
  void before_forces(const Model& m, State& s) const override { update_solid_fraction(m, s); }
};
}  // namespace

const FluidModel& two_region_model() {
  static const TwoRegion model;
  return model;
}

}  // namespace bedload
