// What the tests that run the sawtooth binary share: a file's bytes, and `sawtooth ARGS` with stderr kept
// in a file (stdout discarded), returning the exit code.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace saw::test {

inline std::string slurp(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline int sawtoothWithStderr(const std::string& args, const std::filesystem::path& err) {
  const std::string cmd =
      std::string("'") + SAWTOOTH_BINARY + "' " + args + " >/dev/null 2>'" + err.string() + "' </dev/null";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

}  // namespace saw::test
