// The sweep command's pieces: spec parsing and validation (errors before any run), expansion,
// resume, aggregation from hand-written run folders, and the Slurm / GNU parallel job files.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/sweep_job_files.h"
#include "app/studies/sweep_plan.h"
#include "app/studies/sweep_records.h"
#include "app/studies/sweep_runner.h"
#include "app/studies/sweep_spec.h"
#include "tests/app/binary_test_support.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

// Inline scenes resolve `include: defaults.yaml` against the repository's scenes/ folder.
const std::string kScenePath = std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/inline_test.yaml";

std::string scene(const std::string& sweepBlock) {
  return "name: t\ninclude: defaults.yaml\nsolver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa}\n" +
         sweepBlock;
}

fs::path tempDir(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("sawtooth_test_sweep_" + name);
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

void writeText(const fs::path& p, const std::string& text) {
  fs::create_directories(p.parent_path());
  std::ofstream(p) << text;
}

TEST(SweepSpec, ParsesAxesSeedsAndWindow) {
  const SweepSpec s = readSweepSpecFromString(
      scene("sweep:\n  vary:\n    container.asymmetry: [0, 0.25, 0.5]\n    drive.frequency: [10 Hz, 15 Hz]\n"
            "  seeds: [3, 7]\n  average_from: 500 ms\n"),
      kScenePath);
  ASSERT_EQ(s.axes.size(), 2u);
  EXPECT_EQ(s.axes[0].name, "container.asymmetry");
  EXPECT_EQ(s.axes[0].values, (std::vector<std::string>{"0", "0.25", "0.5"}));
  EXPECT_EQ(s.axes[1].values[1], "15 Hz");
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{3, 7}));
  EXPECT_DOUBLE_EQ(s.averageFrom, 0.5);
  EXPECT_FALSE(s.render);
}

// sweep.early_window: two times inside the runs (defaults.yaml runs 5 s), frozen with the plan so that
// --aggregate-only and the figures report read it back; a window past the end, or backwards, is refused
// at its line, as is an average_from at or past the end (it would average nothing).
TEST(SweepSpec, TheEarlyWindowIsReadCheckedAgainstTheRunsAndFrozenInThePlan) {
  const SweepSpec s = readSweepSpecFromString(scene("sweep:\n  average_from: 3 s\n  early_window: [1 s, 2 s]\n"), kScenePath);
  EXPECT_DOUBLE_EQ(s.earlyFrom, 1);
  EXPECT_DOUBLE_EQ(s.earlyTo, 2);
  EXPECT_EQ(s.earlyWindowLine, 6);
  const auto refused = [](const std::string& block, const std::string& where, const std::string& expected) {
    try {
      readSweepSpecFromString(scene(block), kScenePath);
      ADD_FAILURE() << block << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find(where), std::string::npos) << e.what();
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  refused("sweep:\n  early_window: [2 s, 1 s]\n", ":5:", "from < to, found [2 s, 1 s]");
  refused("sweep:\n  early_window: [1 s, 6 s]\n", ":5:", "ends by the end of each run (solver.duration = 5 s), found [1 s, 6 s]");
  refused("sweep:\n  early_window: [1 s]\n", "sweep.early_window", "two times");
  refused("sweep:\n  average_from: 5 s\n", "sweep.average_from", "before the end of each run");

  const fs::path dir = tempDir("early_window");
  const auto fileScene = [](const std::string& block) {
    std::string text = scene(block);
    text.replace(text.find("defaults.yaml"), 13, std::string(SAWTOOTH_SOURCE_DIR) + "/scenes/defaults.yaml");
    return text;
  };
  writeText(dir / "s.yaml", fileScene("sweep:\n  average_from: 3 s\n  early_window: [1 s, 2 s]\n"));
  const SweepPlan plan = planSweep((dir / "s.yaml").string(), (dir / "out").string(), {}, false);
  writeFrozenScene(plan);
  const SweepPlan back = readFrozenPlan((dir / "out").string());
  EXPECT_DOUBLE_EQ(back.spec.earlyFrom, 1);
  EXPECT_DOUBLE_EQ(back.spec.earlyTo, 2);
  // A sweep without one freezes the plan it froze before the key existed: no early_window_s.
  writeText(dir / "plain.yaml", fileScene("sweep:\n  average_from: 3 s\n"));
  writeFrozenScene(planSweep((dir / "plain.yaml").string(), (dir / "plain").string(), {}, false));
  std::ifstream in(dir / "plain" / "sweep_plan.json");
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text.find("\"early_window_s\""), std::string::npos) << text;
  EXPECT_FALSE(readFrozenPlan((dir / "plain").string()).spec.earlyTo > 0);
}

TEST(SweepSpec, SeedCountMeansOneToN) {
  const SweepSpec s = readSweepSpecFromString(scene("sweep: {seeds: 4}\n"), kScenePath);
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{1, 2, 3, 4}));
  EXPECT_TRUE(s.axes.empty());
}

TEST(SweepSpec, SweepBlockIsBlankedKeepingLineNumbers) {
  const std::string text = scene("sweep:\n  seeds: 2\n# trailing comment\n");
  const SweepSpec s = readSweepSpecFromString(text, kScenePath);
  EXPECT_EQ(s.sceneText.find("sweep"), std::string::npos);
  EXPECT_EQ(std::count(s.sceneText.begin(), s.sceneText.end(), '\n'), std::count(text.begin(), text.end(), '\n'));
}

TEST(SweepSpec, UnknownKeyFailsWithLine) {
  try {
    readSweepSpecFromString(scene("sweep:\n  seeds: 2\n  avrage_from: 1 s\n"), kScenePath);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line, 6);
    EXPECT_EQ(e.keyPath, "sweep.avrage_from");
    EXPECT_NE(std::string(e.what()).find("inline_test.yaml:6"), std::string::npos) << e.what();
  }
}

TEST(SweepSpec, EmptyValueListFails) {
  try {
    readSweepSpecFromString(scene("sweep:\n  vary:\n    container.asymmetry: []\n"), kScenePath);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line, 6);
    EXPECT_NE(e.found.find("empty"), std::string::npos);
  }
}

TEST(SweepSpec, MisspelledVariedKeyFailsBeforeAnyRun) {
  try {
    readSweepSpecFromString(scene("sweep:\n  vary:\n    container.asymetry: [0, 0.1]\n"), kScenePath);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.line, 6);
    EXPECT_EQ(e.keyPath, "sweep.vary.container.asymetry");
    EXPECT_NE(std::string(e.what()).find("asymetry"), std::string::npos);
  }
}

TEST(SweepSpec, OutOfRangeValueFailsNamingIt) {
  try {
    readSweepSpecFromString(scene("sweep:\n  vary:\n    container.asymmetry: [0, 0.7]\n"), kScenePath);
    FAIL() << "no error";
  } catch (const SceneError& e) {
    EXPECT_EQ(e.found, "'0.7'");
  }
}

TEST(SweepSpec, LinkedKeysExpandSpeciesWildcard) {
  const SweepSpec s = readSweepSpecFromString(
      scene("sweep:\n  vary:\n    mu:\n      keys: [\"species[*].plate_friction.static\", "
            "\"species[*].plate_friction.dynamic\"]\n      values: [0, 1.0]\n"),
      kScenePath);
  ASSERT_EQ(s.axes.size(), 1u);
  EXPECT_EQ(s.axes[0].keys, (std::vector<std::string>{"species[0].plate_friction.static",
                                                      "species[1].plate_friction.static",
                                                      "species[0].plate_friction.dynamic",
                                                      "species[1].plate_friction.dynamic"}));
}

TEST(SweepSpec, QuickBlockReplacesSeedsAndAddsOverrides) {
  const std::string text = scene("sweep:\n  seeds: 5\n  quick: {seeds: 1, set: [\"solver.duration=1 s\"]}\n");
  EXPECT_EQ(readSweepSpecFromString(text, kScenePath).seeds.size(), 5u);
  const SweepSpec q = readSweepSpecFromString(text, kScenePath, {}, true);
  EXPECT_EQ(q.seeds.size(), 1u);
  EXPECT_EQ(q.overrides, (std::vector<std::string>{"solver.duration=1 s"}));
}

// --set sweep.seeds / sweep.average_from / sweep.render change the sweep block (after its quick: block) and
// reach no run's scene; any other sweep key, and a sweep key given to a single run, is refused: a run would
// ignore it silently.
TEST(SweepSpec, SweepOverridesFromTheCommandLineChangeTheBlock) {
  const std::string text = scene("sweep:\n  seeds: 5\n  average_from: 3 s\n  quick: {seeds: 1}\n");
  const SweepSpec s = readSweepSpecFromString(
      text, kScenePath, {"solver.duration=30 s", "sweep.average_from=15 s", "sweep.seeds=[2, 4]", "sweep.render=true"},
      true);
  EXPECT_DOUBLE_EQ(s.averageFrom, 15.0);
  EXPECT_EQ(s.seeds, (std::vector<std::uint64_t>{2, 4}));
  EXPECT_TRUE(s.render);
  EXPECT_EQ(s.overrides, (std::vector<std::string>{"solver.duration=30 s"}));
  for (const std::string bad : {"sweep.vary.container.gap=[1]", "sweep.average_from=soon", "sweep.seeds=0"}) {
    try {
      readSweepSpecFromString(text, kScenePath, {bad});
      ADD_FAILURE() << bad << " was accepted";
    } catch (const SceneError& e) {
      EXPECT_NE(std::string(e.what()).find("--set '" + bad + "'"), std::string::npos) << e.what();
    }
  }
  try {
    (void)readSceneFromString(text, kScenePath, {"sweep.seeds=3"});
    ADD_FAILURE() << "a single run accepted sweep.seeds";
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find("overrides of `sawtooth sweep`"), std::string::npos) << e.what();
  }
}

TEST(SweepExpand, CartesianProductTimesSeeds) {
  const SweepSpec s = readSweepSpecFromString(
      scene("sweep:\n  vary:\n    container.asymmetry: [0, 0.5]\n    drive.frequency: [10 Hz, 12 Hz, 15 Hz]\n"
            "  seeds: 2\n"),
      kScenePath);
  const std::vector<SweepRun> runs = expandSweep(s);
  ASSERT_EQ(runs.size(), 12u);
  EXPECT_EQ(runs[0].folder, "container.asymmetry=0_drive.frequency=10_Hz_seed1");
  EXPECT_EQ(runs[1].folder, "container.asymmetry=0_drive.frequency=10_Hz_seed2");
  EXPECT_EQ(runs[2].folder, "container.asymmetry=0_drive.frequency=12_Hz_seed1");
  EXPECT_EQ(runs[11].folder, "container.asymmetry=0.5_drive.frequency=15_Hz_seed2");
  EXPECT_EQ(runs[11].overrides, (std::vector<std::string>{"container.asymmetry=0.5", "drive.frequency=15 Hz",
                                                          "solver.seed=2"}));
  std::set<std::string> unique;
  for (const SweepRun& r : runs) unique.insert(r.folder);
  EXPECT_EQ(unique.size(), runs.size());
}

TEST(SweepResume, CompletedRunJsonIsDoneOthersAreNot) {
  const fs::path d = tempDir("resume");
  writeText(d / "a/run.json", "{\n  \"scene_hash\": \"abc\",\n  \"status\": \"completed\",\n  \"exit_code\": 0\n}\n");
  writeText(d / "b/run.json", "{\n  \"status\": \"interrupted\",\n  \"exit_code\": 130\n}\n");
  writeText(d / "c/series.csv", "t,q\n0,1\n");  // killed before run.json
  EXPECT_TRUE(runIsDone({(d / "a").string(), {}, 1, ""}));
  EXPECT_TRUE(runIsDone({(d / "a").string(), {}, 1, "abc"}));
  EXPECT_FALSE(runIsDone({(d / "a").string(), {}, 1, "other"}));  // scene changed since: redo
  EXPECT_FALSE(runIsDone({(d / "b").string(), {}, 1, ""}));
  EXPECT_FALSE(runIsDone({(d / "c").string(), {}, 1, ""}));
  // A runner over done folders only reuses them; it never spawns (the executable does not exist).
  const RunnerResult r =
      runChildren({{(d / "a").string(), {"run"}, 1, ""}}, 2, "/nonexistent/sawtooth", nullptr, "test");
  EXPECT_EQ(r.reused, 1);
  EXPECT_EQ(r.completed + r.failed, 0);
}

TEST(SweepAggregate, WindowMeanAndFinalsFromHandWrittenSeries) {
  const fs::path d = tempDir("aggregate");
  writeText(d / "container.asymmetry=0_seed1/series.csv",
            "t,q,q_exit,dx_cm\n0,2,nan,0\n0.25,10,nan,0.001\n0.5,20,50,0.002\n0.75,30,60,0.003\n1.0,40,nan,0.004\n");
  writeText(d / "container.asymmetry=0_seed1/run.json",
            "{\"status\": \"completed\", \"wall_time_s\": 12.5, \"commit\": \"54afcb8\"}\n");
  const RunSummary s = summarizeRun((d / "container.asymmetry=0_seed1").string(), 0.5);
  EXPECT_DOUBLE_EQ(s.qMean, (20.0 + 30.0 + 40.0) / 3);  // rows with t >= 0.5
  EXPECT_DOUBLE_EQ(s.qFinal, 40);
  EXPECT_DOUBLE_EQ(s.qExitFinal, 60);                   // the last finite value
  EXPECT_DOUBLE_EQ(s.dxFinal, 0.004);
  EXPECT_DOUBLE_EQ(s.runtime, 12.5);
  EXPECT_EQ(s.commit, "54afcb8");  // the report names the build that made its runs
  EXPECT_EQ(s.status, "completed");

  const SweepSpec spec = readSweepSpecFromString(
      scene("sweep:\n  vary: {container.asymmetry: [0]}\n  seeds: 2\n  average_from: 0.5 s\n"), kScenePath);
  const auto rows = aggregateSweep(spec, expandSweep(spec), d.string());
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[1].status, "missing");
  const std::string csv = aggregateCsv(spec, rows);
  // The bed-state means follow the status: NaN here, the series holds none of those columns.
  std::string bed, bedNan;
  for (const std::string& c : aggregatedBedColumns()) bed += "," + c + "_mean", bedNan += ",nan";
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "container.asymmetry,seed,q_mean,q_final,dx_cm_final,q_exit_final,runtime_s,status" + bed +
                ",dx_cm_mean,t90_s,cpu_s");
  // dx_cm over t >= 0.5: (0.002 + 0.003 + 0.004) / 3; q never has a full 0.5 s window at 90 % of the
  // way from q(0) = 2 to 30 (27.2): t90 is NaN.
  EXPECT_NE(csv.find("\n0,1,30,40,0.004,60,12.5,completed" + bedNan + ",0.003,nan,nan\n"), std::string::npos) << csv;
  EXPECT_NE(csv.find("\n0,2,nan,nan,nan,nan,nan,missing" + bedNan + ",nan,nan,nan\n"), std::string::npos) << csv;
}

// t90 from its definition: q(0) = 0 (the rows with t <= 0.2 s), a plateau of 50 from t = 0.25 s, the
// window [1 s, 3 s]: the 0.5 s running mean first reaches 45 in the window starting at 0.25 s, whose
// middle is 0.5 s.
TEST(SweepAggregate, SaturationTimeFromItsDefinition) {
  const fs::path d = tempDir("aggregate_t90");
  std::string series = "t,q\n0,0\n";
  for (int k = 1; k <= 12; ++k) series += std::to_string(0.25 * k) + ",50\n";
  writeText(d / "run/series.csv", series);
  writeText(d / "run/run.json", "{\"status\": \"completed\"}\n");
  const RunSummary s = summarizeRun((d / "run").string(), 1.0);
  EXPECT_DOUBLE_EQ(s.qMean, 50);
  EXPECT_DOUBLE_EQ(s.t90, 0.5);
}

// A swept value with a unit keeps its column as written and gains its SI number in <axis>_<unit>.
// A bed-state column is aggregated like q: its mean over [average_from, end], NaN cells ignored.
TEST(SweepAggregate, BedStateColumnsAreWindowMeans) {
  const fs::path d = tempDir("aggregate_bed");
  writeText(d / "run/series.csv", "t,q,dy_cm,lacey_m\n0,2,0.5,1\n0.5,20,0.01,0.5\n1.0,40,0.03,NaN\n");
  writeText(d / "run/run.json", "{\"status\": \"completed\"}\n");
  const RunSummary s = summarizeRun((d / "run").string(), 0.5);
  const std::vector<std::string>& names = aggregatedBedColumns();
  const auto at = [&](const std::string& c) { return std::find(names.begin(), names.end(), c) - names.begin(); };
  ASSERT_LT(static_cast<std::size_t>(at("lacey_m")), names.size());
  EXPECT_DOUBLE_EQ(s.bedMeans[static_cast<std::size_t>(at("dy_cm"))], 0.02);
  EXPECT_DOUBLE_EQ(s.bedMeans[static_cast<std::size_t>(at("lacey_m"))], 0.5);
  EXPECT_TRUE(std::isnan(s.bedMeans[static_cast<std::size_t>(at("vx_light"))])) << "a column the series lacks";
}

TEST(SweepAggregate, ValuesWithUnitsGetAnSiColumn) {
  const fs::path d = tempDir("aggregate_si");
  const SweepSpec spec = readSweepSpecFromString(
      scene("sweep:\n  vary: {drive.frequency: [10 Hz, 15 Hz], container.asymmetry: [0.2]}\n  seeds: 1\n"), kScenePath);
  const auto runs = expandSweep(spec);
  writeText(d / runs[1].folder / "series.csv", "t,q\n0,10\n1,20\n");
  writeText(d / runs[1].folder / "run.json", "{\"status\": \"completed\", \"wall_time_s\": 2}\n");
  const std::string csv = aggregateCsv(spec, aggregateSweep(spec, runs, d.string()));
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_EQ(header.substr(0, header.find(",dy_cm_mean")),
            "drive.frequency,drive.frequency_Hz,container.asymmetry,seed,q_mean,q_final,dx_cm_final,q_exit_final,"
            "runtime_s,status");
  EXPECT_NE(csv.find("\n15 Hz,15,0.2,1,15,20,nan,nan,2,completed,"), std::string::npos) << csv;
  double si = 0;
  std::string unit;
  ASSERT_TRUE(sweptValueSi("6 mm", si, unit));
  EXPECT_DOUBLE_EQ(si, 0.006);
  EXPECT_EQ(unit, "m");
  EXPECT_FALSE(sweptValueSi("verlet", si, unit));
  EXPECT_EQ(sweptSiColumn({"solver.integrator", {"solver.integrator"}, {"verlet", "gear5"}, 1}), "");
  EXPECT_EQ(sweptSiColumn({"container.asymmetry", {"container.asymmetry"}, {"0", "0.5"}, 1}), "");
}

TEST(SweepAggregate, SpreadOfSeeds) {
  const Spread s = spreadOf({1, 2, 3, NAN});
  EXPECT_EQ(s.n, 3);
  EXPECT_DOUBLE_EQ(s.mean, 2);
  EXPECT_DOUBLE_EQ(s.stdDev, 1);
  EXPECT_NEAR(s.stdErr, 1 / std::sqrt(3.0), 1e-12);
}

TEST(SweepScripts, SlurmAndParallelRunTheSameCommands) {
  const fs::path d = tempDir("scripts");
  const fs::path scenePath = d / "s.yaml";
  writeText(scenePath, "name: s\ninclude: " + std::string(SAWTOOTH_SOURCE_DIR) +
                           "/scenes/defaults.yaml\nsweep:\n  vary: {container.asymmetry: [0, 0.5]}\n  seeds: 3\n");
  const SweepPlan plan = planSweep(scenePath.string(), (d / "out").string(), {"solver.duration=1 s"}, false);
  ASSERT_EQ(plan.children.size(), 6u);
  EXPECT_EQ(plan.children[0].args[1], (d / "out/sweep_scene.json").string());
  const std::string par = parallelJobList(plan, "/bin/sawtooth");
  EXPECT_EQ(std::count(par.begin(), par.end(), '\n'), 6);
  EXPECT_EQ(par.rfind("/bin/sawtooth run " + (d / "out/sweep_scene.json").string() + " --out ", 0), 0u) << par;
  EXPECT_NE(par.find("--continue --set container.asymmetry=0.5 --set solver.seed=3 --no-render --log " +
                     (d / "out/container.asymmetry=0.5_seed3/log.txt").string() + " --quiet\n"),
            std::string::npos)
      << par;
  const std::string sl = slurmScript(plan, "/bin/sawtooth", slurmResources(plan, 1e-4, {}), "sawtooth sweep ...");
  EXPECT_NE(sl.find("#SBATCH --array=0-5\n"), std::string::npos);
  EXPECT_NE(sl.find("  5) " + commandLine("/bin/sawtooth", plan.children[5]) + " ;;\n"), std::string::npos) << sl;
  // The sweep-wide --set is baked into the frozen scene, not repeated per run.
  EXPECT_EQ(par.find("solver.duration"), std::string::npos);
  EXPECT_NE(plan.frozenText.find("\"duration\": 1"), std::string::npos);
}

TEST(SweepRunner, OneTinyRealRunThroughTheBinary) {
  const fs::path d = tempDir("real");
  writeText(d / "tiny.yaml",
            "name: tiny\ninclude: " + std::string(SAWTOOTH_SOURCE_DIR) +
                "/scenes/defaults.yaml\ncontainer: {teeth: 2, height: 8 cm}\n"
                "gates: {left: {open_time: never}, right: {open_time: never}}\n"
                "species: [{name: steel, count: 10}, {name: plastic, count: 10}]\n"
                "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: 0.002 s, settle_time: 0.001 s}\n"
                "output: {render: false, snapshots: []}\nsweep: {seeds: 1}\n");
  const SweepPlan plan = planSweep((d / "tiny.yaml").string(), (d / "out").string(), {}, false);
  writeFrozenScene(plan);
  const RunnerResult r = runChildren(plan.children, 1, SAWTOOTH_BINARY, nullptr, "test");
  EXPECT_EQ(r.completed, 1) << "see " << plan.children[0].dir << "/log.txt";
  EXPECT_TRUE(runIsDone(plan.children[0]));  // the hash we expect is the one the run wrote
  const RunnerResult again = runChildren(plan.children, 1, SAWTOOTH_BINARY, nullptr, "test");
  EXPECT_EQ(again.reused, 1);
}


std::string slurpFile(const fs::path& p) { return test::slurp(p); }
int sawtoothInto(const std::string& args, const fs::path& err) { return test::sawtoothWithStderr(args, err); }

// The data row of aggregate.csv for a seed (the line starting with "<seed>,").
std::string rowOfSeed(const std::string& csv, int seed) {
  std::istringstream in(csv);
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(std::to_string(seed) + ",", 0) == 0) return line;
  return {};
}

// The records stand for run folders a fresh checkout lacks: a second sweep into an empty folder runs only
// the seed that has no record, and its aggregate.csv carries the recorded seed's row exactly as the first
// sweep wrote it from the run's own folder. A records folder of another sweep scene is refused; a damaged
// record is refused, naming its file.
TEST(SweepRecords, ACheckoutWithoutRunFoldersResumesFromTheRecords) {
  const fs::path d = tempDir("records");
  const std::string tiny =
      "name: tiny\ninclude: " + std::string(SAWTOOTH_SOURCE_DIR) +
      "/scenes/defaults.yaml\ncontainer: {teeth: 2, height: 8 cm}\n"
      "gates: {left: {open_time: never}, right: {open_time: never}}\n"
      "species: [{name: steel, count: 10}, {name: plastic, count: 10}]\n"
      "solver: {integrator: verlet, dt: 1e-5 s, stiffness_cap: 2e7 Pa, duration: 0.002 s, settle_time: 0.001 s}\n"
      "output: {render: false, snapshots: []}\nsweep: {seeds: 1, average_from: 0.001 s}\n";
  writeText(d / "tiny.yaml", tiny);
  const std::string scenePath = "'" + (d / "tiny.yaml").string() + "'";
  const std::string records = "'" + (d / "records").string() + "'";
  ASSERT_EQ(sawtoothInto("sweep " + scenePath + " --jobs 1 --quiet --out '" + (d / "a").string() + "' --records " + records,
                         d / "err1.txt"), 0) << slurpFile(d / "err1.txt");
  const fs::path rec = d / "records" / "seed1.json";
  ASSERT_TRUE(fs::exists(rec)) << slurpFile(d / "err1.txt");
  const std::string first = rowOfSeed(slurpFile(d / "a/aggregate.csv"), 1);
  ASSERT_NE(first.find(",completed,"), std::string::npos) << first;

  ASSERT_EQ(sawtoothInto("sweep " + scenePath + " --jobs 1 --quiet --set sweep.seeds=2 --out '" + (d / "b").string() +
                             "' --records " + records, d / "err2.txt"), 0) << slurpFile(d / "err2.txt");
  EXPECT_NE(slurpFile(d / "err2.txt").find("1 runs recorded in"), std::string::npos) << slurpFile(d / "err2.txt");
  EXPECT_FALSE(fs::exists(d / "b" / "seed1"));  // not run again
  EXPECT_TRUE(fs::exists(d / "b" / "seed2" / "run.json"));
  const std::string csv = slurpFile(d / "b/aggregate.csv");
  EXPECT_EQ(rowOfSeed(csv, 1), first);
  EXPECT_NE(rowOfSeed(csv, 2).find(",completed,"), std::string::npos) << csv;
  EXPECT_TRUE(fs::exists(d / "records" / "seed2.json"));

  // A program version that adds a scene key (at the default that keeps the earlier runs) changes every
  // scene hash: the records still count, since the recorded sweep scene is the planned one but for that
  // key. Simulated: the recorded sweep scene lacks solver.allow_unresolved, the records carry another hash.
  {
    nlohmann::json scene = nlohmann::json::parse(slurpFile(d / "records" / "sweep_scene.json"));
    ASSERT_TRUE(scene["solver"].contains("allow_unresolved"));
    scene["solver"].erase("allow_unresolved");
    std::ofstream(d / "records" / "sweep_scene.json") << scene.dump(2);
    for (const char* f : {"seed1.json", "seed2.json"}) {
      nlohmann::json r = nlohmann::json::parse(slurpFile(d / "records" / f));
      r["scene_hash"] = "0123456789abcdef";
      std::ofstream(d / "records" / f) << r.dump(2);
    }
  }
  ASSERT_EQ(sawtoothInto("sweep " + scenePath + " --jobs 1 --quiet --set sweep.seeds=2 --out '" + (d / "v").string() +
                             "' --records " + records, d / "err3.txt"), 0) << slurpFile(d / "err3.txt");
  EXPECT_NE(slurpFile(d / "err3.txt").find("2 runs recorded in"), std::string::npos) << slurpFile(d / "err3.txt");
  EXPECT_FALSE(fs::exists(d / "v" / "seed1"));
  EXPECT_EQ(rowOfSeed(slurpFile(d / "v/aggregate.csv"), 1), first);

  // Another sweep scene (another duration) is refused: its records would overwrite these.
  EXPECT_EQ(sawtoothInto("sweep " + scenePath + " --jobs 1 --quiet --set 'solver.duration=0.003 s' --out '" +
                             (d / "c").string() + "' --records " + records, d / "err4.txt"), 2);
  EXPECT_NE(slurpFile(d / "err4.txt").find("holds the records of another sweep (solver.duration"), std::string::npos)
      << slurpFile(d / "err4.txt");
  EXPECT_FALSE(fs::exists(d / "c" / "seed1"));

  writeText(rec, "{\"format\": \"sawtooth-sweep-record-1\", \"folder\": \"seed1\"}\n");
  EXPECT_THROW(
      {
        try {
          readSweepRecord((d / "records").string(), "seed1", "");
        } catch (const std::runtime_error& e) {
          EXPECT_NE(std::string(e.what()).find(rec.string() + ": not a sweep record (a damaged file"), std::string::npos)
              << e.what();
          throw;
        }
      },
      std::runtime_error);
}

}  // namespace
}  // namespace saw
