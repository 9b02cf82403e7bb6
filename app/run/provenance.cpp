#include "app/run/provenance.h"

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "sawtooth_build_info.h"

namespace saw {

std::string readFileOrEmpty(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string shellOutput(const std::string& cmd) {
  std::string out;
  if (FILE* p = popen(cmd.c_str(), "r")) {
    char buf[256];
    while (std::fgets(buf, sizeof buf, p)) out += buf;
    pclose(p);
  }
  while (!out.empty() && (out.back() == '\n' || out.back() == ' ')) out.pop_back();
  return out;
}

std::string sourceCommit() {
  const std::string dir = SAWTOOTH_SOURCE_DIR;
  std::string head = shellOutput("git -C '" + dir + "' rev-parse HEAD 2>/dev/null");
  if (head.empty()) return "unknown";
  if (!shellOutput("git -C '" + dir + "' status --porcelain --untracked-files=no 2>/dev/null").empty())
    head += " (with uncommitted changes)";
  return head;
}

std::string sourceTreeFile(const std::string& rel) {
  if (std::filesystem::exists(rel)) return rel;
  return std::string(SAWTOOTH_SOURCE_DIR) + "/" + rel;
}

std::string cpuModel() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

std::string buildCommit() { return build_info::kCommit; }

bool buildDirty() { return build_info::kDirty; }

std::string buildCommitLabel() { return build_info::kCommitLabel; }

std::string compilerVersion() {
#if defined(__clang__)
  return std::string("clang++ ") + __clang_version__;
#else
  return std::string("g++ ") + __VERSION__;
#endif
}

std::string buildFlags() {
#ifdef SAWTOOTH_BUILD_FLAGS
  return SAWTOOTH_BUILD_FLAGS;
#else
  return "unknown";
#endif
}

std::string versionLine() {
  std::string s = std::string("sawtooth ") + SAWTOOTH_VERSION + " (commit " + buildCommit();
  if (buildCommit() == "unknown") return s + ": not built from a git checkout)";
  return s + (buildDirty() ? ", built with uncommitted changes)" : ", clean tree)");
}

}  // namespace saw
