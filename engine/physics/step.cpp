// Setting up a run, one step's forces and the time step (see step.hpp); the
// stages live in integrate.cpp, neighbors.cpp, body_forces.cpp, contacts.cpp
// and the fluid models. Hot loops run over plain arrays; each block names the
// equation it implements.
#include "physics/step.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "physics/body_forces.hpp"
#include "physics/contacts.hpp"
#include "physics/flow_extras.hpp"
#include "physics/fluid_models/fluid_model.hpp"
#include "physics/integrate.hpp"
#include "physics/neighbors.hpp"

namespace bedload {

namespace {
constexpr double kPi = 3.14159265358979323846;
}  // namespace

Model make_model(const Params& p) {
  if (!p.fluid_model) throw std::invalid_argument("Params without a fluid model (flow.feedback)");
  Model m;
  m.p = p;
  m.d = derive(p);
  const double edge = p.edge_correction ? p.dt : 0.0;
  m.pair_law = {p.stiffness, m.d.pebble_pebble.gamma, p.friction, p.tangential_damping, edge};
  m.sphere_law = {p.stiffness, m.d.pebble_sphere.gamma, p.friction, p.tangential_damping, edge};
  m.plane_law = {p.stiffness, m.d.pebble_plane.gamma, p.friction, p.tangential_damping, edge};
  m.edge_margin = p.edge_correction ? edge_margin(p.dt) : 0.0;
  m.approach = {kReachPerSpeed * edge, kReachFloor * m.edge_margin};
  const double span = 2.0 / p.slice_over_radius;  // slices per diameter
  m.slices_per_diameter = std::fabs(span - std::round(span)) < 1e-9 && p.solid_fraction_moments
                              ? static_cast<int>(std::round(span))
                              : 0;
  // a scale of 1 multiplies exactly: the paper's law bit for bit
  m.drag = {p.drag_scale * (6 * kPi * p.viscosity * p.radius),
            p.drag_scale * (0.2 * p.density_fluid * kPi * p.radius * p.radius)};
  m.rot_drag = 8 * kPi * p.viscosity * p.radius * p.radius * p.radius;
  m.inv_mass = 1.0 / m.d.mass;
  m.inv_inertia = 1.0 / m.d.inertia;
  return m;
}

void prepare_state(const Model& m, State& s) {
  const Params& p = m.p;
  s.grid = make_neighbor_grid(p, s.bed);
  const int slices = static_cast<int>(std::ceil(p.box_z / m.d.slice)) + 1;
  s.phi.assign(slices, 0.0);
  s.phi_fixed.assign(slices, 0.0);
  s.flowing.assign(slices, 1);
  s.mask_lo = 0;  // the first update evaluates every slice
  s.mask_hi = slices - 1;

  // roughness spheres never move: their share of phi is computed once
  for (int k = 0; k < s.bed.n; ++k) deposit_sphere(s.phi_fixed, m.d.slice, s.bed.z[k], p.radius);
  const double slab = p.box_x * p.box_y * m.d.slice;
  for (double& v : s.phi_fixed) v /= slab;
  s.flow.setup(p.box_z, m.d.slice, m.d.u_star, p.kappa, m.d.z0);
  if (p.start_shields > 0) apply_shields_now(m, s);
  // forces at t = 0 use predicted = current velocities; the near lists size
  // each pebble's allowance from its speed
  Pebbles& b = s.peb;
  b.px = b.vx;
  b.py = b.vy;
  b.pz = b.vz;
  b.pwx = b.wx;
  b.pwy = b.wy;
  b.pwz = b.wz;
  for (int i = 0; i < b.n; ++i)
    b.speed[i] = std::sqrt(b.px[i] * b.px[i] + b.py[i] * b.py[i] + b.pz[i] * b.pz[i]);
  build_neighbors(p, s);
  p.fluid_model->prepare(m, s);
  prepare_eddies(m, s);
  body_forces(m, s);
  if (has_flow_extras(p)) flow_extra_forces(m, s);
  pair_forces(m, s);
  bedrock_forces(m, s);
  b.was_on_bed = b.on_bed;
  if (p.impact_energy == ImpactEnergy::MobileImpacts) {
    // contacts present at the start count only if their pebble is mobile now
    const double limit = static_speed_limit_now(p, b);
    for (int i = 0; i < b.n; ++i) {
      b.bed_weight[i] = b.speed[i] >= limit ? 1.0 : 0.0;
      b.bed_counts[i] = b.bed_weight[i] > 0;
      b.bed_since[i] = 0;
    }
  }
  s.acc = Accumulators{};
  std::fill(b.drag_x.begin(), b.drag_x.end(), 0.0);  // the budget counts the steps' drag from here
  std::fill(b.drag_c.begin(), b.drag_c.end(), 0.0);
}

void apply_shields_now(const Model& m, State& s) {
  const Params& p = m.p;
  const double u_star =
      u_star_of(flow_shields_at(p, s.time), p.density_fluid, p.density_solid, p.gravity, p.radius);
  if (u_star == s.flow.u_star) return;
  s.flow.u_star = u_star;
  p.fluid_model->shear_velocity_changed(m, s);
}

// Neighbours, solid fraction and flow, and every force at the new positions.
void forces(const Model& m, State& s) {
  if (neighbors_stale(s))
    build_neighbors(m.p, s);  // near lists included
  else if (near_lists_stale(s))
    build_near_lists(m.p, s);
  m.p.fluid_model->before_forces(m, s);
  body_forces(m, s);
  if (has_flow_extras(m.p)) flow_extra_forces(m, s);
  pair_forces(m, s);
  bedrock_forces(m, s);
  m.p.fluid_model->after_forces(m, s);
}

void advance(const Model& m, State& s, long long count) {
  if (count <= 0) return;
  kick_drift(m, s);
  for (long long k = 1; k < count; ++k) {
    forces(m, s);
    kick_across_steps(m, s);
  }
  forces(m, s);
  final_kick(m, s);
}

void step(const Model& m, State& s) { advance(m, s, 1); }

}  // namespace bedload
