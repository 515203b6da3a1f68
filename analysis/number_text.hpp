// A number as short text for reports and keys: printf's %g with the given
// number of significant digits.
#pragma once

#include <cstdio>
#include <string>

namespace analysis {

inline std::string number_text(double v, int significant = 4) {
  char b[32];
  std::snprintf(b, sizeof b, "%.*g", significant, v);
  return b;
}

}  // namespace analysis
