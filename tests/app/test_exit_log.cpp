// exits.csv (app/run/exit_log_observer.h) through the binary: every bead that left, with its origin, agrees
// with the solver's own exit counts (series.csv's exited_* columns, counted where the bead is removed);
// inlet beads have ids above the initial fill's, leave after they were inserted, and their residence is
// exit - insertion on the sample grid; a run killed and resumed writes the same bytes.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <thread>

#include "tests/app/binary_test_support.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

using test::slurp;

std::vector<std::vector<std::string>> csvRows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    std::string c;
    while (std::getline(ls, c, ',')) cells.push_back(c);
    if (!line.empty() && line.back() == ',') cells.push_back("");
    rows.push_back(cells);
  }
  return rows;
}

// A 4-tooth cell of 160 beads, both gates open from t = 0 with their lower edges at 20 mm and the inlet
// refilling: 50-64 beads leave within 2 s, 6 of them born at the inlet (g++ and clang builds alike).
const std::vector<std::string> kSets = {
    "container.teeth=4", "species.steel.count=80", "species.plastic.count=80", "solver.dt=1e-5 s",
    "solver.stiffness_cap=2e7 Pa", "solver.settle_time=0.2 s", "gates.left.open_time=0 s",
    "gates.right.open_time=0 s", "gates.left.lower=20 mm", "gates.right.lower=20 mm", "output.render=false"};

std::string command(const fs::path& out, const std::string& duration) {
  std::string cmd = std::string("'") + SAWTOOTH_BINARY + "' run '" + SAWTOOTH_SOURCE_DIR +
                    "/scenes/fig8_continuous.yaml' --out '" + out.string() + "' --no-render --quiet";
  for (const std::string& s : kSets) cmd += " --set '" + s + "'";
  cmd += " --set 'solver.duration=" + duration + "'";
  return cmd;
}

int sh(const std::string& cmd) {
  const int status = std::system((cmd + " >/dev/null 2>&1 </dev/null").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

TEST(ExitLog, RowsAgreeWithTheSolversCountsAndTheInletsIds) {
  const fs::path d = fs::temp_directory_path() / ("sawtooth_test_exits_" + std::to_string(getpid()));
  fs::remove_all(d);
  ASSERT_EQ(sh(command(d, "2 s")), 0);
  const auto exits = csvRows(slurp(d / "exits.csv"));
  ASSERT_FALSE(exits.empty());
  ASSERT_EQ(exits[0], (std::vector<std::string>{"id", "species", "origin", "inserted_t", "exit_t", "gate", "residence_s"}));
  // The solver's counts at the end of the run (the last row of series.csv, at t = duration).
  const auto series = csvRows(slurp(d / "series.csv"));
  ASSERT_GT(series.size(), 2u);
  std::map<std::string, int> col;
  for (std::size_t k = 0; k < series[0].size(); ++k) col[series[0][k]] = static_cast<int>(k);
  const auto& last = series.back();
  ASSERT_NEAR(std::stod(last[col.at("t")]), 2.0, 1e-9);
  std::map<std::string, int> counted;
  int inletRows = 0;
  for (std::size_t r = 1; r < exits.size(); ++r) {
    const auto& e = exits[r];
    ASSERT_EQ(e.size(), 7u) << r;
    const std::string heavy = e[1] == "steel" ? "heavy" : "light";
    ++counted["exited_" + e[5] + "_" + heavy];
    const double exitT = std::stod(e[4]), residence = std::stod(e[6]);
    // On the sample grid (output.sample_interval = 0.01 s): both times are sample times.
    EXPECT_NEAR(exitT * 100, std::round(exitT * 100), 1e-6) << r;
    if (e[2] == "inlet") {
      ++inletRows;
      const double in = std::stod(e[3]);
      EXPECT_GE(std::stoi(e[0]), 160) << "an inlet bead has an id above the 160 of the initial fill";
      EXPECT_LT(in, exitT) << r;
      EXPECT_NEAR(residence, exitT - in, 1e-9) << r;
      EXPECT_NEAR(in * 100, std::round(in * 100), 1e-6) << r;
    } else {
      EXPECT_EQ(e[2], "initial");
      EXPECT_LT(std::stoi(e[0]), 160) << "an initial bead has an id of the initial fill";
      EXPECT_EQ(e[3], "");
      EXPECT_NEAR(residence, exitT, 1e-9) << "from the first sample, t = 0";
    }
  }
  for (const char* c : {"exited_left_heavy", "exited_left_light", "exited_right_heavy", "exited_right_light"})
    EXPECT_EQ(counted[c], std::stoi(last[col.at(c)])) << c;
  EXPECT_GT(static_cast<int>(exits.size()) - 1, 30) << "a test that sees few exits shows little";
  EXPECT_GT(inletRows, 0) << "no inlet bead left within the run: lengthen it";
  fs::remove_all(d);
}

TEST(ExitLog, AKilledAndResumedRunWritesTheSameBytes) {
  const fs::path ref = fs::temp_directory_path() / ("sawtooth_test_exits_ref_" + std::to_string(getpid()));
  const fs::path cut = fs::temp_directory_path() / ("sawtooth_test_exits_cut_" + std::to_string(getpid()));
  fs::remove_all(ref);
  fs::remove_all(cut);
  ASSERT_EQ(sh(command(ref, "1.5 s")), 0);
  ASSERT_GT(csvRows(slurp(ref / "exits.csv")).size(), 6u) << "too few exits to compare";
  // Killed (SIGKILL: no last checkpoint) after some checkpoints, every 20 ms of wall time, then resumed.
  std::vector<std::string> args = {SAWTOOTH_BINARY, "run", std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/fig8_continuous.yaml",
                                   "--out", cut.string(), "--no-render", "--quiet", "--set", "solver.duration=1.5 s",
                                   "--set", "output.checkpoint_interval=0.02 s"};
  for (const std::string& x : kSets) args.insert(args.end(), {"--set", x});
  std::vector<char*> argv;
  for (std::string& x : args) argv.push_back(x.data());
  argv.push_back(nullptr);
  const pid_t pid = fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    execv(SAWTOOTH_BINARY, argv.data());
    _exit(127);
  }
  for (int k = 0; k < 400 && !fs::exists(cut / "checkpoint.bin"); ++k)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  std::this_thread::sleep_for(std::chrono::milliseconds(400));
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  if (fs::exists(cut / "run.json") && slurp(cut / "run.json").find("\"completed\"") != std::string::npos)
    GTEST_SKIP() << "the run finished before the kill (a very fast machine)";
  std::string resume = std::string("'") + SAWTOOTH_BINARY + "' run '" + SAWTOOTH_SOURCE_DIR +
                       "/scenes/fig8_continuous.yaml' --resume '" + cut.string() + "' --no-render --quiet --set "
                       "'solver.duration=1.5 s' --set 'output.checkpoint_interval=0.02 s'";
  for (const std::string& x : kSets) resume += " --set '" + x + "'";
  ASSERT_EQ(sh(resume), 0);
  EXPECT_EQ(slurp(cut / "exits.csv"), slurp(ref / "exits.csv"));
  EXPECT_EQ(slurp(cut / "series.csv"), slurp(ref / "series.csv"));
  fs::remove_all(ref);
  fs::remove_all(cut);
}

}  // namespace
}  // namespace saw
