// Whole files: written whole or not at all (text goes to PATH.tmp.PID, is
// flushed to disk, then renamed over PATH, so a full disk, a kill or a crash
// never leaves a truncated file under the final name), and read whole.
#pragma once

#include <string>

namespace bedload {

// Creates missing parent directories; throws std::runtime_error naming the
// path and the system's reason, after removing the temporary file. A path that
// exists and is neither a regular file nor a directory (/dev/null, a pipe) is
// written in place: a rename would replace the device with a file.
void write_file_atomic(const std::string& path, const std::string& text);

// The file's bytes; empty when it cannot be read.
std::string read_whole_file(const std::string& path);

}  // namespace bedload
