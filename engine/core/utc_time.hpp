// The clock stamp of outputs and provenance: now, UTC, ISO 8601 to the second.
#pragma once

#include <ctime>
#include <string>

namespace bedload {

inline std::string utc_now_iso() {
  char buf[32];
  const std::time_t t = std::time(nullptr);
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
  return buf;
}

}  // namespace bedload
