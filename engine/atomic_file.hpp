// Whole files or nothing: text goes to PATH.tmp.PID, is flushed to disk, then
// renamed over PATH. A full disk, a kill or a crash never leaves a truncated
// file under the final name.
#pragma once

#include <string>

namespace bedload {

// Creates missing parent directories; throws std::runtime_error naming the
// path and the system's reason, after removing the temporary file.
void write_file_atomic(const std::string& path, const std::string& text);

}  // namespace bedload
