#pragma once

// Running the `plucker` command line from a test, as a user would (PLUCKER_CLI is the built tool's path,
// set by tests/CMakeLists.txt).

#include <sys/wait.h>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace plucker::testing {

struct CommandResult {
  int status = -1;     // the exit code, -1 if the tool did not exit normally
  std::string output;  // stdout and stderr
};

// Runs `plucker <args>` through the shell.
inline CommandResult RunPlucker(const std::string& args) {
  CommandResult run;
  const std::string command = std::string(PLUCKER_CLI) + " " + args + " 2>&1";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer;
  size_t n;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) run.output.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  run.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

inline std::string ReadWholeFile(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace plucker::testing
