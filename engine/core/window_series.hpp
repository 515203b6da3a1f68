// The window series: every time series a run records window by window (output.window), one
// entry each, with its name in each output, its unit, how the window aggregates it and what the
// summary gives of it. Every layer reads this one list: the observables (run/observables.cpp,
// which computes each value), the checkpoints, the HDF5 writer (/observables), the series text
// (.series.dat), the run summary and the summaries reader (analysis/lib/summaries.cpp). The
// table's order is the order of every output: the HDF5 datasets' creation, the text's columns
// and the checkpoint's fields. No engine type beyond two forward declarations, so that the
// analysis can include it.
#pragma once

#include <cstddef>
#include <iterator>
#include <stdexcept>
#include <string>
#include <vector>

namespace bedload {

struct Model;
struct State;

// How a window turns what it saw into its one value.
enum class Aggregate {
  per_area_time,  // an integral over the window divided by W L delta t (Eq. 17)
  sample_mean,    // the mean of the samples taken inside the window
  step_max,       // the largest value at any step of the window
  sample_max,     // the largest value in the window's samples
  at_end,         // the value at the window's end
};

// What the run's summary gives of a series, under its summary key.
enum class SummaryReading {
  none,
  time_mean,              // the block mean over the permanent regime, and its units text
  time_mean_with_column,  // the same where the fluid column is kept (else the units text only)
  run_max,                // the largest window value, a plain number
};

struct SeriesEntry {
  const char* h5_name;       // /observables/<h5_name> in the HDF5 file
  const char* column;        // its column in the .series.dat header
  const char* summary_key;   // its key in the summary ("" where it has none)
  const char* unit;          // the HDF5 unit attribute
  const char* summary_unit;  // the summary's units text, where it says more than unit ("")
  Aggregate aggregate;
  SummaryReading summary;
  // the value at a window's end of a series added at run time (add_window_series); the built-in
  // series have none: run/observables.cpp computes them
  double (*at_window_end)(const Model&, const State&) = nullptr;
};

// The built-in series, in table order.
enum class Series : size_t {
  q_s,
  phi_e,
  bed_friction,
  pair_dissipation,
  impacts,
  cover,
  kinetic,
  max_overlap,
  max_speed,
  drag_budget,
  bed_fluid_stress,
  count
};

inline constexpr SeriesEntry kBuiltinSeries[] = {
    {"q_s", "q_s_kg_per_m_s", "Q_s", "kg/(m s)", "", Aggregate::per_area_time,
     SummaryReading::time_mean},
    // Eqs. 19-20: the normal damping on the bedrock
    {"phi_e", "phi_e_W_per_m2", "Phi_E", "W/m^2", "", Aggregate::per_area_time,
     SummaryReading::time_mean},
    // the tangential work on the bedrock, reported apart from Phi_E
    {"bed_friction_power", "bed_friction_W_per_m2", "bed_friction_power", "W/m^2", "",
     Aggregate::per_area_time, SummaryReading::time_mean},
    // pebble-pebble contacts, normal and tangential
    {"pair_dissipation_power", "pair_dissipation_W_per_m2", "pair_dissipation_power", "W/m^2", "",
     Aggregate::per_area_time, SummaryReading::time_mean},
    // bedrock contacts begun in the window
    {"impact_rate", "impact_rate_per_m2_s", "impact_rate", "1/(m^2 s)", "",
     Aggregate::per_area_time, SummaryReading::time_mean},
    // Eq. 18
    {"cover", "cover", "cover", "-", "", Aggregate::sample_mean, SummaryReading::time_mean},
    // translational + rotational (the state at the window's end where it has no sample)
    {"kinetic_energy", "kinetic_J", "kinetic_energy", "J", "", Aggregate::sample_mean,
     SummaryReading::time_mean},
    {"max_overlap", "max_overlap_m", "max_overlap_m", "m", "", Aggregate::step_max,
     SummaryReading::run_max},
    {"max_speed", "max_speed_m_per_s", "", "m/s", "", Aggregate::sample_max, SummaryReading::none},
    // the momentum budget (any feedback): the window's x drag impulse per area and time
    {"drag_budget", "drag_budget", "drag_budget", "-", "x drag on the pebbles / (rho_w U*^2 W L)",
     Aggregate::per_area_time, SummaryReading::time_mean},
    // the momentum balance (NaN under other feedbacks)
    {"bed_fluid_stress", "bed_fluid_stress", "bed_fluid_stress", "-",
     "the bedrock's share: fluid shear stress at z = 0, plus the roughness spheres' drag per area "
     "under flow.roughness_drag, / (rho_w U*^2)",
     Aggregate::sample_mean, SummaryReading::time_mean_with_column},
};
static_assert(std::size(kBuiltinSeries) == static_cast<size_t>(Series::count),
              "one entry of kBuiltinSeries per value of Series, in its order");

inline constexpr size_t index_of(Series s) { return static_cast<size_t>(s); }

// The units text of the summary.
inline const char* summary_unit_of(const SeriesEntry& e) {
  return *e.summary_unit ? e.summary_unit : e.unit;
}

inline bool has_time_mean(const SeriesEntry& e) {
  return e.summary == SummaryReading::time_mean ||
         e.summary == SummaryReading::time_mean_with_column;
}

namespace detail {
inline std::vector<SeriesEntry>& window_series_list() {
  static std::vector<SeriesEntry> all(std::begin(kBuiltinSeries), std::end(kBuiltinSeries));
  return all;
}
}  // namespace detail

// Every window series: the built-in ones, then those added at run time.
inline const std::vector<SeriesEntry>& window_series() { return detail::window_series_list(); }

// Adds a series after the others, before any run starts (a toy series in a test); its value is
// at_window_end's. Returns its index; throws when it has no at_window_end or a name is taken.
inline size_t add_window_series(const SeriesEntry& e) {
  if (!e.at_window_end)
    throw std::invalid_argument(std::string("window series '") + e.h5_name +
                                "' has no at_window_end");
  for (const SeriesEntry& o : window_series()) {
    const bool same_key = *e.summary_key && std::string(e.summary_key) == o.summary_key;
    if (std::string(e.h5_name) == o.h5_name || std::string(e.column) == o.column || same_key)
      throw std::invalid_argument(std::string("a window series named '") + e.h5_name +
                                  "' (or its column or key) exists already");
  }
  detail::window_series_list().push_back(e);
  return window_series().size() - 1;
}

}  // namespace bedload
