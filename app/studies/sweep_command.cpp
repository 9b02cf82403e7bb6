#include "app/studies/sweep_command.h"

#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <regex>
#include <stdexcept>
#include <thread>

#include "app/cli/command_usage.h"
#include "app/cli/cli_args.h"
#include "app/cli/exit_codes.h"
#include "app/cli/usage_error.h"
#include "app/run/output_files.h"
#include "app/run/run_estimate.h"
#include "app/scene/scene_error.h"
#include "app/scene/scene_reader.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/sweep_job_files.h"
#include "app/studies/sweep_plan.h"
#include "app/studies/sweep_records.h"
#include "render/io_error.h"
#include "sim/sim_error.h"
#include "sim/world.h"

namespace saw {
namespace {

// A job file goes into a folder that exists and can be written: checked before anything is written.
void requireWritableFolderOf(const std::string& file, const std::string& option) {
  std::filesystem::path parent = std::filesystem::absolute(file).parent_path();
  std::error_code ec;
  if (!std::filesystem::is_directory(parent, ec))
    throw IoError(option + " " + file + ": the folder " + parent.string() + " does not exist (create it first)");
  if (access(parent.c_str(), W_OK) != 0) throw IoError(option + " " + file + ": the folder " + parent.string() +
                                                       " cannot be written");
}

// The command that aggregates the sweep later, with every option that shapes the plan and absolute paths.
std::string aggregateCommand(const std::string& exe, const SweepPlan& plan, const CliArgs& args) {
  std::string o = shellQuote(exe) + " sweep " + shellQuote(std::filesystem::absolute(plan.spec.scenePath).string()) +
                  " --out " + shellQuote(plan.outDir) + " --aggregate-only";
  if (args.has("--quick")) o += " --quick";
  for (const std::string& s : args.all("--set")) o += " --set " + shellQuote(s);
  return o;
}

// The seconds per step of the first run on this machine, measured like `check` does.
double probeFirstRun(const SweepPlan& plan) {
  if (plan.children.empty()) return 0;
  const ChildRun& c = plan.children[0];
  std::vector<std::string> own;
  for (std::size_t k = 0; k + 1 < c.args.size(); ++k)
    if (c.args[k] == "--set") own.push_back(c.args[k + 1]);
  const Scene s = readSceneFromString(plan.frozenText, plan.frozenPath, own);
  World world(s, InitialFill::RandomLattice);
  return estimateRun(s, world).secondsPerStep;
}

SlurmResources slurmOptions(const CliArgs& args) {
  SlurmResources r;
  r.time = args.value("--slurm-time", "");
  r.mem = args.value("--slurm-mem", "");
  // What sbatch accepts: minutes, MM:SS, HH:MM:SS, D-HH, D-HH:MM, D-HH:MM:SS; a size with a unit.
  if (args.options.count("--slurm-time") &&
      !std::regex_match(r.time, std::regex(R"(\d+(:\d{1,2}){0,2}|\d+-\d{1,2}(:\d{1,2}){0,2})")))
    throw std::invalid_argument("--slurm-time: expected minutes, HH:MM:SS or D-HH:MM:SS, found '" + r.time + "'");
  if (args.options.count("--slurm-mem") && !std::regex_match(r.mem, std::regex(R"(\d+[KMGT]?)")))
    throw std::invalid_argument("--slurm-mem: expected a size such as 800M or 4G, found '" + r.mem + "'");
  return r;
}

// The plan to aggregate: the one frozen in the sweep folder. A scene given on the command line must
// plan the very same sweep; another (edited since, other --set or --quick) is refused.
SweepPlan frozenPlanChecked(const std::string& scenePath, const std::string& outDir, const CliArgs& args) {
  const SweepPlan frozen = readFrozenPlan(outDir);
  if (scenePath.empty()) return frozen;
  const SweepPlan now = planSweep(scenePath, outDir, args.all("--set"), args.has("--quick"));
  if (now.planHash != frozen.planHash)
    throw SceneError(scenePath, 0, 0, "", "the sweep frozen in " + frozen.outDir + "/sweep_plan.json (plan hash " +
                                              frozen.planHash + ", scene hash " + frozenSceneHash(frozen) + ")",
                     "another sweep (plan hash " + now.planHash + ", scene hash " + frozenSceneHash(now) + ")",
                     "the scene file, --set or --quick differ from when the sweep was planned; aggregate with the "
                     "options it was planned with, or from the frozen plan alone: sawtooth sweep --aggregate-only "
                     "--out " + shellQuote(frozen.outDir));
  return frozen;
}

// --slurm FILE / --parallel FILE: the job files that run the plan's command lines, and how to aggregate
// afterwards. Everything that can fail is checked before the first file is written.
void writeJobFiles(const SweepPlan& plan, const CliArgs& args, const std::string& exe, const SlurmResources& slurmGiven) {
  const bool slurm = args.options.count("--slurm") > 0, parallel = args.options.count("--parallel") > 0;
  if (slurm) requireWritableFolderOf(args.value("--slurm", ""), "--slurm");
  if (parallel) requireWritableFolderOf(args.value("--parallel", ""), "--parallel");
  const std::string hint = aggregateCommand(exe, plan, args);
  std::string script;
  if (slurm) {
    const bool measure = slurmGiven.time.empty();
    script = slurmScript(plan, exe, slurmResources(plan, measure ? probeFirstRun(plan) : 0, slurmGiven), hint);
  }
  writeFrozenScene(plan);
  if (slurm) writeFileAtomic(args.value("--slurm", ""), script);
  if (parallel) writeFileAtomic(args.value("--parallel", ""), parallelJobList(plan, exe));
  std::fprintf(stderr, "wrote job files for %zu runs", plan.runs.size());
  if (slurm)
    std::fprintf(stderr, "; submit: sbatch %s",
                 shellQuote(std::filesystem::absolute(args.value("--slurm", "")).string()).c_str());
  if (parallel)
    std::fprintf(stderr, "; run: parallel --jobs N < %s",
                 shellQuote(std::filesystem::absolute(args.value("--parallel", "")).string()).c_str());
  std::fprintf(stderr, "\nresubmitting is safe (finished runs are skipped); afterwards aggregate with:\n  %s\n",
               hint.c_str());
}

}  // namespace

int runSweepCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  int jobs = 1;
  SlurmResources slurmGiven;
  try {
    args = parseCliArgs(rawArgs, {"--jobs", "--out", "--slurm", "--parallel", "--set", "--slurm-time", "--slurm-mem", "--records"},
                        {"--dry-run", "--aggregate-only", "--include-incomplete", "--quick", "--quiet"});
    const bool aggregateFromFolder = args.has("--aggregate-only") && args.positional.empty() && args.options.count("--out");
    if (args.positional.size() != 1 && !aggregateFromFolder)
      throw std::invalid_argument("expected one scene file (--aggregate-only --out DIR needs none)");
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    jobs = static_cast<int>(integerOption("--jobs", args.value("--jobs", std::to_string(hw)), 1, 4096));
    slurmGiven = slurmOptions(args);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::string scenePath = args.positional.empty() ? std::string() : args.positional[0];
  const std::string outDefault = "outputs/" + std::filesystem::path(scenePath).stem().string() + "-sweep";
  const std::string outDir = args.value("--out", outDefault);
  const bool includeIncomplete = args.has("--include-incomplete");
  const std::string recordsDir = args.value("--records", "");

  if (args.has("--aggregate-only")) {
    const SweepPlan plan = frozenPlanChecked(scenePath, outDir, args);
    if (!recordsDir.empty()) requireRecordsOfThisSweep(recordsDir, plan.frozenText);
    const std::vector<RunSummary> rows = writeAggregate(plan, includeIncomplete, recordsDir);
    const std::vector<std::string> unfinished = describeUnfinished(rows, plan.outDir);
    std::fprintf(stderr, "wrote %s/aggregate.csv (%zu rows, %zu not completed)\n", plan.outDir.c_str(), rows.size(),
                 unfinished.size());
    for (const std::string& u : unfinished) std::fprintf(stderr, "  not completed: %s\n", u.c_str());
    if (!unfinished.empty())
      std::fprintf(stderr, "%s%zu of %zu runs did not complete; %s (run or resubmit them: they continue)\n",
                   errorPrefix("sweep").c_str(), unfinished.size(), rows.size(),
                   includeIncomplete ? "their truncated means are included (--include-incomplete)"
                                     : "their means are left out (nan; --include-incomplete keeps them)");
    return unfinished.empty() ? kExitOk : kExitNumericalAbort;
  }

  const SweepPlan plan = planSweep(scenePath, outDir, args.all("--set"), args.has("--quick"));
  const std::string exe = selfExecutable();
  std::fprintf(stderr, "sweep %s: %zu runs (%zu parameter points x %zu seeds) into %s\n", scenePath.c_str(),
               plan.runs.size(), plan.runs.size() / std::max<std::size_t>(plan.spec.seeds.size(), 1),
               plan.spec.seeds.size(), plan.outDir.c_str());

  // The runs to start: not done in their folders, and not recorded in recordsDir with their scene hash.
  std::vector<ChildRun> toRun;
  std::vector<std::size_t> planIndex;
  std::vector<bool> recorded(plan.children.size(), false);
  int staleRecords = 0;
  if (!recordsDir.empty()) requireRecordsOfThisSweep(recordsDir, plan.frozenText);
  const bool sameSweep = !recordsDir.empty() && recordsOfThisSweep(recordsDir, plan.frozenText);
  for (std::size_t i = 0; i < plan.children.size(); ++i) {
    const ChildRun& c = plan.children[i];
    bool stale = false;
    if (!recordsDir.empty() && !runIsDone(c) &&
        readSweepRecord(recordsDir, plan.runs[i].folder, c.expectedHash, sameSweep, &stale)) {
      recorded[i] = true;
      continue;
    }
    staleRecords += stale ? 1 : 0;
    toRun.push_back(c);
    planIndex.push_back(i);
  }
  if (!recordsDir.empty())
    std::fprintf(stderr, "sweep: %zu runs recorded in %s (not run again)%s\n", plan.children.size() - toRun.size(),
                 recordsDir.c_str(),
                 staleRecords ? (", " + std::to_string(staleRecords) + " records of another scene hash (run again)").c_str()
                              : "");
  if (args.has("--dry-run")) {
    for (std::size_t i = 0; i < plan.children.size(); ++i) {
      const ChildRun& c = plan.children[i];
      std::printf("%s%s\n", recorded[i] ? "# recorded: " : runIsDone(c) ? "# done: " : "", commandLine(exe, c).c_str());
    }
    return kExitOk;
  }
  if (args.options.count("--slurm") || args.options.count("--parallel")) {
    writeJobFiles(plan, args, exe, slurmGiven);
    return kExitOk;
  }
  writeFrozenScene(plan);
  // Each run's record is written as soon as it completes, so an interrupted batch keeps its finished runs.
  const ChildCompleted record = [&](std::size_t k) {
    if (recordsDir.empty()) return;
    const std::size_t i = planIndex[k];
    RunSummary s = summarizeRun(plan.outDir + "/" + plan.runs[i].folder, plan.spec.averageFrom);
    s.axisValues = plan.runs[i].axisValues;
    s.seed = plan.runs[i].seed;
    s.folder = plan.runs[i].folder;
    if (!s.completed()) return;
    writeRecordsScene(recordsDir, plan.frozenText);
    writeSweepRecord(recordsDir, s, plan.children[i].expectedHash);
  };
  const RunnerResult r =
      runChildren(toRun, jobs, "/proc/self/exe", args.has("--quiet") ? nullptr : stderr, "sweep", record);
  std::fprintf(stderr, "sweep: %d completed, %d reused, %d failed in %s\n", r.completed, r.reused, r.failed,
               formatDuration(r.wallSeconds).c_str());
  const std::vector<RunSummary> rows = writeAggregate(plan, includeIncomplete, recordsDir);
  const std::vector<std::string> unfinished = describeUnfinished(rows, plan.outDir);
  std::fprintf(stderr, "wrote %s/aggregate.csv (%zu rows, %zu not completed)\n", plan.outDir.c_str(), rows.size(),
               unfinished.size());
  // A failed or interrupted run says why (runnerExitCode); a plan with runs left unfinished is exit 3.
  if (const int code = runnerExitCode(r)) return code;
  return unfinished.empty() ? kExitOk : kExitNumericalAbort;
}

}  // namespace saw
