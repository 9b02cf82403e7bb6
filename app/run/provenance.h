// Small helpers the reports share: reading a whole file, a shell command's output, and where a result
// was measured (source commit, CPU model), and which commit this binary was built from.
#pragma once

#include <string>

namespace saw {

// The file's bytes, or an empty string when it cannot be read.
std::string readFileOrEmpty(const std::string& path);
// Standard output of a shell command with trailing newlines and spaces removed ("" on failure).
std::string shellOutput(const std::string& cmd);
// git HEAD of the source tree, with " (with uncommitted changes)" when tracked files differ; "unknown".
std::string sourceCommit();
// rel (a path inside the repository, "scenes/sensitivity.yaml") in the working directory when it is there,
// else in the source tree this binary was built from.
std::string sourceTreeFile(const std::string& rel);
// /proc/cpuinfo's model name, or "unknown".
std::string cpuModel();

// The commit this binary was built from, recorded at build time (CMake: cmake/build_info.cmake writes
// the generated header sawtooth_build_info.h at every build, rewriting it only when it changes):
// `git rev-parse --short HEAD`, or "unknown" when the source was not a git checkout.
std::string buildCommit();
// Whether `git status --porcelain` listed changes when the binary was built (false when unknown).
bool buildDirty();
// buildCommit() with "-dirty" appended for a dirty tree: "5ed27d2-dirty". The PNG provenance chunk
// sawtooth:commit carries the same text.
std::string buildCommitLabel();
// The compiler that built this binary: "g++ 12.2.0" or "clang++ 14.0.6".
std::string compilerVersion();
// The build type and the flags that decide how the solver rounds (CMake records them at configure
// time): "Release: -O3 -DNDEBUG -fno-math-errno -march=native -ffp-contract=off".
std::string buildFlags();
// `sawtooth --version`: "sawtooth 0.1.0 (commit 5ed27d2, built with uncommitted changes)".
std::string versionLine();

}  // namespace saw
