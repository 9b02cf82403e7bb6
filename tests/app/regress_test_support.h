// What the regress tests share: a tiny scene and suite written into a temporary folder, and the
// sawtooth binary run with its exit code and output captured.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include <gtest/gtest.h>

namespace saw::regress_test {

namespace fs = std::filesystem;

struct Outcome {
  int code = -1;
  std::string out, err;
};

inline std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

inline void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

// `sawtooth ARGS` (ARGS already shell-quoted where needed), run in dir.
inline Outcome sawtooth(const std::string& args, const fs::path& dir) {
  const fs::path out = dir / "stdout.txt", err = dir / "stderr.txt";
  const std::string cmd = "cd '" + dir.string() + "' && '" + SAWTOOTH_BINARY + "' " + args + " >'" + out.string() +
                          "' 2>'" + err.string() + "'";
  const int status = std::system(cmd.c_str());
  Outcome o;
  o.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  o.out = readText(out);
  o.err = readText(err);
  return o;
}

// A fresh folder per test, named with the pid so that two test runs at once do not share it.
inline fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sawtooth_test_regress_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// 30 beads in a 3-tooth cell, gates closed, 0.1 s of settling and 0.1 s of shaking at the fast setting
// (about 0.3 s of wall time with its two snapshots); under the sanitizers 20 beads and half the time.
inline std::string tinyScene() {
  const bool san = std::getenv("SAWTOOTH_SANITIZER_BUILD") != nullptr;
  return std::string("name: tiny\ninclude: ") + SAWTOOTH_SOURCE_DIR +
         "/scenes/defaults.yaml\n"
         "container: {teeth: 3, height: 8 cm}\n"
         "gates: {left: {open_time: never}, right: {open_time: never}}\n"
         "species:\n  - {name: steel, count: " + (san ? "10" : "15") + "}\n  - {name: plastic, count: " +
         (san ? "10" : "15") + "}\n"
         "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: " + (san ? "0.05" : "0.1") +
         " s, settle_time: " + (san ? "0.05" : "0.1") + " s}\n"
         "output: {width: 320, height: 180, sample_interval: 0.01 s}\n";
}

// A suite of two cases of the tiny scene, horizontal and vertical drive; extraB is added to case b's
// set list (e.g. `, "species[1].colour=[0.1, 0.2, 0.9]"`).
inline std::string tinySuite(const std::string& extraB = "") {
  return "name: tiny\n"
         "snapshots: [0, end]\n"
         "tolerances:\n"
         "  image: {bad_pixels: 8, threshold: 48}\n"
         "  series: {q: 5, kinetic_energy: 1e-6}\n"
         "cases:\n"
         "  - {name: a, scene: tiny.yaml}\n"
         "  - {name: b, scene: tiny.yaml, set: [\"drive.direction=vertical\"" + extraB + "]}\n";
}

// A folder with tiny.yaml and suite.yaml.
inline fs::path tinySuiteDir(const std::string& name) {
  const fs::path d = tempDir(name);
  writeText(d / "tiny.yaml", tinyScene());
  writeText(d / "suite.yaml", tinySuite());
  return d;
}

// Removes a test's folder when the test passed; a failing test leaves it for a look.
inline void removeUnlessFailed(const fs::path& dir) {
  if (!::testing::Test::HasFailure()) fs::remove_all(dir);
}

inline bool contains(const std::string& text, const std::string& part) { return text.find(part) != std::string::npos; }

// The line `regress check` prints for a case ("ok   a: ..." / "FAIL b: ..."), or "".
inline std::string caseLine(const std::string& out, const std::string& name) {
  std::istringstream in(out);
  for (std::string line; std::getline(in, line);)
    if (line.rfind("ok   " + name + ":", 0) == 0 || line.rfind("FAIL " + name + ":", 0) == 0) return line;
  return "";
}

}  // namespace saw::regress_test
