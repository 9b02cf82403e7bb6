// Runs that stop and continue: a real `sawtooth run` killed with SIGKILL at random moments and resumed
// with --resume gives the same series.csv, particle files and final state hash, byte for byte, as an
// uninterrupted run; --extend continues a finished run as if it had run longer at once; damaged,
// foreign and missing checkpoints are refused with exit 2; a folder that holds another run is refused
// without --force; a second run into a locked folder is refused.
#include <gtest/gtest.h>

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <optional>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/run/run_record.h"

extern char** environ;

namespace saw {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(SAWTOOTH_TEST_DATA) + "/../scenes/quickstart.yaml";

// A short quickstart: 300 beads, 0.25 s of settling and 0.4 s of shaking, a checkpoint every 20 ms of
// wall time, snapshots inside the run (at 0 in the shorter runs), no movie (the movie is tested in test_render).
// Under the sanitizers every step is several times slower: there the beads are softened to dt = 1e-5 s
// (five times fewer steps) and settle for 0.05 s (the settling phase is still crossed by checkpoints, as
// one checkpoint is written every 20 ms of wall time); the reference and the resumed runs use the same
// settings either way.
std::vector<std::string> shortRun(double duration = 0.4) {
  const bool sanitizers = std::getenv("SAWTOOTH_SANITIZER_BUILD") != nullptr;
  std::vector<std::string> a = {
      "--set", "solver.duration=" + std::to_string(duration) + " s",
      "--set", sanitizers ? "solver.settle_time=0.05 s" : "solver.settle_time=0.25 s",
      "--set", duration >= 0.25 ? "output.snapshots=[0.1, 0.25]" : "output.snapshots=[0]",
      "--set", "output.checkpoint_interval=0.02 s", "--no-render", "--quiet"};
  if (sanitizers) a.insert(a.end(), {"--set", "solver.dt=1e-5 s", "--set", "solver.stiffness_cap=2e7 Pa"});
  return a;
}

std::string tempDir(const std::string& name) {
  // The pid in the name: two suites run at once (a sanitizer build beside a plain one) must not share.
  const auto dir = fs::temp_directory_path() / ("sawtooth_test_resume_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir.string();
}

pid_t spawn(const std::vector<std::string>& args) {
  std::vector<std::string> store{SAWTOOTH_BINARY};
  store.insert(store.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& a : store) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 0, "/dev/null", O_RDONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, SAWTOOTH_BINARY, &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

int waitExit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

int run(std::vector<std::string> args) { return waitExit(spawn(args)); }

std::vector<std::string> with(std::vector<std::string> a, const std::vector<std::string>& b) {
  a.insert(a.end(), b.begin(), b.end());
  return a;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string stateHashOf(const std::string& dir) {
  const std::string j = slurp(dir + "/run.json");
  const auto at = j.find("\"state_hash\": \"");
  return at == std::string::npos ? "" : j.substr(at + 15, 16);
}

// The outputs that must be identical, byte for byte.
void expectSameOutputs(const std::string& a, const std::string& b, const std::string& what) {
  for (const char* f : {"series.csv", "particles_0.100.csv", "particles_0.250.csv", "particles_final.csv"}) {
    const std::string x = slurp(a + "/" + f), y = slurp(b + "/" + f);
    EXPECT_FALSE(x.empty()) << a << "/" << f;
    EXPECT_TRUE(x == y) << f << " differs (" << what << ")";
  }
  EXPECT_EQ(stateHashOf(a), stateHashOf(b)) << what;
  EXPECT_FALSE(stateHashOf(a).empty());
}

TEST(Resume, SigkillAtRandomMomentsThenResumeGivesTheSameBytes) {
  const std::string ref = tempDir("ref");
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(with({"run", kScene, "--out", ref}, shortRun())), 0);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  std::mt19937 rng(2024);  // fixed seed: the same kill moments every time
  std::uniform_real_distribution<double> moment(0.1, 0.9);
  int resumedFromCheckpoint = 0;
  // Under the sanitizers: two kills, four otherwise.
  const int kills = std::getenv("SAWTOOTH_SANITIZER_BUILD") ? 2 : 4;
  for (int k = 0; k < kills; ++k) {
    const std::string dir = tempDir("kill" + std::to_string(k));
    const pid_t pid = spawn(with({"run", kScene, "--out", dir}, shortRun()));
    ASSERT_GT(pid, 0);
    std::this_thread::sleep_for(std::chrono::duration<double>(moment(rng) * wall));
    kill(pid, SIGKILL);
    const int killed = waitExit(pid);
    if (killed == 0) continue;  // finished before the kill: nothing to resume
    EXPECT_EQ(killed, 128 + SIGKILL);
    if (!fs::exists(dir + "/checkpoint.bin")) {
      // Killed before the first checkpoint: the folder is not resumable, and says so.
      EXPECT_EQ(run(with({"run", kScene, "--resume", dir}, shortRun())), 2);
      continue;
    }
    ++resumedFromCheckpoint;
    ASSERT_EQ(run(with({"run", kScene, "--resume", dir}, shortRun())), 0) << "kill " << k;
    expectSameOutputs(ref, dir, "killed at attempt " + std::to_string(k));
    EXPECT_FALSE(fs::exists(dir + "/run.lock")) << "the lock of the killed run is taken over and released";
  }
  EXPECT_GE(resumedFromCheckpoint, kills / 2) << "most kills must fall after a checkpoint";
}

TEST(Resume, SigintThenResumeGivesTheSameBytes) {
  const std::string ref = tempDir("ref_int"), dir = tempDir("int");
  ASSERT_EQ(run(with({"run", kScene, "--out", ref}, shortRun())), 0);
  const pid_t pid = spawn(with({"run", kScene, "--out", dir}, shortRun()));
  // Signal once the run is in its loop (its first checkpoint exists, so its handlers are installed): a
  // fixed delay would fall into the start-up on a loaded machine, where SIGINT's default action kills.
  for (int k = 0; k < 1000 && !fs::exists(dir + "/checkpoint.bin"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGINT);
  const int code = waitExit(pid);
  if (code == 0) GTEST_SKIP() << "the run finished before the signal (a very fast machine)";
  EXPECT_EQ(code, 130);
  EXPECT_NE(slurp(dir + "/run.json").find("\"status\": \"interrupted\""), std::string::npos);
  ASSERT_EQ(run(with({"run", kScene, "--resume", dir}, shortRun())), 0);
  expectSameOutputs(ref, dir, "SIGINT");
}

// What sweep children and job scripts run: --continue resumes an interrupted run of the same scene, and
// starts afresh over anything else (a finished run of other settings, no checkpoint).
TEST(Resume, ContinueResumesOrStartsAfresh) {
  const std::string ref = tempDir("ref_cont"), dir = tempDir("cont");
  ASSERT_EQ(run(with({"run", kScene, "--out", ref}, shortRun())), 0);
  const pid_t pid = spawn(with({"run", kScene, "--out", dir, "--continue"}, shortRun()));
  // Wait for the first checkpoint, then kill.
  for (int k = 0; k < 400 && !fs::exists(dir + "/checkpoint.bin"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGKILL);
  waitExit(pid);
  ASSERT_EQ(run(with({"run", kScene, "--out", dir, "--continue"}, shortRun())), 0);
  expectSameOutputs(ref, dir, "--continue after SIGKILL");
  // Other settings over the finished run: a fresh run replaces it.
  ASSERT_EQ(run(with({"run", kScene, "--out", dir, "--continue", "--set", "solver.seed=8"}, shortRun())), 0);
  EXPECT_NE(slurp(dir + "/series.csv"), slurp(ref + "/series.csv"));
}

TEST(Resume, ExtendEqualsTheLongerRun) {
  const std::string longer = tempDir("long"), dir = tempDir("extend");
  ASSERT_EQ(run(with({"run", kScene, "--out", longer}, shortRun(0.4))), 0);
  ASSERT_EQ(run(with({"run", kScene, "--out", dir}, shortRun(0.25))), 0);
  // The scene file still says 0.25 s: --extend adds to the duration the checkpoint records.
  ASSERT_EQ(run(with({"run", kScene, "--extend", "0.15s", dir}, shortRun(0.25))), 0);
  expectSameOutputs(longer, dir, "extend");
  // A completed run is extended, not resumed; an unfinished one is resumed, not extended.
  EXPECT_EQ(run(with({"run", kScene, "--resume", dir}, shortRun(0.25))), 2);
}

// The binary with args, its stderr (the run's last line) into errPath; the exit code.
int runLogged(const std::vector<std::string>& args, const std::string& errPath) {
  std::string cmd = std::string(SAWTOOTH_BINARY);
  for (const std::string& a : args) cmd += " '" + a + "'";
  const int status = std::system((cmd + " < /dev/null > /dev/null 2> " + errPath).c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

// The rate the run's last line prints: "(38.21 M particle-steps/s)".
double printedRate(const std::string& log) {
  const std::size_t at = log.rfind(" M particle-steps/s)");
  const std::size_t open = at == std::string::npos ? std::string::npos : log.rfind('(', at);
  return open == std::string::npos ? NAN : std::atof(log.c_str() + open + 1) * 1e6;
}

std::vector<std::string> loud(std::vector<std::string> a) {
  a.erase(std::remove(a.begin(), a.end(), "--quiet"), a.end());
  return a;
}

// A continued run's speed is this process's: its beads x its own steps over its own solver time, not
// the steps of the earlier processes over this one's time. run.json lists every process; the printed
// rate is the last one's. The steps of this process are read independently of the list: the run's
// total minus what the run.json of the first process said.
void expectRatesOfThisProcess(const RunRecord& before, const RunRecord& after, const std::string& log,
                              const std::string& what) {
  SCOPED_TRACE(what);
  ASSERT_TRUE(before.solver && after.solver);
  const SolverRunRecord &a = *before.solver, &b = *after.solver;
  const long ownSteps = b.steps - a.steps;
  ASSERT_GT(ownSteps, 0);
  // 10 significant digits in run.json: a relative 1e-8 is rounding.
  const double expected = static_cast<double>(b.counts.inside) * ownSteps / b.solverSeconds;
  EXPECT_NEAR(b.particleStepsPerSecond, expected, 1e-8 * expected);
  // Printed with two decimals in millions.
  EXPECT_NEAR(printedRate(log), b.particleStepsPerSecond, 0.0051e6) << log;
  ASSERT_EQ(b.processes.size(), a.processes.size() + 1);
  for (std::size_t k = 0; k < a.processes.size(); ++k) {
    EXPECT_EQ(b.processes[k].steps, a.processes[k].steps);
    // The earlier process as its last checkpoint saw it: the same steps and (to rounding) rate.
    EXPECT_NEAR(b.processes[k].particleStepsPerSecond, a.processes[k].particleStepsPerSecond,
                1e-6 * a.processes[k].particleStepsPerSecond);
  }
  EXPECT_EQ(b.processes.back().steps, ownSteps);
  EXPECT_DOUBLE_EQ(b.processes.back().particleStepsPerSecond, b.particleStepsPerSecond);
  EXPECT_DOUBLE_EQ(b.processes.back().solverSeconds, b.solverSeconds);
  double wall = 0;
  long steps = 0;
  for (const RunProcessRecord& p : b.processes) {
    wall += p.wallSeconds;
    steps += p.steps;
    EXPECT_LE(p.solverSeconds, p.wallSeconds);
  }
  EXPECT_EQ(steps, b.steps);
  // The whole run's wall time is the sum of its processes' (each measured at its last checkpoint,
  // microseconds before the end).
  EXPECT_NEAR(wall, b.wallSeconds, 0.01);
}

TEST(Resume, RatesAfterExtendAndResumeAreThisProcesss) {
  const std::string dir = tempDir("rates");
  const std::string err = dir + ".log";
  ASSERT_EQ(runLogged(with({"run", kScene, "--out", dir}, loud(shortRun(0.1))), err), 0);
  const std::optional<RunRecord> first = readRunRecord(dir);
  ASSERT_TRUE(first && first->solver);
  ASSERT_EQ(first->solver->processes.size(), 1u);
  EXPECT_EQ(first->solver->processes[0].steps, first->solver->steps);
  EXPECT_NEAR(printedRate(slurp(err)), first->solver->particleStepsPerSecond, 0.0051e6);

  ASSERT_EQ(runLogged(with({"run", kScene, "--extend", "0.1s", dir}, loud(shortRun(0.1))), err), 0);
  const std::optional<RunRecord> extended = readRunRecord(dir);
  ASSERT_TRUE(extended);
  expectRatesOfThisProcess(*first, *extended, slurp(err), "--extend");
  EXPECT_NE(slurp(err).find("over 2 processes"), std::string::npos) << slurp(err);

  // Interrupted, then resumed: the resumed process's rate is over its own steps too.
  const std::string cut = tempDir("rates_int");
  const pid_t pid = spawn(with({"run", kScene, "--out", cut}, shortRun()));
  for (int k = 0; k < 1000 && !fs::exists(cut + "/checkpoint.bin"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  kill(pid, SIGINT);
  if (waitExit(pid) == 0) GTEST_SKIP() << "the run finished before the signal (a very fast machine)";
  const std::optional<RunRecord> stopped = readRunRecord(cut);
  ASSERT_TRUE(stopped && stopped->status == RunStatus::Interrupted);
  ASSERT_EQ(runLogged(with({"run", kScene, "--resume", cut}, loud(shortRun())), err), 0);
  const std::optional<RunRecord> resumed = readRunRecord(cut);
  ASSERT_TRUE(resumed && resumed->completed());
  expectRatesOfThisProcess(*stopped, *resumed, slurp(err), "--resume");
}

TEST(Resume, BadCheckpointsAreRefusedAndNothingIsOverwritten) {
  const std::string dir = tempDir("bad");
  ASSERT_EQ(run(with({"run", kScene, "--out", dir}, shortRun(0.05))), 0);
  const std::string good = slurp(dir + "/checkpoint.bin"), series = slurp(dir + "/series.csv");
  auto refused = [&](const std::string& bytes, const std::vector<std::string>& extra = {}) {
    std::ofstream(dir + "/checkpoint.bin", std::ios::binary | std::ios::trunc) << bytes;
    const int code = run(with(with({"run", kScene, "--extend", "0.05s", dir}, shortRun(0.05)), extra));
    EXPECT_EQ(slurp(dir + "/series.csv"), series) << "a refused continuation must not touch the outputs";
    return code;
  };
  EXPECT_EQ(refused(good.substr(0, good.size() / 2)), 2);                 // truncated
  std::string flipped = good;
  flipped[flipped.size() / 2] ^= 0x10;
  EXPECT_EQ(refused(flipped), 2);                                         // damaged
  std::string otherFormat = good;
  otherFormat[20] = 99;
  EXPECT_EQ(refused(otherFormat), 2);                                     // another format version
  EXPECT_EQ(refused("not a checkpoint"), 2);
  EXPECT_EQ(refused(good, {"--set", "solver.seed=99"}), 2);               // another scene
  fs::remove(dir + "/checkpoint.bin");
  EXPECT_EQ(run(with({"run", kScene, "--resume", dir}, shortRun(0.05))), 2);  // none at all
}

TEST(RunFolder, AnotherRunsFolderIsRefusedUnlessForced) {
  const std::string dir = tempDir("owned");
  ASSERT_EQ(run(with({"run", kScene, "--out", dir}, shortRun(0.05))), 0);
  const std::string before = slurp(dir + "/series.csv");
  EXPECT_EQ(run(with({"run", kScene, "--out", dir, "--set", "solver.seed=5"}, shortRun(0.05))), 2);
  EXPECT_EQ(slurp(dir + "/series.csv"), before);
  // --force clears the run's own files (a stale snapshot of the old run must not survive) and no others.
  std::ofstream(dir + "/particles_9.000.csv") << "stale";
  std::ofstream(dir + "/notes.txt") << "mine";
  ASSERT_EQ(run(with({"run", kScene, "--out", dir, "--force", "--set", "solver.seed=5"}, shortRun(0.05))), 0);
  EXPECT_FALSE(fs::exists(dir + "/particles_9.000.csv"));
  EXPECT_TRUE(fs::exists(dir + "/notes.txt"));
  EXPECT_NE(slurp(dir + "/series.csv"), before);
}

TEST(RunFolder, ASecondRunIntoALockedFolderIsRefused) {
  const std::string dir = tempDir("locked");
  fs::create_directories(dir);
  // A live holder: this test process.
  std::ofstream(dir + "/run.lock") << getpid() << "\n";
  EXPECT_EQ(run(with({"run", kScene, "--out", dir}, shortRun(0.05))), 2);
  EXPECT_FALSE(fs::exists(dir + "/series.csv"));
  // A stale lock of a process that is gone is taken over.
  const pid_t gone = spawn({"--version"});
  waitExit(gone);
  std::ofstream(dir + "/run.lock", std::ios::trunc) << gone << "\n";
  EXPECT_EQ(run(with({"run", kScene, "--out", dir}, shortRun(0.05))), 0);
  EXPECT_FALSE(fs::exists(dir + "/run.lock"));
}

}  // namespace
}  // namespace saw
