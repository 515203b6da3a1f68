// make bench: settle a scene, time it, export it (see bench_scene.hpp).
#include "bench_scene.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <vector>

#include "scene.hpp"
#include "step.hpp"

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
    f << s.peb.n + k + 1 << " 2 " << d << " " << p.density_solid << " " << s.bed.x[k] << " " << s.bed.y[k]
      << " " << s.bed.z[k] << "\n";
  f << "\nVelocities\n\n";
  for (int i = 0; i < s.peb.n; ++i)
    f << i + 1 << " " << s.peb.vx[i] << " " << s.peb.vy[i] << " " << s.peb.vz[i] << " " << s.peb.wx[i] << " "
      << s.peb.wy[i] << " " << s.peb.wz[i] << "\n";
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

}  // namespace

json bench_scene(const Params& p, const BenchOptions& opt) {
  const Model m = make_model(p);
  State s = make_initial_state(p, m.d);
  {
    Params ps = p;
    ps.dt = opt.settle_dt;
    const Model ms = make_model(ps);
    prepare_state(ms, s);
    const long long settle_steps = std::llround(opt.settle / ps.dt);
    for (long long i = 0; i < settle_steps; ++i) step(ms, s);
  }
  // forces and lists for the timed model (its dt enters the contact-edge weighting)
  prepare_state(m, s);
  if (!opt.lammps_dir.empty()) export_lammps(m, s, opt.lammps_dir);
  std::vector<double> ns;
  const long long chunk = std::max(1LL, opt.steps / 3);
  for (int rep = 0; rep < 3; ++rep) {
    const auto t0 = std::chrono::steady_clock::now();
    for (long long i = 0; i < chunk; ++i) step(m, s);
    const double sec = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    ns.push_back(1e9 * sec / (double(chunk) * s.peb.n));
  }
  std::sort(ns.begin(), ns.end());
  double pairs = static_cast<double>(s.nl.pi.size()) / std::max(1, s.peb.n);
  return {{"n_mobile", s.peb.n}, {"n_bedrock", s.bed.n}, {"timed_steps", 3 * chunk},
          {"settle_s", opt.settle}, {"settle_dt", opt.settle_dt}, {"ns_per_particle_step_median", ns[1]},
          {"ns_per_particle_step_all", ns}, {"pair_list_per_pebble", pairs},
          {"feedback", p.feedback}, {"dt", p.dt}};
}

}  // namespace bedload
