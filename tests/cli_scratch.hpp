// Test helper: the real command line (BEDLOAD_EXE) run in a scratch directory, for the tests
// that drive whole runs (test_reliability, test_output_contents).
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

namespace bedload::test {

inline std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// A fresh directory under the system's temporary one, named by the test's folder and the
// process, removed with everything in it at the end of its scope.
struct Scratch {
  std::filesystem::path dir;
  Scratch(const std::string& folder, const std::string& name) {
    dir = std::filesystem::temp_directory_path() /
          ("bedload-" + folder + "-" + name + "-" + std::to_string(getpid()));
    std::filesystem::remove_all(dir);
    std::filesystem::create_directories(dir);
  }
  ~Scratch() { std::filesystem::remove_all(dir); }
  std::string operator/(const std::string& f) const { return (dir / f).string(); }
};

// Runs `exe` with args and the extra environment; kill_after_ms >= 0 sends sig after that long.
// Returns the wait status.
inline int run_program(const std::string& exe, const std::vector<std::string>& args,
                       int kill_after_ms = -1, int sig = SIGKILL,
                       const std::vector<std::string>& env = {}) {
  const pid_t pid = fork();
  if (pid == 0) {
    for (const auto& e : env) putenv(const_cast<char*>(e.c_str()));
    std::vector<char*> argv;
    argv.push_back(const_cast<char*>(exe.c_str()));
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    execv(exe.c_str(), argv.data());
    _exit(127);
  }
  if (kill_after_ms >= 0) {
    std::this_thread::sleep_for(std::chrono::milliseconds(kill_after_ms));
    kill(pid, sig);
  }
  int status = 0;
  waitpid(pid, &status, 0);
  return status;
}

inline int exit_code(int status) {
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

}  // namespace bedload::test
