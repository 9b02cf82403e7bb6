// What a cluster user relies on, short of a real scheduler (tests/cluster/ runs a real Slurm and GNU
// parallel): job files with absolute, quoted paths and resources derived from the runs; `run
// --continue` skipping a finished run and `--log` keeping a quiet run's lines; aggregation from the
// frozen plan, refusing a changed scene, failing on unfinished runs and keeping their truncated means
// out; the printed aggregation command; a job file into a missing folder failing before any write.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "app/run/json_file.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/sweep_job_files.h"
#include "app/studies/sweep_plan.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

fs::path tempDir(const std::string& name) {
  // A space in every folder: the job files must quote what they name.
  const fs::path p = fs::temp_directory_path() / ("sawtooth jobs " + std::to_string(getpid())) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string quoted(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

// Runs the binary with args (shell-quoted here) from folder cwd; returns the exit code, output in out.
int runBinary(const std::vector<std::string>& args, std::string& out, const fs::path& cwd = fs::temp_directory_path()) {
  const fs::path log = fs::temp_directory_path() / ("sawtooth_jobs_out_" + std::to_string(getpid()) + ".txt");
  // Appended piece by piece: g++ 12 warns (-Wrestrict, a false positive) on "literal" + std::string here.
  std::string cmd = "cd ";
  cmd += quoted(cwd.string());
  cmd += " && ";
  cmd += quoted(SAWTOOTH_BINARY);
  for (const std::string& a : args) {
    cmd += ' ';
    cmd += quoted(a);
  }
  cmd += " > ";
  cmd += quoted(log.string());
  cmd += " 2>&1";
  const int status = std::system(cmd.c_str());
  out = slurp(log);
  fs::remove(log);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// 20 beads, 3 ms of simulated time: a real run in a fraction of a second.
std::string tinyScene(const std::string& sweepBlock) {
  return "name: tiny\ninclude: " + std::string(SAWTOOTH_SOURCE_DIR) +
         "/scenes/defaults.yaml\ncontainer: {teeth: 2, height: 8 cm}\n"
         "gates: {left: {open_time: never}, right: {open_time: never}}\n"
         "species: [{name: steel, count: 10}, {name: plastic, count: 10}]\n"
         "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: 0.002 s, settle_time: 0.001 s}\n"
         "output: {render: false, snapshots: [], sample_interval: 0.0005 s}\n" +
         sweepBlock;
}

TEST(SweepJobFiles, AbsoluteQuotedPathsFromARelativeOut) {
  const fs::path d = tempDir("paths");
  writeText(d / "s.yaml", tinyScene("sweep: {vary: {container.asymmetry: [0, 0.5]}, seeds: 2}\n"));
  const fs::path cwd = fs::current_path();
  fs::current_path(d);
  const SweepPlan plan = planSweep("s.yaml", "out dir/sw", {}, false);
  fs::current_path(cwd);
  EXPECT_EQ(plan.outDir, (d / "out dir/sw").string());
  const std::string sl = slurmScript(plan, "/opt/saw tooth/sawtooth", slurmResources(plan, 1e-4, {}), "HINT");
  EXPECT_NE(sl.find("#SBATCH --chdir=\"" + (d / "out dir/sw").string() + "\"\n"), std::string::npos) << sl;
  EXPECT_NE(sl.find("#SBATCH --output=\"" + (d / "out dir/sw").string() + "/slurm-%A_%a.out\"\n"), std::string::npos);
  EXPECT_NE(sl.find("  3) '/opt/saw tooth/sawtooth' run '" + (d / "out dir/sw/sweep_scene.json").string() +
                    "' --out '" + (d / "out dir/sw/container.asymmetry=0.5_seed2").string() + "' --continue"),
            std::string::npos)
      << sl;
  EXPECT_NE(sl.find("# Afterwards: HINT\n"), std::string::npos);
  EXPECT_EQ(sl.find("\ncd "), std::string::npos);  // nothing depends on the folder it is submitted from
  const std::string par = parallelJobList(plan, "/opt/saw tooth/sawtooth");
  EXPECT_EQ(par.rfind("'/opt/saw tooth/sawtooth' run '/", 0), 0u) << par;
  // A literal % in --output's pattern is doubled; a double quote cannot be written in an #SBATCH line.
  const SweepPlan percent = planSweep((d / "s.yaml").string(), (d / "100%").string(), {}, false);
  EXPECT_NE(slurmScript(percent, "/bin/s", {"1:00:00", "1G", 1}, "H").find("/100%%/slurm-%A_%a.out\""),
            std::string::npos);
  const SweepPlan quote = planSweep((d / "s.yaml").string(), (d / "a\"b").string(), {}, false);
  EXPECT_THROW(slurmScript(quote, "/bin/s", {"1:00:00", "1G", 1}, "H"), std::invalid_argument);
}

TEST(SweepJobFiles, CpusTimeAndMemoryFromTheRuns) {
  const fs::path d = tempDir("resources");
  writeText(d / "s.yaml", tinyScene("sweep: {vary: {solver.threads: [1, 2]}, seeds: 1}\n"));
  const SweepPlan plan = planSweep((d / "s.yaml").string(), (d / "out").string(), {}, false);
  // 300 steps per run: at 10 s per step the longest takes 3000 s, with the margin 9000 s = 2:30:00.
  const SlurmResources r = slurmResources(plan, 10.0, {});
  EXPECT_EQ(r.cpusPerTask, 2);  // the largest solver.threads
  EXPECT_EQ(r.time, "2:30:00");
  EXPECT_EQ(r.mem, slurmMemory(20, false));
  const std::string sl = slurmScript(plan, "/bin/s", r, "H");
  EXPECT_NE(sl.find("#SBATCH --cpus-per-task=2\n#SBATCH --time=2:30:00\n#SBATCH --mem=" + r.mem + "\n"),
            std::string::npos)
      << sl;
  // A fast run still gets the minimum; given values win.
  EXPECT_EQ(slurmResources(plan, 1e-6, {}).time, slurmDuration(60.0 * kSlurmMinMinutes));
  const SlurmResources given = slurmResources(plan, 10.0, {"3-00:00:00", "4G", 8});
  EXPECT_EQ(given.time, "3-00:00:00");
  EXPECT_EQ(given.mem, "4G");
  EXPECT_EQ(given.cpusPerTask, 8);
  EXPECT_EQ(slurmDuration(59), "0:01:00");
  EXPECT_EQ(slurmDuration(86400 + 3600 + 61), "1-01:02:00");
  // More beads need more memory; rendering more still.
  EXPECT_LT(std::stol(slurmMemory(1000, false)), std::stol(slurmMemory(1000000, false)));
  EXPECT_LT(std::stol(slurmMemory(1000, false)), std::stol(slurmMemory(1000, true)));
}

TEST(SweepJobFiles, SlurmIntoAMissingFolderWritesNothing) {
  const fs::path d = tempDir("missing");
  writeText(d / "s.yaml", tinyScene("sweep: {seeds: 2}\n"));
  std::string out;
  EXPECT_EQ(runBinary({"sweep", (d / "s.yaml").string(), "--out", (d / "sw").string(), "--slurm",
                       (d / "no/such/job.sbatch").string()},
                      out),
            4)
      << out;
  EXPECT_NE(out.find("does not exist"), std::string::npos) << out;
  EXPECT_FALSE(fs::exists(d / "sw")) << "the frozen scene must not be written before the job file can be";
  EXPECT_EQ(runBinary({"sweep", (d / "s.yaml").string(), "--out", (d / "sw").string(), "--parallel",
                       (d / "no/jobs.txt").string()},
                      out),
            4);
  EXPECT_FALSE(fs::exists(d / "sw"));
}

// The hint names absolute paths and every option that shapes the plan, so that it works when pasted
// anywhere; it aggregates exactly the generated plan.
TEST(SweepJobFiles, AggregationHintCarriesOptionsAndAbsolutePaths) {
  const fs::path d = tempDir("hint");
  writeText(d / "s.yaml", tinyScene("sweep:\n  seeds: 3\n  quick: {seeds: 1}\n"));
  std::string out;
  ASSERT_EQ(runBinary({"sweep", "s.yaml", "--out", "sw", "--quick", "--set", "drive.frequency=12 Hz", "--parallel",
                       "jobs.txt"},
                      out, d),
            0)
      << out;
  const std::string want = " sweep " + quoted((d / "s.yaml").string()) + " --out " + quoted((d / "sw").string()) +
                           " --aggregate-only --quick --set 'drive.frequency=12 Hz'";
  const std::size_t at = out.find(want);
  ASSERT_NE(at, std::string::npos) << out;
  const std::string jobs = slurp(d / "jobs.txt");
  EXPECT_EQ(std::count(jobs.begin(), jobs.end(), '\n'), 1);  // --quick: 1 seed
  // Pasted as printed (from another folder): one run missing, so exit 3 naming it; nothing is refused.
  const std::size_t lineStart = out.rfind('\n', at) + 1;
  const std::string hint = out.substr(lineStart, out.find('\n', at) - lineStart);
  const int status = std::system(("cd / && " + hint + " > /dev/null 2>&1").c_str());
  EXPECT_EQ(WEXITSTATUS(status), 3) << hint;
}

TEST(SweepFrozenPlan, AggregationReadsTheFrozenPlanAndRefusesAnotherScene) {
  const fs::path d = tempDir("frozen");
  writeText(d / "s.yaml", tinyScene("sweep: {vary: {container.asymmetry: [0, 0.5]}, seeds: 1, average_from: 1 ms}\n"));
  std::string out;
  ASSERT_EQ(runBinary({"sweep", (d / "s.yaml").string(), "--out", (d / "sw").string(), "--jobs", "2", "--quiet"}, out),
            0)
      << out;
  const std::string aggregate = slurp(d / "sw/aggregate.csv");
  const SweepPlan frozen = readFrozenPlan((d / "sw").string());
  EXPECT_EQ(frozen.runs.size(), 2u);
  EXPECT_EQ(frozen.planHash, planSweep((d / "s.yaml").string(), (d / "sw").string(), {}, false).planHash);
  // The scene edited after the sweep: aggregating with it is refused, naming both hashes.
  writeText(d / "s.yaml", tinyScene("sweep: {vary: {container.asymmetry: [0, 0.25]}, seeds: 1, average_from: 1 ms}\n"));
  EXPECT_EQ(runBinary({"sweep", (d / "s.yaml").string(), "--out", (d / "sw").string(), "--aggregate-only"}, out), 2);
  EXPECT_NE(out.find("plan hash " + frozen.planHash), std::string::npos) << out;
  EXPECT_EQ(runBinary({"sweep", (d / "s.yaml").string(), "--out", (d / "sw").string(), "--aggregate-only", "--set",
                       "drive.frequency=12 Hz"},
                      out),
            2);
  // The frozen plan alone aggregates what ran, as the sweep did.
  fs::remove(d / "sw/aggregate.csv");
  EXPECT_EQ(runBinary({"sweep", "--aggregate-only", "--out", (d / "sw").string()}, out), 0) << out;
  EXPECT_EQ(slurp(d / "sw/aggregate.csv"), aggregate);
  // A damaged plan is refused.
  writeText(d / "sw/sweep_scene.json", slurp(d / "sw/sweep_scene.json") + " ");
  EXPECT_EQ(runBinary({"sweep", "--aggregate-only", "--out", (d / "sw").string()}, out), 2);
  EXPECT_NE(out.find("does not match its hash"), std::string::npos) << out;
}

TEST(SweepFrozenPlan, UnfinishedRunsFailTheAggregationAndStayOutOfTheMeans) {
  const fs::path d = tempDir("unfinished");
  writeText(d / "s.yaml", tinyScene("sweep: {seeds: 4, average_from: 0.5 s}\n"));
  // Runs as long as the series below (1 s), so that the window [0.5 s, end] lies inside them.
  const SweepPlan plan = planSweep((d / "s.yaml").string(), (d / "sw").string(), {"solver.duration=1 s"}, false);
  writeFrozenScene(plan);
  const std::string series = "t,q,q_exit,dx_cm\n0,10,nan,0\n0.5,20,nan,0.001\n1,30,nan,0.002\n";
  const auto runJson = [&](std::size_t i, const std::string& status, const std::string& hash) {
    writeText(d / "sw" / plan.runs[i].folder / "series.csv", series);
    writeText(d / "sw" / plan.runs[i].folder / "run.json",
              "{\"status\": \"" + status + "\", \"scene_hash\": \"" + hash + "\", \"wall_time_s\": 1}\n");
  };
  runJson(0, "completed", plan.children[0].expectedHash);
  runJson(1, "interrupted", plan.children[1].expectedHash);
  runJson(2, "completed", "0123456789abcdef");  // a run of another scene in the folder
  std::string out;
  EXPECT_EQ(runBinary({"sweep", "--aggregate-only", "--out", (d / "sw").string()}, out), 3);
  for (std::size_t i = 1; i < 4; ++i) EXPECT_NE(out.find(plan.runs[i].folder), std::string::npos) << out;
  EXPECT_EQ(out.find(plan.runs[0].folder + " ("), std::string::npos) << out;
  EXPECT_NE(out.find("interrupted at t = 1 s"), std::string::npos) << out;
  // Each row ends with the bed-state columns' means after its status.
  const std::string csv = slurp(d / "sw/aggregate.csv");
  EXPECT_NE(csv.find("\n1,25,30,0.002,nan,1,completed,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n2,nan,nan,nan,nan,1,interrupted,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n3,nan,nan,nan,nan,1,other_scene,"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n4,nan,nan,nan,nan,nan,missing,"), std::string::npos) << csv;
  // Asked for, the truncated means are kept; still exit 3, since the sweep is not finished.
  EXPECT_EQ(runBinary({"sweep", "--aggregate-only", "--include-incomplete", "--out", (d / "sw").string()}, out), 3);
  EXPECT_NE(slurp(d / "sw/aggregate.csv").find("\n2,25,30,0.002,nan,1,interrupted,"), std::string::npos);
}

// What every sweep child and job file runs: a finished run is left alone (not one file touched), and
// --log keeps the final line of a --quiet run.
TEST(RunContinue, FinishedRunIsSkippedAndTheLogKeepsQuietLines) {
  const fs::path d = tempDir("continue");
  writeText(d / "s.yaml", tinyScene(""));
  const std::string dir = (d / "run").string(), log = (d / "run/log.txt").string();
  std::string out;
  const std::vector<std::string> args = {"run", (d / "s.yaml").string(), "--out", dir, "--continue", "--quiet",
                                         "--log", log};
  ASSERT_EQ(runBinary(args, out), 0) << out;
  EXPECT_EQ(out.find("completed in"), std::string::npos) << "--quiet keeps the final line off stderr";
  const std::string first = slurp(log);
  EXPECT_NE(first.find("tiny: completed in "), std::string::npos) << first;
  EXPECT_NE(first.find("outputs in " + dir), std::string::npos) << first;
  const auto seriesTime = fs::last_write_time(dir + "/series.csv"), reportTime = fs::last_write_time(dir + "/run.json");
  const std::string report = slurp(dir + "/run.json");
  ASSERT_EQ(runBinary(args, out), 0) << out;
  EXPECT_EQ(fs::last_write_time(dir + "/series.csv"), seriesTime);
  EXPECT_EQ(fs::last_write_time(dir + "/run.json"), reportTime);
  EXPECT_EQ(slurp(dir + "/run.json"), report);
  const std::string second = slurp(log);
  EXPECT_EQ(second.rfind(first, 0), 0u) << "the log is appended to";
  EXPECT_NE(second.find("holds this run completed", first.size()), std::string::npos) << second;
  // Other settings over the finished run: a fresh run replaces it.
  ASSERT_EQ(runBinary({"run", (d / "s.yaml").string(), "--out", dir, "--continue", "--quiet", "--set",
                       "solver.seed=9"},
                      out),
            0);
  EXPECT_NE(slurp(dir + "/run.json"), report);
  // Bad input writes no folder for its log.
  EXPECT_EQ(runBinary({"run", (d / "s.yaml").string(), "--out", (d / "bad").string(), "--set", "solver.dt=-1",
                       "--log", (d / "bad/log.txt").string()},
                      out),
            2);
  EXPECT_FALSE(fs::exists(d / "bad"));
}

}  // namespace
}  // namespace saw
