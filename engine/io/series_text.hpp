// Plain-text copies of a run's time series and profiles, for gnuplot
// (which cannot read HDF5). Same numbers as /observables in the HDF5 file.
#pragma once

#include <string>

#include "run/run.hpp"

namespace bedload {

// PREFIX.series.dat: one line per window; PREFIX.profiles.dat: one line per slice.
void write_series_text(const std::string& prefix, const RunResult& r,
                       const std::string& provenance);

}  // namespace bedload
