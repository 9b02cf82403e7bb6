// Hostile scene input: what may be read as a scene or an include (regular files up to 4 MiB), the
// size of a parsed document, values clipped in messages, the limits on the work a scene asks for
// (steps, movie frames, frame size, beads), and commands that must exit 2 instead of terminating.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "app/tools/bench_command.h"
#include "app/run/run_command.h"
#include "app/scene/scene_input.h"
#include "app/scene/scene_limits.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_spec.h"
#include "app/cli/usage_error.h"
#include "sim/sim_error.h"

namespace saw {
namespace {

// The message of the SceneError that reading must raise (a test failure if none).
std::string errorText(const std::string& yaml, const std::vector<std::string>& overrides = {}) {
  try {
    readSceneFromString(yaml, "t.yaml", overrides);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError";
  return {};
}

std::string fileErrorText(const std::string& path) {
  try {
    readScene(path);
  } catch (const SceneError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no SceneError for " << path;
  return {};
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// prefix + i, appended (GCC 12 warns falsely, -Wrestrict, on "literal" + std::string temporaries).
std::string numbered(const std::string& prefix, int i, const std::string& suffix = "") {
  return std::string(prefix).append(std::to_string(i)).append(suffix);
}

class HostileFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = std::filesystem::path(::testing::TempDir()) /
           ("hostile_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }
  std::string write(const std::string& name, const std::string& text) {
    const auto p = dir_ / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
  }
  std::filesystem::path dir_;
};

// ---- files ------------------------------------------------------------------------------------

TEST_F(HostileFiles, ADirectoryIsNotAScene) {
  const std::string what = fileErrorText(dir_.string());
  EXPECT_TRUE(contains(what, "is a directory")) << what;
  const std::string top = write("top.yaml", "name: t\ninclude: " + dir_.string() + "\n");
  const std::string inc = fileErrorText(top);
  EXPECT_TRUE(contains(inc, "top.yaml:2:10: include: expected a readable scene file")) << inc;
  EXPECT_TRUE(contains(inc, "is a directory")) << inc;
}

TEST_F(HostileFiles, DevicesAreNotRead) {
  // /dev/zero never ends: reading it as a file would take all memory.
  const std::string what = fileErrorText("/dev/zero");
  EXPECT_TRUE(contains(what, "not a regular file (a character device)")) << what;
  const std::string top = write("top.yaml", "name: t\ninclude: /dev/urandom\n");
  const std::string inc = fileErrorText(top);
  EXPECT_TRUE(contains(inc, "top.yaml:2:10: include:")) << inc;
  EXPECT_TRUE(contains(inc, "a character device")) << inc;
}

TEST_F(HostileFiles, FilesAboveTheSizeLimitAreRefused) {
  // Valid YAML (a comment) one byte above the limit, so only the size can refuse it.
  std::string big = "name: t\n#";
  big.resize(kMaxSceneFileBytes + 1, 'x');
  const std::string top = write("big.yaml", big);
  const std::string what = fileErrorText(top);
  EXPECT_TRUE(contains(what, "big.yaml")) << what;
  EXPECT_TRUE(contains(what, "is " + std::to_string(kMaxSceneFileBytes + 1) + " bytes, above the 4 MiB limit"))
      << what;
  const std::string inc = fileErrorText(write("top.yaml", "name: t\ninclude: big.yaml\n"));
  EXPECT_TRUE(contains(inc, "top.yaml:2:10: include:")) << inc;
  EXPECT_TRUE(contains(inc, "above the 4 MiB limit")) << inc;
  // At the limit it is read.
  big.resize(kMaxSceneFileBytes);
  EXPECT_NO_THROW(readScene(write("limit.yaml", big)));
}

TEST_F(HostileFiles, IncludeDepthIsBounded) {
  for (int i = 0; i <= kMaxIncludeDepth; ++i)
    write(numbered("f", i, ".yaml"), numbered("include: f", i + 1, ".yaml\n"));
  write(numbered("f", kMaxIncludeDepth + 1, ".yaml"), "solver: {dt: 2e-6}\n");
  const std::string top = write("top.yaml", "name: t\ninclude: f0.yaml\n");
  const std::string what = fileErrorText(top);
  EXPECT_TRUE(contains(what, "at most 16 nested includes")) << what;
  // Sixteen levels are fine.
  write("g15.yaml", "solver: {dt: 2e-6}\n");
  for (int i = 0; i < 15; ++i) write(numbered("g", i, ".yaml"), numbered("include: g", i + 1, ".yaml\n"));
  EXPECT_DOUBLE_EQ(readScene(write("top2.yaml", "name: t\ninclude: g0.yaml\n")).solver.dt, 2e-6);
}

// ---- document size ----------------------------------------------------------------------------

std::string flowList(long n, const std::string& item) {
  std::string s = "[";
  for (long i = 0; i < n; ++i) s += (i ? "," : "") + item;
  return s + "]";
}

TEST(HostileYaml, LongListsAreRefusedBeforeBuildingNodes) {
  const std::string what = errorText("name: t\noutput:\n  snapshots: " + flowList(kMaxCollectionEntries + 1, "0") + "\n");
  EXPECT_TRUE(contains(what, "t.yaml:3:14: expected a list of at most 10000 entries, found a longer list")) << what;
  // The same list from --set.
  const std::string set = errorText("name: t\n", {"output.snapshots=" + flowList(kMaxCollectionEntries + 1, "0")});
  EXPECT_TRUE(contains(set, "at most 10000 entries")) << set;
  EXPECT_TRUE(contains(set, "--set 'output.snapshots=[0,0,0")) << set;
  EXPECT_LT(set.size(), 400u) << set;
}

TEST(HostileYaml, DocumentsWithTooManyNodesAreRefused) {
  // Each list is within the entry limit; together they hold 6 x 9999 x 2 values.
  std::string yaml = "name: t\n";
  for (int i = 0; i < 6; ++i) yaml.append(numbered("k", i, ": ")).append(flowList(9999, "[1]")).append("\n");
  const std::string what = errorText(yaml);
  EXPECT_TRUE(contains(what, "a document of at most 100000 values")) << what;
}

TEST(HostileYaml, LongValuesAreClippedInMessages) {
  const std::string value(1000000, 'x');
  const std::string what = errorText("name: t\nsolver: {dt: " + value + "}\n");
  EXPECT_TRUE(contains(what, "found '" + std::string(80, 'x') + "\u2026' (1000000 bytes)")) << what.substr(0, 300);
  EXPECT_LT(what.size(), 400u);
  const std::string set = errorText("name: t\n", {"solver.dt=" + value});
  EXPECT_TRUE(contains(set, "\u2026' (1000000 bytes)")) << set.substr(0, 300);
  EXPECT_LT(set.size(), 600u);
  // A long key path from --set.
  const std::string key = errorText("name: t\n", {"species." + value + ".count=1"});
  EXPECT_LT(key.size(), 600u);
  // Short values are shown whole.
  EXPECT_TRUE(contains(errorText("name: t\nsolver: {dt: -1}\n"), "found '-1'"));
}

TEST(HostileYaml, ClippingKeepsWholeUtf8Characters) {
  const std::string s = "'" + std::string(79, 'a') + "\u00e9\u00e9'";  // 'é' is two bytes
  const std::string c = clipForMessage(s);
  EXPECT_EQ(c, "'" + std::string(79, 'a') + "\u2026' (83 bytes)");
}

TEST(HostileYaml, SweepSeedsOutOfRangeAreSceneErrors) {
  try {
    readSweepSpecFromString("name: t\nsweep:\n  seeds: [1, 99999999999999999999999]\n", "t.yaml", {}, false);
    ADD_FAILURE() << "no SceneError";
  } catch (const SceneError& e) {
    EXPECT_TRUE(contains(e.what(), "t.yaml:3:14: sweep.seeds: expected a non-negative integer seed")) << e.what();
  }
}

// ---- limits on the run ------------------------------------------------------------------------

std::string limitText(const std::vector<std::string>& overrides, const std::string& yaml = "name: t\n") {
  try {
    readSceneFromString(yaml, "t.yaml", overrides);
  } catch (const SceneLimitError& e) {
    return e.what();
  } catch (const SceneError& e) {
    ADD_FAILURE() << "a SceneError that is not a SceneLimitError: " << e.what();
    return {};
  }
  ADD_FAILURE() << "no SceneLimitError";
  return {};
}

TEST(SceneLimits, AbsurdStepCountsAreRefused) {
  const std::string what = limitText({"solver.dt=1e-300"});
  EXPECT_TRUE(contains(what, "--set 'solver.dt=1e-300': solver.dt: expected at most 1e+11 steps")) << what;
  EXPECT_TRUE(contains(what, "5.3e+300 steps")) << what;
  // The paper's dt over a long run is fine: 1000 s at 1e-6 s is 1e9 steps.
  EXPECT_NO_THROW(readSceneFromString("name: t\n", "t.yaml", {"solver.duration=1000 s"}));
  // (with few enough series rows: duration / sample_interval <= 1e7 is checked first)
  EXPECT_TRUE(contains(limitText({"output.sample_interval=1 s", "solver.duration=1e6 s"}),
                       "solver.duration: expected at most 1e+11 steps"));
}

TEST(SceneLimits, MovieFramesAndFrameSize) {
  const std::string fps = limitText({"output.fps=1e9"});
  EXPECT_TRUE(contains(fps, "output.fps: expected at most 1e+06 movie frames")) << fps;
  EXPECT_TRUE(contains(fps, "output.movie: false")) << fps;
  EXPECT_NO_THROW(readSceneFromString("name: t\n", "t.yaml", {"output.fps=1e9", "output.movie=false"}));
  const std::string size = limitText({"output.width=16384", "output.height=16384"});
  EXPECT_TRUE(contains(size, "output.height: expected a frame of at most 8192 pixels per side, found 16384 x 16384"))
      << size;
  const std::string pixels = limitText({"output.width=8192", "output.height=8192"});
  EXPECT_TRUE(contains(pixels, "at most 4e+07 pixels")) << pixels;
  EXPECT_NO_THROW(readSceneFromString("name: t\n", "t.yaml", {"output.width=3840", "output.height=2160"}));
}

// The neighbour grid: a layered cell 2 km deep needs 64 x 32 x 277 777 cells of 7.2 mm (5.7e8), a cell
// 1 km long and 100 m high 1.4e5 x 1.4e4 (1.9e9); both are refused before any memory is taken. A 10 m
// deep box (2.8e6 cells) reads.
TEST(SceneLimits, NeighbourGridCells) {
  const std::string deep = limitText({"container.gap=2000 m"});
  EXPECT_TRUE(contains(deep, "container.gap: expected a neighbour grid of at most 2e+08 cells")) << deep;
  EXPECT_TRUE(contains(deep, "64 x 32 x 2.78e+05")) << deep;
  const std::string wide = limitText({"container.teeth=1000", "container.period=1 m", "container.height=100 m"});
  EXPECT_TRUE(contains(wide, "expected a neighbour grid of at most 2e+08 cells")) << wide;
  EXPECT_NO_THROW(readSceneFromString("name: t\n", "t.yaml", {"container.gap=10 m"}));
}

TEST(SceneLimits, AtLeastOneBead) {
  const std::string what =
      limitText({}, "name: t\nspecies:\n  - {name: steel, count: 0}\n  - {name: plastic, count: 0}\n");
  EXPECT_TRUE(contains(what, "expected at least one bead (sum of species counts), found 0 beads")) << what;
  EXPECT_NO_THROW(readSceneFromString("name: t\nspecies:\n  - {name: steel, count: 1}\n", "t.yaml"));
}

TEST(SceneLimits, CheckPrintsARefusedVerdict) {
  const std::string path = ::testing::TempDir() + "/hostile_check.yaml";
  std::ofstream(path) << "name: t\n";
  ::testing::internal::CaptureStdout();
  const int code = runCheckCommand({path, "--set", "solver.dt=1e-300"});
  const std::string out = ::testing::internal::GetCapturedStdout();
  EXPECT_EQ(code, 2);
  EXPECT_TRUE(contains(out, "verdict: REFUSED: --set 'solver.dt=1e-300': solver.dt: expected at most 1e+11 steps"))
      << out;
  EXPECT_FALSE(contains(out, "verdict: ok"));
  std::remove(path.c_str());
}

// The binary's exit status for a shell command line (stdout and stderr discarded).
int runBinary(const std::string& args) {
  const int status = std::system((std::string(SAWTOOTH_BINARY) + " " + args + " >/dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// check throws a SceneError for them (main exits with 2).
TEST(SceneLimits, CheckRefusesDevicesAndDirectories) {
  EXPECT_THROW(runCheckCommand({"/dev/zero"}), SceneError);
  EXPECT_THROW(runCheckCommand({::testing::TempDir()}), SceneError);
  EXPECT_EQ(runBinary("check /dev/zero"), 2);
}

TEST(SceneLimits, RunRefusesBeforeWritingAnything) {
  const auto dir = std::filesystem::path(::testing::TempDir()) / "hostile_run";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "s.yaml") << "name: t\n";
  std::ofstream(dir / "none.yaml") << "name: t\nspecies:\n  - {name: steel, count: 0}\n";
  const std::string scene = (dir / "s.yaml").string(), out = (dir / "out").string();
  EXPECT_EQ(runBinary("run " + scene + " --out " + out + " --set solver.dt=1e-300"), 2);
  EXPECT_EQ(runBinary("run " + scene + " --out " + out + " --set output.fps=1e9"), 2);
  EXPECT_EQ(runBinary("run " + (dir / "none.yaml").string() + " --out " + out), 2);
  EXPECT_EQ(runBinary("run /dev/zero --out " + out), 2);
  EXPECT_FALSE(std::filesystem::exists(out));
  EXPECT_EQ(runBinary("check " + scene + " --set output.fps=1e9"), 2);
  std::filesystem::remove_all(dir);
}

// ---- commands that must not terminate ---------------------------------------------------------

TEST(BenchCommand, BadArgumentsExitTwo) {
  // 16000 beads do not fit the bench cell: a SimError naming the size, which main maps to exit 2.
  try {
    runBenchCommand({"--sizes", "16000", "--steps", "1"});
    ADD_FAILURE() << "no error";
  } catch (const SimError& e) {
    EXPECT_NE(std::string(e.what()).find("--sizes 16000: "), std::string::npos) << e.what();
  }
  EXPECT_THROW(runBenchCommand({"--threads", "many"}), UsageError);
  EXPECT_THROW(runBenchCommand({"--steps", "99999999999999999999"}), UsageError);
  EXPECT_THROW(runBenchCommand({"--sizes", "500,,1000"}), UsageError);
  EXPECT_THROW(runBenchCommand({"--sizes", "0"}), UsageError);
  EXPECT_THROW(runBenchCommand({"--integrator", "euler"}), UsageError);
  EXPECT_THROW(runBenchCommand({"--steps"}), UsageError);
  // The binary: exit 2, not SIGABRT from std::terminate.
  EXPECT_EQ(runBinary("bench --sizes 16000 --steps 1"), 2);
  EXPECT_EQ(runBinary("bench --steps 99999999999999999999"), 2);
}

}  // namespace
}  // namespace saw
