// Small helpers the reports share: reading a whole file, a shell command's output, and where a result
// was measured (source commit, CPU model).
#pragma once

#include <string>

namespace saw {

// The file's bytes, or an empty string when it cannot be read.
std::string readFileOrEmpty(const std::string& path);
// Standard output of a shell command with trailing newlines and spaces removed ("" on failure).
std::string shellOutput(const std::string& cmd);
// git HEAD of the source tree, with " (with uncommitted changes)" when tracked files differ; "unknown".
std::string sourceCommit();
// /proc/cpuinfo's model name, or "unknown".
std::string cpuModel();

}  // namespace saw
