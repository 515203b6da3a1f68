// The fields of a run's summary that the fits, the tables and the report read
// (analysis/lib/summaries.cpp), each derived independently in a scene where it
// is known: Phi_E and the impact rate of impacts of known speed (Eq. 9), the
// split of the dissipation between pebble pairs and the bedrock, the kinetic
// energy, the cover of a resting layer (Eq. 18), the momentum budget and the
// wall stress under the momentum balance, Theta_total, and the standard errors.
// The bed friction of a pebble spun up to rolling closes the dissipation terms.
// Already tested elsewhere and not repeated here: Q_s of gliding pebbles
// (test_closed_forms), the bedrock damping work of one plane impact and of a
// resting pebble (test_readings Impacts.*), the cover rule on hand-set speeds
// (test_readings Observables.CoverAtRestAndInMotion), the budget's impulse
// (test_momentum_balance), the blocking error of an AR(1) series (test_scene_run).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "run/run.hpp"
#include "scene_builder.hpp"

using namespace bedload;
using namespace bedload::test;
using nlohmann::json;

namespace {
constexpr double kPi = 3.14159265358979323846;

// Eq. 9 from the oscillator's own constants: e = exp(-beta pi / omega_d), beta = Gamma / 2 m*
double eq9_restitution(double mass_eff, double k, double gamma) {
  const double beta = gamma / (2 * mass_eff);
  return std::exp(-beta * kPi / std::sqrt(k / mass_eff - beta * beta));
}

double pebble_mass(const Params& p) {
  return 4.0 / 3.0 * kPi * p.radius * p.radius * p.radius * p.density_solid;
}

// the step/record loop of a run, up to `windows` closed windows
void run_windows(const Model& m, State& s, Recorder& rec, size_t windows) {
  while (rec.series.t_end.size() < windows) {
    advance(m, s, std::min(rec.next_sample_step, rec.next_window_step) - s.step);
    record(m, s, rec);
  }
}

double mean_of(const json& summary, const char* key) {
  return summary.at(key).at("mean").get<double>();
}
double stderr_of(const json& summary, const char* key) {
  return summary.at(key).at("stderr").get<double>();
}

// A layer of 6 pebbles let go from the lattice (centres at 1.6 R, 3 x 2 sites
// in a 0.4 x 0.3 m box, one per 2R cell of the 4 x 3 cells) in vacuum under
// gravity onto the plane (no roughness spheres); `layers` 2 stacks a second
// layer right above the first. The contacts are overdamped (Gamma above
// 2 sqrt(k m), no rebound: one impact a pebble) and Phi_E counts every
// bedrock contact, so what the bedrock takes is the energy the fall released.
struct Drop {
  double duration = 0.4, transient = 0.0, window = 0.05;
  int layers = 1;
  double gamma = 3.3e4, dt = 1e-6;
};
Params dropped_layer(const Drop& d) {
  return vacuum_params({{"gravity", 9.8},
                        {"box.length_x", 0.4},
                        {"box.width_y", 0.3},
                        {"sediment.count", 6 * d.layers},
                        {"contact.damping_mode", "literal"},
                        {"contact.damping", d.gamma},
                        {"output.impact_energy", "all_contacts"},
                        {"output.window", d.window},
                        {"output.sample_interval", 0.01},
                        {"output.snapshot_interval", 0.0},
                        {"time.dt", d.dt},
                        {"time.duration", d.duration},
                        {"time.transient", d.transient}});
}

// water over the bedrock, the default momentum balance (stress forcing), no
// pebbles unless asked
Params flow_params(json extra) {
  json in = {{"fluid.density", 1000.0},
             {"fluid.viscosity", 1e-3},
             {"gravity", 9.8},
             {"flow.feedback", "momentum_balance"},
             {"output.snapshot_interval", 0.0},
             {"time.dt", 5e-6}};
  for (auto it = extra.begin(); it != extra.end(); ++it) in[it.key()] = it.value();
  return vacuum_params(in);
}

// Theta_total from its definition: the stress the bed took, (budget + wall) rho_w U*^2, over
// (rho_s - rho_w) g 2R, with U* from Eq. 13
double theta_total_of(const Params& p, double budget, double wall) {
  const double u_star2 =
      p.shields * 2 * (p.density_solid - p.density_fluid) * p.gravity * p.radius / p.density_fluid;
  return p.density_fluid * u_star2 * (budget + wall) /
         ((p.density_solid - p.density_fluid) * p.gravity * 2 * p.radius);
}

}  // namespace

TEST(SummaryFields, ImpactsOfKnownSpeedOnRoughnessSpheresGivePhiEAndTheImpactRate) {
  // three pebbles fall head-on onto three roughness spheres at 1, 0.7 and 0.5 m/s in vacuum,
  // all touching down 2.5 ms in, inside window 1 of 2 ms (contact 0.25 ms): that window's
  // Phi_E is the sum of Eq. 9's losses (1 - e^2) m v^2 / 2 over (window L W), its impact rate
  // 3 / (window L W), and nothing else counts anywhere (no pair, no friction: head-on)
  const Params p = vacuum_params(
      {{"time.dt", 1e-6}, {"output.window", 0.002}, {"output.sample_interval", 0.0005}});
  const Model m = model_of(p);
  const double zs = p.bedrock_height - p.radius, r = p.radius, mass = pebble_mass(p);
  const double v[3] = {1.0, 0.7, 0.5};
  std::vector<Body> pebbles, spheres;
  for (int i = 0; i < 3; ++i) {
    spheres.push_back({0.3 + 0.5 * i, 0.5, zs});
    pebbles.push_back({0.3 + 0.5 * i, 0.5, zs + 2 * r + 0.0025 * v[i], 0, 0, -v[i]});
  }
  State s = custom_state(m, pebbles, spheres);
  Recorder rec = make_recorder(m, s);
  run_windows(m, s, rec, 4);
  const double e = eq9_restitution(mass, p.stiffness, m.d.pebble_sphere.gamma);
  EXPECT_NEAR(e, p.restitution, 1e-9) << "Gamma set for the bedrock's e";
  double lost = 0, kinetic_after = 0;
  for (int i = 0; i < 3; ++i) {
    lost += (1 - e * e) * 0.5 * mass * v[i] * v[i];
    kinetic_after += 0.5 * mass * s.peb.vz[i] * s.peb.vz[i];
  }
  const double area = p.box_x * p.box_y, per = 1.0 / (p.window * area);
  const WindowSeries& w = rec.series;
  // 1e-3: the damping work summed step by step differs from the energy the discrete contact
  // loses by O((dt / T_coll)^2), measured 1.3e-4 of it at dt = T_coll / 254
  EXPECT_NEAR(w[Series::phi_e][1], lost * per, 1e-3 * lost * per);
  double kinetic_before = 0;
  for (double vi : v) kinetic_before += 0.5 * mass * vi * vi;
  EXPECT_NEAR(w[Series::phi_e][1] / per, kinetic_before - kinetic_after, 1e-3 * lost)
      << "J: Phi_E is the energy the impacts took";
  EXPECT_NEAR(w[Series::impacts][1], 3 / (p.window * area), 1e-12 * per);
  for (size_t i = 0; i < 4; ++i) {
    if (i != 1) {
      EXPECT_EQ(w[Series::phi_e][i], 0.0) << "window " << i;
      EXPECT_EQ(w[Series::impacts][i], 0.0) << "window " << i;
    }
    EXPECT_EQ(w[Series::pair_dissipation][i], 0.0) << "window " << i;
    EXPECT_LT(w[Series::bed_friction][i], 1e-12 * lost * per) << "window " << i;  // rounding only
  }
}

TEST(SummaryFields, AHeadOnPairCollisionInVacuumCountsOnlyInThePairTerm) {
  // two pebbles meet head-on at a closing speed of 1.2 m/s far above the bed, each spinning
  // about the line of centres (no sliding at the contact): window 1 holds the collision, whose
  // pair dissipation is (1 - e^2) mu v^2 / 2 with mu = m / 2 (Eq. 9 for the pair's m*); the
  // bedrock terms stay 0; the kinetic energy (window means of the samples) is m v^2 / 4 plus
  // the spins' I w^2 before and the rebound's after
  const Params p = vacuum_params(
      {{"time.dt", 1e-6}, {"output.window", 0.002}, {"output.sample_interval", 0.0005}});
  const Model m = model_of(p);
  const double r = p.radius, mass = pebble_mass(p), inertia = 0.4 * mass * r * r;
  const double v = 1.2, spin = 3.0, gap = 0.5 * v * 0.0025;  // they touch 2.5 ms in
  State s = custom_state(m, {{1.0 - r - gap, 0.5, 0.5, 0.5 * v, 0, 0, spin, 0, 0},
                             {1.0 + r + gap, 0.5, 0.5, -0.5 * v, 0, 0, -spin, 0, 0}});
  Recorder rec = make_recorder(m, s);
  run_windows(m, s, rec, 4);
  const double mu = 0.5 * mass;
  const double e = eq9_restitution(mu, p.stiffness, m.d.pebble_pebble.gamma);
  const double lost = (1 - e * e) * 0.5 * mu * v * v;
  const double per = 1.0 / (p.window * p.box_x * p.box_y);
  const WindowSeries& w = rec.series;
  // 1e-3 as for the bedrock impacts (the same discrete contact)
  EXPECT_NEAR(w[Series::pair_dissipation][1], lost * per, 1e-3 * lost * per);
  for (size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(w[Series::phi_e][i], 0.0) << "window " << i;
    EXPECT_EQ(w[Series::bed_friction][i], 0.0) << "window " << i;
    EXPECT_EQ(w[Series::impacts][i], 0.0) << "window " << i;
    if (i != 1) {
      EXPECT_EQ(w[Series::pair_dissipation][i], 0.0) << "window " << i;
    }
  }
  const double spins = inertia * spin * spin;  // two pebbles at I w^2 / 2
  EXPECT_NEAR(w[Series::kinetic][0], mass * v * v / 4 + spins, 1e-12 * (mass * v * v + spins));
  // after: from the bodies' own velocities, and Eq. 9's e^2 of the closing energy (1e-3 of the
  // whole: e^2 is 1 % of it, and the discrete e within a few % of Eq. 9's)
  const double after = 0.5 * mass * (s.peb.vx[0] * s.peb.vx[0] + s.peb.vx[1] * s.peb.vx[1]) +
                       0.5 * inertia * (s.peb.wx[0] * s.peb.wx[0] + s.peb.wx[1] * s.peb.wx[1]);
  EXPECT_NEAR(w[Series::kinetic][3], after, 1e-12 * after);
  EXPECT_NEAR(w[Series::kinetic][3], e * e * mass * v * v / 4 + spins,
              1e-3 * (mass * v * v / 4 + spins));
  EXPECT_NEAR(w[Series::pair_dissipation][1] / per, w[Series::kinetic][0] - w[Series::kinetic][3],
              1e-3 * lost)
      << "J: the pair term is the energy the collision took";
}

TEST(SummaryFields, APebbleSlidingIntoRollingLosesASeventhOfMvSquaredToBedFriction) {
  // a pebble resting on the plane under gravity (pressed to the equilibrium overlap m g / k)
  // set sliding at v without spin: whatever the tangential law, its angular momentum about the
  // contact point is kept, so it ends rolling at 5 v / 7 (I = 2 m R^2 / 5) and the friction has
  // taken m v^2 / 2 - (m + I / R^2) (5 v / 7)^2 / 2 = m v^2 / 7. The sliding decays in
  // m / (3.5 G) = 75 ms; over 1 s the windows' bed friction adds up to it, Phi_E stays 0
  const Params p = vacuum_params({{"gravity", 9.8},
                                  {"time.dt", 2e-6},
                                  {"output.window", 0.1},
                                  {"output.sample_interval", 0.01}});
  const Model m = model_of(p);
  const double mass = pebble_mass(p), v = 0.5;
  const double sink = mass * p.gravity / p.stiffness;
  State s = custom_state(m, {{1.0, 0.5, p.radius - sink, v, 0, 0}});
  Recorder rec = make_recorder(m, s);
  run_windows(m, s, rec, 10);
  const double expected = mass * v * v / 7;
  const double window_area = p.window * p.box_x * p.box_y;
  double friction = 0, bedrock = 0, pairs = 0, impacts = 0;
  for (size_t i = 0; i < 10; ++i) {
    friction += rec.series[Series::bed_friction][i] * window_area;
    bedrock += rec.series[Series::phi_e][i] * window_area;
    pairs += rec.series[Series::pair_dissipation][i] * window_area;
    impacts += rec.series[Series::impacts][i] * window_area;
  }
  // 1e-3: the step-sampled friction power over a decay of 37 000 steps, and e^-13 of the
  // sliding left at the end (measured 2.7e-5)
  EXPECT_NEAR(friction, expected, 1e-3 * expected);
  EXPECT_NEAR(s.peb.vx[0], 5 * v / 7, 1e-3 * v) << "m/s: rolling";
  EXPECT_LT(bedrock, 1e-6 * expected) << "J: no normal motion, no damping";
  EXPECT_EQ(pairs, 0.0);
  EXPECT_EQ(impacts, 0.0) << "in contact from the start: no contact begins";
}

TEST(SummaryFields, ADroppedLayerGivesTheSummaryItsFallsEnergyImpactsCoverAndKineticEnergy) {
  // the whole run (transient 0, 20 windows of 50 ms, T = 1 s): the six pebbles fall 0.6 R,
  // land at t = sqrt(1.2 R / g) = 78 ms and stay. The bedrock takes the potential energy
  // released, m g 0.6 R, and the damping's share of the final sinking, (m g)^2 / 2k, each
  const Params p = dropped_layer(Drop{1.0, 0.0, 0.05});
  const RunResult r = run_simulation(p, {});
  ASSERT_EQ(r.status, "completed");
  const json& sum = r.summary;
  const double mass = pebble_mass(p), mg = mass * p.gravity;
  const double area = p.box_x * p.box_y, span = p.duration;
  const double released = 6 * (mg * 0.6 * p.radius + mg * mg / (2 * p.stiffness));
  // 1e-3: the step-summed damping work against the energy the discrete contact takes,
  // O((dt / tau)^2) (measured 2.3e-4 at dt = 1e-6, 9e-4 at 2e-6)
  EXPECT_NEAR(mean_of(sum, "Phi_E"), released / (span * area), 1e-3 * released / (span * area));
  // every landing lies in one window: a series of n windows with one non-zero x has the mean
  // x / n and the standard error sqrt(sum (x_i - mean)^2 / (n (n - 1))) = x / n, the mean
  EXPECT_NEAR(stderr_of(sum, "Phi_E"), mean_of(sum, "Phi_E"), 1e-9 * mean_of(sum, "Phi_E"));
  // one impact a pebble (overdamped: no rebound)
  EXPECT_NEAR(mean_of(sum, "impact_rate"), 6 / (span * area), 1e-12 * 6 / (span * area));
  EXPECT_NEAR(stderr_of(sum, "impact_rate"), 6 / (span * area), 1e-9 * 6 / (span * area));
  // straight down: no pair contact, no sliding, no flux
  EXPECT_EQ(mean_of(sum, "pair_dissipation_power"), 0.0);
  EXPECT_EQ(mean_of(sum, "bed_friction_power"), 0.0);
  EXPECT_EQ(mean_of(sum, "Q_s"), 0.0);
  EXPECT_EQ(sum["Phi_E"]["windows"].get<long>(), 20);
  // cover (Eq. 18): 6 of the 12 cells once landed; of the 100 samples (every 10 ms, 5 a
  // window) the first 7 fall at g t >= 0.098 m/s, above the 0.01 m/s floor (all six alike:
  // none below a tenth of the fastest), the 93 after are at rest
  EXPECT_NEAR(mean_of(sum, "cover"), 0.5 * 93 / 100, 1e-12);
  // kinetic energy: the samples' mean, 6 m (g t_k)^2 / 2 for the 7 in free fall (Verlet's
  // velocity is exact under a constant force), about 0 after
  double kinetic = 0;
  for (int k = 1; k <= 7; ++k) kinetic += 6 * 0.5 * mass * std::pow(p.gravity * 0.01 * k, 2);
  EXPECT_NEAR(mean_of(sum, "kinetic_energy"), kinetic / 100, 1e-9 * kinetic / 100);
}

TEST(SummaryFields, ALayerAtRestReadsItsCellsAsCoverAndTakesNoImpacts) {
  // the same layer over 0.4 s with the first 0.2 s left out as the transient: every sample has
  // the six pebbles at rest in six of the 12 cells: C = 1/2 in every window, its error 0
  const RunResult r = run_simulation(dropped_layer(Drop{0.4, 0.2, 0.05}), {});
  ASSERT_EQ(r.status, "completed");
  const json& sum = r.summary;
  EXPECT_EQ(sum["cover"]["windows"].get<long>(), 4);
  EXPECT_DOUBLE_EQ(mean_of(sum, "cover"), 0.5);
  EXPECT_EQ(stderr_of(sum, "cover"), 0.0);
  EXPECT_EQ(mean_of(sum, "impact_rate"), 0.0) << "the landings are in the transient";
  EXPECT_LT(mean_of(sum, "Phi_E"), 1e-12) << "W/m^2: nothing moves";
  EXPECT_LT(mean_of(sum, "kinetic_energy"), 1e-15) << "J";
}

TEST(SummaryFields, AStackedColumnLosesItsPotentialEnergyToPairsAndBedrockTogether) {
  // two layers, each pebble of the upper one 2.02 R right above one of the lower: the columns
  // land (the lower on the plane, the upper on the lower) and come to rest pressed, the plane
  // by 2 m g (sinking 2 m g / k), the pair by m g (m g / k). What the fall released goes
  // partly to the pair contacts and partly to the bedrock, and all of it to one or the other:
  // released = m g (z1 - z1') + m g (z2 - z2') - k (d1^2 + d2^2) / 2 a column
  const Params p = dropped_layer(Drop{0.25, 0.0, 0.05, 2, 5e4, 5e-7});
  const RunResult r = run_simulation(p, {});
  ASSERT_EQ(r.status, "completed");
  const json& sum = r.summary;
  const double mg = pebble_mass(p) * p.gravity, k = p.stiffness, rad = p.radius;
  const double d1 = 2 * mg / k, d2 = mg / k;
  const double z1 = 1.6 * rad, z2 = z1 + 2.02 * rad;
  const double z1_rest = rad - d1, z2_rest = z1_rest + 2 * rad - d2;
  const double released =
      6 * (mg * (z1 - z1_rest) + mg * (z2 - z2_rest) - 0.5 * k * (d1 * d1 + d2 * d2));
  const double per = 1.0 / (p.duration * p.box_x * p.box_y);
  const double bedrock = mean_of(sum, "Phi_E"), pairs = mean_of(sum, "pair_dissipation_power");
  // 1e-3 as for the single layer, at half its step (measured 2.0e-4; the stiffer damping,
  // Gamma = 5e4 kg/s, above the 2 sqrt(2 k m) = 4.6e4 kg/s of the column on the plane, left
  // 7.8e-4 at dt = 1e-6)
  EXPECT_NEAR(bedrock + pairs + mean_of(sum, "bed_friction_power"), released * per,
              1e-3 * released * per);
  // the upper pebble's fall ends in the pair contact, the lower's on the plane
  EXPECT_GT(pairs, 0.2 * released * per);
  EXPECT_GT(bedrock, 0.2 * released * per);
  EXPECT_NEAR(mean_of(sum, "impact_rate"), 6 * per, 1e-12 * 6 * per)
      << "only the lower layer touches the bedrock";
}

TEST(SummaryFields, ClearWaterPutsTheWholeStressOnTheWall) {
  // no pebbles under the momentum balance with stress forcing: the fluid carries rho U*^2 down
  // to the bedrock, so the wall takes 1, the pebbles 0, and Theta_total is Theta
  const Params p = flow_params({{"flow.shields", 0.083},
                                {"box.length_x", 0.4},
                                {"box.width_y", 0.3},
                                {"sediment.count", 0},
                                {"time.duration", 0.2},
                                {"time.transient", 0.1},
                                {"output.window", 0.02}});
  const RunResult r = run_simulation(p, {});
  ASSERT_EQ(r.status, "completed");
  const json& sum = r.summary;
  EXPECT_EQ(mean_of(sum, "drag_budget"), 0.0);
  EXPECT_NEAR(mean_of(sum, "bed_fluid_stress"), 1.0, 1e-9);
  EXPECT_NEAR(mean_of(sum, "shields_total"), theta_total_of(p, 0.0, 1.0), 1e-9 * p.shields);
  EXPECT_NEAR(theta_total_of(p, 0.0, 1.0), p.shields, 1e-12) << "Eq. 13 round trip";
}

TEST(SummaryFields, ARestingBedAndTheWallBetweenItsPebblesTakeTheWholeStress) {
  // 30 pebbles (sigma 0.65) let go onto dense roughness (chi 0.5) under Theta = 0.01, far below
  // the threshold, with a stiff tangential regularisation (G = 1e4 kg/s: little creep) settle in
  // the pockets within 1.6 s (windows of 0.2 s: the kinetic energy falls from 3 J to a few mJ).
  // At rest the steady column's stress at the top, rho U*^2, is what the pebbles' drag and the
  // wall below take: budget + bed_fluid_stress = 1; Theta_total = Theta
  const Params p = flow_params({{"flow.shields", 0.01},
                                {"bedrock.chi", 0.5},
                                {"box.length_x", 0.6},
                                {"box.width_y", 0.6},
                                {"sediment.count", 30},
                                {"contact.tangential_damping", 1e4},
                                {"time.duration", 2.6},
                                {"time.transient", 1.6},
                                {"output.window", 0.2}});
  const RunResult r = run_simulation(p, {});
  ASSERT_EQ(r.status, "completed");
  const json& sum = r.summary;
  ASSERT_LT(mean_of(sum, "kinetic_energy"), 0.01) << "J: the bed is not at rest";
  const double budget = mean_of(sum, "drag_budget"), wall = mean_of(sum, "bed_fluid_stress");
  // 1e-3: the drag is summed every step and the wall stress sampled every 10 ms, on a bed that
  // still creeps (measured 1 + 2.7e-5 over the five windows, 1 - 2e-4 to 1 + 4e-4 window by
  // window)
  EXPECT_NEAR(budget + wall, 1.0, 1e-3);
  EXPECT_GT(budget, 0.5) << "the pebbles take most of it";
  EXPECT_GT(wall, 0.01) << "the bedrock between them takes its share";
  EXPECT_NEAR(mean_of(sum, "shields_total"), theta_total_of(p, budget, wall), 1e-12 * p.shields);
  EXPECT_NEAR(mean_of(sum, "shields_total"), p.shields, 1e-3 * p.shields);
}

TEST(SummaryFields, UnderTheTwoRegionRuleThetaTotalIsThePebblesDragAlone) {
  // no fluid column: no wall stress in the summary, and Theta_total is the budget's stress
  const Params p = flow_params({{"flow.feedback", "two_region"},
                                {"flow.shields", 0.083},
                                {"box.length_x", 0.4},
                                {"box.width_y", 0.3},
                                {"sediment.count", 6},
                                {"time.duration", 0.3},
                                {"time.transient", 0.1},
                                {"output.window", 0.05}});
  const RunResult r = run_simulation(p, {});
  ASSERT_EQ(r.status, "completed");
  const json& sum = r.summary;
  EXPECT_FALSE(sum.contains("bed_fluid_stress"));
  const double budget = mean_of(sum, "drag_budget");
  EXPECT_GT(budget, 0.1) << "the flow drags the pebbles";
  EXPECT_NEAR(mean_of(sum, "shields_total"), theta_total_of(p, budget, 0.0), 1e-12 * p.shields);
}

TEST(SummaryFields, BlockMeanOfWhiteNoiseGivesSigmaOverRootNAndSkipsTheTransient) {
  // independent normal windows of sigma 2: the standard error of the mean is sigma / sqrt(n);
  // the blocking estimate reaches its plateau (no correlation to wait for). The windows before
  // `first` (a transient of 1e6) do not count.
  std::mt19937_64 rng(5);
  std::normal_distribution<double> normal(3.0, 2.0);
  const size_t n = 4096, skip = 100;
  const double truth = 2.0 / std::sqrt(double(n));
  double ratio_sum = 0;
  int inside = 0;
  const int trials = 40;
  for (int t = 0; t < trials; ++t) {
    std::vector<double> x(skip, 1e6);
    for (size_t i = 0; i < n; ++i) x.push_back(normal(rng));
    const Mean m = block_mean(x, skip);
    const Mean plain = block_mean(std::vector<double>(x.begin() + skip, x.end()), 0);
    EXPECT_EQ(m.value, plain.value);
    EXPECT_EQ(m.stderr_, plain.stderr_);
    EXPECT_EQ(m.n, static_cast<long>(n));
    // 15 %: the estimate of one series scatters by about 1 / sqrt(2 n / block) (2 % at block
    // 2), and the plateau reads the larger of two levels
    EXPECT_NEAR(m.stderr_, truth, 0.15 * truth);
    EXPECT_TRUE(m.plateau);
    ratio_sum += m.stderr_ / truth;
    if (std::fabs(m.value - 3.0) < 2 * m.stderr_) ++inside;
  }
  // the average over 40 series: within 4 % (each scatters by 2-3 %, a few % of bias upward from
  // the larger of two levels)
  EXPECT_NEAR(ratio_sum / trials, 1.0, 0.04);
  EXPECT_GE(inside, 34);  // 95 % of 40 within 2 standard errors: 38 expected
}
