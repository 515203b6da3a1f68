// Turbulent fluctuations and lift (see flow_extras.hpp).
#include "physics/flow_extras.hpp"

#include <algorithm>
#include <cmath>

#include "core/fluid.hpp"
#include "core/rng.hpp"
#include "physics/fluid_models/fluid_model.hpp"

namespace bedload {

namespace {
constexpr double kPi = 3.14159265358979323846;
constexpr double kEddyLife = 0.33;      // lifetime = 0.33 l / u_R (Maurin et al. 2015)
constexpr double kViscousFloor = 11.6;  // l >= kappa 11.6 nu / u_R: no eddy smaller than the
                                        // viscous sublayer
constexpr double kLongestEddy = 10.0;   // s, as Maurin's cap
constexpr std::uint64_t kEddyStream =
    0x5EEDEDD1E5ull;  // the eddies' stream differs from the scene's

// a face quantity (faces at f h, f = 0..n) at height z, linearly
double at_faces(const std::vector<double>& v, double z, double h) {
  if (v.empty()) return 0.0;
  const double x = std::clamp(z / h, 0.0, static_cast<double>(v.size() - 1));
  const size_t f = std::min(static_cast<size_t>(x), v.size() - 2);
  const double t = x - f;
  return v[f] + t * (v[f + 1] - v[f]);
}

void renew_eddy(const Model& m, State& s, int i, Rng& rng) {
  Eddies& e = s.eddies;
  const double h = m.d.slice, rho = m.p.density_fluid, nu = m.p.viscosity / rho;
  const double z = s.peb.z[i];
  const double stress = std::max(0.0, at_faces(s.column.reynolds, z, h));
  const double u_r = std::sqrt(stress / rho);
  if (!(u_r > 0) || !std::isfinite(z)) {  // no turbulence here (inside a bed): look again later
    e.ux[i] = e.uy[i] = e.uz[i] = 0;
    e.until[i] = s.time + m.p.fluid_interval;
    return;
  }
  // streamwise and vertical deviates correlated so that -<u'w'> = u_R^2, with
  // <w'^2> = u_R^2 and <u'^2> = 2 u_R^2 (Nezu 1977, as Maurin et al.)
  const double r1 = rng.normal(), r2 = rng.normal(), r3 = rng.normal();
  e.uz[i] = r1 * u_r;
  e.uy[i] = r2 * u_r;
  e.ux[i] = (r3 - r1) * u_r;
  const double l = std::max(at_faces(s.column.mixing, z, h), m.p.kappa * kViscousFloor * nu / u_r);
  e.until[i] = s.time + std::min(kEddyLife * l / u_r, kLongestEddy);
}
}  // namespace

bool has_flow_extras(const Params& p) { return p.fluctuations || p.lift_coefficient > 0; }

double point_speed(const Model& m, const State& s, double z) {
  if (!m.p.fluid_model->keeps_column() || s.column.u.empty()) return s.flow.at(z);
  const std::vector<double>& u = s.column.u;
  const double h = m.d.slice, z0 = m.d.z0;
  if (z < 0.5 * h) return z > z0 ? u[0] * std::log(z / z0) / std::log(0.5 * h / z0) : 0.0;
  const size_t k = static_cast<size_t>(z / h - 0.5);
  if (k + 1 >= u.size()) return u.back();
  // linear in ln z between the centres: exact for a log law from z = 0
  const double t = std::log(z / ((k + 0.5) * h)) / std::log((k + 1.5) / (k + 0.5));
  return u[k] + t * (u[k + 1] - u[k]);
}

void prepare_eddies(const Model& m, State& s) {
  if (!m.p.fluctuations) return;
  Eddies& e = s.eddies;
  const size_t n = static_cast<size_t>(s.peb.n);
  e.ux.assign(n, 0.0);
  e.uy.assign(n, 0.0);
  e.uz.assign(n, 0.0);
  e.until.assign(n, -1.0);  // every eddy is drawn at the first forces
  e.rng = m.p.seed ^ kEddyStream;
}

void flow_extra_forces(const Model& m, State& s) {
  Pebbles& b = s.peb;
  if (m.p.fluctuations) {
    Eddies& e = s.eddies;
    Rng rng(e.rng);
    for (int i = 0; i < b.n; ++i) {
      if (s.time >= e.until[i]) renew_eddy(m, s, i, rng);
      if (e.ux[i] == 0 && e.uy[i] == 0 && e.uz[i] == 0) continue;
      // the drag body_forces gave, and the drag with the eddy added to the fluid's velocity
      const double ux0 = s.flow.at(b.z[i]) - b.px[i], uy0 = -b.py[i], uz0 = -b.pz[i];
      const double ux1 = ux0 + e.ux[i], uy1 = uy0 + e.uy[i], uz1 = uz0 + e.uz[i];
      const double c0 = drag_factor(m.drag, ux0, uy0, uz0), c1 = drag_factor(m.drag, ux1, uy1, uz1);
      const double dx = c1 * ux1 - c0 * ux0;
      b.fx[i] += dx;
      b.fy[i] += c1 * uy1 - c0 * uy0;
      b.fz[i] += c1 * uz1 - c0 * uz0;
      b.drag_x[i] += dx;  // the momentum budget and the fluid's sink see the actual drag
      b.drag_c[i] += c1 - c0;
    }
    e.rng = rng.s;
  }
  if (m.p.lift_coefficient > 0) {
    // F_L = 1/2 rho C_L pi R^2 (u_T^2 - u_B^2), u_T and u_B the flow's speed
    // relative to the pebble at its top and bottom (signed squares)
    const double r = m.p.radius;
    const double k = 0.5 * m.p.density_fluid * m.p.lift_coefficient * kPi * r * r;
    for (int i = 0; i < b.n; ++i) {
      if (!std::isfinite(b.z[i])) continue;
      const double top = point_speed(m, s, b.z[i] + r) - b.px[i];
      const double bottom = point_speed(m, s, b.z[i] - r) - b.px[i];
      b.fz[i] += k * (top * std::fabs(top) - bottom * std::fabs(bottom));
    }
  }
}

}  // namespace bedload
