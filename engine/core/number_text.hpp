// Numbers as text, for the series files, the reports and the tools' tables:
// the one place where their formats are chosen.
#pragma once

#include <cmath>
#include <cstdio>
#include <string>

namespace bedload {

// printf's %g with the given number of significant digits
inline std::string number_text(double v, int significant = 4) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", significant, v);
  return b;
}

// a printf format of one double ("%.3f"), for table columns
inline std::string format_number(const char* printf_format, double v) {
  char b[64];
  std::snprintf(b, sizeof b, printf_format, v);
  return b;
}

// every digit a double needs to read back the same (series files); NaN as gnuplot reads it
inline std::string exact_number_text(double v) {
  return std::isfinite(v) ? number_text(v, 9) : "NaN";
}

// three digits, or an exponent when very small or large (report tables)
inline std::string report_number(double v) {
  if (!std::isfinite(v)) return v > 0 ? "inf" : (v < 0 ? "-inf" : "nan");
  const double a = std::fabs(v);
  return a != 0 && (a < 0.01 || a >= 1e4) ? format_number("%.2e", v) : number_text(v, 3);
}

}  // namespace bedload

namespace analysis {
using bedload::exact_number_text;
using bedload::format_number;
using bedload::number_text;
using bedload::report_number;
}  // namespace analysis
