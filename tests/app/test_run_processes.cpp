// Runs and sweeps stopped from outside, through the binary: SIGINT while a run is still settling
// (status, phase and times in run.json, the outputs that exist), and the child processes of a sweep —
// a killed child named with its cause and the sweep's exit code "interrupted", children that die with
// a killed parent, aggregate.csv after SIGTERM / SIGHUP of the parent.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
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

#include "app/run/json_file.h"
#include "app/run/particle_csv.h"
#include "render/series_table.h"

extern char** environ;

namespace fs = std::filesystem;

namespace saw {
namespace {

using Clock = std::chrono::steady_clock;

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sawtooth_test_procs_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// The binary with args, stdout and stderr into log (read with readText), stdin from /dev/null.
pid_t spawnBinary(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<std::string> store{SAWTOOTH_BINARY};
  store.insert(store.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : store) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, SAWTOOTH_BINARY, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

// The exit code (128 + signal when killed), or -1 after timeoutSeconds (the process is killed then).
int waitExit(pid_t pid, double timeoutSeconds = 60) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeoutSeconds);
  int status = 0;
  while (waitpid(pid, &status, WNOHANG) == 0) {
    if (Clock::now() > end) {
      kill(pid, SIGKILL);
      waitpid(pid, &status, 0);
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// Waits until pred() holds; false after timeoutSeconds.
template <class Pred>
bool waitFor(Pred pred, double timeoutSeconds = 30) {
  const auto end = Clock::now() + std::chrono::duration<double>(timeoutSeconds);
  while (!pred()) {
    if (Clock::now() > end) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return true;
}

std::string readText(const fs::path& p) {
  std::ifstream in(p);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

bool contains(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// The pid in a run folder's run.lock (0 while there is none).
long lockHolder(const fs::path& runDir) {
  long pid = 0;
  std::ifstream(runDir / "run.lock") >> pid;
  return pid;
}

// A process that is gone or a zombie (a child of the killed parent, reparented, may wait to be reaped).
bool processGone(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  if (!stat) return true;
  std::string line;
  std::getline(stat, line);
  const std::size_t close = line.rfind(')');
  return close == std::string::npos || close + 2 >= line.size() || line[close + 2] == 'Z';
}

// 20 beads, no rendering; settle and shake for as long as given (the tests stop them much earlier).
std::string tinyScene(const std::string& settle, const std::string& duration, const std::string& extra = "") {
  return "name: procs\ninclude: " + std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/defaults.yaml\n" +
         "container: {teeth: 2, height: 8 cm}\n"
         "gates: {left: {open_time: never}, right: {open_time: never}}\n"
         "species: [{name: steel, count: 10}, {name: plastic, count: 10}]\n"
         "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: " + duration +
         ", settle_time: " + settle + "}\n"
         "output: {render: false, snapshots: [0, end]}\n" + extra;
}

TEST(RunInterrupted, DuringSettlingSaysSoWithNoNegativeTime) {
  const fs::path d = tempDir("settle");
  std::ofstream(d / "scene.yaml") << tinyScene("100 s", "1 s");
  const fs::path out = d / "out";
  const pid_t pid = spawnBinary({"run", (d / "scene.yaml").string(), "--out", out.string()}, d / "log.txt");
  ASSERT_GT(pid, 0);
  // series.csv.tmp is opened just before the loop starts settling.
  ASSERT_TRUE(waitFor([&] { return fs::exists(out / "series.csv.tmp"); })) << readText(d / "log.txt");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));
  kill(pid, SIGINT);
  EXPECT_EQ(waitExit(pid), 130) << readText(d / "log.txt");
  const std::string log = readText(d / "log.txt");
  EXPECT_TRUE(contains(log, "interrupted during settling")) << log;

  const nlohmann::json report = readJsonFileOrNull((out / "run.json").string());
  ASSERT_FALSE(report.is_null()) << log;
  EXPECT_EQ(jsonString(report, {"status"}), "interrupted");
  EXPECT_EQ(jsonString(report, {"stopped_during"}), "settling");
  EXPECT_TRUE(contains(jsonString(report, {"status_detail"}), "interrupted during settling")) << report.dump();
  EXPECT_TRUE(contains(jsonString(report, {"status_detail"}), "SIGINT")) << report.dump();
  // No drive time yet; settling got somewhere between none and all of its 100 s.
  EXPECT_EQ(jsonNumber(report, {"time_simulated_s"}), 0);
  const double settled = jsonNumber(report, {"settle_time_simulated_s"});
  EXPECT_GT(settled, 0);
  EXPECT_LT(settled, 100);
  // What exists: the state reached, a series with its header and no rows (no sample before t = 0),
  // the checkpoint to resume from; no lock, no temporary file.
  EXPECT_EQ(readParticleCsv((out / "particles_final.csv").string()).rows.size(), 20u);
  EXPECT_EQ(readSeriesCsv((out / "series.csv").string()).rows(), 0u);
  EXPECT_TRUE(fs::exists(out / "checkpoint.bin"));
  for (const auto& e : fs::directory_iterator(out)) {
    EXPECT_NE(e.path().extension(), ".tmp") << e.path();
    EXPECT_NE(e.path().filename(), "run.lock");
  }
}

// A sweep of two seeds of a run far longer than the test, both at once.
fs::path writeLongSweep(const fs::path& d) {
  std::ofstream(d / "sweep.yaml") << tinyScene("0.001 s", "1000 s", "sweep: {seeds: 2}\n");
  return d / "sweep.yaml";
}

TEST(SweepChildren, AKilledChildIsNamedWithItsCauseAndTheSweepSaysInterrupted) {
  const fs::path d = tempDir("killchild");
  const fs::path scene = writeLongSweep(d), out = d / "sweep";
  const pid_t sweep = spawnBinary({"sweep", scene.string(), "--out", out.string(), "--jobs", "2"}, d / "log.txt");
  ASSERT_GT(sweep, 0);
  const fs::path seed1 = out / "seed1", seed2 = out / "seed2";
  ASSERT_TRUE(waitFor([&] { return lockHolder(seed1) > 0 && lockHolder(seed2) > 0; })) << readText(d / "log.txt");
  kill(static_cast<pid_t>(lockHolder(seed1)), SIGKILL);
  // The other run goes on; stop the sweep as a user would, once the killed one is reported.
  ASSERT_TRUE(waitFor([&] { return contains(readText(d / "log.txt"), "run failed"); })) << readText(d / "log.txt");
  kill(static_cast<pid_t>(lockHolder(seed2)), SIGTERM);
  const int code = waitExit(sweep);
  const std::string log = readText(d / "log.txt");
  EXPECT_EQ(code, 130) << "interrupted, not the numerical abort code 3\n" << log;
  EXPECT_TRUE(contains(log, seed1.string())) << log;
  EXPECT_TRUE(contains(log, "killed by SIGKILL (signal 9)")) << log;
  EXPECT_TRUE(contains(log, "interrupted by SIGTERM (exit 143)")) << log;
  EXPECT_TRUE(fs::exists(out / "aggregate.csv")) << log;
}

TEST(SweepChildren, ChildrenDieWithAKilledParent) {
  const fs::path d = tempDir("killparent");
  const fs::path scene = writeLongSweep(d), out = d / "sweep";
  const pid_t sweep = spawnBinary({"sweep", scene.string(), "--out", out.string(), "--jobs", "2"}, d / "log.txt");
  ASSERT_GT(sweep, 0);
  const fs::path seed1 = out / "seed1", seed2 = out / "seed2";
  ASSERT_TRUE(waitFor([&] { return lockHolder(seed1) > 0 && lockHolder(seed2) > 0; })) << readText(d / "log.txt");
  const long child1 = lockHolder(seed1), child2 = lockHolder(seed2);
  kill(sweep, SIGKILL);
  EXPECT_EQ(waitExit(sweep), 128 + SIGKILL);
  // Each child got SIGTERM from the kernel and stopped as a run stops on SIGTERM: outputs and run.json.
  EXPECT_TRUE(waitFor([&] { return processGone(child1) && processGone(child2); }, 20)) << "children outlive the sweep";
  for (const fs::path& run : {seed1, seed2}) {
    const nlohmann::json report = readJsonFileOrNull((run / "run.json").string());
    EXPECT_EQ(jsonString(report, {"status"}), "interrupted") << readText(run / "log.txt");
    EXPECT_TRUE(contains(jsonString(report, {"status_detail"}), "SIGTERM")) << report.dump();
  }
}

TEST(SweepChildren, SigtermOrSighupOfTheParentStopsTheRunsAndWritesTheAggregate) {
  for (const int sig : {SIGTERM, SIGHUP}) {
    SCOPED_TRACE(sig);
    const fs::path d = tempDir("stop" + std::to_string(sig));
    const fs::path scene = writeLongSweep(d), out = d / "sweep";
    const pid_t sweep = spawnBinary({"sweep", scene.string(), "--out", out.string(), "--jobs", "2"}, d / "log.txt");
    ASSERT_GT(sweep, 0);
    ASSERT_TRUE(waitFor([&] { return lockHolder(out / "seed1") > 0 && lockHolder(out / "seed2") > 0; }))
        << readText(d / "log.txt");
    kill(sweep, sig);
    EXPECT_EQ(waitExit(sweep), 128 + sig) << readText(d / "log.txt");
    EXPECT_TRUE(fs::exists(out / "aggregate.csv")) << readText(d / "log.txt");
    EXPECT_FALSE(contains(readText(d / "log.txt"), "run failed")) << "runs the sweep stopped are not failures";
  }
}

}  // namespace
}  // namespace saw
