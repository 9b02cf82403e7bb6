// The job files of a sweep: a GNU parallel list and a Slurm job array, both running exactly the
// command lines a local sweep runs (`run --out DIR --continue`), so that resubmitting either is always
// safe: a finished run is skipped, an interrupted one continues from its checkpoint, a missing one
// starts. Every path in them is absolute and quoted, so they work from any folder, and in folders
// with spaces.
#pragma once

#include <string>

#include "app/cli/shell_text.h"
#include "app/studies/sweep_plan.h"

namespace saw {

// "EXE run SCENE --out DIR --continue --set k=v ... --log DIR/log.txt --quiet", shell-quoted.
std::string commandLine(const std::string& exe, const ChildRun& run);
// One command per line, for `parallel --jobs N < FILE`.
std::string parallelJobList(const SweepPlan& plan, const std::string& exe);

// What a Slurm task asks for. Empty strings: derived from the plan.
struct SlurmResources {
  std::string time;        // --time, e.g. "1:30:00"
  std::string mem;         // --mem, e.g. "600M"
  int cpusPerTask = 0;     // 0: the largest solver.threads of the runs
};

// The Slurm defaults for a plan: --cpus-per-task the largest solver.threads; --time the longest
// run's estimate (its steps at secondsPerStep measured on the first run, scaled by its bead count)
// with kSlurmTimeMargin and at least kSlurmMinMinutes; --mem from the bead count (slurmMemory).
SlurmResources slurmResources(const SweepPlan& plan, double secondsPerStepFirstRun, const SlurmResources& given);
// Megabytes a run of this many beads needs, with a margin: "600M".
std::string slurmMemory(std::size_t beads, bool render);

// A Slurm job array (one task per run) running the same command lines. aggregateHint: the command
// that aggregates afterwards. Throws std::invalid_argument for a path Slurm cannot take (a double
// quote or a line break).
std::string slurmScript(const SweepPlan& plan, const std::string& exe, const SlurmResources& res,
                        const std::string& aggregateHint);

}  // namespace saw
