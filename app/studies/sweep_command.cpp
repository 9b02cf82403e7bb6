#include "app/studies/sweep_command.h"

#include <cstdio>
#include <algorithm>
#include <filesystem>
#include <stdexcept>
#include <thread>

#include "app/cli/cli_args.h"
#include "app/run/output_files.h"
#include "app/studies/sweep_aggregate.h"
#include "app/studies/sweep_plan.h"
#include "app/cli/usage_error.h"

namespace saw {

int runSweepCommand(const std::vector<std::string>& rawArgs) {
  CliArgs args;
  int jobs = 1;
  try {
    args = parseCliArgs(rawArgs, {"--jobs", "--out", "--slurm", "--parallel", "--set"},
                        {"--dry-run", "--aggregate-only", "--quick", "--quiet"});
    if (args.positional.size() != 1) throw std::invalid_argument("expected one scene file");
    const unsigned hw = std::max(1u, std::thread::hardware_concurrency());
    jobs = static_cast<int>(integerOption("--jobs", args.value("--jobs", std::to_string(hw)), 1, 4096));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  const std::string scenePath = args.positional[0];
  const std::string stem = std::filesystem::path(scenePath).stem().string();
  const SweepPlan plan = planSweep(scenePath, args.value("--out", "outputs/" + stem + "-sweep"), args.all("--set"),
                                   args.has("--quick"));
  const std::string exe = selfExecutable();
  const std::string cwd = std::filesystem::current_path().string();
  std::fprintf(stderr, "sweep %s: %zu runs (%zu parameter points x %zu seeds) into %s\n", scenePath.c_str(),
               plan.runs.size(), plan.runs.size() / std::max<std::size_t>(plan.spec.seeds.size(), 1),
               plan.spec.seeds.size(), plan.outDir.c_str());

  if (args.has("--dry-run")) {
    for (const ChildRun& c : plan.children)
      std::printf("%s%s\n", runIsDone(c) ? "# done: " : "", commandLine(exe, c).c_str());
    return 0;
  }
  if (args.options.count("--slurm") || args.options.count("--parallel")) {
    writeFrozenScene(plan);
    if (args.options.count("--slurm")) writeFileAtomic(args.value("--slurm", ""), slurmScript(plan, exe, cwd));
    if (args.options.count("--parallel"))
      writeFileAtomic(args.value("--parallel", ""), parallelJobList(plan, exe, cwd));
    std::fprintf(stderr, "wrote job files for %zu runs; run them, then: sawtooth sweep %s --out %s --aggregate-only\n",
                 plan.runs.size(), scenePath.c_str(), plan.outDir.c_str());
    return 0;
  }
  int code = 0;
  if (!args.has("--aggregate-only")) {
    writeFrozenScene(plan);
    const RunnerResult r = runChildren(plan.children, jobs, "/proc/self/exe", args.has("--quiet") ? nullptr : stderr, "sweep");
    std::fprintf(stderr, "sweep: %d completed, %d reused, %d failed in %s\n", r.completed, r.reused, r.failed,
                 formatDuration(r.wallSeconds).c_str());
    code = runnerExitCode(r);
  }
  const std::vector<RunSummary> rows = writeAggregate(plan);
  int missing = 0;
  for (const RunSummary& s : rows) missing += s.status != "completed";
  std::fprintf(stderr, "wrote %s/aggregate.csv (%zu rows, %d not completed)\n", plan.outDir.c_str(), rows.size(),
               missing);
  return code;
}

}  // namespace saw
