// make bench: settle a scene, time it, export it (see bench_scene.hpp).
#include "run/bench_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "core/isa.hpp"
#include "physics/fluid_models/fluid_model.hpp"
#include "physics/neighbors.hpp"
#include "physics/step.hpp"
#include "setup/scene.hpp"

namespace bedload {

using nlohmann::json;

namespace {

void export_lammps(const Model& m, const State& s, const std::string& dir) {
  std::filesystem::create_directories(dir);
  const Params& p = m.p;
  const double d = 2 * p.radius;
  std::ofstream f(dir + "/state.data");
  f.precision(17);
  f << "LAMMPS data file written by bedload bench (settled state)\n\n"
    << s.peb.n + s.bed.n << " atoms\n2 atom types\n\n"
    << "0 " << p.box_x << " xlo xhi\n0 " << p.box_y << " ylo yhi\n"
    << -2 * p.radius << " " << p.box_z << " zlo zhi\n\nAtoms # sphere\n\n";
  auto wrap = [](double v, double l) { return v - l * std::floor(v / l); };
  for (int i = 0; i < s.peb.n; ++i)
    f << i + 1 << " 1 " << d << " " << p.density_solid << " " << wrap(s.peb.x[i], p.box_x) << " "
      << wrap(s.peb.y[i], p.box_y) << " " << s.peb.z[i] << "\n";
  for (int k = 0; k < s.bed.n; ++k)
    f << s.peb.n + k + 1 << " 2 " << d << " " << p.density_solid << " " << s.bed.x[k] << " "
      << s.bed.y[k] << " " << s.bed.z[k] << "\n";
  f << "\nVelocities\n\n";
  for (int i = 0; i < s.peb.n; ++i)
    f << i + 1 << " " << s.peb.vx[i] << " " << s.peb.vy[i] << " " << s.peb.vz[i] << " "
      << s.peb.wx[i] << " " << s.peb.wy[i] << " " << s.peb.wz[i] << "\n";
  for (int k = 0; k < s.bed.n; ++k) f << s.peb.n + k + 1 << " 0 0 0 0 0 0\n";
  // the same law constants, in LAMMPS's form (gamma per unit effective mass)
  std::ofstream q(dir + "/params.in");
  q.precision(17);
  q << "# written by bedload bench: the scene's constants for in.bedload\n"
    << "variable kn equal " << p.stiffness << "\n"
    << "variable gamman equal " << m.d.pebble_plane.gamma / m.d.mass << "\n"
    << "variable gammat equal " << p.tangential_damping / m.d.mass << "\n"
    << "variable xmu equal " << p.friction << "\n"
    << "variable dt equal " << p.dt << "\n"
    << "variable ustar equal " << m.d.u_star << "\n"
    << "variable kappa equal " << p.kappa << "\n"
    << "variable z0 equal " << m.d.z0 << "\n"
    << "variable stokes equal " << m.drag.stokes << "\n"
    << "variable newton equal " << m.drag.newton << "\n"
    << "variable weight equal " << m.d.weight << "\n"
    << "variable nmobile equal " << s.peb.n << "\n";
}

// The settled box repeated tile x tile times; positions wrapped first.
State tile_state(const State& s, const Params& p, int tile) {
  State t;
  const int copies = tile * tile;
  t.bed.n = s.bed.n * copies;
  t.peb.resize(s.peb.n * copies);
  int i = 0;
  for (int a = 0; a < tile; ++a)
    for (int c = 0; c < tile; ++c) {
      const double ox = a * p.box_x, oy = c * p.box_y;
      for (int q = 0; q < s.bed.n; ++q) {
        t.bed.x.push_back(s.bed.x[q] + ox);
        t.bed.y.push_back(s.bed.y[q] + oy);
        t.bed.z.push_back(s.bed.z[q]);
      }
      for (int q = 0; q < s.peb.n; ++q, ++i) {
        t.peb.x[i] = s.peb.x[q] - p.box_x * std::floor(s.peb.x[q] / p.box_x) + ox;
        t.peb.y[i] = s.peb.y[q] - p.box_y * std::floor(s.peb.y[q] / p.box_y) + oy;
        t.peb.z[i] = s.peb.z[q];
        t.peb.vx[i] = s.peb.vx[q];
        t.peb.vy[i] = s.peb.vy[q];
        t.peb.vz[i] = s.peb.vz[q];
        t.peb.wx[i] = s.peb.wx[q];
        t.peb.wy[i] = s.peb.wy[q];
        t.peb.wz[i] = s.peb.wz[q];
      }
    }
  return t;
}

template <class T>
double bytes(const std::vector<T>& v) {
  return static_cast<double>(v.capacity() * sizeof(T));
}

}  // namespace

// Heap bytes held by the run's state (every array the step reads or writes).
double state_bytes(const State& s) {
  const Pebbles& b = s.peb;
  double sum = 0;
  for (const auto* v :
       {&b.x,  &b.y,  &b.z,  &b.vx,    &b.vy,     &b.vz,     &b.px,        &b.py, &b.pz,
        &b.wx, &b.wy, &b.wz, &b.pwx,   &b.pwy,    &b.pwz,    &b.fx,        &b.fy, &b.fz,
        &b.tx, &b.ty, &b.tz, &b.speed, &b.drag_x, &b.drag_c, &b.bed_weight})
    sum += bytes(*v);
  sum += bytes(b.on_bed) + bytes(b.was_on_bed) + bytes(b.bed_since) + bytes(b.bed_counts);
  sum += bytes(s.bed.x) + bytes(s.bed.y) + bytes(s.bed.z);
  const NeighborList& nl = s.nl;
  sum += bytes(nl.pi) + bytes(nl.pj) + bytes(nl.psx) + bytes(nl.psy);
  sum += bytes(nl.bi) + bytes(nl.bk) + bytes(nl.bsx) + bytes(nl.bsy);
  sum += bytes(nl.near_pi) + bytes(nl.near_pj) + bytes(nl.near_psx) + bytes(nl.near_psy);
  sum += bytes(nl.near_bi) + bytes(nl.near_bk) + bytes(nl.near_bsx) + bytes(nl.near_bsy) +
         bytes(nl.near_plane);
  sum += bytes(nl.near_room);
  const NeighborGrid& g = s.grid;
  sum += bytes(g.bed_start) + bytes(g.bed_index) + bytes(g.cell_start) + bytes(g.cell_index) +
         bytes(g.cell_of);
  sum += bytes(s.flow.log_speed) + bytes(s.flow.speed);
  sum += bytes(s.phi) + bytes(s.phi_fixed) + bytes(s.flowing) + bytes(s.phi_moments) +
         bytes(s.phi_reach_count);
  return sum;
}

// Whether a contact at centre distance d (vector dx, dy, dz, i to partner)
// with relative predicted velocity v passes the approach filter
// (contacts.cpp, gather_approaching): the same arithmetic.
namespace {
bool approaching(const ApproachFilter& a, double r, double dx, double dy, double dz, double vx,
                 double vy, double vz) {
  const double dist = std::sqrt(dx * dx + dy * dy + dz * dz);
  const double gap = (dist - 2 * r) * dist;
  const double bound = a.per_speed * std::fabs(vx * dx + vy * dy + vz * dz) + a.floor * dist;
  return !(gap >= bound);
}
}  // namespace

// Contact entries per pebble, for each kind of contact: pebble pairs in the
// Verlet and near lists, within reach of the contact law this step
// (contact_margin: what the scan keeps), passing the approach filter (what the
// law evaluates) and touching; the same for the roughness spheres, and the
// plane's near list and kept contacts.
json pair_counts(const Model& m, const State& s) {
  const NeighborList& nl = s.nl;
  const Pebbles& b = s.peb;
  const double r = m.p.radius;
  long long within = 0, evaluated = 0, touching = 0;
  for (size_t q = 0; q < nl.pi.size(); ++q) {
    const int i = nl.pi[q], j = nl.pj[q];
    const double dx = b.x[j] - b.x[i] + nl.psx[q], dy = b.y[j] - b.y[i] + nl.psy[q],
                 dz = b.z[j] - b.z[i];
    const double d2 = dx * dx + dy * dy + dz * dz;
    const double reach = 2 * r + contact_margin(m.edge_margin, m.p.dt, b.speed[i] + b.speed[j]);
    const bool in = d2 < reach * reach;
    within += in;
    evaluated += in && approaching(m.approach, r, dx, dy, dz, b.px[i] - b.px[j], b.py[i] - b.py[j],
                                   b.pz[i] - b.pz[j]);
    touching += d2 < 4 * r * r;
  }
  long long bed_within = 0, bed_evaluated = 0;
  for (size_t q = 0; q < nl.near_bi.size(); ++q) {
    const int i = nl.near_bi[q], k = nl.near_bk[q];
    const double dx = s.bed.x[k] - b.x[i] + nl.near_bsx[q],
                 dy = s.bed.y[k] - b.y[i] + nl.near_bsy[q], dz = s.bed.z[k] - b.z[i];
    const double reach = 2 * r + contact_margin(m.edge_margin, m.p.dt, b.speed[i]);
    const bool in = dx * dx + dy * dy + dz * dz < reach * reach;
    bed_within += in;
    bed_evaluated += in && approaching(m.approach, r, dx, dy, dz, b.px[i], b.py[i], b.pz[i]);
  }
  long long plane_kept = 0;
  for (const int i : nl.near_plane)
    plane_kept += r - b.z[i] > -m.approach.margin(std::fabs(b.pz[i]), m.edge_margin);
  const double n = std::max(1, b.n);
  return {{"list", nl.pi.size() / n},
          {"near", nl.near_pi.size() / n},
          {"within_reach", within / n},
          {"evaluated", evaluated / n},
          {"touching", touching / n},
          {"bed_near", nl.near_bi.size() / n},
          {"bed_within_reach", bed_within / n},
          {"bed_evaluated", bed_evaluated / n},
          {"plane_near", nl.near_plane.size() / n},
          {"plane_kept", plane_kept / n}};
}

json bench_scene(const Params& p, const BenchOptions& opt) {
  const Model m = make_model(p);
  State s = make_initial_state(p, m.d);
  {
    Params ps = p;
    ps.dt = opt.settle_dt;
    const Model ms = make_model(ps);
    prepare_state(ms, s);
    const long long settle_steps = std::llround(opt.settle / ps.dt);
    advance(ms, s, settle_steps);
  }
  Params pt = p;
  if (opt.tile > 1) {
    s = tile_state(s, p, opt.tile);
    pt.box_x *= opt.tile;
    pt.box_y *= opt.tile;
    pt.pebble_count = s.peb.n;
  }
  const Model mt = make_model(pt);
  // forces and lists for the timed model (its dt enters the contact-edge weighting)
  prepare_state(mt, s);
  if (!opt.lammps_dir.empty()) export_lammps(mt, s, opt.lammps_dir);
  std::vector<double> ns;
  const long long builds0 = s.nl.builds, near0 = s.nl.near_builds, phi0 = s.phi_updates;
  const long long chunk = std::max(1LL, opt.steps / 3);
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    advance(mt, s, chunk);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ns.push_back(1e9 * sec / (double(chunk) * s.peb.n));
  }
  std::sort(ns.begin(), ns.end());
  double pairs = static_cast<double>(s.nl.pi.size()) / std::max(1, s.peb.n);
  return {{"n_mobile", s.peb.n},
          {"n_bedrock", s.bed.n},
          {"timed_steps", 3 * chunk},
          {"tile", opt.tile},
          {"box", {pt.box_x, pt.box_y}},
          {"state_bytes_per_pebble", state_bytes(s) / std::max(1, s.peb.n)},
          {"settle_s", opt.settle},
          {"settle_dt", opt.settle_dt},
          {"ns_per_particle_step_median", ns[1]},
          {"ns_per_particle_step_all", ns},
          {"pair_list_per_pebble", pairs},
          {"pairs_per_pebble_at_end", pair_counts(mt, s)},
          {"steps_per_list_build", 3.0 * chunk / std::max(1LL, s.nl.builds - builds0)},
          {"steps_per_near_build", 3.0 * chunk / std::max(1LL, s.nl.near_builds - near0)},
          {"steps_per_solid_fraction_update", 3.0 * chunk / std::max(1LL, s.phi_updates - phi0)},
          {"feedback", p.fluid_model->name()},
          {"dt", p.dt},
          {"isa", compiled_isa()}};
}

}  // namespace bedload
