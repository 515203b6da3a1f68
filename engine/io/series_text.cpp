// Text tables (see series_text.hpp).
#include "io/series_text.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>
#include <vector>

#include "core/atomic_file.hpp"
#include "core/number_text.hpp"
#include "core/window_series.hpp"

namespace bedload {

namespace {
void write_atomic(const std::string& path, const std::string& text) {
  write_file_atomic(path, text);
}
}  // namespace

void write_series_text(const std::string& prefix, const RunResult& r,
                       const std::string& provenance) {
  const WindowSeries& w = r.recorder.series;
  const std::vector<SeriesEntry>& all = window_series();
  std::string s = "# " + provenance + "\n# t_end_s";
  for (const SeriesEntry& e : all) s.append(" ").append(e.column);
  s += "\n";
  for (size_t i = 0; i < w.t_end.size(); ++i) {
    s += exact_number_text(w.t_end[i]);
    for (size_t k = 0; k < all.size(); ++k) s.append(" ").append(exact_number_text(w.values[k][i]));
    s += "\n";
  }
  write_atomic(prefix + ".series.dat", s);

  const Profiles& p = r.recorder.profiles;
  const double ns = std::max(1L, p.samples);
  const double slab = r.model.p.box_x * r.model.p.box_y * r.model.d.slice;
  // the stress partition (momentum_balance): the fluid's shear stress at the slice centre and the
  // stress the grains carry there (the drag of every slice above), both over rho U*^2; NaN
  // otherwise
  const bool column = !p.fluid_u.empty();
  const double tau_top = r.model.p.density_fluid * r.model.d.u_star * r.model.d.u_star;
  std::vector<double> grains(p.z.size() + 1, 0.0);
  if (column)
    for (size_t k = p.z.size(); k-- > 0;)
      grains[k] = grains[k + 1] + p.fluid_drag[k] / ns * r.model.d.slice;
  std::string t = "# " + provenance +
                  "\n# z_m phi_mobile phi_fixed v_fluid_m_per_s v_pebble_m_per_s u_fluid_m_per_s "
                  "tau_fluid_over_rhoU2 tau_grains_over_rhoU2  (time means after the transient, " +
                  std::to_string(p.samples) +
                  " samples; v_fluid: the speed a pebble centred there feels; u_fluid, "
                  "tau: the momentum balance's fluid column, NaN under other feedbacks)\n";
  for (size_t k = 0; k < p.z.size(); ++k) {
    const double vp = p.volume_sum[k] > 0 ? p.vx_volume_sum[k] / p.volume_sum[k] : NAN;
    const double uf = column ? p.fluid_u[k] / ns : NAN;
    const double tf = column && tau_top > 0
                          ? 0.5 * (p.fluid_stress[k] + p.fluid_stress[k + 1]) / ns / tau_top
                          : NAN;
    const double tg = column && tau_top > 0 ? 0.5 * (grains[k] + grains[k + 1]) / tau_top : NAN;
    t += exact_number_text(p.z[k]) + " " + exact_number_text(p.volume_sum[k] / (ns * slab)) + " " +
         exact_number_text(p.phi_fixed[k]) + " " + exact_number_text(p.v_fluid[k] / ns) + " " +
         exact_number_text(vp) + " " + exact_number_text(uf) + " " + exact_number_text(tf) + " " +
         exact_number_text(tg) + "\n";
  }
  write_atomic(prefix + ".profiles.dat", t);
}

}  // namespace bedload
