// The fluid-model interface (engine/physics/fluid_models): a model is one
// file and one registration line. Here a toy model, still water (V_f = 0
// everywhere, whatever the Shields number), is added from this file alone,
// chosen through the manifest like the built-in ones, and checked against the
// closed form of a pebble coasting to rest under the drag of Eqs. 14-15.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "physics/fluid_models/fluid_model.hpp"
#include "run/run.hpp"
#include "scene_builder.hpp"

using namespace bedload;
using namespace bedload::test;

namespace {

class StillWater final : public FluidModel {
 public:
  const char* name() const override { return "still_water"; }
  const char* description() const override { return "a toy: the fluid at rest everywhere"; }
  void prepare(const Model&, State& s) const override { still(s); }
  void shear_velocity_changed(const Model&, State& s) const override { still(s); }

 private:
  static void still(State& s) { std::fill(s.flow.speed.begin(), s.flow.speed.end(), 0.0); }
};

const StillWater& still_water() {
  static const StillWater model;
  static const bool registered = (register_fluid_model(model), true);  // the one registration line
  (void)registered;
  return model;
}

}  // namespace

TEST(FluidModels, TheBuiltInOnesAreListedOnceInTheKeysOrder) {
  EXPECT_EQ(fluid_model_names().substr(0, 36), "two_region|momentum_balance|none");
  for (const char* name : {"two_region", "momentum_balance", "none"}) {
    ASSERT_NE(find_fluid_model(name), nullptr) << name;
    EXPECT_STREQ(find_fluid_model(name)->name(), name);
  }
  EXPECT_EQ(find_fluid_model("no_such_model"), nullptr);
  EXPECT_THROW(register_fluid_model(*find_fluid_model("none")), std::invalid_argument);
}

TEST(FluidModels, AToyModelFromOneFileRunsThroughTheManifest) {
  still_water();
  // chosen by name like the built-in ones; an unknown name is still refused with the list
  const Params p = vacuum_params({{"flow.feedback", "still_water"},
                                  {"flow.shields", 0.083},
                                  {"fluid.density", 1000.0},
                                  {"fluid.viscosity", 1e-3},
                                  {"time.dt", 1e-5}});
  ASSERT_EQ(p.fluid_model, &still_water());
  try {
    vacuum_params({{"flow.feedback", "stil_water"}});
    FAIL() << "an unknown fluid model was accepted";
  } catch (const ManifestError& e) {
    EXPECT_NE(std::string(e.what()).find("still_water"), std::string::npos) << e.what();
  }
  EXPECT_NE(derived_json(p, derive(p))["reading"].get<std::string>().find("; feedback still_water"),
            std::string::npos);

  // a pebble far above the bed, no gravity, launched at v0 along x: in still
  // water the drag c(v) v = (a + b v) v slows it as
  //   v(t) = a v0 e^{-at} / (a + b v0 (1 - e^{-at})),  a = stokes / m, b = newton / m
  // gravity 0, so the shear velocity of Theta = 0.083 under g is given by hand:
  // the log law would blow at about 5 m/s a metre up
  const double u_star = 0.35;
  Model m = model_of(p);
  m.d.u_star = u_star;
  const double v0 = 1.0;
  State s = custom_state(m, {{1.0, 0.5, 1.0, v0}});
  ASSERT_GT(s.flow.log_speed[s.flow.nodes - 1], 4.0) << "the log law's table is not set";
  EXPECT_EQ(s.flow.at(1.0), 0.0) << "the toy model's prepare hook did not run";
  const double a = m.drag.stokes * m.inv_mass, b = m.drag.newton * m.inv_mass;
  const long long steps = 20000;  // 0.2 s
  advance(m, s, steps);
  const double t = steps * p.dt, e = std::exp(-a * t);
  const double expected = a * v0 * e / (a + b * v0 * (1 - e));
  // velocity Verlet's error on this smooth decay is O(dt^2): 1e-6 relative
  // would still catch a drag factor off by 0.01 % or a flow left at the log law
  EXPECT_NEAR(s.peb.vx[0], expected, 1e-6 * expected);
  EXPECT_LT(s.peb.vx[0], 0.9 * v0) << "the pebble was not slowed";

  // under the log law (none) the flow drives it instead
  Model flowing = model_of(vacuum_params({{"flow.feedback", "none"},
                                          {"flow.shields", 0.083},
                                          {"fluid.density", 1000.0},
                                          {"fluid.viscosity", 1e-3},
                                          {"time.dt", 1e-5}}));
  flowing.d.u_star = u_star;
  State driven = custom_state(flowing, {{1.0, 0.5, 1.0, v0}});
  advance(flowing, driven, steps);
  EXPECT_GT(driven.peb.vx[0], v0);
}
