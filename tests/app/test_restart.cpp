// Restarts from another run's checkpoint (initial_state.checkpoint): with the same settings the new run
// is byte for byte the run continued with --extend (series, particles, state hash); with a new drive
// frequency it runs, follows the new drive from the restart time on and records the change in run.json;
// a change to the bead set is refused with exit 2, naming the key.
#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace saw {
namespace {

namespace fs = std::filesystem;

const std::string kScene = std::string(SAWTOOTH_TEST_DATA) + "/../scenes/quickstart.yaml";

// The quickstart softened to dt = 1e-5 s (the fast setting of its sweep), 0.05 s of settling: a few
// seconds per run, and a series sampled every 10 ms.
std::string quick(double duration, bool quiet = true) {
  return " --set 'solver.duration=" + std::to_string(duration) +
         " s' --set 'solver.settle_time=0.05 s' --set 'solver.dt=1e-5 s' --set 'solver.stiffness_cap=2e7 Pa'"
         " --set 'output.snapshots=[0]' --set 'output.sample_interval=0.01 s' --no-render" +
         std::string(quiet ? " --quiet" : "");
}

std::string tempDir(const std::string& name) {
  const auto dir = fs::temp_directory_path() / ("sawtooth_test_restart_" + std::to_string(getpid()) + "_" + name);
  fs::remove_all(dir);
  return dir.string();
}

struct Result {
  int code = -1;
  std::string output;  // stdout and stderr
};

Result sawtooth(const std::string& args) {
  Result r;
  FILE* p = popen((std::string(SAWTOOTH_BINARY) + " " + args + " 2>&1").c_str(), "r");
  if (!p) return r;
  char buf[4096];
  while (std::fgets(buf, sizeof buf, p)) r.output += buf;
  const int status = pclose(p);
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

nlohmann::json runJson(const std::string& dir) { return nlohmann::json::parse(slurp(dir + "/run.json")); }

// A finished 0.1 s run, copied aside before anything continues it: the checkpoint a restart reads.
std::string finishedRun(const std::string& name) {
  const std::string dir = tempDir(name);
  const Result r = sawtooth("run " + kScene + " --out " + dir + quick(0.1));
  EXPECT_EQ(r.code, 0) << r.output;
  return dir;
}

TEST(Restart, WithTheSameSettingsIsByteIdenticalToContinuing) {
  const std::string first = finishedRun("same_first");
  const std::string copy = tempDir("same_copy");
  fs::copy(first, copy, fs::copy_options::recursive);
  // Continuing: the first run extended to 0.15 s in its own folder.
  const Result extended = sawtooth("run " + kScene + " --extend 0.05s " + first + quick(0.15));
  ASSERT_EQ(extended.code, 0) << extended.output;
  // Restarting: a new run in a new folder from the copy's checkpoint, under the same settings.
  const std::string restarted = tempDir("same_restarted");
  const Result r = sawtooth("run " + kScene + " --out " + restarted + quick(0.15) +
                            " --set initial_state.checkpoint=" + copy);
  ASSERT_EQ(r.code, 0) << r.output;
  for (const char* f : {"series.csv", "particles_final.csv"}) {
    const std::string a = slurp(first + "/" + f), b = slurp(restarted + "/" + f);
    EXPECT_FALSE(a.empty()) << f;
    EXPECT_TRUE(a == b) << f << " differs between the extended and the restarted run";
  }
  const nlohmann::json a = runJson(first), b = runJson(restarted);
  EXPECT_EQ(a.at("state_hash"), b.at("state_hash"));
  // Only the duration differs from the checkpoint's scene.
  ASSERT_TRUE(b.at("restart").is_object()) << b.dump();
  ASSERT_EQ(b.at("restart").at("changed").size(), 1u) << b.at("restart").dump();
  EXPECT_EQ(b.at("restart").at("changed")[0].at("key"), "solver.duration");
  EXPECT_TRUE(a.at("restart").is_null());
}

TEST(Restart, WithANewDriveFrequencyFollowsTheNewDriveAndRecordsTheChange) {
  const std::string first = finishedRun("freq_first");
  const std::string restarted = tempDir("freq_restarted");
  // Not --quiet: the run's log lists the changed keys.
  const Result r = sawtooth("run " + kScene + " --out " + restarted + quick(0.2, false) +
                            " --set initial_state.checkpoint=" + first + " --set 'drive.frequency=10 Hz'");
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("drive.frequency 15 -> 10"), std::string::npos) << r.output;
  const nlohmann::json j = runJson(restarted);
  const nlohmann::json& restart = j.at("restart");
  EXPECT_NEAR(restart.at("time").get<double>(), 0.1, 1e-9);
  bool found = false;
  for (const auto& k : restart.at("changed"))
    if (k.at("key") == "drive.frequency") {
      found = true;
      EXPECT_EQ(k.at("from").get<double>(), 15);
      EXPECT_EQ(k.at("to").get<double>(), 10);
    }
  EXPECT_TRUE(found) << restart.dump();
  // The series keeps the first run's rows and continues to 0.2 s; after the restart the container moves
  // as X(t) = -x0 cos(2 pi f t) with the new f (x0 = 5 mm): the recorded displacement is that closed form.
  std::istringstream series(slurp(restarted + "/series.csv"));
  std::string line;
  std::getline(series, line);
  std::vector<std::string> header;
  for (std::stringstream h(line); std::getline(h, line, ',');) header.push_back(line);
  const auto column = [&](const char* name) {
    return static_cast<std::size_t>(std::find(header.begin(), header.end(), name) - header.begin());
  };
  const std::size_t tCol = column("t"), xCol = column("container_x");
  ASSERT_LT(xCol, header.size());
  int after = 0;
  for (std::string row; std::getline(series, row);) {
    std::vector<double> v;
    for (std::stringstream c(row); std::getline(c, line, ',');) v.push_back(std::strtod(line.c_str(), nullptr));
    const double t = v.at(tCol), f = t > 0.1 + 1e-9 ? 10 : 15;
    // series.csv has 10 significant digits (t to ~1e-11 s, X to ~1e-12 m): 1e-9 m holds the rounding, while
    // the old frequency would be off by up to the amplitude, 5e-3 m.
    EXPECT_NEAR(v.at(xCol), -5e-3 * std::cos(2 * M_PI * f * t), 1e-9) << "t = " << t;
    after += t > 0.1 + 1e-9;
  }
  EXPECT_EQ(after, 10);  // 0.11 ... 0.20 s
}

TEST(Restart, AChangedBeadCountIsRefusedNamingTheKey) {
  const std::string first = finishedRun("count_first");
  const std::string restarted = tempDir("count_restarted");
  const Result r = sawtooth("run " + kScene + " --out " + restarted + quick(0.2) + " --set initial_state.checkpoint=" +
                            first + " --set species[0].count=100");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("species[0].count"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("bead set"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(restarted + "/run.json")) << "a refused restart writes nothing";
}

}  // namespace
}  // namespace saw
