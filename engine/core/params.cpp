// Derived quantities and the closed forms of the contact oscillator (Eq. 9).
#include "core/params.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace bedload {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

double restitution_of(double m, double k, double gamma) {
  const double beta = gamma / (2.0 * m);
  const double w0sq = k / m;
  if (beta * beta >= w0sq) return 0.0;  // overdamped: no rebound
  const double wd = std::sqrt(w0sq - beta * beta);
  return std::exp(-beta * kPi / wd);
}

double contact_duration_of(double m, double k, double gamma) {
  const double beta = gamma / (2.0 * m);
  const double w0sq = k / m;
  if (beta * beta >= w0sq) return std::numeric_limits<double>::infinity();
  return kPi / std::sqrt(w0sq - beta * beta);
}

double gamma_for_restitution(double m, double k, double e) {
  // e = exp(-beta pi / wd), wd^2 = w0^2 - beta^2  =>  beta = w0 |ln e| / sqrt(pi^2 + ln^2 e)
  const double le = std::log(e);
  const double w0 = std::sqrt(k / m);
  const double beta = w0 * std::fabs(le) / std::sqrt(kPi * kPi + le * le);
  return 2.0 * m * beta;
}

double u_star_of(double shields, double rho_w, double rho_s, double g, double radius) {
  if (rho_w <= 0) return 0.0;  // no fluid, no flow (test scenes in vacuum)
  return std::sqrt(shields * 2.0 * (rho_s - rho_w) * g * radius / rho_w);
}

double shields_of(double u_star, double rho_w, double rho_s, double g, double radius) {
  return rho_w * u_star * u_star / (2.0 * (rho_s - rho_w) * g * radius);
}

const char* phi_shape_name(PhiShape s) { return s == PhiShape::Column ? "column" : "exact_caps"; }
const char* log_origin_name(LogOrigin o) {
  return o == LogOrigin::BedSurface ? "bed_surface" : "bedrock";
}

const char* impact_energy_name(ImpactEnergy e) {
  return e == ImpactEnergy::MobileImpacts ? "mobile_impacts" : "all_contacts";
}

const char* damping_mode_name(DampingMode m) {
  switch (m) {
    case DampingMode::BedrockRestitution:
      return "bedrock_restitution";
    case DampingMode::PerPairRestitution:
      return "per_pair_restitution";
    case DampingMode::Literal:
      return "literal";
  }
  return "?";
}

static ContactType make_contact(double mass_eff, double k, double gamma) {
  ContactType c;
  c.mass_eff = mass_eff;
  c.gamma = gamma;
  c.restitution = restitution_of(mass_eff, k, gamma);
  c.duration = contact_duration_of(mass_eff, k, gamma);
  return c;
}

Derived derive(const Params& p) {
  Derived d;
  const double area = p.box_x * p.box_y;
  const double disk = kPi * p.radius * p.radius;
  const double volume = 4.0 / 3.0 * kPi * p.radius * p.radius * p.radius;
  d.n_pebbles = p.pebble_count >= 0
                    ? p.pebble_count
                    : static_cast<int>(std::lround(p.sigma * area / disk));  // Eq. 5
  d.n_bedrock = static_cast<int>(std::lround(p.chi * area / disk));          // Eq. 4
  d.mass = volume * p.density_solid;
  d.inertia = 0.4 * d.mass * p.radius * p.radius;
  d.weight = (p.density_solid - p.density_fluid) * volume * p.gravity;
  d.u_star = u_star_of(flow_shields(p), p.density_fluid, p.density_solid, p.gravity, p.radius);
  d.z0 = p.z0_over_radius * p.radius;
  d.slice = p.slice_over_radius * p.radius;
  d.z_roughness = p.bedrock_height - p.radius;

  const double m = d.mass, k = p.stiffness;
  double g_pp = 0, g_bed = 0;
  switch (p.damping_mode) {
    case DampingMode::BedrockRestitution:
      g_pp = g_bed = gamma_for_restitution(m, k, p.restitution);
      break;
    case DampingMode::PerPairRestitution:
      g_pp = gamma_for_restitution(0.5 * m, k, p.restitution);
      g_bed = gamma_for_restitution(m, k, p.restitution);
      break;
    case DampingMode::Literal:
      g_pp = g_bed = p.damping_literal;
      break;
  }
  d.pebble_pebble = make_contact(0.5 * m, k, g_pp);
  d.pebble_sphere = make_contact(m, k, g_bed);  // fixed sphere: infinite mass
  d.pebble_plane = make_contact(m, k, g_bed);
  const double tmin =
      std::min({d.pebble_pebble.duration, d.pebble_sphere.duration, d.pebble_plane.duration});
  d.steps_per_collision = tmin / p.dt;
  d.n_steps = static_cast<long long>(std::llround(p.duration / p.dt));
  return d;
}

double stable_dt_bound(const Params& p, const Derived& d) {
  // The undamped half-period of the stiffest oscillator: a pebble between two
  // neighbours in a dense bed doubles the stiffness it feels, hence 2k.
  // Velocity Verlet is stable below 2/omega; we allow a quarter of the margin
  // found in doc/numerics.md so that multi-contact states stay well inside it.
  const double m_eff = std::min(d.pebble_pebble.mass_eff, d.pebble_plane.mass_eff);
  const double omega = std::sqrt(2.0 * p.stiffness / m_eff);
  return 0.5 / omega;
}

}  // namespace bedload
