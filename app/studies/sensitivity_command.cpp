#include "app/studies/sensitivity_command.h"

#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <thread>

#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/report/json_table.h"
#include "app/run/json_file.h"
#include "app/run/output_files.h"
#include "app/run/provenance.h"
#include "app/studies/sensitivity_estimate.h"
#include "app/scene/sensitivity_plan_reader.h"
#include "app/studies/sensitivity_points.h"
#include "app/studies/sensitivity_record.h"
#include "app/studies/sensitivity_report.h"
#include "app/studies/sweep_runner.h"

namespace fs = std::filesystem;

namespace saw {
namespace {

struct SensitivityOptions {
  std::string planPath, outDir, reportPath, scenesDir, recordDir;
  std::vector<std::string> only;
  int jobs = 1;
  bool quick = false, resume = false, dryRun = false, reportOnly = false;
};

SensitivityOptions parseOptions(const std::vector<std::string>& raw) {
  SensitivityOptions o;
  CliArgs a;
  try {
    a = parseCliArgs(raw, {"--out", "--jobs", "--only", "--report", "--scenes", "--records"},
                     {"--quick", "--resume", "--dry-run", "--report-only"});
    if (a.positional.size() > 1) throw std::invalid_argument("unexpected argument '" + a.positional[1] + "'");
    const std::string j = a.value("--jobs", std::to_string(std::max(1u, std::thread::hardware_concurrency())));
    o.jobs = static_cast<int>(integerOption("--jobs", j, 1, 4096));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  o.quick = a.has("--quick"), o.resume = a.has("--resume"), o.dryRun = a.has("--dry-run");
  o.reportOnly = a.has("--report-only");
  o.planPath = a.positional.empty() ? sourceTreeFile("scenes/sensitivity.yaml") : a.positional[0];
  o.outDir = a.value("--out", o.quick ? "outputs/sensitivity-quick" : "outputs/sensitivity");
  o.reportPath = a.value("--report", o.quick ? o.outDir + "/SENSITIVITY.md" : std::string("docs/SENSITIVITY.md"));
  o.recordDir = a.value("--records", (fs::path(o.reportPath).parent_path() / "sensitivity" / "points").string());
  o.scenesDir = a.value("--scenes", fs::path(sourceTreeFile("scenes/paper_common.yaml")).parent_path().string());
  o.only = splitCommaList(a.value("--only", ""));
  return o;
}

void printDryRun(const StudyEstimate& e, const std::vector<SensitivityPoint>& points) {
  for (const SensitivityPoint& p : points)
    if (!p.notRun.empty()) std::printf("not run: %s: %s\n", p.folder.c_str(), p.notRun.c_str());
  int toRun = 0;
  for (const StudyRunCost& r : e.runs) {
    std::printf("%-8s %s  (%s, %.2g CPU-h)\n", r.done ? "done" : "run", r.dir.c_str(), r.point.c_str(),
                r.cpuSeconds / 3600);
    toRun += !r.done;
  }
  std::printf("%zu points, %zu runs (%d to run); estimated %.1f CPU-hours to run, %.1f for the whole study\n",
              points.size(), e.runs.size(), toRun, e.cpuSecondsToRun / 3600, e.cpuSeconds / 3600);
  std::printf("  from `sawtooth check`'s estimate (a timed burst of settling steps per figure scene):");
  for (const auto& [stem, rate] : e.cpuPerParticleStep) std::printf(" %s %.3g us", stem.c_str(), rate * 1e6);
  std::printf(" per particle-step; a packed, shaken bed costs more, a loaded machine takes longer in wall time\n");
}

// A folder as the report names it: relative to the working directory, or its last two components when
// it lies elsewhere (a report in the repository names no path outside it).
std::string displayedDir(const std::string& dir) {
  std::error_code ec;
  const fs::path rel = fs::relative(fs::absolute(dir), fs::current_path(), ec);
  if (!ec && !rel.empty() && rel.begin()->string() != "..") return rel.generic_string();
  const fs::path abs = fs::absolute(dir).lexically_normal();
  return (abs.parent_path().filename() / abs.filename()).generic_string();
}

// The points' records that match their planned runs (nullopt: none, or stale, which is said).
std::vector<std::optional<PointRecord>> loadRecords(const SensitivityOptions& o, std::vector<SensitivityPoint>& points) {
  std::vector<std::optional<PointRecord>> records;
  for (SensitivityPoint& p : points) {
    std::string why;
    records.push_back(p.notRun.empty() ? readPointRecord(o.recordDir, p, why) : std::nullopt);
    if (!why.empty()) std::fprintf(stderr, "sensitivity: %s\n", why.c_str());
    p.recorded = records.back().has_value();
  }
  return records;
}

// Evaluate a point from its runs and record it when they are all complete. Returns the result.
PointResult evaluateAndRecord(const SensitivityOptions& o, SensitivityPoint& p, const SensitivityPlan& plan) {
  PointResult r = evaluatePoint(p, plan);
  if (p.notRun.empty() && r.runsTotal > 0 && r.runsDone == r.runsTotal) writePointRecord(o.recordDir, r);
  return r;
}

// Every point's result: from its runs where they are all there, else from its record (a point with
// neither is evaluated as it is: missing). fromRecordsOnly: read no run folder (writes nothing), for
// --dry-run. Complete points are recorded unless fromRecordsOnly.
std::vector<PointResult> collectResults(const SensitivityOptions& o, const SensitivityPlan& plan,
                                        std::vector<SensitivityPoint>& points,
                                        const std::vector<std::optional<PointRecord>>& records, bool fromRecordsOnly) {
  std::vector<PointResult> results;
  for (std::size_t i = 0; i < points.size(); ++i) {
    PointResult r;
    r.point = &points[i];
    if (!fromRecordsOnly) r = evaluateAndRecord(o, points[i], plan);
    const bool complete = !fromRecordsOnly && r.runsTotal > 0 && r.runsDone == r.runsTotal;
    if (records[i] && !complete) r = resultFromRecord(points[i], *records[i], plan);
    results.push_back(std::move(r));
  }
  return results;
}

// The report from whatever runs and records exist.
void writeReport(const SensitivityOptions& o, const SensitivityPlan& plan, std::vector<SensitivityPoint>& points,
                 const std::vector<std::optional<PointRecord>>& records) {
  const std::vector<PointResult> results = collectResults(o, plan, points, records, false);
  const fs::path report = fs::absolute(o.reportPath);
  const std::string plotDir = (report.parent_path() / "sensitivity").string();
  fs::create_directories(report.parent_path());
  writeFileAtomic(report.string(), sensitivityReport(plan, results, displayedDir(o.outDir), displayedDir(o.recordDir),
                                                     plotDir, "sensitivity/"));
  const std::string twin = twinPath(report.string());
  writeFileAtomic(twin, jsonFileText(sensitivityJson(plan, results)));
  std::fprintf(stderr, "sensitivity: wrote %s, %s and its plots in %s\n", o.reportPath.c_str(), twin.c_str(),
               plotDir.c_str());
}

// Plan added points, load their records and append both; returns their folders, comma-separated.
std::string appendPoints(const SensitivityOptions& o, const SensitivityPlan& plan, std::vector<SensitivityPoint>& added,
                         std::vector<SensitivityPoint>& points, std::vector<std::optional<PointRecord>>& records,
                         const std::string& scenes) {
  planSensitivityPoints(added, plan, scenes, o.outDir);
  std::vector<std::optional<PointRecord>> addedRecords = loadRecords(o, added);
  std::string list;
  for (std::size_t i = 0; i < added.size(); ++i) {
    list += (list.empty() ? "" : ", ") + added[i].folder;
    points.push_back(std::move(added[i]));
    records.push_back(std::move(addedRecords[i]));
  }
  return list;
}

// With cross: {auto: N}, once the one-at-a-time pass is complete: choose the crossed pairs from its
// results, plan their points (appended to points) and load their records. Returns whether it did.
bool addChosenCrosses(const SensitivityOptions& o, SensitivityPlan& plan, std::vector<SensitivityPoint>& points,
                      std::vector<std::optional<PointRecord>>& records, const std::string& scenes,
                      bool fromRecordsOnly) {
  if (!plan.autoCross || !plan.crosses.empty()) return false;
  const std::vector<PointResult> results = collectResults(o, plan, points, records, fromRecordsOnly);
  const auto pairs = chooseCrosses(plan, results);
  if (pairs.empty()) return false;
  plan.crosses = pairs;
  // The cross asks whether a pair makes the disagreeing claims hold: its points run their figures only
  // (Fig. 8's 50 s runs, a third of a point, serve the steady-state claim alone).
  const std::vector<std::string> figures = figuresOfClaims(plan, crossedClaims(plan, results));
  std::vector<SensitivityPoint> added;
  for (SensitivityPoint& p : expandSensitivityPoints(plan, o.only))
    if (p.crossed) {
      p.figures = figures;
      added.push_back(std::move(p));
    }
  appendPoints(o, plan, added, points, records, scenes);
  std::string list;
  for (const auto& [a, b] : pairs) list += (list.empty() ? "" : ", ") + a + " × " + b;
  std::fprintf(stderr, "sensitivity: crossed pairs chosen from the one-at-a-time results: %s (%zu points)\n",
               list.c_str(), added.size());
  return true;
}

// With confirm: in the plan, once no confirmation point is planned yet: the confirmation points of the
// verdicts measured so far (their records loaded), appended to points. Returns whether any was added.
bool addConfirmations(const SensitivityOptions& o, const SensitivityPlan& plan, std::vector<SensitivityPoint>& points,
                      std::vector<std::optional<PointRecord>>& records, const std::string& scenes,
                      bool fromRecordsOnly) {
  if (!plan.confirm) return false;
  for (const SensitivityPoint& p : points)
    if (p.confirm) return false;
  std::vector<std::map<std::string, Verdict>> verdicts;
  for (const PointResult& r : collectResults(o, plan, points, records, fromRecordsOnly)) {
    verdicts.emplace_back();
    for (const auto& [id, c] : r.claims)
      if (c.runs == ClaimRuns::complete) verdicts.back()[id] = c.verdict;
  }
  std::vector<SensitivityPoint> added = confirmationPoints(plan, points, verdicts);
  if (added.empty()) return false;
  const std::string list = appendPoints(o, plan, added, points, records, scenes);
  std::fprintf(stderr, "sensitivity: to confirm at the confirm setting: %s\n", list.c_str());
  return true;
}

// The report of the whole plan, whatever --only chose to run: every point from its runs or its record,
// so a pass over a few parameters never replaces the study's report with a partial one.
void writeWholePlanReport(const SensitivityOptions& o, const std::string& scenes) {
  SensitivityPlan plan = readSensitivityPlan(o.planPath, o.quick, figureSceneTable());
  std::vector<SensitivityPoint> points = expandSensitivityPoints(plan, {});
  planSensitivityPoints(points, plan, scenes, o.outDir);
  std::vector<std::optional<PointRecord>> records = loadRecords(o, points);
  addChosenCrosses(o, plan, points, records, scenes, false);
  addConfirmations(o, plan, points, records, scenes, false);
  writeReport(o, plan, points, records);
}

bool allRunsDone(const SensitivityPoint& p) {
  for (const auto& [stem, s] : p.ctx.sweeps)
    for (const ChildRun& c : s.plan.children)
      if (!runIsDone(c)) return false;
  return true;
}

// After each completed run: when it was its point's last, the point is evaluated and recorded at once,
// so a study killed later keeps every point it finished.
ChildCompleted recordFinishedPoints(const SensitivityOptions& o, const SensitivityPlan& plan,
                                    std::vector<SensitivityPoint>& points, const std::vector<ChildRun>& children) {
  auto pointOfDir = std::make_shared<std::map<std::string, std::size_t>>();
  for (std::size_t i = 0; i < points.size(); ++i)
    for (const auto& [stem, s] : points[i].ctx.sweeps)
      for (const ChildRun& c : s.plan.children) (*pointOfDir)[c.dir] = i;
  return [&o, &plan, &points, &children, pointOfDir](std::size_t index) {
    const auto it = pointOfDir->find(children[index].dir);
    if (it == pointOfDir->end()) return;
    SensitivityPoint& p = points[it->second];
    if (!allRunsDone(p)) return;
    const PointResult r = evaluateAndRecord(o, p, plan);
    if (r.runsDone == r.runsTotal)
      std::fprintf(stderr, "\nsensitivity: point %s finished; recorded in %s\n", p.folder.c_str(),
                   pointRecordPath(o.recordDir, p).c_str());
  };
}

// One pass's runs; each point is recorded as soon as its last run completes. what: the pass in the log.
RunnerResult runPass(const SensitivityOptions& o, const SensitivityPlan& plan, std::vector<SensitivityPoint>& points,
                     const std::vector<ChildRun>& children, const std::string& what) {
  return runChildren(children, o.jobs, "/proc/self/exe", stderr, "sensitivity (" + what + ")",
                     recordFinishedPoints(o, plan, points, children));
}

}  // namespace

int runSensitivityCommand(const std::vector<std::string>& raw) {
  const SensitivityOptions o = parseOptions(raw);
  SensitivityPlan plan = readSensitivityPlan(o.planPath, o.quick, figureSceneTable());
  std::vector<SensitivityPoint> points;
  try {
    points = expandSensitivityPoints(plan, o.only);
  } catch (const std::invalid_argument& e) {
    throw UsageError(std::string("--only: ") + e.what());
  }
  const bool runs = !o.dryRun && !o.reportOnly;
  if (runs && !o.resume && fs::exists(o.outDir + "/baseline"))
    throw UsageError(o.outDir + " already holds a study: add --resume to continue it (finished runs are reused), "
                     "or choose another --out");
  const std::string scenes = writeStudyScenes(plan, o.scenesDir, o.outDir, true);
  planSensitivityPoints(points, plan, scenes, o.outDir);
  std::vector<std::optional<PointRecord>> records = loadRecords(o, points);
  // Points finished before this invocation (their runs all reused) are recorded before anything runs.
  if (runs)
    for (SensitivityPoint& p : points)
      if (p.notRun.empty() && !p.recorded && allRunsDone(p)) evaluateAndRecord(o, p, plan);
  addChosenCrosses(o, plan, points, records, scenes, o.dryRun);
  if (o.dryRun || o.reportOnly) addConfirmations(o, plan, points, records, scenes, o.dryRun);
  if (o.dryRun) {
    printDryRun(estimateStudy(points), points);
    if (plan.autoCross && plan.crosses.empty())
      std::printf("crossed: every pair of the %d parameters that move the disagreeing claims most, chosen once the "
                  "one-at-a-time pass is complete (not counted above)\n", plan.autoCross);
    return kExitOk;
  }
  writeFileAtomic(o.outDir + "/plan.yaml", readFileOrEmpty(o.planPath));
  for (const SensitivityPoint& p : points)
    if (!p.notRun.empty()) std::fprintf(stderr, "sensitivity: not run: %s: %s\n", p.folder.c_str(), p.notRun.c_str());
  RunnerResult r1, r2, r3;
  if (runs) {
    const std::vector<ChildRun> oneAtATime = sensitivityChildren(points, PointPass::OneAtATime, true);
    std::fprintf(stderr, "sensitivity: %zu points; %zu one-at-a-time runs, then the crossed ones, %d at once, into %s\n",
                 points.size(), oneAtATime.size(), o.jobs, o.outDir.c_str());
    r1 = runPass(o, plan, points, oneAtATime, "one at a time");
    if (!r1.interrupted) {
      addChosenCrosses(o, plan, points, records, scenes, false);
      const std::vector<ChildRun> crossed = sensitivityChildren(points, PointPass::Crossed, true);
      std::fprintf(stderr, "sensitivity: %zu crossed runs\n", crossed.size());
      r2 = runPass(o, plan, points, crossed, "crossed");
    }
    // The confirmations, once the grid is complete: where a verdict changed, at the confirm setting.
    if (!r1.interrupted && !r2.interrupted && !r1.failed && !r2.failed) {
      addConfirmations(o, plan, points, records, scenes, false);
      const std::vector<ChildRun> confirm = sensitivityChildren(points, PointPass::Confirm, true);
      std::fprintf(stderr, "sensitivity: %zu confirmation runs\n", confirm.size());
      r3 = runPass(o, plan, points, confirm, "confirm");
    }
    std::fprintf(stderr, "sensitivity: runs %d completed, %d reused, %d failed in %s\n",
                 r1.completed + r2.completed + r3.completed, r1.reused + r2.reused + r3.reused,
                 r1.failed + r2.failed + r3.failed,
                 formatDuration(r1.wallSeconds + r2.wallSeconds + r3.wallSeconds).c_str());
  }
  if (o.only.empty())
    writeReport(o, plan, points, records);
  else
    writeWholePlanReport(o, scenes);
  if (r1.interrupted || r2.interrupted || r3.interrupted) return exitForSignal(SIGINT);
  return (r1.failed + r2.failed + r3.failed) ? kExitNumericalAbort : kExitOk;
}

}  // namespace saw
