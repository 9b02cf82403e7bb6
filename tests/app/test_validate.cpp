// `sawtooth validate liggghts`: the restitution measurement on
// the analytic case of Hertz with LIGGGHTS' damping (Sawtooth alone), the options, and a tiny study run
// twice in both codes (the second invocation reuses every run). The LIGGGHTS tests are in the suite
// LiggghtsRun (which CI's sanitizer pass leaves out) and skip, saying why, without liggghts.
#include <gtest/gtest.h>

#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>

#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/scene/enum_names.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_runner.h"
#include "app/studies/tradeoff_measure.h"
#include "app/studies/validate_records.h"
#include "app/studies/validate_rolling.h"
#include "app/studies/validate_tables.h"
#include "app/studies/validate_speed.h"

namespace saw {
namespace {

namespace fs = std::filesystem;

std::string matchedScene() { return std::string(SAWTOOTH_TEST_DATA) + "/../scenes/validation/matched.yaml"; }

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// `sawtooth ARGS` with stdout and stderr into log; its exit code.
int sawtooth(const std::string& args, const fs::path& log) {
  const int st = std::system((std::string("'") + SAWTOOTH_BINARY + "' " + args + " >'" + log.string() + "' 2>&1").c_str());
  return WIFEXITED(st) ? WEXITSTATUS(st) : -1;
}

// Hertz with LIGGGHTS' damping, F = K d^(3/2) + alpha sqrt(m K) d^(1/4) d', alpha = sqrt(5) |beta|,
// beta = ln e / sqrt(ln^2 e + pi^2) (gamma_n = 2 sqrt(5/6) |beta| sqrt(S_n m), S_n = 2 E* sqrt(R d) = 1.5 K
// sqrt(d)), clamped at F >= 0, scales with d* = (m v^2 / K)^(2/5), t* = d*/v to
// x'' = -max(0, x^(3/2) + alpha x^(1/4) x'), x(0) = 0, x'(0) = 1: e depends on alpha alone, not on the
// speed, the mass or the modulus. Here by RK4 at h = 2e-5 (the scaled contact lasts ~3.3; halving h
// changes e by < 1e-7).
double scaledRestitution(double alpha) {
  auto acc = [&](double x, double v) {
    const double xp = std::max(x, 0.0);
    return -std::max(0.0, std::pow(xp, 1.5) + alpha * std::pow(xp, 0.25) * v);
  };
  double x = 0, v = 1;
  const double h = 2e-5;
  for (long k = 0; k < 10000000 && (k == 0 || x > 0); ++k) {
    const double k1x = v, k1v = acc(x, v);
    const double k2x = v + 0.5 * h * k1v, k2v = acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v);
    const double k3x = v + 0.5 * h * k2v, k3v = acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v);
    const double k4x = v + h * k3v, k4v = acc(x + h * k3x, v + h * k3v);
    x += h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x);
    v += h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
  }
  return -v;
}

// Every pair and bead-wall contact of the matched scene at dt = 1e-7 s (>= 2700 steps per collision):
// Sawtooth's e against the scaled law, at two speeds. Velocity Verlet with the half-step velocity in the
// damping is first order in dt / t_c for e: 1/2700 ~ 4e-4, hence the tolerance 1e-3.
TEST(ValidateRestitution, HertzWithLiggghtsDampingGivesTheScaledLawsRestitution) {
  const Scene s = readScene(matchedScene(), {"solver.dt=1e-7 s"});
  for (const double speed : {0.5, 2.0}) {
    const std::vector<RestitutionResult> all = measureAllRestitution(s, speed);
    ASSERT_EQ(all.size(), 5u);  // steel-steel, steel-plastic, plastic-plastic, steel-wall, plastic-wall
    const double table[5] = {0.70, std::sqrt(0.70 * 0.87), 0.87, 0.70, 0.87};
    for (std::size_t k = 0; k < all.size(); ++k) {
      SCOPED_TRACE(all[k].label + " at " + std::to_string(speed) + " m/s");
      ASSERT_FALSE(all[k].aborted) << all[k].abortReason;
      const double le = std::log(table[k]);
      const double expected = scaledRestitution(std::sqrt(5.0) * std::abs(le) / std::sqrt(le * le + M_PI * M_PI));
      EXPECT_NEAR(all[k].restitution, expected, 1e-3);
      // The clamp makes e a little larger than the table's value (docs/MODEL.md §1.4), never smaller.
      EXPECT_GT(expected, table[k]);
    }
  }
}

TEST(ValidateSpeed, TheLoopTimeLineGivesParticleStepsPerSecond) {
  const std::string log = "Setting up run ...\nLoop time of 2.5 on 2 procs for 5000 steps with 1000 atoms\n";
  EXPECT_DOUBLE_EQ(liggghtsLoopRate(log), 1000.0 * 5000 / 2.5);
  EXPECT_TRUE(std::isnan(liggghtsLoopRate("ERROR: Lost atoms\n")));
}

TEST(ValidateCommand, BadOptionsExit2NamingThem) {
  const fs::path log = fs::temp_directory_path() / ("sawtooth_validate_opts_" + std::to_string(getpid()));
  struct Case {
    const char* args;
    const char* says;
  };
  for (const Case& c : {Case{"validate lammps", "expected the code to validate against: 'liggghts'"},
                        Case{"validate liggghts --seeds 0", "--seeds expects an integer from 1 to 100, found '0'"},
                        Case{"validate liggghts --duration fast", "--duration expects a time"},
                        Case{"validate liggghts --duration -2s", "--duration expects a time"},
                        Case{"validate liggghts --sizes 500,x", "--sizes expects an integer"},
                        Case{"validate liggghts --set solver.dt=-1 --no-speed --out /nonexistent/v", "solver.dt"}}) {
    SCOPED_TRACE(c.args);
    EXPECT_EQ(sawtooth(c.args, log), 2);
    EXPECT_NE(slurp(log).find(c.says), std::string::npos) << slurp(log);
  }
  EXPECT_FALSE(fs::exists("/nonexistent/v"));
  fs::remove(log);
}

// The runner starts another program (here sh) in its work folder, as the LIGGGHTS runs are started; such
// a run counts as completed on exit 0 and as failed otherwise, with no run.json either way.
TEST(ValidateRunner, AnotherProgramRunsInItsWorkFolder) {
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_validate_runner_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir / "work");
  ChildRun ok, bad;
  ok.dir = (dir / "ok").string();
  ok.program = "/bin/sh";
  ok.workDir = (dir / "work").string();
  ok.args = {"-c", "pwd > here.txt"};
  bad = ok;
  bad.dir = (dir / "bad").string();
  bad.args = {"-c", "exit 3"};
  const RunnerResult r = runChildren({ok, bad}, 2, "/nonexistent", nullptr, "test");
  EXPECT_EQ(r.completed, 1);
  EXPECT_EQ(r.failed, 1);
  EXPECT_EQ(slurp(dir / "work/here.txt"), fs::canonical(dir / "work").string() + "\n");
  EXPECT_TRUE(fs::exists(dir / "ok/log.txt"));  // the log stays in the run's own folder
  fs::remove_all(dir);
}

// The full study's shape (3 seeds × 20 s in the matched cell) without runs: values are filled in by hand.
void syntheticStudy(ValidationData& d, std::vector<ValidationUnit>& units) {
  d.duration = 20;
  d.seeds = 3;
  d.cellLength = 0.43;
  d.diameter = 0.006;
  d.cases = validationCases(d.duration);
  units = validationUnits(d.cases, d.seeds, "/nonexistent", {});
}

// Synthetic values in, records out and back: the tables judged from the records are the tables judged
// from the values; a record of the wrong shape is refused naming the file and the member.
TEST(ValidateRecords, TheRecordsReadBackToTheSameVerdicts) {
  ValidationData d;
  std::vector<ValidationUnit> units;
  syntheticStudy(d, units);
  int k = 0;
  for (const ValidationUnit& u : units) {
    UnitResult r;
    r.unit = &u;
    for (RunValues* v : {&r.sawtooth, &r.liggghts, &r.paper}) {
      v->status = nameOf(RunStatus::Completed);
      v->q = 40 + (k++ % 7);
      v->dx = -0.13 + 0.001 * (k % 5);
      v->yMean = 0.027 + 1e-5 * (k % 3);
      v->top = 0.049;
      v->seconds = 100;
      v->commit = "abc1234";
    }
    if (u.vcase->bed) r.paper = RunValues{};
    d.units.push_back(r);
  }
  ImpactRow row;
  row.c = {"steel-wall 30 deg", 0, -1, 0.5, 30};
  row.sawtooth = {0.72, 0.377, 0.415, 27.7, ""};
  row.liggghts = {0.72, 0.383, 0.395, 28.1, ""};
  row.kondic = {0.72, 0.40, 0.45, 28.4, ""};
  d.impacts.push_back(row);
  d.rolling.muR = 0.02;
  d.rolling.analyticStop = 8.9195e-3;
  d.rolling.sawtooth = {0.3568, 8.9195e-3, 1.734e-7, ""};
  d.rolling.liggghts = {0.3566, 8.9146e-3, 1.733e-7, ""};
  const fs::path file = fs::temp_directory_path() / ("sawtooth_records_" + std::to_string(getpid()) + ".json");
  writeFileAtomic(file.string(), jsonFileText(validationRecords(d)));
  ValidationData back;
  std::vector<ValidationUnit> backUnits;
  readValidationRecords(file.string(), back, backUnits);
  const ValidationTables a = validationTables(d), b = validationTables(back);
  EXPECT_EQ(b.comparisons, a.comparisons);
  EXPECT_EQ(markdownTable(b.shaking), markdownTable(a.shaking));
  EXPECT_EQ(markdownTable(b.spreads), markdownTable(a.spreads));
  EXPECT_EQ(markdownTable(b.paperLaws), markdownTable(a.paperLaws));
  EXPECT_EQ(markdownTable(b.rolling), markdownTable(a.rolling));
  EXPECT_EQ(a.tally.agrees + a.tally.disagrees + a.tally.inconclusive, b.tally.agrees + b.tally.disagrees + b.tally.inconclusive);
  // A member of the wrong type.
  std::string text = slurp(file);
  const std::size_t at = text.find("\"q_mean\": ");
  ASSERT_NE(at, std::string::npos);
  text.replace(at, std::string("\"q_mean\": ").size(), "\"q_mean\": \"many\", \"x\": ");
  writeFileAtomic(file.string(), text);
  try {
    readValidationRecords(file.string(), back, backUnits);
    ADD_FAILURE() << "a text where a number belongs was read";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(file.string()), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("runs[0].sawtooth.q_mean is not a number"), std::string::npos) << e.what();
  }
  fs::remove(file);
}

// The table of verdicts the margins change against the earlier rule (|d| <= 2 SE + tol): an identity,
// a margin not below its signal, and an interval across the margin are listed with what changed them; a
// comparison both rules agree on is not.
TEST(ValidateTables, AVerdictTheMarginsChangeIsListedWithWhatChangedIt) {
  ValidationData d;
  std::vector<ValidationUnit> units;
  syntheticStudy(d, units);
  // Per case name: Sawtooth's and LIGGGHTS' <q>_t by seed (the SDs of the study's horizontal κ = 0 case).
  const std::map<std::string, std::pair<std::vector<double>, std::vector<double>>> q = {
      {"horizontal_k0_20s", {{46.05, 46.4, 46.75}, {44.6, 51.0, 57.4}}},
      {"horizontal_k0.5_20s", {{0.85, 1.2, 1.55}, {1.2, 1.9, 2.6}}},
      {"vertical_k0_20s", {{30.0, 30.5, 31.0}, {30.2, 30.6, 31.1}}},
      {"vertical_k0.5_20s", {{3.0, 4.0, 5.0}, {4.0, 5.0, 6.0}}}};
  for (const ValidationUnit& u : units) {
    UnitResult r;
    r.unit = &u;
    const int k = u.seed - 1;
    for (RunValues* v : {&r.sawtooth, &r.liggghts}) {
      v->status = nameOf(RunStatus::Completed);
      v->dx = 0.10 + 0.001 * k;  // the same in both codes: no change
      v->yMean = 0.0274 + 1e-5 * k;
      v->top = 0.0490 + 1e-5 * k;
      if (!u.vcase->bed) v->q = (v == &r.sawtooth ? q.at(u.vcase->name).first : q.at(u.vcase->name).second)[k];
    }
    d.units.push_back(r);
  }
  ImpactRow row;
  row.c = {"steel-wall", 0, -1, 0.5, 0};
  row.sawtooth.restitution = row.liggghts.restitution = 0.7179;
  d.impacts.push_back(row);
  const ValidationTables t = validationTables(d);
  const std::string changes = markdownTable(t.ruleChanges);
  EXPECT_NE(changes.find("| steel-wall | 0.005 | agrees | 0.0001 | identical | an identity check"), std::string::npos) << changes;
  EXPECT_NE(changes.find("| horizontal, κ = 0: ⟨q⟩_t [%] | 12.4 | agrees | 5.0 | inconclusive | the 90 % interval must lie inside the margin"),
            std::string::npos) << changes;
  EXPECT_NE(changes.find("| horizontal, κ = 0.5: ⟨q⟩_t [%] |"), std::string::npos) << changes;
  EXPECT_NE(changes.find("the margin is not below the signal"), std::string::npos) << changes;
  EXPECT_EQ(changes.find("vertical, κ = 0: ⟨q⟩_t"), std::string::npos) << changes;  // agrees under both
  EXPECT_EQ(changes.find("mean centre height"), std::string::npos) << changes;
  // Counted agreements: vertical κ = 0's ⟨q⟩_t, the four ⟨Δx_cm⟩_t (10 cm in both codes) and the two heights.
  EXPECT_EQ(t.tally.agrees, 7);
  EXPECT_EQ(t.tally.inconclusive, 1);
  EXPECT_EQ(t.tally.marginAboveSignal, 2);
  EXPECT_EQ(t.tally.identities, 1);
}

bool onPath(const char* program) {
  return std::system((std::string("command -v ") + program + " >/dev/null 2>&1").c_str()) == 0;
}

// A tiny study (4 + 4 beads, 1 seed, 0.02 s) in both codes, then the same command again: the second
// invocation makes no run and leaves every run's files as they were; the report has every table.
TEST(LiggghtsRun, ValidateRunsBothCodesAndReusesFinishedRuns) {
  if (!onPath("liggghts")) GTEST_SKIP() << "liggghts is not on PATH (Debian: apt-get install liggghts)";
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_validate_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const std::string args = "validate liggghts --seeds 1 --duration 0.02s --no-speed --jobs 2 --out '" + dir.string() +
                           "' --report '" + (dir / "V.md").string() +
                           "' --set species[0].count=4 --set species[1].count=4 --set 'solver.settle_time=0.02 s'"
                           " --set 'solver.duration=0.02 s' --set 'output.sample_interval=0.01 s'";
  ASSERT_EQ(sawtooth(args, dir.string() + ".log1"), 0) << slurp(dir.string() + ".log1");
  const fs::path sawSeries = dir / "horizontal_k0_0.02s/seed1/sawtooth/series.csv";
  const fs::path ligSeries = dir / "vertical_k0.5_0.02s/seed1/liggghts/series.csv";
  ASSERT_TRUE(fs::exists(sawSeries));
  ASSERT_TRUE(fs::exists(ligSeries));
  ASSERT_TRUE(fs::exists(dir / "bed/seed1/liggghts/run.json"));
  const auto t1 = fs::last_write_time(sawSeries), t2 = fs::last_write_time(ligSeries);
  ASSERT_EQ(sawtooth(args, dir.string() + ".log2"), 0) << slurp(dir.string() + ".log2");
  const std::string second = slurp(dir.string() + ".log2");
  EXPECT_NE(second.find("(0 to make)"), std::string::npos) << second;
  EXPECT_EQ(fs::last_write_time(sawSeries), t1);
  EXPECT_EQ(fs::last_write_time(ligSeries), t2);
  const std::string report = slurp(dir / "V.md");
  for (const char* part : {"## Head-on impacts", "| steel-wall |", "## Oblique impact", "## Rolling resistance",
                           "| rock-back within 10 ms of the stop |", "## Settled bed", "| horizontal, κ = 0.5 |",
                           "### Seed-to-seed spreads", "## What the paper's laws change", "14 of 14 runs completed"})
    EXPECT_NE(report.find(part), std::string::npos) << part;
  ASSERT_TRUE(fs::exists(dir / "V.json"));
  ASSERT_TRUE(fs::exists(dir / "validation/records/validation.json"));
  // Judged again from the records alone: the same rules, tables and verdicts.
  fs::rename(dir / "horizontal_k0_0.02s", dir / "moved");  // no run is read
  ASSERT_EQ(sawtooth("validate liggghts --from-records --report '" + (dir / "V.md").string() + "'", dir.string() + ".log3"), 0)
      << slurp(dir.string() + ".log3");
  const std::string again = slurp(dir / "V.md");
  const auto tables = [](const std::string& r) { return r.substr(r.find("## Summary"), r.find("## Speed") - r.find("## Summary")); };
  EXPECT_EQ(tables(again), tables(report));
  fs::remove(dir.string() + ".log3");
  fs::remove_all(dir);
  fs::remove(dir.string() + ".log1");
  fs::remove(dir.string() + ".log2");
}

// LIGGGHTS' epsd2 bead stops at the closed-form distance 7 v0² / (10 μ_r g), within the 1e-3 of the Sawtooth
// test (tests/app/test_validate_rolling.cpp: the stop's detection, the wall spring's compliance, δ/R);
// the second call reuses the run.
TEST(LiggghtsRun, TheEpsd2BeadStopsWhereTheConstantTorqueSays) {
  if (!onPath("liggghts")) GTEST_SKIP() << "liggghts is not on PATH (Debian: apt-get install liggghts)";
  const fs::path dir = fs::temp_directory_path() / ("sawtooth_rolling_" + std::to_string(getpid()));
  fs::remove_all(dir);
  const Scene base = readScene(matchedScene(), {});
  std::string note;
  const RollingRow row = rollingComparison(base, "liggghts", dir.string(), note);
  ASSERT_TRUE(note.empty()) << note;
  ASSERT_TRUE(row.liggghts.error.empty()) << row.liggghts.error;
  EXPECT_NEAR(row.liggghts.stopDistance, row.analyticStop, 1e-3 * row.analyticStop);
  EXPECT_GT(row.liggghts.rockBack, 0);
  const auto written = fs::last_write_time(dir / "rolling" / kRollingTrace);
  rollingComparison(base, "liggghts", dir.string(), note);
  EXPECT_EQ(fs::last_write_time(dir / "rolling" / kRollingTrace), written);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace saw
