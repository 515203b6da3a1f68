// Constant run parameters: everything a manifest can set, in SI units.
// Defaults live in setup/manifest.cpp's key table (one entry per key, with
// unit, range and source), which writes every field; the initial values below
// only make a Params well-formed (zero, false, the first choice) and are no
// defaults. Derived quantities (N, N_b, m, U*, damping) are computed once by
// derive().
#pragma once

#include <cstdint>
#include <string>

namespace bedload {

class FluidModel;  // how the pebbles act back on the flow (physics/fluid_models)

enum class DampingMode {
  BedrockRestitution,  // one Gamma for all contacts, from e at a bedrock impact (m* = m)
  PerPairRestitution,  // Gamma per contact type, so that every type has restitution e
  Literal              // the paper's printed Gamma (contact.damping), whatever e it gives
};

// How a pebble's volume is shared among the slices of Sect. 2.3.
enum class PhiShape {
  ExactCaps,  // the exact volume of the sphere inside each slice
  Column      // its volume spread evenly over its height 2R
};

// Where the log law of Eq. 11 starts.
enum class LogOrigin {
  Bedrock,    // z measured from the plane z = 0 (the paper's text)
  BedSurface  // z measured from the top of the dense region, less a depth (beyond the text)
};

// What Eqs. 19-20 count as the energy of impacts on the bedrock.
enum class ImpactEnergy {
  AllContacts,   // damping work of every pebble-bedrock contact, all the time it lasts
  MobileImpacts  // only contacts begun by a mobile pebble (Eq. 18 rule), over their first
                 // impact_duration
};

struct Params {
  // box (periodic in x and y)
  double box_x = 0, box_y = 0, box_z = 0;  // m

  // pebbles
  double radius = 0;               // m, pebbles and roughness spheres alike (paper Table 1)
  double density_solid = 0;        // kg/m^3
  double sigma = 0;                // sediment supply, Eq. 5 (used when pebble_count < 0)
  int pebble_count = -1;           // N given directly; -1: derived from sigma
  bool staggered_lattice = false;  // start: odd layers offset by half a spacing (Sect. 2.5 reading)
  bool rained_start = false;       // start: pebbles at random places in a loose layer above the bed
  bool scattered_layer = false;    // start: the lattice's partial top layer on random sites

  // bedrock
  double chi = 0;             // roughness surface density, Eq. 4
  double bedrock_height = 0;  // h_b, m: top of the roughness spheres

  // fluid
  double density_fluid = 0;  // kg/m^3
  double viscosity = 0;      // Pa s
  double gravity = 0;        // m/s^2

  // flow
  double shields = 0;  // Theta, Eq. 13
  double start_shields =
      0;                  // Theta at t = 0, falling linearly to shields over start_ramp (0: none)
  double start_ramp = 0;  // s
  double kappa = 0;       // von Karman constant
  double z0_over_radius = 0;                // z0 / R
  const FluidModel* fluid_model = nullptr;  // flow.feedback, one of physics/fluid_models
  double fluid_interval = 0;                // s, momentum balance: time between two fluid solves
  bool fluid_inertia =
      false;  // momentum balance: rho eps du/dt kept (false: the steady balance each solve)
  double mixing_phi_max = 0;      // phi_m of the mixing length (0: the run's own, a running mean)
  bool velocity_forcing = false;  // momentum balance: the top holds the clear-water log-law speed
                                  // (false: the top holds the stress rho U*^2)
  bool roughness_drag = false;    // momentum balance: roughness spheres take drag and count in
                                  // phi, over a hydraulically smooth wall (false: the wall law
                                  // with z0 stands for them)
  bool fluctuations = false;      // momentum balance: each pebble feels a turbulent eddy (Maurin)
  double lift_coefficient = 0;  // C_L of the lift on the speed difference across a pebble (0: none)
  double drag_scale = 1;        // factor on the drag coefficient C_D (1: the paper's sphere law)
  double stress_scale = 1;      // factor on the flow's stress rho U*^2 (1: Eq. 13's Theta)
  bool feedback_counts_fixed = false;  // roughness spheres count in phi
  double phi_b = 0;                    // solid-fraction threshold
  PhiShape phi_shape = PhiShape::ExactCaps;
  LogOrigin log_origin = LogOrigin::Bedrock;
  double log_origin_depth = 0;          // R units, below the top of the dense region
  double slice_over_radius = 0;         // slice height / R
  bool solid_fraction_moments = false;  // exact moment method when 2R / slice is whole (step.cpp)

  // contacts
  double stiffness = 0;  // k, N/m
  DampingMode damping_mode = DampingMode::BedrockRestitution;
  double restitution = 0;         // e target for the restitution modes
  double damping_literal = 0;     // Gamma for DampingMode::Literal, kg/s
  double friction = 0;            // mu
  double tangential_damping = 0;  // G, kg/s (Eq. 10)
  bool edge_correction = false;   // weight damping by the in-contact part of the step (contact.hpp)

  // numerics
  double dt = 0;                     // s
  double duration = 0;               // s of simulated time
  double transient = 0;              // s discarded before time means
  double skin_over_radius = 0;       // Verlet-list skin / R
  double near_skin_over_radius = 0;  // near-list skin / R (0: no near list)
  bool force_dt = false;             // allow dt beyond the stability bound
  bool adaptive = false;  // detect the transient, stop at the target error (duration = maximum)
  double target_rel_error = 0;  // relative standard error of Q_s and Phi_E to stop at

  // observables and output
  double window = 0;             // q_s window delta t, s (Eq. 17)
  double sample_interval = 0;    // cover / profiles / health sampling, s
  double snapshot_interval = 0;  // particle snapshots, s (0: final state only)
  double cover_threshold = 0;    // speed fraction for "static" (Eq. 18)
  double cover_speed_floor = 0;  // m/s: slower than this is static whatever the largest speed
  ImpactEnergy impact_energy = ImpactEnergy::AllContacts;
  double impact_duration = 0;  // bedrock T_coll units; 0: the whole contact
  bool progress = false;       // progress lines on stderr

  std::uint64_t seed = 0;
};

// One contact type's damped linear oscillator (Eq. 9).
struct ContactType {
  double mass_eff = 0;     // m*, kg
  double gamma = 0;        // Gamma, kg/s
  double restitution = 0;  // e from Eq. 9 (0 if overdamped)
  double duration = 0;     // T_coll, s (inf if overdamped)
};

// Quantities computed once from Params.
struct Derived {
  int n_pebbles = 0;
  int n_bedrock = 0;
  double mass = 0;         // kg
  double inertia = 0;      // kg m^2
  double weight = 0;       // immersed weight, N (positive number, acts along -z)
  double u_star = 0;       // shear velocity, m/s (Eq. 13)
  double z0 = 0;           // m
  double slice = 0;        // m
  double z_roughness = 0;  // centre height of roughness spheres, m
  ContactType pebble_pebble, pebble_sphere, pebble_plane;
  double steps_per_collision = 0;  // T_coll(min) / dt
  long long n_steps = 0;
};

Derived derive(const Params& p);

// Closed forms of Eq. 9 for a linear spring-dashpot of mass m*.
double restitution_of(double mass_eff, double k, double gamma);
double contact_duration_of(double mass_eff, double k, double gamma);
// Inverse: the Gamma that gives restitution e.
double gamma_for_restitution(double mass_eff, double k, double e);
// Shields number <-> shear velocity (Eq. 13).
double u_star_of(double shields, double rho_w, double rho_s, double g, double radius);
double shields_of(double u_star, double rho_w, double rho_s, double g, double radius);

// The largest dt the engine accepts without force_dt: a fraction of the
// shortest contact's undamped period (see doc/numerics.md).
double stable_dt_bound(const Params& p, const Derived& d);

const char* damping_mode_name(DampingMode m);
const char* impact_energy_name(ImpactEnergy e);
const char* phi_shape_name(PhiShape s);
const char* log_origin_name(LogOrigin o);

// Theta at time t: flow.shields, or on the way down from flow.start_shields.
inline double shields_at(const Params& p, double t) {
  if (!(p.start_shields > 0) || t >= p.start_ramp) return p.shields;
  return p.start_shields + (p.shields - p.start_shields) * (t / p.start_ramp);
}

// The Theta the flow applies (at time t): the scene's, times flow.stress_scale (a stress known
// only to a factor; 1 by default, and x * 1 is x, so the default changes no bit).
inline double flow_shields(const Params& p) { return p.shields * p.stress_scale; }
inline double flow_shields_at(const Params& p, double t) {
  return shields_at(p, t) * p.stress_scale;
}

// Eq. 18's static rule: slower than threshold x the largest speed, or than the floor.
inline double static_speed_limit(const Params& p, double max_speed) {
  const double relative = p.cover_threshold * max_speed;
  return relative > p.cover_speed_floor ? relative : p.cover_speed_floor;
}

}  // namespace bedload
