#pragma once
/// \file Runs the `polystance` binary as a user does, for end-to-end tests (header-only, POSIX).

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace polystance::testing {

struct CliRun {
  int status = -1;  ///< exit status (128 + signal when killed)
  std::string out, err;
};

inline std::string ReadAll(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

/// Runs `binary ARGS` through the shell with stdin from /dev/null, capturing stdout and stderr.
inline CliRun RunCli(const std::string& binary, const std::string& args) {
  static int counter = 0;
  const auto dir = std::filesystem::temp_directory_path() / ("polystance_cli_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto out = dir / ("out" + std::to_string(counter));
  const auto err = dir / ("err" + std::to_string(counter++));
  const std::string command = binary + " " + args + " >" + out.string() + " 2>" + err.string() + " </dev/null";
  const int raw = std::system(command.c_str());
  CliRun run;
  run.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : 128 + WTERMSIG(raw);
  run.out = ReadAll(out);
  run.err = ReadAll(err);
  return run;
}

}  // namespace polystance::testing
